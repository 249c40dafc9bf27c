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
  replay.cc
  result_json.cc
  throughput.cc
  convergence.cc
)
target_include_directories(ruda_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CONCURRENTQUEUE_INCLUDE_DIR})
target_link_libraries(ruda_engine PUBLIC mujoco::mujoco OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
set_source_files_properties(mujoco_model.cc PROPERTIES COMPILE_DEFINITIONS "${RUDA_SOURCE_DIR_DEFINITION}")

# offscreen rendering and video, a library of its own so the core engine links no GL: OSMesa
# (software GL; never libEGL, which MuJoCo's loader would pick first and fail with), lodepng for
# PNG (MuJoCo itself uses it), ffmpeg as a separate process
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)
add_library(ruda_render STATIC
  image.cc
  offscreen_renderer.cc
  video_writer.cc
)
target_include_directories(ruda_render PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${OSMESA_INCLUDE_DIR} ${LODEPNG_INCLUDE_DIR})
target_link_libraries(ruda_render PUBLIC ruda_engine PRIVATE ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY})
