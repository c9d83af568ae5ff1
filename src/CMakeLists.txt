# One library per concern; dependencies run one way:
# core -> blade -> fem, aero -> model -> solve -> io -> study -> apps.
function(rotoraero_library name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  if(_srcs)
    add_library(rotoraero_${name} STATIC ${_srcs})
    target_include_directories(rotoraero_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  else()
    add_library(rotoraero_${name} INTERFACE)
    target_include_directories(rotoraero_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
  endif()
  add_library(rotoraero::${name} ALIAS rotoraero_${name})
endfunction()

# The layers, lowest first (installed by cmake/RotoraeroPackage.cmake).
set(ROTORAERO_LIBRARIES core blade fem aero model solve io study)
foreach(lib ${ROTORAERO_LIBRARIES})
  rotoraero_library(${lib})
endforeach()

function(rotoraero_link name)
  get_target_property(_type rotoraero_${name} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    target_link_libraries(rotoraero_${name} INTERFACE ${ARGN})
  else()
    target_link_libraries(rotoraero_${name} PUBLIC ${ARGN})
  endif()
endfunction()

rotoraero_link(core Eigen3::Eigen fmt::fmt)
rotoraero_link(blade rotoraero::core tomlplusplus::tomlplusplus)
rotoraero_link(fem rotoraero::blade)
rotoraero_link(aero rotoraero::core)
rotoraero_link(model rotoraero::fem rotoraero::aero)
rotoraero_link(solve rotoraero::model SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared Threads::Threads)
rotoraero_link(io rotoraero::solve nlohmann_json::nlohmann_json)
rotoraero_link(study rotoraero::io)

# The paper's baseline case files, compiled into `rotoraero paper` so it runs from any
# directory (src/study/baseline_cases.h.in).
file(READ ${PROJECT_SOURCE_DIR}/cases/stiff-inplane.toml ROTORAERO_STIFF_INPLANE_TOML)
file(READ ${PROJECT_SOURCE_DIR}/cases/soft-inplane.toml ROTORAERO_SOFT_INPLANE_TOML)
configure_file(study/baseline_cases.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/study/baseline_cases.h @ONLY)
target_include_directories(rotoraero_study PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/cases/stiff-inplane.toml
             ${PROJECT_SOURCE_DIR}/cases/soft-inplane.toml)
