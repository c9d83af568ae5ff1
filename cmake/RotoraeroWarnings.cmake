# Compiler warnings per target, not through global compile options, so that a project
# adding rotoraero with add_subdirectory() keeps its own flags.
option(ROTORAERO_WERROR "Treat compiler warnings of rotoraero's targets as errors (CI)" OFF)

# The warnings of rotoraero's own code (GCC and Clang).
function(rotoraero_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic
                                           -Wno-unused-parameter)
  if(ROTORAERO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# rotoraero_warnings on every target with sources defined in `dir` and the directories
# below it (libraries, the CLI, tests, benchmarks, the Python extension): one place, so
# that a new test or layer gets the warnings without a line of its own.
function(rotoraero_warnings_in dir)
  get_property(_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_t IN LISTS _targets)
    get_target_property(_type ${_t} TYPE)
    if(_type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      rotoraero_warnings(${_t})
    endif()
  endforeach()
  get_property(_subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(_d IN LISTS _subdirs)
    rotoraero_warnings_in(${_d})
  endforeach()
endfunction()
