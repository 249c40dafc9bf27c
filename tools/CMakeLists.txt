# tools/: the command line, one file per subcommand (parsing and printing; the work is in tasks/
# and engine/)
add_executable(ruda
  main.cc
  analyze_command.cc
  command_options.cc
  compare_command.cc
  bench_command.cc
  bench_costs.cc
  eval_command.cc
  explore_command.cc
  ladder_command.cc
  render_command.cc
  reproduce_command.cc
  run_command.cc
  sweep_launch.cc
)
target_include_directories(ruda PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ruda PRIVATE ruda_run ruda_analysis ruda_compare ruda_tasks_render ruda_explore
                                   ruda_bench ruda_tasks_bench CLI11::CLI11)
# the binary sits in build/, next to models/ one level up in the source tree
set_target_properties(ruda PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# cmake --install: a relocatable tree, bin/ruda, lib/ruda/libruda_dart.so (engine/dart) and
# share/ruda/models/ (the binary finds both relative to itself)
install(TARGETS ruda RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/models/hexapod.xml ${CMAKE_SOURCE_DIR}/models/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ruda/models)
