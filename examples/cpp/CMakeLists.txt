# A program built against the installed rotoraero package (docs/install.md):
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<rotoraero's prefix>
#   cmake --build build-example && build-example/analyze_example
cmake_minimum_required(VERSION 3.25)
project(rotoraero_example LANGUAGES CXX)

find_package(rotoraero 0.1 CONFIG REQUIRED)

add_executable(analyze_example analyze_example.cc)
target_link_libraries(analyze_example PRIVATE rotoraero::rotoraero)
# The installed case files (share/rotoraero/cases), the default of the program's argument.
target_compile_definitions(analyze_example PRIVATE
                           ROTORAERO_CASES_DIR="${rotoraero_CASES_DIR}")
