# Each tests/python/test_*.py is one ctest (pytest with Python3_EXECUTABLE, the build
# tree's package first on PYTHONPATH), labelled "python" plus the labels of a line
# "# ctest-labels: slow".
file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_t ${_py_tests})
  get_filename_component(_name ${_t} NAME_WE)
  file(STRINGS ${_t} _lab REGEX "^# ctest-labels:")
  set(_labels python)
  if(_lab)
    string(REGEX REPLACE "^# ctest-labels:[ ]*" "" _extra "${_lab}")
    separate_arguments(_extra)
    list(APPEND _labels ${_extra})
  endif()
  add_test(NAME python.${_name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${_name} PROPERTIES LABELS "${_labels}" ENVIRONMENT
    "PYTHONPATH=${ROTORAERO_PYTHON_BUILD_DIR};ROTORAERO_BINARY=$<TARGET_FILE:rotoraero>;ROTORAERO_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
