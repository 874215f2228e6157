#!/usr/bin/env bash
# foilcat: run every test (C unit tests, FMU tests through the C master, fmpy
# tests) after bringing the set-up and the build up to date.
#
#   tools/test.sh [extra ctest arguments, e.g. -R python]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh"
CTEST=/usr/bin/ctest            # Debian's, not the one in .venv/bin
[ -x "$CTEST" ] || CTEST="$(command -v ctest)"
status=0
"$CTEST" --test-dir "$ROOT/build" --output-on-failure -j2 "$@" || status=$?
exit "$status"
