#!/usr/bin/env bash
# Checks the installed CMake package (docs/install.md): installs the build tree BUILD
# (default build/, already built) into a temporary prefix, builds examples/cpp against
# it with find_package(rotoraero) and runs the example, which fails unless its analyses
# converge and agree with closed-form checks.
#   bash scripts/check-package.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S examples/cpp -B "$build/examples/cpp" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" >/dev/null
cmake --build "$build/examples/cpp"
"$build/examples/cpp/analyze_example"
