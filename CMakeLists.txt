cmake_minimum_required(VERSION 3.25)
project(rotoraero VERSION 0.1.0 LANGUAGES CXX)

# C++20 comes with the libraries (cmake/RotoraeroPackage.cmake: target_compile_features).
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RotoraeroWarnings)  # ROTORAERO_WERROR, rotoraero_warnings()
include(RotoraeroPackage)

# BUILD_TESTING (CTest's option, ON by default) builds the tests.
include(CTest)
option(ROTORAERO_BUILD_BENCH "Build the benchmarks" ON)
option(ROTORAERO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ROTORAERO_SKIP_SLOW_TESTS "Do not build the tests labelled slow (the sanitizer build)" OFF)
option(ROTORAERO_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies SANITIZE)" OFF)

if(ROTORAERO_FUZZ)
  set(ROTORAERO_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ROTORAERO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The versions also required of a consumer of the installed package
# (cmake/rotoraeroConfig.cmake.in). SUNDIALS 6: SUNContext and sunrealtype arrived in 6.0,
# CVodeSetErrHandlerFn (solve/ode.cc) is gone in 7; SUNDIALS' version file accepts only
# the same major version (Debian 12 has 6.4).
set(ROTORAERO_EIGEN_VERSION 3.4)
set(ROTORAERO_SUNDIALS_VERSION 6.0)
find_package(Eigen3 ${ROTORAERO_EIGEN_VERSION} REQUIRED NO_MODULE)
find_package(SUNDIALS ${ROTORAERO_SUNDIALS_VERSION} CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(Threads REQUIRED)

# The Python package (python/, docs/python.md): pybind11 and Debian's /usr/bin/python3
# (not a pyenv or virtualenv python3 first on PATH), on when pybind11 is found (off by
# default in a sanitized build: /usr/bin/python3 cannot load an ASan extension).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the rotoraero package")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(pybind11_FOUND AND NOT ROTORAERO_SANITIZE)
  option(ROTORAERO_BUILD_PYTHON "Build the Python package (python/)" ON)
else()
  option(ROTORAERO_BUILD_PYTHON "Build the Python package (python/)" OFF)
endif()
if(ROTORAERO_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "ROTORAERO_BUILD_PYTHON needs pybind11 (apt-get install pybind11-dev) "
                        "and Python 3 development files")
  endif()
  # The static libraries go into the extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(ROTORAERO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ROTORAERO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BUILD_TESTING)
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
  if(ROTORAERO_BUILD_PYTHON)
    add_subdirectory(tests/python)
  endif()
endif()
if(ROTORAERO_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()

# The package (installed layers, headers, CLI, cases, rotoraeroConfig.cmake) over the
# layers src/CMakeLists.txt defines, then the warnings on every target of ours.
get_directory_property(_layers DIRECTORY src DEFINITION ROTORAERO_LAYERS)
rotoraero_package(LAYERS ${_layers})
rotoraero_warnings_in(${PROJECT_SOURCE_DIR})
