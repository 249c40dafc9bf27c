# the utilities every room shares, one home each: whole-file reads, CSV tables by column name,
# atomic writes and their temporaries, output folders, quantiles, the Kolmogorov-Smirnov test,
# child processes, number formatting, progress lines, the build's description. the C++ standard
# library and POSIX only
add_library(ruda_util STATIC
  atomic_file.cc
  csv_table.cc
  build_info.cc
  child_process.cc
  file_read.cc
  kolmogorov_smirnov.cc
  number_format.cc
  output_folder.cc
  progress.cc
  quantiles.cc
  text_quoting.cc
)
target_include_directories(ruda_util PUBLIC ${CMAKE_SOURCE_DIR})
# build_info.cc alone carries the build's flags and parts (engine/CMakeLists.txt adds the parts)
set_property(SOURCE build_info.cc APPEND PROPERTY COMPILE_DEFINITIONS
  RUDA_BUILD_ARCH="${RUDA_ARCH}" RUDA_BUILD_FLAGS="${RUDA_BUILD_FLAGS}"
  RUDA_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RUDA_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
