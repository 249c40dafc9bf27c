cmake_minimum_required(VERSION 3.20)
project(ruda VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

# three builds (Release, ASan+UBSan, TSan) of the same sources: ccache makes the repeated ones
# cheap (tools/setup.sh installs it)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# the auto-encoder's matrix products are 2.3x faster with the machine's vector units (AVX2/FMA,
# measured); the build runs where it is used, and results stay deterministic on a given machine.
# every target gets the same flags: Eigen's alignment must agree across translation units.
# AVX-512 is left out: no faster here, and gcc 12 warns falsely inside its intrinsics
option(RUDA_NATIVE "build for this machine's CPU (-march=native)" ON)
if(RUDA_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
endif()

# sanitizer builds (tools/test.sh): RUDA_SANITIZE=address,undefined or thread
set(RUDA_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...)")
if(RUDA_SANITIZE)
  add_compile_options(-fsanitize=${RUDA_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${RUDA_SANITIZE})
  if(RUDA_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# fuzzing (tools/test.sh's fuzz stage, clang only): every object gets libFuzzer's coverage
# instrumentation; the fuzz targets in tests/fuzz link libFuzzer itself
option(RUDA_FUZZ "build the fuzz targets for libFuzzer (clang)" OFF)
if(RUDA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_path(CONCURRENTQUEUE_INCLUDE_DIR concurrentqueue/blockingconcurrentqueue.h REQUIRED)

add_compile_definitions(RUDA_VERSION="${PROJECT_VERSION}")
# the source tree, so the binary finds models/ from anywhere; defined only where it is used, so
# that other objects do not depend on the checkout's path (ccache shares them between clones)
set(RUDA_SOURCE_DIR_DEFINITION RUDA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(engine)
add_subdirectory(qd)
add_subdirectory(tasks)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
