include(GoogleTest)

# engine suites; the thread-related ones also run under ThreadSanitizer (tools/test.sh)
add_executable(engine_tests
  engine/batch_evaluator_test.cc
  engine/controller_test.cc
  engine/episode_test.cc
  engine/genome_file_test.cc
  engine/mujoco_model_test.cc
  engine/orientation_test.cc
  engine/result_queue_test.cc
)
target_include_directories(engine_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE ruda_engine Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# QD suites: no physics
add_executable(qd_tests
  qd/archive_test.cc
  qd/container_size_control_test.cc
  qd/conv_autoencoder_test.cc
  qd/descriptor_source_test.cc
  qd/nn_layers_test.cc
  qd/pca_encoder_test.cc
  qd/qd_loop_test.cc
  qd/relevance_test.cc
  qd/variation_test.cc
)
target_include_directories(qd_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(qd_tests PRIVATE ruda_qd GTest::gtest_main)
gtest_discover_tests(qd_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# tasks: the simulation bound to the QD code
add_executable(tasks_tests
  tasks/downstream_task_test.cc
  tasks/experiment_test.cc
  tasks/hexapod_scorer_test.cc
  tasks/navigation_resimulation_test.cc
  tasks/run_config_test.cc
)
target_include_directories(tasks_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(tasks_tests PRIVATE ruda_tasks GTest::gtest_main)
gtest_discover_tests(tasks_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# the command line: bad input gives a one-line error and a non-zero exit
set(RUDA_BIN $<TARGET_FILE:ruda>)
add_test(NAME cli.help COMMAND ${RUDA_BIN} --help)
add_test(NAME cli.eval_help COMMAND ${RUDA_BIN} eval --help)
add_test(NAME cli.bench_help COMMAND ${RUDA_BIN} bench --help)
add_test(NAME cli.eval_missing_model
         COMMAND ${RUDA_BIN} eval --random 1 --model ${CMAKE_SOURCE_DIR}/no/such/model.xml)
set_tests_properties(cli.eval_missing_model PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: model file not found: .*no/such/model.xml")
add_test(NAME cli.eval_missing_genome_file COMMAND ${RUDA_BIN} eval --genome /no/such/genome.json)
set_tests_properties(cli.eval_missing_genome_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: cannot read genome file /no/such/genome.json")
add_test(NAME cli.eval_needs_a_source COMMAND ${RUDA_BIN} eval)
set_tests_properties(cli.eval_needs_a_source PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.eval_random_runs COMMAND ${RUDA_BIN} eval --random 3 --threads 2 --summary)
set_tests_properties(cli.eval_random_runs PROPERTIES PASS_REGULAR_EXPRESSION "\"valid\": 3")
add_test(NAME cli.bench_json
         COMMAND ${RUDA_BIN} bench --threads 2 --seconds 0.2 --json)
set_tests_properties(cli.bench_json PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"contacts_per_step\".*\"evals_per_s\".*\"steps_per_s\".*\"threads\": 2.*\"timestep\"")
add_test(NAME cli.eval_out_refuses_to_overwrite
         COMMAND ${RUDA_BIN} eval --random 1 --out ${CMAKE_SOURCE_DIR}/models/hexapod.xml)
set_tests_properties(cli.eval_out_refuses_to_overwrite PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: .*hexapod.xml already exists")
add_test(NAME cli.eval_out_unwritable_folder
         COMMAND ${RUDA_BIN} eval --random 1 --out /no/such/folder/out.json)
set_tests_properties(cli.eval_out_unwritable_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: cannot write /no/such/folder/out.json")

# ruda run: configuration errors, folders, and a real SIGKILL followed by --resume
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_config.json "{\"iterations\": 10, \"colour\": \"red\"}")
add_test(NAME cli.run_config_unknown_key
         COMMAND ${RUDA_BIN} run --config ${CMAKE_CURRENT_BINARY_DIR}/bad_config.json
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never-written)
set_tests_properties(cli.run_config_unknown_key PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: .*bad_config.json: unknown key 'colour'")
add_test(NAME cli.run_refuses_a_non_empty_folder
         COMMAND ${RUDA_BIN} run --iterations 1 --out ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(cli.run_refuses_a_non_empty_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: .*models exists and is not empty")
add_test(NAME cli.run_resume_needs_a_run_folder COMMAND ${RUDA_BIN} run --resume ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(cli.run_resume_needs_a_run_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "ruda: error: .*is not a run folder")
add_test(NAME cli.run_unknown_variant COMMAND ${RUDA_BIN} run --variant nope)
set_tests_properties(cli.run_unknown_variant PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.run_killed_and_resumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/kill_resume_test.sh ${RUDA_BIN})
set_tests_properties(cli.run_killed_and_resumed PROPERTIES TIMEOUT 600)
