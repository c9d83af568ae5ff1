# Each tests/<concern>/*_test.cc becomes one executable registered with ctest,
# labelled with its concern (ctest -L fem). A test file may set labels with a line
# "// ctest-labels: slow".
#
# A test of a layer (tests/<layer>/) links that layer's library and the layers it
# includes (scripts/check_layers.py checks that they are the layer's own dependencies;
# tests may read the shipped case files with the case reader, io/case_reader.h); tests/problems/ is the test problems' library; the other tests (apps,
# verification) link study.
include(GoogleTest)
add_subdirectory(problems)
file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(_t ${_tests})
  get_filename_component(_name ${_t} NAME_WE)
  get_filename_component(_dir ${_t} DIRECTORY)
  get_filename_component(_concern ${_dir} NAME)
  file(STRINGS ${_t} _lab REGEX "^// ctest-labels:")
  if(ROTORAERO_SKIP_SLOW_TESTS AND _lab MATCHES "[ :]slow( |$)")
    continue()  # not built: the sanitizer phase runs ctest -LE slow
  endif()
  add_executable(${_name} ${_t})
  if(_concern IN_LIST ROTORAERO_LAYERS)
    set(_libs rotoraero::${_concern})
  else()
    set(_libs rotoraero::study)
  endif()
  file(STRINGS ${_t} _includes REGEX "^#include \"[a-z_]+/")
  foreach(_inc ${_includes})
    string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" _incdir "${_inc}")
    if(_incdir STREQUAL "fuzz")
      list(APPEND _libs rotoraero::io)
    elseif(_incdir STREQUAL "problems")
      list(APPEND _libs rotoraero::problems)
    elseif(_incdir IN_LIST ROTORAERO_LAYERS)
      list(APPEND _libs rotoraero::${_incdir})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _libs)
  target_link_libraries(${_name} PRIVATE ${_libs} GTest::gtest_main GTest::gmock)
  target_include_directories(${_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(_concern STREQUAL "apps")
    target_link_libraries(${_name} PRIVATE rotoraero_commands)  # the command functions
  endif()
  target_compile_definitions(${_name} PRIVATE ROTORAERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ROTORAERO_BINARY="$<TARGET_FILE:rotoraero>")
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

# The layering: every #include of src/, apps/, tests/ and bench/ against the layer table
# (scripts/check_layers.py, docs/architecture.md).
if(DEFINED Python3_EXECUTABLE)
  set(_python ${Python3_EXECUTABLE})
else()
  set(_python python3)
endif()
add_test(NAME check_layers COMMAND ${_python} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(check_layers PROPERTIES LABELS "layers")
