#!/usr/bin/env bash
# Regenerates the key reference of docs/case-file.md (the tables between
# "<!-- keys:begin SECTION -->" and "<!-- keys:end -->") from the case schema,
# src/io/case_schema.cc: builds the schema test in BUILD_DIR (default build/, configured
# if needed) and runs it with ROTORAERO_UPDATE_CASE_DOC=1, which rewrites the doc;
# the same test, run normally, fails while the doc and the table differ.
#   bash scripts/update-case-doc.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
[ -f "$build/build.ninja" ] || [ -f "$build/Makefile" ] ||
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target case_schema_test
ROTORAERO_UPDATE_CASE_DOC=1 "$build/tests/case_schema_test" \
  --gtest_filter=CaseSchemaTest.DocKeyReferenceIsTheTable
git --no-pager diff --stat -- docs/case-file.md || true
