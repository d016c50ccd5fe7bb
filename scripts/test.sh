#!/usr/bin/env bash
# Every test: set up (idempotent), build, run gtests, pytest suites and rostests, print one closing line
# "N passed, N failed[, N skipped]" and exit non-zero on any failure, build error or missing result file.
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh" --no-build
exec "$ROOT/scripts/run_workspace_tests.sh" "$ROOT"
