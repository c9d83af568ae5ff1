# The command functions (apps/commands/: options in, streams in, exit status out) are
# a library of their own, so tests/apps call them without the binary.
file(GLOB _command_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cc)
add_library(rotoraero_commands STATIC ${_command_srcs})
target_link_libraries(rotoraero_commands PUBLIC rotoraero::study)
target_include_directories(rotoraero_commands PUBLIC ${PROJECT_SOURCE_DIR})

file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(rotoraero ${_app_srcs})
target_link_libraries(rotoraero PRIVATE rotoraero_commands CLI11::CLI11)
