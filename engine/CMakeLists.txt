add_library(ruda_engine STATIC
  batch_evaluator.cc
  controller.cc
  evaluation.cc
  episode.cc
  servo.cc
  servo_step.cc
  genome_file.cc
  hexapod.cc
  mujoco_model.cc
  orientation.cc
  random_genomes.cc
  replay.cc
  result_json.cc
  throughput.cc
  convergence.cc
  dart_evaluator.cc
  dart_loader.cc
  make_evaluator.cc
  mpi_messages.cc
  mpi_session.cc
)
target_include_directories(ruda_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CONCURRENTQUEUE_INCLUDE_DIR})
target_link_libraries(ruda_engine PUBLIC mujoco::mujoco OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# distributed evaluation over MPI (mpi_session.h), built when an MPI library is found: rank 0
# coordinates, the other ranks evaluate. without it every process runs locally
# (MPI's C interface, from C++: the deprecated C++ bindings are left out)
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(ruda_engine PRIVATE mpi_channel.cc mpi_evaluator.cc mpi_worker.cc)
  target_link_libraries(ruda_engine PUBLIC MPI::MPI_CXX)
  target_compile_definitions(ruda_engine PUBLIC RUDA_HAVE_MPI)
  message(STATUS "MPI ${MPI_CXX_VERSION}: building distributed evaluation")
else()
  message(STATUS "MPI not found: ruda runs on one machine only")
endif()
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

# the DART backend, a module loaded with dlopen (dart_backend.h): built when DART 6.12 is found,
# for baseline x86-64 with Eigen's alignment as libdart has it, symbols hidden but its entry
find_package(DART 6.12 QUIET CONFIG COMPONENTS dart collision-ode collision-bullet)
if(DART_FOUND)
  add_library(ruda_dart MODULE dart_model.cc servo.cc)
  target_compile_options(ruda_dart PRIVATE -march=x86-64 -mtune=generic -fvisibility=hidden
                                           -fvisibility-inlines-hidden)
  target_compile_definitions(ruda_dart PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_include_directories(ruda_dart PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(ruda_dart PRIVATE mujoco::mujoco dart dart-collision-ode dart-collision-bullet)
  set_target_properties(ruda_dart PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set_property(SOURCE dart_loader.cc APPEND PROPERTY COMPILE_DEFINITIONS
               RUDA_DART_MODULE="$<TARGET_FILE:ruda_dart>")
  add_dependencies(ruda_engine ruda_dart)
  message(STATUS "DART ${DART_VERSION}: building the DART backend (build/libruda_dart.so)")
else()
  message(STATUS "DART 6.12 not found: ruda compare and the DART tests are left out")
endif()
