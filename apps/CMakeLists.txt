file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(rotoraero ${_app_srcs})
target_link_libraries(rotoraero PRIVATE rotoraero::study CLI11::CLI11)
target_include_directories(rotoraero PRIVATE ${PROJECT_SOURCE_DIR})
