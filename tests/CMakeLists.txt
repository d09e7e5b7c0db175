# One GoogleTest executable per folder; files are globbed. Tests that drive the command line
# get its path as ROTORSWEEP_EXE and the source tree as ROTORSWEEP_SOURCE_DIR.
include(GoogleTest)
function(rs_test_dir name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ROTORSWEEP_EXE="$<TARGET_FILE:rotorsweep>"
                             ROTORSWEEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(NOT ROTORSWEEP_TSAN)  # make tsan builds the scheduler tests alone, not the engine
    add_dependencies(${name} rotorsweep)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

rs_test_dir(test_analysis analysis rs_analysis rs_core)      # numerics on synthetic systems
rs_test_dir(test_physics physics rs_jobs rs_rotor rs_analysis rs_core)  # blade, aero, inflow, rotor
rs_test_dir(test_schema schema rs_jobs)                       # schemas and spec validation
rs_test_dir(test_scheduler scheduler rs_scheduler)            # expansion, keys, store, pool
rs_test_dir(test_app app rs_jobs rs_scheduler)                # the command line as a subprocess

# libFuzzer smoke run (issue 9): each fuzz target 3 s on its committed corpus, built with clang
# in a folder of its own inside this build (scripts/fuzz.sh, FUZZ_BUILD_TYPE=smoke: -O0, the
# 12 sources the targets reach); only where clang and its fuzzer runtime exist. `make fuzz`
# (build-fuzz, RelWithDebInfo, 10 minutes a target) is the long run.
find_program(RS_CLANGXX clang++)
execute_process(COMMAND ${RS_CLANGXX} -print-file-name=libclang_rt.fuzzer-x86_64.a
                OUTPUT_VARIABLE rs_fuzzer_runtime OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(RS_CLANGXX AND EXISTS "${rs_fuzzer_runtime}" AND NOT ROTORSWEEP_FUZZ)
  add_test(NAME fuzz_smoke
           COMMAND ${CMAKE_COMMAND} -E env FUZZ_BUILD_TYPE=smoke
                   bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz-smoke 3)
  set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 1500 LABELS fuzz)
endif()

# Slurm on a real one-node cluster (issue 13): scripts/local-slurm.sh starts munged, slurmctld
# and slurmd in a temporary directory; the test FAILS where Slurm cannot start (run as root
# with slurm-wlm and munge installed; `ctest -LE slurm` leaves it out).
add_test(NAME slurm_cluster COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_cluster_test.sh
                                    $<TARGET_FILE:rotorsweep> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 300 LABELS slurm)
