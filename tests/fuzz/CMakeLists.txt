# libFuzzer targets (clang only; configured with -DROTORAERO_FUZZ=ON, scripts/fuzz.sh).
add_executable(case_fuzz case_fuzz.cc)
target_link_libraries(case_fuzz PRIVATE rotoraero::io)
target_include_directories(case_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_options(case_fuzz PRIVATE -fsanitize=fuzzer)
