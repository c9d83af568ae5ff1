#!/usr/bin/env bash
# Installs rotoraero's build dependencies from Debian 12's packages (only what is missing).
# This is the one place that installs system packages: scripts/build.sh, run.sh, test.sh,
# fuzz.sh and check-format.sh call it; CMake installs nothing.
# --fuzz also installs clang and libFuzzer (scripts/fuzz.sh, CI); --format clang-format 14
# (scripts/check-format.sh, CI).
set -euo pipefail
pkgs=(g++ cmake ninja-build pkg-config libeigen3-dev libsundials-dev libcli11-dev
      libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev
      libbenchmark-dev gnuplot-nox
      pybind11-dev python3-dev python3-numpy python3-distributed python3-pytest)
for arg in "$@"; do
  case $arg in
    --fuzz) pkgs+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev python3) ;;
    --format) pkgs+=(clang-format-14) ;;
    *) echo "usage: install-deps.sh [--fuzz] [--format]" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
