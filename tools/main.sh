#!/usr/bin/env bash
# foilcat main job: set up and build, run the default scenarios through the C
# master, print their metrics as a table, write CSVs and PNG plots to results/.
#
#   tools/main.sh
#
# Scenarios: straight; decay in heave, roll and pitch. For each scenario NAME:
# results/NAME.csv (time series), results/NAME.json (metrics, as foilcat
# --json prints them), results/NAME.png (heave, roll, pitch, speed).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh"

MASTER="$ROOT/build/bin/foilcat"
PY="$ROOT/.venv/bin/python"
RES="$ROOT/results"
mkdir -p "$RES"
[ -x "$MASTER" ] || { echo "main: $MASTER was not built" >&2; exit 1; }

# name | foilcat arguments
SCENARIOS=(
  "straight|straight"
  "decay-heave|decay --dof heave"
  "decay-roll|decay --dof roll"
  "decay-pitch|decay --dof pitch"
)

failed=()
ran=()
for entry in "${SCENARIOS[@]}"; do
  name="${entry%%|*}"
  read -r -a args <<< "${entry#*|}"
  echo "main: foilcat ${args[*]}"
  rm -f "$RES/$name.csv" "$RES/$name.json"
  if "$MASTER" "${args[@]}" --out "$RES/$name.csv" --json > "$RES/$name.json"; then
    ran+=("$name")
  else
    echo "main: scenario $name failed (foilcat ${args[*]})" >&2
    failed+=("$name")
  fi
done

if [ "${#ran[@]}" -gt 0 ]; then
  # The metrics table: one block per scenario, one row per metric.
  "$PY" - "$RES" "${ran[@]}" <<'PYEOF'
import json, os, sys

res, names = sys.argv[1], sys.argv[2:]

def fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if v is None:
        return "n/a"
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, dict)):
        return json.dumps(v)
    return str(v)

rows = []
for name in names:
    path = os.path.join(res, name + ".json")
    try:
        with open(path) as f:
            metrics = json.load(f)
    except (OSError, ValueError) as e:
        rows.append((name, "(unreadable metrics)", str(e)))
        continue
    if not isinstance(metrics, dict):
        metrics = {"value": metrics}
    def flatten(prefix, d):
        for key, value in d.items():
            full = f"{prefix}{key}"
            if isinstance(value, dict):
                yield from flatten(full + ".", value)
            else:
                yield full, value
    for key, value in flatten("", metrics):
        rows.append((name, key, fmt(value)))

w0 = max([len("scenario")] + [len(r[0]) for r in rows])
w1 = max([len("metric")] + [len(r[1]) for r in rows])
w2 = max([len("value")] + [len(r[2]) for r in rows])
line = f"+-{'-' * w0}-+-{'-' * w1}-+-{'-' * w2}-+"
print()
print(line)
print(f"| {'scenario':<{w0}} | {'metric':<{w1}} | {'value':>{w2}} |")
print(line)
prev = None
for scen, key, value in rows:
    if prev is not None and scen != prev:
        print(line)
    print(f"| {scen if scen != prev else '':<{w0}} | {key:<{w1}} | {value:>{w2}} |")
    prev = scen
print(line)
print()
PYEOF

  csvs=()
  for name in "${ran[@]}"; do
    [ -s "$RES/$name.csv" ] && csvs+=("$RES/$name.csv")
  done
  if [ "${#csvs[@]}" -gt 0 ]; then
    "$PY" "$ROOT/tools/plot_timeseries.py" "${csvs[@]}" || failed+=("plots")
  fi
fi

echo "main: results in $RES"
if [ "${#failed[@]}" -gt 0 ]; then
  echo "main: failed: ${failed[*]}" >&2
  exit 1
fi
