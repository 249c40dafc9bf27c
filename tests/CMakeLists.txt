include(GoogleTest)

# the suites mirror the tree: tests/engine (core, util, mpi), tests/engine/render,
# tests/engine/dart, tests/qd (and qd/nn), tests/tasks/{hexapod,run,analysis,compare,render}.
# the optional parts' suites are built only with the part (RUDA_MPI, RUDA_RENDER, RUDA_DART)

# engine suites; the thread-related ones also run under ThreadSanitizer (tools/test.sh)
add_executable(engine_tests
  engine/batch_evaluator_test.cc
  engine/controller_test.cc
  engine/convergence_test.cc
  engine/episode_test.cc
  engine/genome_file_test.cc
  engine/mpi/mpi_messages_test.cc
  engine/mujoco_model_test.cc
  engine/contact_pairs_test.cc
  engine/contact_rule_test.cc
  engine/orientation_test.cc
  engine/replay_test.cc
  engine/result_queue_test.cc
  engine/servo_accuracy_test.cc
  engine/servo_test.cc
  engine/util/atomic_file_test.cc
  engine/util/child_process_test.cc
  engine/util/enum_names_test.cc
  engine/util/file_read_test.cc
  engine/util/kolmogorov_smirnov_test.cc
  engine/util/number_format_test.cc
  engine/util/output_folder_test.cc
  engine/util/quantiles_test.cc
  engine/util/text_quoting_test.cc
)
target_include_directories(engine_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE ruda_engine ruda_mpi ruda_bench Eigen3::Eigen GTest::gtest_main)
# timeouts sized for the lab's servo, whose solver makes an episode about 3x the position
# servo's (CHANGELOG.md, 2026-12-24), and for the sanitizer builds, 2-3x slower again
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# rendering: OSMesa, PNG and ffmpeg
if(RUDA_RENDER_BUILT)
  add_executable(render_tests
    engine/render/image_test.cc
    engine/render/offscreen_renderer_test.cc
    engine/render/video_writer_test.cc
    tasks/render/elite_render_test.cc
  )
  target_include_directories(render_tests PRIVATE ${CMAKE_SOURCE_DIR} ${LODEPNG_INCLUDE_DIR})
  target_link_libraries(render_tests PRIVATE ruda_tasks_render ${LODEPNG_LIBRARY} GTest::gtest_main)
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

