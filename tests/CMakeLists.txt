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
  add_dependencies(${name} rotorsweep)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

rs_test_dir(test_engine engine rs_jobs rs_rotor rs_analysis rs_core)
rs_test_dir(test_scheduler scheduler rs_scheduler)
rs_test_dir(test_app app rs_jobs rs_scheduler)
