# One static library per engine area; sources are globbed so a new file needs no CMake edit.
function(rs_engine_lib name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARGN})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

rs_engine_lib(rs_core core Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
              SUNDIALS::cvodes_shared SUNDIALS::kinsol_shared SUNDIALS::nvecserial_shared
              SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
rs_engine_lib(rs_analysis analysis rs_core)
rs_engine_lib(rs_structure structure rs_core)
rs_engine_lib(rs_aero aero rs_core)
rs_engine_lib(rs_inflow inflow rs_core)
rs_engine_lib(rs_rotor rotor rs_structure rs_aero rs_inflow rs_core)
rs_engine_lib(rs_jobs jobs rs_rotor rs_analysis rs_core valijson)
target_compile_definitions(rs_jobs PRIVATE ROTORSWEEP_SCHEMA_DIR="${CMAKE_SOURCE_DIR}/schemas")