# the DART backend, when it is built; the module is named to the tests (the binary finds it
# beside itself)
if(RUDA_DART_BUILT)
  set(DART_MODULE_ENVIRONMENT RUDA_DART_MODULE=$<TARGET_FILE:ruda_dart>)
  add_executable(dart_tests engine/dart/dart_backend_test.cc)
  target_include_directories(dart_tests PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(dart_tests PRIVATE ruda_dart_client GTest::gtest_main)
  gtest_discover_tests(dart_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900
                       ENVIRONMENT ${DART_MODULE_ENVIRONMENT})
endif()

# QD suites: no physics
add_executable(qd_tests
  qd/archive_test.cc
  qd/container_size_control_test.cc
  qd/descriptor_normalisation_test.cc
  qd/descriptor_source_test.cc
  qd/nn/conv_autoencoder_test.cc
  qd/nn/nn_layers_test.cc
  qd/nn/winograd_layers_test.cc
  qd/pca_encoder_test.cc
  qd/qd_loop_test.cc
  qd/qd_metrics_test.cc
  qd/relevance_test.cc
  qd/variants_test.cc
  qd/variation_test.cc
)
target_include_directories(qd_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(qd_tests PRIVATE ruda_variants GTest::gtest_main)
gtest_discover_tests(qd_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# tasks: the simulation bound to the QD code
add_executable(tasks_tests
  tasks/analysis/analysis_test.cc
  tasks/analysis/claims_test.cc
  tasks/analysis/gnuplot_test.cc
  tasks/analysis/scale_ladder_test.cc
  tasks/analysis/statistics_test.cc
  tasks/bench/qd_benchmark_test.cc
  tasks/compare/compare_report_test.cc
  tasks/compare/comparison_statistics_test.cc
  tasks/hexapod/downstream_task_test.cc
  tasks/hexapod/hand_coded_grids_test.cc
  tasks/hexapod/hexapod_qd_metrics_test.cc
  tasks/hexapod/hexapod_scorer_test.cc
  tasks/hexapod/navigation_resimulation_test.cc
  tasks/run/elite_selection_test.cc
  tasks/run/experiment_test.cc
  tasks/run/numerical_faults_test.cc
  tasks/run/run_config_test.cc
  tasks/run/archive_folder_test.cc
  tasks/run/run_folder_test.cc
  tasks/run/slurm_array_test.cc
  tasks/run/sweep_test.cc
)
target_include_directories(tasks_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(tasks_tests PRIVATE ruda_run ruda_analysis ruda_compare ruda_tasks_bench
                                          GTest::gtest_main)
gtest_discover_tests(tasks_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800
                     ENVIRONMENT "${DART_MODULE_ENVIRONMENT}")

# fuzz targets, one per reader of outside input (tests/fuzz): every build replays their corpora
# (seeds, inputs the fuzzer found interesting, crash reproducers); with RUDA_FUZZ they are
# libFuzzer binaries, which tools/fuzz.sh runs for a while in tools/test.sh's fuzz stage
foreach(target config genome_file npy checkpoint run_folder mjcf csv)
  if(RUDA_FUZZ)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cc)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0)
  else()
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cc fuzz/replay_main.cc)
    set(replay "")
  endif()
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE ruda_run)
  add_test(NAME fuzz.${target}.corpus
           COMMAND fuzz_${target} ${replay} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
endforeach()

# the command line: bad input gives a one-line error and a non-zero exit
set(RUDA_BIN $<TARGET_FILE:ruda>)
# a CLI test that checks the exit status as well as the output: 0 on success, 1 for an error met
# while working, 2 for wrong usage (PASS_REGULAR_EXPRESSION alone ignores the status)
function(ruda_cli_test name status regex)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_cli.sh ${status} ${regex}
                                ${ARGN})
endfunction()
# what the refusal tests point at, in the build tree (no test writes into or aims at the sources)
set(CLI_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/cli-fixtures)
file(WRITE ${CLI_FIXTURES}/not-empty/some-file "a folder that is not a run folder and not empty\n")
file(WRITE ${CLI_FIXTURES}/existing.json "{}\n")
add_test(NAME cli.help COMMAND ${RUDA_BIN} --help)
add_test(NAME cli.eval_help COMMAND ${RUDA_BIN} eval --help)
add_test(NAME cli.bench_help COMMAND ${RUDA_BIN} bench --help)
ruda_cli_test(cli.eval_missing_model 1 "ruda: error: model file not found: .*no/such/model.xml"
              ${RUDA_BIN} eval --random 1 --model ${CLI_FIXTURES}/no/such/model.xml)
ruda_cli_test(cli.eval_missing_genome_file 1 "ruda: error: cannot read genome file /no/such/genome.json"
              ${RUDA_BIN} eval --genome /no/such/genome.json)
ruda_cli_test(cli.eval_needs_a_source 2 "ruda: error: eval: give --genome FILE or --random N"
              ${RUDA_BIN} eval)
# a batch that cannot fit memory is refused before any work; a device as an input file too
ruda_cli_test(cli.eval_random_too_large 1 "ruda: error: --random 100000000 needs about .* GB, more than half of this machine's"
              ${RUDA_BIN} eval --random 100000000)
ruda_cli_test(cli.eval_genome_from_dev_zero 1 "ruda: error: cannot read genome file /dev/zero: not a regular file"
              ${RUDA_BIN} eval --genome /dev/zero)
ruda_cli_test(cli.run_config_from_dev_zero 1 "ruda: error: cannot read config file /dev/zero: not a regular file"
              ${RUDA_BIN} run --task forward --variant hc --config /dev/zero --out ${CMAKE_CURRENT_BINARY_DIR}/dev-zero-run)
