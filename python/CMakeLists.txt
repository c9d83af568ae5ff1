# The Python package: the extension rotoraero._core (src/module.cc) over the same
# libraries as the CLI, and the pure-Python package rotoraero/ (docs/python.md). The build
# tree's package is assembled in ${CMAKE_BINARY_DIR}/python (PYTHONPATH of the tests,
# scripts/build.sh's .pth); `cmake --install` puts it into /usr/bin/python3's path.
set(ROTORAERO_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")

pybind11_add_module(rotoraero_python MODULE src/module.cc)
set_target_properties(rotoraero_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${ROTORAERO_PYTHON_BUILD_DIR}/rotoraero)
target_link_libraries(rotoraero_python PRIVATE rotoraero::study)

file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotoraero/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/rotoraero/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/rotoraero/py.typed)
set(_py_outputs)
foreach(_f ${_py_files})
  get_filename_component(_n ${_f} NAME)
  set(_out ${ROTORAERO_PYTHON_BUILD_DIR}/rotoraero/${_n})
  add_custom_command(OUTPUT ${_out} COMMAND ${CMAKE_COMMAND} -E copy ${_f} ${_out}
                     DEPENDS ${_f} COMMENT "rotoraero/${_n}" VERBATIM)
  list(APPEND _py_outputs ${_out})
endforeach()
add_custom_target(rotoraero_python_files ALL DEPENDS ${_py_outputs})
add_dependencies(rotoraero_python rotoraero_python_files)

# Installed into the purelib of Python3_EXECUTABLE under CMAKE_INSTALL_PREFIX: on Debian
# (scheme posix_local) /usr/local/lib/python3.11/dist-packages for the prefix /usr/local,
# which Debian's python3 has on sys.path.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c [=[
import sysconfig
scheme = sysconfig.get_default_scheme()
p = sysconfig.get_path("purelib", scheme, vars={"base": "@P@", "platbase": "@P@"})
rel = p.split("@P@/", 1)[1]
if scheme == "posix_local" and rel.startswith("local/"):
    rel = rel[len("local/"):]  # Debian's scheme adds local/ to the /usr prefix
print(rel)
]=]
  OUTPUT_VARIABLE _purelib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR _purelib STREQUAL "")
  set(_purelib lib/python3/dist-packages)
endif()
set(ROTORAERO_PYTHON_INSTALL_DIR ${_purelib} CACHE STRING
    "Install directory of the rotoraero Python package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS rotoraero_python LIBRARY DESTINATION ${ROTORAERO_PYTHON_INSTALL_DIR}/rotoraero)
install(FILES ${_py_files} DESTINATION ${ROTORAERO_PYTHON_INSTALL_DIR}/rotoraero)
