# offscreen rendering and video, a library of its own so the core engine links no GL: OSMesa
# (software GL; never libEGL, which MuJoCo's loader would pick first and fail with), lodepng for
# PNG (MuJoCo itself uses it), ffmpeg as a separate process (found on PATH when a video starts).
# without them (RUDA_RENDER=OFF, or AUTO and one is missing) render_stub.cc stands in and
# anything that renders refuses
if(NOT RUDA_RENDER STREQUAL "OFF")
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_library(OSMESA_LIBRARY OSMesa)
  find_path(LODEPNG_INCLUDE_DIR lodepng.h)
  find_library(LODEPNG_LIBRARY lodepng)
endif()
if(OSMESA_INCLUDE_DIR AND OSMESA_LIBRARY AND LODEPNG_INCLUDE_DIR AND LODEPNG_LIBRARY)
  set(render_found TRUE)
endif()
ruda_optional_part(RENDER "${render_found}" "libosmesa6-dev and liblodepng-dev")

add_library(ruda_render STATIC image.cc render_quality.cc video_writer.cc)
target_link_libraries(ruda_render PUBLIC ruda_engine)
if(RUDA_RENDER_BUILT)
  target_sources(ruda_render PRIVATE offscreen_renderer.cc png.cc)
  target_include_directories(ruda_render PRIVATE ${OSMESA_INCLUDE_DIR} ${LODEPNG_INCLUDE_DIR})
  target_link_libraries(ruda_render PRIVATE ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY})
else()
  target_sources(ruda_render PRIVATE render_stub.cc)
endif()
