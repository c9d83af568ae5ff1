#!/usr/bin/env bash
# Installs dependencies, builds, and reproduces Celi & Friedmann (1988): Table 1 and
# Figures 1 to 12 with their plots, in out/paper/ (REPORT.md is the report).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/rotoraero paper --output out/paper "$@"
