cmake_minimum_required(VERSION 3.22)
project(rotorsweep VERSION 0.1.0 LANGUAGES CXX)

# Bumped whenever a change can alter any physics field of any result: part of every job key.
set(ROTORSWEEP_MODEL_VERSION "rs-model-1" CACHE STRING "physics model version (enters job keys)")

option(ROTORSWEEP_TESTS "build the GoogleTest suites" ON)
option(ROTORSWEEP_BENCH "build the Google Benchmark programs" ON)
option(ROTORSWEEP_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTORSWEEP_MPI "distributed backend over MPI (not yet implemented)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra)
if(ROTORSWEEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(OpenMP REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(valijson REQUIRED)
find_package(Threads REQUIRED)

# Build facts recorded in every result's provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE RS_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE RS_GIT_STATUS OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(RS_GIT_COMMIT STREQUAL "")
  set(RS_GIT_COMMIT "unknown")
endif()
if(RS_GIT_STATUS STREQUAL "")
  set(RS_GIT_DIRTY 0)
else()
  set(RS_GIT_DIRTY 1)
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" RS_BT_UPPER)
set(RS_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${RS_BT_UPPER}}")
configure_file(cmake/BuildInfo.hpp.in ${CMAKE_BINARY_DIR}/generated/rotorsweep/BuildInfo.hpp @ONLY)

add_subdirectory(engine)
add_subdirectory(scheduler)
add_subdirectory(app)

if(ROTORSWEEP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ROTORSWEEP_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
