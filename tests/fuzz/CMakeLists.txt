# libFuzzer targets (clang only; configured with -DROTORAERO_FUZZ=ON, scripts/fuzz.sh).
# case_fuzz compiles only the sources its link would pull from the layers (the case
# reader, the case, the blade model, the modes): 22 of the 45 of core to io, without the
# solvers, the analysis and the reports, about a third of their compile time. A source
# the reader comes to need shows up as an undefined reference at this link.
set(_s ${PROJECT_SOURCE_DIR}/src)
add_executable(case_fuzz case_fuzz.cc
  ${_s}/core/phase_timer.cc
  ${_s}/system/finite_difference.cc ${_s}/system/periodic_system.cc
  ${_s}/blade/distribution.cc
  ${_s}/fem/gauss.cc ${_s}/fem/linear_operator.cc ${_s}/fem/mesh.cc ${_s}/fem/modes.cc
  ${_s}/fem/structure.cc ${_s}/fem/targets.cc
  ${_s}/aero/c81.cc ${_s}/aero/factory.cc ${_s}/aero/inflow.cc ${_s}/aero/quasi_steady.cc
  ${_s}/aero/table_model.cc
  ${_s}/model/blade_operator.cc ${_s}/model/blade_system.cc
  ${_s}/analysis/case.cc
  ${_s}/io/case_overrides.cc ${_s}/io/case_reader.cc ${_s}/io/case_schema.cc
  ${_s}/io/case_validation.cc)
target_compile_features(case_fuzz PRIVATE cxx_std_20)
target_link_libraries(case_fuzz PRIVATE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                                        tomlplusplus::tomlplusplus)
target_include_directories(case_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests ${_s})
target_link_options(case_fuzz PRIVATE -fsanitize=fuzzer)
