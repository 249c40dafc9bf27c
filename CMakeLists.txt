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

# the build's instruction set: portable by default, so one binary runs on every node of a cluster
# and rounds the same everywhere. x86-64-v3 (AVX2, FMA; Haswell, 2013, and later) keeps the
# auto-encoder's vector products; RUDA_ARCH=native builds for this machine's CPU only. gcc
# contracts a*b+c into one fused multiply-add wherever it likes (its default for C++), so the
# rounding would depend on the compiler's choices and the ISA: RUDA_FP_CONTRACT=off (default)
# rounds every product (Eigen's explicit FMA kernels stay); fast is the compiler's default, which
# ruda used before it had this option (docs/builds.md measures both). every target gets the same flags:
# Eigen's alignment must agree across translation units. AVX-512 is left out unless
# RUDA_AVX512=ON with an ISA that has it (x86-64-v4, or native on such a CPU): the auto-encoder's
# products then use 16-wide kernels (faster where the CPU runs them at full width, as Zen 4 and 5
# and recent Xeons do), and results round differently from the default build (docs/builds.md)
set(RUDA_ARCH "x86-64-v3" CACHE STRING "-march for every target: x86-64-v3 (default), native, x86-64, ...")
option(RUDA_AVX512 "let RUDA_ARCH's AVX-512, if it has any, be used (results round differently)" OFF)
set(RUDA_FP_CONTRACT "off" CACHE STRING "-ffp-contract: off (default) or fast")
set_property(CACHE RUDA_FP_CONTRACT PROPERTY STRINGS off fast)
if(NOT RUDA_FP_CONTRACT MATCHES "^(off|fast)$")
  message(FATAL_ERROR "RUDA_FP_CONTRACT must be off or fast, not '${RUDA_FP_CONTRACT}'")
endif()
set(RUDA_ARCH_FLAGS -march=${RUDA_ARCH} -ffp-contract=${RUDA_FP_CONTRACT})
if(NOT RUDA_AVX512)
  list(INSERT RUDA_ARCH_FLAGS 1 -mno-avx512f)
else()
  # gcc 12 warns falsely inside the AVX-512 intrinsics that take _mm512_undefined_*() (gcc bug
  # 105593), wherever Eigen inlines them into our code
  list(APPEND RUDA_ARCH_FLAGS -Wno-maybe-uninitialized)
endif()
add_compile_options(${RUDA_ARCH_FLAGS})
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
string(JOIN " " RUDA_BUILD_FLAGS ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${RUDA_ARCH_FLAGS})
string(STRIP "${RUDA_BUILD_FLAGS}" RUDA_BUILD_FLAGS)

# the optional parts: AUTO builds what it finds, ON fails when it is missing, OFF leaves it out.
# a part left out is replaced by a stub whose commands refuse with one line naming the option
# and the package (engine/mpi/mpi_stub.cc, engine/render/render_stub.cc, engine/dart/dart_stub.cc)
foreach(part MPI RENDER DART)
  set(RUDA_${part} AUTO CACHE STRING "build the ${part} part: AUTO, ON or OFF")
  set_property(CACHE RUDA_${part} PROPERTY STRINGS AUTO ON OFF)
endforeach()
# ruda_optional_part(MPI <found> "<packages>"): sets RUDA_MPI_BUILT, or stops when ON and missing
# (left_out: what a build without the part does instead; by default a stub refuses its commands)
function(ruda_optional_part part found packages)
  set(left_out "a stub refuses its commands")
  if(ARGC GREATER 3)
    set(left_out "${ARGV3}")
  endif()
  string(TOUPPER "${RUDA_${part}}" mode)
  if(mode MATCHES "^(1|TRUE|YES)$")
    set(mode ON)
  elseif(mode MATCHES "^(0|FALSE|NO)$")
    set(mode OFF)
  endif()
  if(NOT mode MATCHES "^(AUTO|ON|OFF)$")
    message(FATAL_ERROR "RUDA_${part} must be AUTO, ON or OFF, not '${RUDA_${part}}'")
  endif()
  if(mode STREQUAL "OFF")
    set(built OFF)
  elseif(found)
    set(built ON)
  elseif(mode STREQUAL "ON")
    message(FATAL_ERROR "RUDA_${part}=ON but it was not found: install ${packages}")
  else()
    set(built OFF)
  endif()
  if(built)
    message(STATUS "RUDA_${part}: built")
  else()
    message(STATUS "RUDA_${part}: left out (${mode}; needs ${packages}): ${left_out}")
  endif()
  set(RUDA_${part}_BUILT ${built} CACHE INTERNAL "whether RUDA_${part} was built")
endfunction()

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

# the Python module (python/, `import ruda`): AUTO builds it where pybind11 and Python's headers
# are found. Debian's /usr/bin/python3 is preferred to a pyenv one first on PATH (the module must
# match the interpreter that imports it, and Debian's has numpy and pandas); -DPython_EXECUTABLE=
# picks another. a module links the static libraries into a shared object, so they are compiled
# position-independent, but only in builds that have the module (docs/python.md measures it)
set(RUDA_PYTHON AUTO CACHE STRING "build the Python module: AUTO, ON or OFF")
set_property(CACHE RUDA_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(ruda_python_found OFF)
string(TOUPPER "${RUDA_PYTHON}" ruda_python_mode)
if(ruda_python_mode STREQUAL "AUTO" AND (RUDA_SANITIZE OR RUDA_FUZZ))
  # an instrumented module cannot load into the uninstrumented python3: AUTO leaves it out
  message(STATUS "RUDA_PYTHON: left out of sanitizer and fuzzing builds (-DRUDA_PYTHON=ON forces it)")
elseif(NOT ruda_python_mode MATCHES "^(OFF|0|FALSE|NO)$")
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python found above
    find_package(pybind11 2.6 CONFIG QUIET)
    set(ruda_python_found ${pybind11_FOUND})
  endif()
endif()
ruda_optional_part(PYTHON ${ruda_python_found} "pybind11-dev python3-dev"
                   "no `import ruda` (the CLI is unchanged)")
if(RUDA_PYTHON_BUILT)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_definitions(RUDA_VERSION="${PROJECT_VERSION}")
# the source tree, so the binary finds models/ from anywhere; defined only where it is used, so
# that other objects do not depend on the checkout's path (ccache shares them between clones)
set(RUDA_SOURCE_DIR_DEFINITION RUDA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GNUInstallDirs)

add_subdirectory(engine)
add_subdirectory(qd)
add_subdirectory(tasks)
add_subdirectory(tools)
if(RUDA_PYTHON_BUILT)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
