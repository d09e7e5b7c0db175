file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rotorsweep ${srcs})
target_include_directories(rotorsweep PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rotorsweep PRIVATE rs_jobs rs_scheduler CLI11::CLI11)
