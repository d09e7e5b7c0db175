# Physics-agnostic: study expansion, keys, thread pool, SQLite store, provenance, progress.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rs_scheduler STATIC ${srcs})
target_include_directories(rs_scheduler PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rs_scheduler PUBLIC nlohmann_json::nlohmann_json SQLite::SQLite3
                      Threads::Threads valijson)
