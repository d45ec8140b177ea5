cmake_minimum_required(VERSION 3.18)
project(game LANGUAGES CXX VERSION 0.1.0)

# GAME: learning explicit intertask mappings for transfer in RL (IEEE CEC 2023), in C++.
# Layout follows the design card: envs (plain C++), src (RL substrate, data, mapping, search,
# transfer, stats), models (LibTorch), tools (the `game` CLI), experiments, tests.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GAME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAME_BUILD_BENCHMARKS "Build experiments/bench" ON)
option(GAME_BUILD_PYTHON "Build the gamerl Python package (pybind11, for /usr/bin/python3)" ON)
if(GAME_BUILD_PYTHON)
  # The static libraries go into Python extension modules too.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Torch REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# MPI (Open MPI): experiments' jobs over ranks and island GAME (src/distributed/). On by
# default where MPI is found; off, every command runs in one process as before.
find_package(MPI COMPONENTS CXX QUIET)
option(GAME_WITH_MPI "Spread experiments and island GAME over MPI ranks" ${MPI_CXX_FOUND})
if(GAME_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter)

# AddressSanitizer and UndefinedBehaviorSanitizer over everything we compile (tools/test
# --sanitize): the first finding stops the process with a report, so a test that hits one fails.
option(GAME_SANITIZE "Build with -fsanitize=address,undefined (-fno-sanitize-recover)" OFF)
# libFuzzer (clang; tools/fuzz): every library with coverage feedback and the same sanitizers;
# the fuzz targets in tests/fuzz/ add libFuzzer's main.
option(GAME_FUZZ "Build tests/fuzz/ as libFuzzer targets (needs clang)" OFF)
if(GAME_SANITIZE OR GAME_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(GAME_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAME_FUZZ needs clang (CXX=clang++); tools/fuzz sets it up")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Copies `files` into `dir` whenever they change, as the custom target `target` (built by ALL):
# the Python package's modules, the report scripts beside the binaries.
function(game_copy_files target dir)
  set(outputs)
  foreach(source ${ARGN})
    get_filename_component(name ${source} NAME)
    add_custom_command(OUTPUT ${dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${dir}/${name} DEPENDS ${source}
                       COMMENT "${dir}/${name}")
    list(APPEND outputs ${dir}/${name})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()

add_subdirectory(src)
add_subdirectory(envs)
add_subdirectory(models)
add_subdirectory(experiments/runner)
add_subdirectory(tools)

if(GAME_BUILD_PYTHON)
  if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(src/python)
endif()

if(GAME_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(experiments/bench)
endif()

if(GAME_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