# a seed out of range is refused on the command line as in a config (CLI11 alone read -1 and
# 2^64 both as 2^64 - 1)
ruda_cli_test(cli.eval_negative_seed 2 "ruda: error: --seed: a seed is an integer in .0, 18446744073709551615., got '-1'"
              ${RUDA_BIN} eval --random 1 --seed -1)
ruda_cli_test(cli.run_seed_past_64_bits 2 "ruda: error: --seed: a seed is an integer in .0, 18446744073709551615., got '18446744073709551616'"
              ${RUDA_BIN} run --task forward --variant hc --iterations 1 --seed 18446744073709551616)
ruda_cli_test(cli.eval_random_runs 0 "\"valid\": 3"
              ${RUDA_BIN} eval --random 3 --threads 2 --summary)
ruda_cli_test(cli.bench_json 0 "\"contacts_per_step\".*\"evals_per_s\".*\"mj_step_steps_per_s\".*\"ratio_to_mj_step\".*\"solver_iterations_per_step\".*\"steps_per_s\".*\"threads\": 2.*\"timestep\""
              ${RUDA_BIN} bench --threads 2 --seconds 0.2 --json)
# the servo's accuracy, the same controllers on the same model twice: where they end agrees
ruda_cli_test(cli.bench_servo_against_itself 0 "\"final_x\": 0.0,.*\"final_y\": 0.0,.*\"final_yaw\": 0.0,.*\"mean_duty\": 0.0"
              ${RUDA_BIN} bench --servo --controllers 4 --threads 2 --against ${CMAKE_SOURCE_DIR}/models/hexapod.xml --json)
ruda_cli_test(cli.bench_against_needs_servo 1 "ruda: error: --against, --genomes and --run are for --servo"
              ${RUDA_BIN} bench --against ${CMAKE_SOURCE_DIR}/models/hexapod.xml)
# 600 rows: 450 trained and 150 validated, at 24 182 784 and 8 189 952 operations a row (the
# counts ProductsCountTheirOperations checks by hand)
ruda_cli_test(cli.bench_encoder_json 0 "\"machine_gemm_gflop_per_s\".*\"rows\": 600.*\"share_of_gemm_rate\".*\"training_gflop\": 10.8822528.*\"validation_gflop\": 1.2284928"
              ${RUDA_BIN} bench --encoder --rows 600 --epochs 1 --threads 2 --json)
# the side-by-side measurement of a run against the bench (R-MeS: no encoder to train)
set(RUN_AGAINST_BENCH ${CMAKE_CURRENT_BINARY_DIR}/run-against-bench)
ruda_cli_test(cli.run_against_bench 0 "bench before-1 .*bench after-1 .*run / bench .*where it went +evaluation"
              bash -c "rm -rf ${RUN_AGAINST_BENCH} && ${CMAKE_SOURCE_DIR}/tools/run_against_bench.sh --ruda ${RUDA_BIN} --variant rmes --iterations 2 --benches 1 --seconds 0.2 --out ${RUN_AGAINST_BENCH}")
ruda_cli_test(cli.run_against_bench_ruda_errors 2 "run_against_bench.sh: ruda run failed \\(status 2\\): ruda: error: --iterations"
              bash -c "rm -rf ${RUN_AGAINST_BENCH}-bad && ${CMAKE_SOURCE_DIR}/tools/run_against_bench.sh --ruda ${RUDA_BIN} --iterations 0 --benches 1 --seconds 0.2 --out ${RUN_AGAINST_BENCH}-bad")
ruda_cli_test(cli.eval_out_refuses_to_overwrite 1 "ruda: error: .*existing.json already exists"
              ${RUDA_BIN} eval --random 1 --out ${CLI_FIXTURES}/existing.json)
ruda_cli_test(cli.eval_out_unwritable_folder 1 "ruda: error: cannot write /no/such/folder/out.json"
              ${RUDA_BIN} eval --random 1 --out /no/such/folder/out.json)
