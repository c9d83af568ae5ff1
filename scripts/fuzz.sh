#!/usr/bin/env bash
# Builds the libFuzzer target of the case reader (tests/fuzz/case_fuzz.cc) with clang
# under ASan+UBSan in build-fuzz/ and runs it for SECONDS (default 90) from a seed
# corpus made of cases/*.toml, after replaying the regression inputs of
# tests/fuzz/regressions/. Any crash, sanitizer report, uncaught exception or timeout
# fails (exit != 0); the input that found it is left in build-fuzz/ (crash-*, timeout-*).
# ROTORAERO_WERROR=ON makes warnings errors (CI).
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-90}"
bash scripts/install-deps.sh --fuzz
# -O1 with line tables, as the libFuzzer documentation builds its targets: the reader is
# cheap at -O1, and the Eigen-heavy sources the target compiles (the blade model, the
# modes; tests/fuzz/CMakeLists.txt) compile much faster.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DROTORAERO_FUZZ=ON -DBUILD_TESTING=OFF -DROTORAERO_BUILD_BENCH=OFF \
      -DROTORAERO_WERROR="${ROTORAERO_WERROR:-OFF}" >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target case_fuzz
fuzz=build-fuzz/tests/fuzz/case_fuzz
seeds=build-fuzz/fuzz-seeds
corpus=build-fuzz/fuzz-corpus
rm -rf "$seeds" && mkdir -p "$seeds" "$corpus"
cp cases/*.toml "$seeds"/
# Seeds with overrides (after a line "%%"), so the override parser is reached too.
for f in cases/*.toml; do
  b=$(basename "$f" .toml)
  { cat "$f"; printf '\n%%%%\nblade.x_I=-0.05\ncase.name=x\nsolution.basis=uncoupled\n'; } \
    > "$seeds/$b-set.toml"
done
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
echo "fuzz: replaying tests/fuzz/regressions"
"$fuzz" -runs=0 tests/fuzz/regressions
echo "fuzz: ${seconds}s from $(ls "$seeds" | wc -l) seeds"
cd build-fuzz
"./tests/fuzz/case_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -print_final_stats=1 fuzz-corpus fuzz-seeds
