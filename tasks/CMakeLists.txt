# tasks/ binds the simulation (engine/) to the QD code (qd/), a target per room:
# hexapod/ (the robot's QD and downstream tasks, grids, scorer), run/ (a run's configuration,
# lifecycle and folder), analysis/ (statistics and figures across runs), compare/ (MuJoCo
# against DART), render/ (elites to video), bench/ (the benchmarks of the QD core, the encoder
# and rendering), explore/ (the explorer's pages)
add_library(ruda_hexapod STATIC
  hexapod/downstream_task.cc
  hexapod/hand_coded_grids.cc
  hexapod/hexapod_qd_metrics.cc
  hexapod/hexapod_scorer.cc
  hexapod/navigation_resimulation.cc
  hexapod/qd_tasks.cc
)
target_link_libraries(ruda_hexapod PUBLIC ruda_engine ruda_qd)

add_library(ruda_run STATIC
  run/checkpoint.cc
  run/elite_selection.cc
  run/experiment.cc
  run/npy.cc
  run/run_config.cc
  run/archive_folder.cc
  run/run_folder.cc
  run/run_records.cc
  run/slurm_array.cc
  run/sweep.cc
)
target_link_libraries(ruda_run PUBLIC ruda_hexapod ruda_variants ruda_mpi ruda_dart_client)

# the paper's claims (analysis/paper_claims.json) are compiled in, so an installed ruda has them
file(READ analysis/paper_claims.json RUDA_PAPER_CLAIMS)
configure_file(analysis/paper_claims.cc.in ${CMAKE_CURRENT_BINARY_DIR}/paper_claims.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS analysis/paper_claims.json)
add_library(ruda_analysis STATIC
  analysis/analysis.cc
  analysis/analysis_figures.cc
  analysis/analysis_tables.cc
  analysis/claims.cc
  analysis/gnuplot.cc
  analysis/reproduction.cc
  analysis/run_metrics.cc
  analysis/scale_ladder.cc
  analysis/statistics.cc
  ${CMAKE_CURRENT_BINARY_DIR}/paper_claims.cc
)
target_link_libraries(ruda_analysis PUBLIC ruda_run)

add_library(ruda_compare STATIC
  compare/compare_report.cc
  compare/engine_compare.cc
  compare/comparison_statistics.cc
  compare/reference_cases.cc
)
target_link_libraries(ruda_compare PUBLIC ruda_hexapod ruda_analysis ruda_dart_client ruda_bench)

# elites to video: the rendering library is linked only by what renders
add_library(ruda_tasks_render STATIC render/elite_render.cc render/side_by_side.cc)
target_link_libraries(ruda_tasks_render PUBLIC ruda_run ruda_render ruda_bench)

# the benchmarks of what tasks/ binds (ruda bench --qd, --encoder, --render): the QD core's
# costs on real evaluations, the auto-encoder's training, rendering; the engine's own benchmarks
# are engine/bench's
add_library(ruda_tasks_bench STATIC bench/encoder_benchmark.cc bench/qd_benchmark.cc
                                    bench/render_benchmark.cc)
target_link_libraries(ruda_tasks_bench PUBLIC ruda_run ruda_tasks_render ruda_bench)

# the explorer (ruda explore): HTML pages of runs and sweeps; the pages' own HTML, CSS and
# JavaScript (explore/page/) are compiled in, so an installed ruda has them
foreach(asset CSS:explorer.css CHARTS_JS:charts.js RUN_HTML:run.html RUN_JS:run.js
              SWEEP_HTML:sweep.html SWEEP_JS:sweep.js)
  string(REPLACE ":" ";" asset "${asset}")
  list(GET asset 0 asset_name)
  list(GET asset 1 asset_file)
  file(READ explore/page/${asset_file} RUDA_EXPLORER_${asset_name})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS explore/page/${asset_file})
endforeach()
configure_file(explore/page_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/explore_page_assets.cc @ONLY)
add_library(ruda_explore STATIC
  explore/descriptor_projection.cc
  explore/explorer.cc
  explore/js_literal.cc
  explore/run_page.cc
  explore/sweep_page.cc
  ${CMAKE_CURRENT_BINARY_DIR}/explore_page_assets.cc
)
target_link_libraries(ruda_explore PUBLIC ruda_tasks_render ruda_run)
