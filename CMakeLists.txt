cmake_minimum_required(VERSION 3.25)
project(kittwin VERSION 0.1 LANGUAGES C CXX)

# One library per src/ folder (see docs/architecture.md); lower layers never include higher ones.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KITTWIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KITTWIN_BUILD_TESTS "Build the tests" ON)
option(KITTWIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
if(KITTWIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The program lands at build/kittwin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
# Bullet in double precision: millimetre clearances need it (docs/architecture.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
pkg_check_modules(OPENNI2 REQUIRED IMPORTED_TARGET libopenni2)

# OMPL: Debian's ompl.pc adds -std=c++14 and a bogus -L; build the target by hand.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATH_SUFFIXES ompl-1.5 REQUIRED)
find_library(OMPL_LIBRARY ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
add_library(kittwin_ompl INTERFACE)
target_include_directories(kittwin_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(kittwin_ompl INTERFACE ${OMPL_LIBRARY} Boost::serialization Boost::filesystem
                      Boost::system Eigen3::Eigen)

# Precompiled headers: most of a translation unit's compile time is parsing the standard library,
# Eigen and OpenCV's core (grasp.cc: 150k of its 172k preprocessed lines), so they are parsed once
# into kittwin_pch and every target reuses it (docs/performance.md "Building"). Off for a compiler
# or a tool that cannot read GCC's .gch.
option(KITTWIN_PCH "Precompile the standard library's, Eigen's and OpenCV core's headers" ON)
# Unity builds: a library's sources compiled a few to a unit, so that the templates they share
# are instantiated once (a clean build's time; an edit then recompiles its whole unit).
option(KITTWIN_UNITY "Compile each library's and the program's sources a few to a unit" ON)
set(KITTWIN_PCH_HEADERS <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstdlib>
    <cstring> <filesystem> <fstream> <functional> <iostream> <limits> <map> <memory> <mutex>
    <optional> <set> <sstream> <string> <string_view> <thread> <unordered_map> <utility> <vector>
    <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp>)
if(KITTWIN_PCH)
  add_compile_options(-Winvalid-pch)
  file(WRITE ${CMAKE_BINARY_DIR}/kittwin_pch.cc "")
  add_library(kittwin_pch OBJECT ${CMAKE_BINARY_DIR}/kittwin_pch.cc)
  target_link_libraries(kittwin_pch PRIVATE Eigen3::Eigen opencv_core)
  target_precompile_headers(kittwin_pch PRIVATE ${KITTWIN_PCH_HEADERS})
endif()
# kittwin_use_pch(TARGET [FROM PCH_TARGET]): TARGET's sources start from the precompiled headers.
function(kittwin_use_pch target)
  cmake_parse_arguments(ARG "" "FROM" "" ${ARGN})
  if(NOT ARG_FROM)
    set(ARG_FROM kittwin_pch)
  endif()
  if(KITTWIN_PCH)
    target_precompile_headers(${target} REUSE_FROM ${ARG_FROM})
  endif()
endfunction()

# kittwin_add_library(NAME SOURCES ... DEPS ... [PRIVATE_DEPS ...]): one library per src/ folder.
# DEPS are part of the library's interface (its headers include them); PRIVATE_DEPS are used by its
# sources only, so their include paths do not reach the library's users.
function(kittwin_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  kittwin_use_pch(${name})
  if(KITTWIN_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  endif()
  if(ARG_PRIVATE_DEPS)
    target_link_libraries(${name} PRIVATE ${ARG_PRIVATE_DEPS})
  endif()
endfunction()

add_subdirectory(src/common)
add_subdirectory(src/frame_format)
add_subdirectory(src/geometry)
add_subdirectory(src/mesh_io)
add_subdirectory(src/scene)
add_subdirectory(src/robot)
add_subdirectory(src/physics)
add_subdirectory(src/render)
add_subdirectory(src/vision)
add_subdirectory(src/planning)
add_subdirectory(src/hw)
add_subdirectory(src/sim)
add_subdirectory(src/real)
add_subdirectory(src/replay)
add_subdirectory(src/serve)
add_subdirectory(src/task)
add_subdirectory(src/bench)
add_subdirectory(src/app)

if(KITTWIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  if(KITTWIN_PCH)
    # The tests' own: the same headers and GoogleTest's.
    file(WRITE ${CMAKE_BINARY_DIR}/kittwin_test_pch.cc "")
    add_library(kittwin_test_pch OBJECT ${CMAKE_BINARY_DIR}/kittwin_test_pch.cc)
    target_link_libraries(kittwin_test_pch PRIVATE Eigen3::Eigen opencv_core GTest::gtest)
    target_precompile_headers(kittwin_test_pch PRIVATE ${KITTWIN_PCH_HEADERS} <gtest/gtest.h>)
    # Tests are compiled with these definitions; the precompiled header must see the same.
    target_compile_definitions(kittwin_test_pch PRIVATE KITTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         KITTWIN_BINARY_DIR="${CMAKE_BINARY_DIR}")
  endif()
  # kittwin_add_test(NAME SOURCES ... DEPS ... LABELS ...): one GoogleTest program per source file.
  # Tests run with the project root as working directory, so paths like scenes/x.yaml work.
  function(kittwin_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE KITTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               KITTWIN_BINARY_DIR="${CMAKE_BINARY_DIR}")
    kittwin_use_pch(${name} FROM kittwin_test_pch)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    if(NOT ARG_LABELS)
      set(ARG_LABELS unit)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endfunction()
  add_subdirectory(tests)
endif()

if(KITTWIN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# libFuzzer targets (clang): cmake -DKITTWIN_FUZZ=ON, see fuzz/CMakeLists.txt.
if(KITTWIN_FUZZ)
  add_subdirectory(fuzz)
endif()
