add_executable(ruda
  main.cc
  analyze_command.cc
  command_options.cc
  compare_command.cc
  bench_command.cc
  eval_command.cc
  mpi_bench.cc
  progress.cc
  render_command.cc
  run_command.cc
)
target_include_directories(ruda PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ruda PRIVATE ruda_tasks ruda_tasks_render CLI11::CLI11)
# the binary sits in build/, next to models/ one level up in the source tree
set_target_properties(ruda PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
