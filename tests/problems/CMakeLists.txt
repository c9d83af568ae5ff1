# Test problems (textbook periodic systems with known answers): a test-only library for
# the tests and benchmarks of the solvers, not installed.
add_library(rotoraero_problems STATIC ${CMAKE_CURRENT_LIST_DIR}/textbook.cc)
target_include_directories(rotoraero_problems PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rotoraero_problems PUBLIC rotoraero::system PRIVATE rotoraero::core)
add_library(rotoraero::problems ALIAS rotoraero_problems)
