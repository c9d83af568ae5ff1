# Each tests/<concern>/*_test.cc becomes one executable registered with ctest,
# labelled with its concern (ctest -L fem). A test file may set labels with a line
# "// ctest-labels: slow".
include(GoogleTest)
file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(_t ${_tests})
  get_filename_component(_name ${_t} NAME_WE)
  get_filename_component(_dir ${_t} DIRECTORY)
  get_filename_component(_concern ${_dir} NAME)
  add_executable(${_name} ${_t})
  target_link_libraries(${_name} PRIVATE rotoraero::study GTest::gtest_main GTest::gmock)
  target_include_directories(${_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(_concern STREQUAL "apps")
    target_link_libraries(${_name} PRIVATE rotoraero_commands)  # the command functions
  endif()
  target_compile_definitions(${_name} PRIVATE ROTORAERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ROTORAERO_BINARY="$<TARGET_FILE:rotoraero>")
  file(STRINGS ${_t} _lab REGEX "^// ctest-labels:")
  set(_labels ${_concern})
  if(_lab)
    string(REGEX REPLACE "^// ctest-labels:[ ]*" "" _extra "${_lab}")
    separate_arguments(_extra)  # "slow verification": two labels
    list(APPEND _labels ${_extra})
  endif()
  add_dependencies(${_name} rotoraero)
  gtest_discover_tests(${_name} PROPERTIES LABELS "${_concern}" DISCOVERY_TIMEOUT 60)
  if(_lab)
    # A list does not survive gtest_discover_tests' PROPERTIES (it arrives split into
    # separate arguments), so the labels are set after discovery from the test list.
    set(_lab_file "${CMAKE_CURRENT_BINARY_DIR}/${_name}_labels.cmake")
    file(WRITE "${_lab_file}" "foreach(_t IN LISTS ${_name}_TESTS)\n"
                              "  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${_labels}\")\n"
                              "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_lab_file}")
  endif()
endforeach()
