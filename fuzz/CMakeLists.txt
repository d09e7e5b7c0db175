# libFuzzer targets (issue 9): configured only with -DROTORSWEEP_FUZZ=ON and clang, in a build
# of their own (scripts/fuzz.sh), where everything is compiled with
# -fsanitize=fuzzer-no-link,address,undefined. Each target's seed corpus is fuzz/corpus/<name>.
#
# The five targets share one object library of exactly the sources they reach (12 files, not
# the 54 of rs_scheduler + rs_core + rs_aero): each is compiled once, the engine's numerics
# (SUNDIALS, Eigen-heavy aero) not at all. The list is what the linker pulls out of the static
# libraries for these targets (ld -Map of the Release build); a new dependency of one of these
# files shows up as an undefined reference when the fuzz targets link (ctest fuzz_smoke).
set(rs_fuzz_sources
    scheduler/Axis.cpp
    scheduler/CanonicalJson.cpp
    scheduler/JsonInput.cpp
    scheduler/OutputSelector.cpp
    scheduler/Sha256.cpp
    scheduler/Study.cpp
    scheduler/StudySchemaMessage.cpp
    scheduler/StudyValidation.cpp
    engine/jobs/SchemaValidator.cpp
    engine/jobs/JobDefaults.cpp
    engine/aero/AirfoilTable.cpp
    engine/aero/C81.cpp)
list(TRANSFORM rs_fuzz_sources PREPEND ${CMAKE_SOURCE_DIR}/)
add_library(rs_fuzz_objects OBJECT ${rs_fuzz_sources})
add_dependencies(rs_fuzz_objects rs_git_info)
target_include_directories(rs_fuzz_objects PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated
                                                  ${CMAKE_BINARY_DIR}/scheduler/generated)
target_link_libraries(rs_fuzz_objects PUBLIC nlohmann_json::nlohmann_json valijson
                                             SQLite::SQLite3 Threads::Threads Eigen3::Eigen)

set(rs_fuzz_targets fuzz_job fuzz_study fuzz_selector fuzz_canonical_json fuzz_c81)
foreach(t IN LISTS rs_fuzz_targets)
  add_executable(${t} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
  target_link_libraries(${t} PRIVATE rs_fuzz_objects)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${rs_fuzz_targets})
