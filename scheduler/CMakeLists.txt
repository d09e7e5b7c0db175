# Physics-agnostic: study expansion, keys, thread pool, SQLite store, provenance, progress.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The MPI backend, or its stand-in that says the build has none.
if(ROTORSWEEP_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  list(FILTER srcs EXCLUDE REGEX "MpiRunnerDisabled\\.cpp$")
else()
  list(FILTER srcs EXCLUDE REGEX "MpiRunner\\.cpp$")
endif()
add_library(rs_scheduler STATIC ${srcs})
if(ROTORSWEEP_MPI)
  target_link_libraries(rs_scheduler PRIVATE MPI::MPI_CXX)
endif()
get_filename_component(rs_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
target_include_directories(rs_scheduler PUBLIC ${rs_root} ${CMAKE_BINARY_DIR}/generated
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rs_scheduler PUBLIC nlohmann_json::nlohmann_json SQLite::SQLite3
                      Threads::Threads valijson)

# The study schema is compiled into the library, so an installed binary needs no source tree.
set(rs_study_schema ${rs_root}/schemas/study.schema.json)
file(READ ${rs_study_schema} RS_STUDY_SCHEMA_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rs_study_schema})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/StudySchemaText.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/scheduler/StudySchemaText.hpp @ONLY)
