add_library(ruda_engine STATIC
  batch_evaluator.cc
  controller.cc
  evaluation.cc
  episode.cc
  genome_file.cc
  hexapod.cc
  mujoco_model.cc
  orientation.cc
  random_genomes.cc
  result_json.cc
  throughput.cc
  convergence.cc
)
target_include_directories(ruda_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CONCURRENTQUEUE_INCLUDE_DIR})
target_link_libraries(ruda_engine PUBLIC mujoco::mujoco OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
set_source_files_properties(mujoco_model.cc PROPERTIES COMPILE_DEFINITIONS "${RUDA_SOURCE_DIR_DEFINITION}")
