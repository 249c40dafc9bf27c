# tasks/ binds the simulation (engine/) to the QD code (qd/)
add_library(ruda_tasks STATIC
  analysis.cc
  atomic_file.cc
  checkpoint.cc
  experiment.cc
  gnuplot.cc
  hand_coded_grids.cc
  npy.cc
  run_config.cc
  run_folder.cc
  run_records.cc
  statistics.cc
  downstream_task.cc
  elite_selection.cc
  compare_report.cc
  engine_compare.cc
  engine_comparison.cc
  reference_cases.cc
  hexapod_scorer.cc
  navigation_resimulation.cc
  qd_tasks.cc
  qd_benchmark.cc
)
target_include_directories(ruda_tasks PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ruda_tasks PUBLIC ruda_engine ruda_qd)

# elites to video: the rendering library is linked only by what renders
add_library(ruda_tasks_render STATIC elite_render.cc render_benchmark.cc)
target_link_libraries(ruda_tasks_render PUBLIC ruda_tasks ruda_render)
