#!/usr/bin/env bash
# foilcat benchmark: a 60 s straight run with each solver through the C master;
# prints right-hand-side evaluations, steps, wall time and real-time factor.
#
#   tools/bench.sh [extra foilcat options]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh" >&2
exec "$ROOT/build/bin/foilcat" bench "$@"
