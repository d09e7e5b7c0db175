# Google Benchmark programs, one per file: bench_<file stem>.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${srcs})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(bench_${stem} ${src})
  target_include_directories(bench_${stem} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(bench_${stem} PRIVATE rs_jobs rs_scheduler benchmark::benchmark)
  target_compile_definitions(bench_${stem} PRIVATE ROTORSWEEP_EXE="$<TARGET_FILE:rotorsweep>"
                             ROTORSWEEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
