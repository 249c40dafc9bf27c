# engine/: the simulation core (model, controller, episode, evaluators, queue, genomes), and
# beside it, each a target of its own: util/ (what every room shares), mpi/, render/, dart/,
# bench/. nothing here knows archives or QD
add_subdirectory(util)

add_library(ruda_engine STATIC
  batch_evaluator.cc
  controller.cc
  contact_pairs.cc
  contact_rule.cc
  episode.cc
  evaluation.cc
  genome_file.cc
  hexapod.cc
  json_text.cc
  mujoco_model.cc
  mujoco_simulator.cc
  orientation.cc
  random_genomes.cc
  replay.cc
  result_json.cc
  servo.cc
  servo_step.cc
)
target_include_directories(ruda_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CONCURRENTQUEUE_INCLUDE_DIR})
target_link_libraries(ruda_engine PUBLIC ruda_util mujoco::mujoco OpenMP::OpenMP_CXX
                                         nlohmann_json::nlohmann_json)
set_source_files_properties(mujoco_model.cc PROPERTIES COMPILE_DEFINITIONS "${RUDA_SOURCE_DIR_DEFINITION}")

add_subdirectory(mpi)
add_subdirectory(render)
add_subdirectory(dart)
add_subdirectory(bench)

# which optional parts this build has, for ruda --version and summary.json
set_property(SOURCE util/build_info.cc DIRECTORY util APPEND PROPERTY COMPILE_DEFINITIONS
  RUDA_BUILT_MPI=$<BOOL:${RUDA_MPI_BUILT}> RUDA_BUILT_RENDER=$<BOOL:${RUDA_RENDER_BUILT}>
  RUDA_BUILT_DART=$<BOOL:${RUDA_DART_BUILT}>)