# a folder that exists but takes no file: refused before the batch is even sized
ruda_cli_test(cli.eval_out_procfs 1 "ruda: error: cannot write /proc/ruda-eval.json: cannot create a temporary file"
              ${RUDA_BIN} eval --random 100000000 --out /proc/ruda-eval.json)

# ruda run: configuration errors, folders, and a real SIGKILL followed by --resume
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_config.json "{\"iterations\": 10, \"colour\": \"red\"}")
ruda_cli_test(cli.run_config_unknown_key 1 "ruda: error: .*bad_config.json: unknown key 'colour'"
              ${RUDA_BIN} run --config ${CMAKE_CURRENT_BINARY_DIR}/bad_config.json --out ${CMAKE_CURRENT_BINARY_DIR}/never-written)
ruda_cli_test(cli.run_refuses_a_non_empty_folder 1 "ruda: error: .*not-empty exists and is not empty"
              ${RUDA_BIN} run --iterations 1 --out ${CLI_FIXTURES}/not-empty)
ruda_cli_test(cli.run_resume_needs_a_run_folder 1 "ruda: error: .*is not a run folder"
              ${RUDA_BIN} run --resume ${CLI_FIXTURES}/not-empty)
ruda_cli_test(cli.run_unknown_variant 2 "ruda: error: --variant: nope not in"
              ${RUDA_BIN} run --variant nope)
# under mpirun, when MPI is built: 3 ranks equal a local run, faults end the job, sweeps
if(RUDA_MPI_BUILT AND MPIEXEC_EXECUTABLE)
  foreach(mode equal faults sweep)
    add_test(NAME cli.mpi_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/mpi_test.sh ${RUDA_BIN} ${mode})
    set_tests_properties(cli.mpi_${mode} PROPERTIES TIMEOUT 1800)
  endforeach()
endif()
# reliability: a campaign of SIGKILLs (during checkpoint writes too), SIGINT and SIGTERM, a
# read-only output and a full disk (tests/tools/fault_injection_test.sh); a short soak with flat
# memory and steady throughput (tools/soak.sh; alone, since it judges throughput)
add_test(NAME cli.run_fault_injection
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/fault_injection_test.sh ${RUDA_BIN})
set_tests_properties(cli.run_fault_injection PROPERTIES TIMEOUT 2700)
if(NOT RUDA_SANITIZE)
  # two minutes of R-MeS: with the lab's servo a minute of RUDA is ~25 iterations, and the
  # auto-encoder's updates (iterations 10, 30) then fall inside the judged quarters, where their
  # CPU time reads as a throughput drop; RUDA is soaked by tools/soak.sh's longer runs
  add_test(NAME cli.soak
           COMMAND bash -c "rm -rf \"$1\" && \"$0\" --minutes 2 --variant rmes --ruda \"$2\" --out \"$1\""
                   ${CMAKE_SOURCE_DIR}/tools/soak.sh ${CMAKE_CURRENT_BINARY_DIR}/soak ${RUDA_BIN})
  set_tests_properties(cli.soak PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
endif()
add_test(NAME cli.run_killed_and_resumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/kill_resume_test.sh ${RUDA_BIN})
set_tests_properties(cli.run_killed_and_resumed PROPERTIES TIMEOUT 1800)

# a genome file: a walker's controller
string(REPEAT "0.3, -0.2, " 154 GENOME_VALUES)
string(REGEX REPLACE ", $" "" GENOME_VALUES "${GENOME_VALUES}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/walker.json "{\"genome\": [${GENOME_VALUES}]}")
if(RUDA_RENDER_BUILT)
# ruda render: a small run to render from (prepared once), the files it writes, and bad input
set(RENDER_RUN ${CMAKE_CURRENT_BINARY_DIR}/render-run)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render_run.json
     "{\"iterations\": 3, \"batch_size\": 16, \"target_size\": 40, \"task_period\": 3}")
add_test(NAME cli.render_prepare_run
         COMMAND sh -c "rm -rf '${RENDER_RUN}' && '${RUDA_BIN}' run --task halfroll --variant rmes --seed 2 --threads 2 --config '${CMAKE_CURRENT_BINARY_DIR}/render_run.json' --out '${RENDER_RUN}'")
set_tests_properties(cli.render_prepare_run PROPERTIES FIXTURES_SETUP render_run)
ruda_cli_test(cli.render_best 0 "video:  .*render-run/videos/elite-[0-9]+.mp4.*poster: .*render-run/videos/poster.png"
              ${RUDA_BIN} render --run ${RENDER_RUN} --seconds 1 --fps 10 --width 320 --height 240)
set_tests_properties(cli.render_best PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_index_out_of_range 1 "ruda: error: --select index 99999 is out of range: the archive holds [0-9]+ elites"
              ${RUDA_BIN} render --run ${RENDER_RUN} --select index:0,99999)
set_tests_properties(cli.render_index_out_of_range PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_unknown_selection 1 "ruda: error: --select 'worst' is not one of best, top:K"
              ${RUDA_BIN} render --run ${RENDER_RUN} --select worst)
set_tests_properties(cli.render_unknown_selection PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_one_video_for_several 1 "ruda: error: --out .*two.mp4 names one video but 2 behaviours are selected: add --montage"
              ${RUDA_BIN} render --run ${RENDER_RUN} --select top:2 --out ${CMAKE_CURRENT_BINARY_DIR}/two.mp4)
set_tests_properties(cli.render_one_video_for_several PROPERTIES FIXTURES_REQUIRED render_run)
# an existing video is not replaced without --force, and no folder is written through a link
file(WRITE ${CLI_FIXTURES}/existing.mp4 "a user's video\n")
file(MAKE_DIRECTORY ${CLI_FIXTURES}/link-target)
file(CREATE_LINK ${CLI_FIXTURES}/link-target ${CLI_FIXTURES}/linked-videos SYMBOLIC)
ruda_cli_test(cli.render_existing_output 1 "ruda: error: .*existing.mp4 already exists: remove it, choose another --out, or give --force"
              ${RUDA_BIN} render --run ${RENDER_RUN} --out ${CLI_FIXTURES}/existing.mp4)
set_tests_properties(cli.render_existing_output PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_through_a_link 1 "ruda: error: .*linked-videos is a symbolic link: ruda does not write through one"
              ${RUDA_BIN} render --run ${RENDER_RUN} --out ${CLI_FIXTURES}/linked-videos)
set_tests_properties(cli.render_through_a_link PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_unwritable_output 1 "ruda: error: cannot write to /dev/null/videos"
              ${RUDA_BIN} render --run ${RENDER_RUN} --out /dev/null/videos)
set_tests_properties(cli.render_unwritable_output PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_without_ffmpeg 1 "ruda: error: ffmpeg not found on PATH"
              ${CMAKE_COMMAND} -E env PATH=/nonexistent ${RUDA_BIN} render --run ${RENDER_RUN} --seconds 0.2 --out ${CMAKE_CURRENT_BINARY_DIR}/no-ffmpeg)
set_tests_properties(cli.render_without_ffmpeg PROPERTIES FIXTURES_REQUIRED render_run)
ruda_cli_test(cli.render_run_without_archive 1 "ruda: error: .*not-empty is not a run folder"
              ${RUDA_BIN} render --run ${CLI_FIXTURES}/not-empty)
ruda_cli_test(cli.render_genome_needs_out 1 "ruda: error: --genome needs --out"
              ${RUDA_BIN} render --genome ${CMAKE_CURRENT_BINARY_DIR}/g.json)
ruda_cli_test(cli.render_odd_size 1 "ruda: error: --width and --height must be even"
              ${RUDA_BIN} render --run ${CLI_FIXTURES}/not-empty --width 641)
# MuJoCo's GL loader picks EGL before OSMesa: the binary must not pull libEGL in
add_test(NAME cli.render_binary_does_not_link_egl
         COMMAND sh -c "ldd '${RUDA_BIN}' | grep -q libOSMesa && ! ldd '${RUDA_BIN}' | grep -q libEGL")
ruda_cli_test(cli.render_genome_file 0 "video:  .*walker.mp4.*poster: .*walker.png.*5 frames of 320x240"
              ${RUDA_BIN} render --genome ${CMAKE_CURRENT_BINARY_DIR}/walker.json --seconds 0.5 --fps 10 --width 320 --height 240 --out ${CMAKE_CURRENT_BINARY_DIR}/walker.mp4 --force)

else()
  # a build without rendering refuses with the option and the packages
  ruda_cli_test(cli.render_not_built 1 "ruda: error: this ruda was built without rendering .*-DRUDA_RENDER=ON"
                ${RUDA_BIN} render --genome ${CMAKE_CURRENT_BINARY_DIR}/walker.json --out ${CMAKE_CURRENT_BINARY_DIR}/walker.mp4)
endif()

# ruda compare: a 5-controller comparison writes every file; bad input
ruda_cli_test(cli.compare_two_sources 1 "ruda: error: give one of --random N, --genomes FILE, --run DIR"
              ${RUDA_BIN} compare --random 3 --genomes ${CMAKE_CURRENT_BINARY_DIR}/walker.json)
ruda_cli_test(cli.compare_refuses_a_non_empty_folder 1 "ruda: error: .*not-empty exists and is not empty"
              ${RUDA_BIN} compare --random 3 --out ${CLI_FIXTURES}/not-empty)
if(RUDA_DART_BUILT)
  add_test(NAME cli.compare_five_controllers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_test.sh ${RUDA_BIN} ${CMAKE_CURRENT_BINARY_DIR}/compare-5)
  ruda_cli_test(cli.compare_unknown_detector 2
                "ruda: error: --collision: unknown collision detector 'havok' \\(ode, bullet, fcl or dart\\)"
                ${RUDA_BIN} compare --random 2 --collision havok
                --out ${CMAKE_CURRENT_BINARY_DIR}/compare-havok)
  ruda_cli_test(cli.run_unknown_floor 2
                "ruda: error: --floor: unknown DART floor 'carpet' \\(box or plane\\)"
                ${RUDA_BIN} run --engine dart --floor carpet --iterations 1
                --out ${CMAKE_CURRENT_BINARY_DIR}/run-carpet)
  # the QD loop on DART: every variant, and a SIGKILL followed by --resume
  add_test(NAME cli.run_dart_every_variant
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/dart_run_test.sh ${RUDA_BIN} ${RUDA_RENDER_BUILT})
  add_test(NAME cli.run_dart_killed_and_resumed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/kill_resume_test.sh ${RUDA_BIN} dart)
  set_tests_properties(cli.run_dart_every_variant cli.run_dart_killed_and_resumed
                       PROPERTIES TIMEOUT 1800 ENVIRONMENT "${DART_MODULE_ENVIRONMENT}")
else()
  ruda_cli_test(cli.compare_not_built 1 "ruda: error: .*built without the DART backend .*-DRUDA_DART=ON"
                ${RUDA_BIN} compare --random 2 --out ${CMAKE_CURRENT_BINARY_DIR}/compare-no-dart)
  ruda_cli_test(cli.run_dart_not_built 1 "ruda: error: .*built without the DART backend .*-DRUDA_DART=ON"
                ${RUDA_BIN} run --engine dart --iterations 1 --out ${CMAKE_CURRENT_BINARY_DIR}/run-no-dart)
endif()
if(NOT RUDA_MPI_BUILT)
  ruda_cli_test(cli.bench_mpi_not_built 1 "ruda: error: bench --mpi: this ruda was built without MPI .*-DRUDA_MPI=ON"
                ${RUDA_BIN} bench --mpi --seconds 0.2)
endif()

# cmake --install: a relocatable tree (the model and the DART module found relative to bin/ruda)
add_test(NAME cli.install_relocatable
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install-test ${RUDA_DART_BUILT})

# ruda sweep and ruda analyze on a tiny grid of real runs
add_test(NAME cli.sweep_and_analyze
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/sweep_analyze_test.sh ${RUDA_BIN} ${CMAKE_CURRENT_BINARY_DIR}/sweep-test)
set_tests_properties(cli.sweep_and_analyze PROPERTIES TIMEOUT 1800)
# ruda reproduce on a small grid: the claims and an independent check of their p-values
add_test(NAME cli.reproduce_small_grid
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/reproduce_test.sh ${RUDA_BIN} ${CMAKE_CURRENT_BINARY_DIR}/reproduce-test)
set_tests_properties(cli.reproduce_small_grid PROPERTIES TIMEOUT 1800)
# the Python module (python/tests): identity with ruda eval, input errors, the GIL, load_run.
# pytest's temporaries and caches stay in the build tree
if(RUDA_PYTHON_BUILT)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python-test ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RUDA_BINARY=$<TARGET_FILE:ruda>;PYTHONDONTWRITEBYTECODE=1")
  # docs/python.md's example, small: it runs and draws its figure
  add_test(NAME python.map_elites_example
           COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/examples/map_elites.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/map-elites-test --initial 40 --batches 2
                   --batch-size 20 --threads 2)
  set_tests_properties(python.map_elites_example PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "cells filled.*figure .*map-elites-test/map.png"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
ruda_cli_test(cli.analyze_needs_runs 2 "ruda: error: runs is required"
              ${RUDA_BIN} analyze)
ruda_cli_test(cli.sweep_unknown_variant 1 "ruda: error: unknown variant 'nope'"
              ${RUDA_BIN} sweep --variants ruda,nope --out ${CMAKE_CURRENT_BINARY_DIR}/never)
# ruda sweep --slurm: a 4-run grid as a job array under a single-node Slurm started by the test
# (skipped, saying why, where munged, slurmctld or slurmd cannot start), equal to a local sweep;
# a run stopped by SIGTERM finished by submitting again
add_test(NAME cli.slurm_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_test.sh ${RUDA_BIN} ${CMAKE_CURRENT_BINARY_DIR}/slurm-test)
set_tests_properties(cli.slurm_sweep PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
# ruda analyze on a grid with holes (what the Slurm analysis job meets): missing runs listed
add_test(NAME cli.analyze_missing_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm/analyze_missing_test.sh ${RUDA_BIN} ${CMAKE_CURRENT_BINARY_DIR}/analyze-missing-test)
set_tests_properties(cli.analyze_missing_runs PROPERTIES TIMEOUT 600)
ruda_cli_test(cli.slurm_bad_cpus 1 "ruda: error: --cpus-per-run must be at least 1"
              ${RUDA_BIN} sweep --slurm --cpus-per-run 0 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
ruda_cli_test(cli.slurm_bad_time 1 "ruda: error: --time must be HH:MM:SS or D-HH:MM:SS"
              ${RUDA_BIN} reproduce --slurm --time 4h --out ${CMAKE_CURRENT_BINARY_DIR}/never)
ruda_cli_test(cli.slurm_submit_needs_slurm 2 "ruda: error: --submit requires --slurm"
              ${RUDA_BIN} sweep --submit --out ${CMAKE_CURRENT_BINARY_DIR}/never)

# ruda explore: its parts, its refusals, and its pages in headless Chromium on a real small sweep
add_executable(explore_tests tasks/explore/explorer_parts_test.cc)
target_include_directories(explore_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(explore_tests PRIVATE ruda_explore GTest::gtest_main)
gtest_discover_tests(explore_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
ruda_cli_test(cli.explore_not_a_folder 1 "ruda: error: .*no/such/run is not a folder"
              ${RUDA_BIN} explore ${CLI_FIXTURES}/no/such/run)
ruda_cli_test(cli.explore_neither_run_nor_sweep 1 "ruda: error: .*not-empty is neither a run folder .*nor a sweep folder"
              ${RUDA_BIN} explore ${CLI_FIXTURES}/not-empty)
set(EXPLORE_SWEEP ${CMAKE_CURRENT_BINARY_DIR}/explore-sweep)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/explore_run.json
     "{\"batch_size\": 16, \"target_size\": 40, \"task_period\": 2}")
add_test(NAME cli.explore_prepare_sweep
         COMMAND sh -c "rm -rf '${EXPLORE_SWEEP}' && '${RUDA_BIN}' sweep --tasks forward --variants ruda,rmes --seeds 1 --iterations 4 --jobs 2 --config '${CMAKE_CURRENT_BINARY_DIR}/explore_run.json' --out '${EXPLORE_SWEEP}'")
set_tests_properties(cli.explore_prepare_sweep PROPERTIES FIXTURES_SETUP explore_sweep TIMEOUT 900)
# skipped (77) only where chromium is not installed
add_test(NAME cli.explorer_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/explorer_browser_test.py
                 ${RUDA_BIN} ${EXPLORE_SWEEP} ${CMAKE_CURRENT_BINARY_DIR}/explorer-browser)
set_tests_properties(cli.explorer_browser PROPERTIES FIXTURES_REQUIRED explore_sweep
                     SKIP_RETURN_CODE 77 TIMEOUT 900)
file(WRITE ${CLI_FIXTURES}/unfinished-run/config.json "{}\n")
ruda_cli_test(cli.explore_unfinished_run 1 "ruda: error: .*unfinished-run has not finished .no summary.json."
              ${RUDA_BIN} explore ${CLI_FIXTURES}/unfinished-run --out ${CMAKE_CURRENT_BINARY_DIR}/explore-unfinished)
ruda_cli_test(cli.explore_unwritable_output 1 "ruda: error: cannot write to /dev/null/explorer"
              ${RUDA_BIN} explore ${EXPLORE_SWEEP}/runs/forward-rmes-s1 --out /dev/null/explorer)
set_tests_properties(cli.explore_unwritable_output PROPERTIES FIXTURES_REQUIRED explore_sweep)
# a user's own folder is not written over without --force, and never through a link
# ruda ladder: two grids at least, each a finished ruda reproduce folder; --out checked first
ruda_cli_test(cli.ladder_needs_two_grids 2 "ruda: error: grids: At least 2 required"
              ${RUDA_BIN} ladder ${CLI_FIXTURES}/not-empty)
ruda_cli_test(cli.ladder_not_a_grid 1 "ruda: error: .*not-empty is not a grid of ruda reproduce .no runs/."
              ${RUDA_BIN} ladder ${CLI_FIXTURES}/not-empty ${CLI_FIXTURES}
              --out ${CMAKE_CURRENT_BINARY_DIR}/ladder-never)
ruda_cli_test(cli.ladder_refuses_a_users_folder 1 "ruda: error: .*not-empty exists and is not empty: choose another --out, or give --force"
              ${RUDA_BIN} ladder a b --out ${CLI_FIXTURES}/not-empty)
ruda_cli_test(cli.explore_refuses_a_users_folder 1 "ruda: error: .*not-empty exists and is not empty: choose another --out, or give --force"
              ${RUDA_BIN} explore ${EXPLORE_SWEEP}/runs/forward-rmes-s1 --out ${CLI_FIXTURES}/not-empty)
set_tests_properties(cli.explore_refuses_a_users_folder PROPERTIES FIXTURES_REQUIRED explore_sweep)
file(CREATE_LINK ${CLI_FIXTURES}/link-target ${CLI_FIXTURES}/linked-folder SYMBOLIC)
ruda_cli_test(cli.explore_through_a_link 1 "ruda: error: .*linked-folder is a symbolic link: ruda does not write through one"
              ${RUDA_BIN} explore ${EXPLORE_SWEEP}/runs/forward-rmes-s1 --out ${CLI_FIXTURES}/linked-folder --force)
set_tests_properties(cli.explore_through_a_link PROPERTIES FIXTURES_REQUIRED explore_sweep)
