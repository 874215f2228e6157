#!/usr/bin/env bash
# foilcat main job: set up and build, run the default scenarios through the C
# master, print their metrics, write their time series, metrics and plots to
# results/, run the paper's foil studies into results/studies/, and write the
# report page of all of it (results/report.html, results/report.md).
#
#   tools/main.sh
#
# Steps (progress "main: [k/6] ...", "(k/n)" per run):
#   1. tools/setup.sh;
#   2. the straight run and the free decays in heave, roll and pitch;
#   3. bare-hull turning circles (35 deg) at Fn 0.1-0.85 and a 20/20 zigzag
#      at 15 kn, two runs at a time; the metrics table of 2 and 3 with the
#      IMO markers (results/maneuvers.{csv,json});
#   4. the velocity polar of the L-foils in 20 and 30 kn of true wind at TWA 60, 90,
#      120, 150 deg (foilcat polar, results/polar.{json,csv});
#   5. foilcat-analysis studies all (results/studies/);
#   6. foilcat-analysis report.
# Each run NAME leaves results/NAME.csv (time series), results/NAME.json
# (metrics, as foilcat --json prints them) and results/NAME.png.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NSTEPS=6
step() { echo "main: [$1/$NSTEPS] $2"; }
step 1 "setup and build (tools/setup.sh)"
"$ROOT/tools/setup.sh"

MASTER="$ROOT/build/bin/foilcat"
ANALYSIS="$ROOT/.venv/bin/foilcat-analysis"
# the analysis tools run this tree's master and FMU
export FOILCAT_MASTER="$MASTER" FOILCAT_FMU="$ROOT/build/FoilingCatamaran.fmu"
RES="$ROOT/results"
mkdir -p "$RES"
[ -x "$MASTER" ] || { echo "main: $MASTER was not built" >&2; exit 1; }
failed=()

# name | foilcat arguments
BASIC=(
  "straight|straight"
  "decay-heave|decay --dof heave"
  "decay-roll|decay --dof roll"
  "decay-pitch|decay --dof pitch"
)
MAN_FN=(0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.85)
MAN=()
for fn in "${MAN_FN[@]}"; do
  MAN+=("turning-circle-Fn$fn|turning-circle --foils none --rudder 35 --froude $fn")
done
MAN+=("zigzag-20-20|zigzag --foils none --rudder 20 --heading 20 --speed 7.717")

# runs of an earlier main job (other speeds, say) would join this one's report
rm -f "$RES"/straight.* "$RES"/decay-*.* "$RES"/turning-circle-*.* "$RES"/zigzag-*.* "$RES"/maneuvers.*
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
run() {  # name, foilcat arguments...: the CSV and the JSON, the status in TMP
  local name="$1"; shift
  if "$MASTER" "$@" --out "$RES/$name.csv" --json > "$RES/$name.json" 2> "$TMP/$name.err"; then
    echo ok > "$TMP/$name.rc"
  else
    echo fail > "$TMP/$name.rc"
  fi
}
run_all() {  # step number, entries "name|arguments"...: two at a time
  local s="$1"; shift
  local k=0 n="$#"
  for entry in "$@"; do
    k=$((k + 1))
    read -r -a args <<< "${entry#*|}"
    echo "main: [$s/$NSTEPS] foilcat ${args[*]} ($k/$n)"
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n || true; done
    run "${entry%%|*}" "${args[@]}" &
  done
  wait
}
collect() {  # entries...: the JSONs of the runs that went well
  for entry in "$@"; do
    name="${entry%%|*}"
    if [ "$(cat "$TMP/$name.rc" 2>/dev/null)" = ok ]; then
      echo "$RES/$name.json"
    else
      echo "main: $name failed: $(tail -n 1 "$TMP/$name.err")" >&2
      echo "FAILED:$name"
    fi
  done
}

step 2 "straight run and free decays"
run_all 2 "${BASIC[@]}"
step 3 "maneuvers: bare-hull turning circles across Froude numbers, zigzag"
run_all 3 "${MAN[@]}"
jsons=()
while read -r line; do
  case "$line" in FAILED:*) failed+=("${line#FAILED:}") ;; *) jsons+=("$line") ;; esac
done < <(collect "${BASIC[@]}" "${MAN[@]}")
if [ "${#jsons[@]}" -gt 0 ]; then
  echo
  "$ANALYSIS" table "${jsons[@]}" --csv "$RES/maneuvers.csv" --json "$RES/maneuvers.json" ||
    failed+=("table")
  echo
fi
csvs() {  # prefix: the CSVs of the runs of that kind
  for f in "$RES"/$1*.csv; do [ -s "$f" ] && echo "$f"; done
}
mapfile -t basic_csv < <(for e in "${BASIC[@]}"; do f="$RES/${e%%|*}.csv"; [ -s "$f" ] && echo "$f"; done)
[ "${#basic_csv[@]}" -eq 0 ] || "$ANALYSIS" plot-timeseries "${basic_csv[@]}" || failed+=("plots")
mapfile -t tc_csv < <(csvs turning-circle-)
[ "${#tc_csv[@]}" -eq 0 ] || "$ANALYSIS" plot-maneuvers turning-circle "${tc_csv[@]}" ||
  failed+=("turning-circle-plots")
mapfile -t zz_csv < <(csvs zigzag-)
[ "${#zz_csv[@]}" -eq 0 ] || "$ANALYSIS" plot-maneuvers zigzag "${zz_csv[@]}" || failed+=("zigzag-plots")

step 4 "velocity polar (foilcat polar --foils L --tws 10.29,15.43 --twa 60,90,120,150)"
rm -f "$RES"/polar.*
if "$MASTER" polar --foils L --tws 10.29,15.43 --twa 60,90,120,150 --json --out "$RES/polar.csv" \
    > "$RES/polar.json" 2> "$TMP/polar.err"; then
  "$ANALYSIS" plot-polar "$RES/polar.json" --out "$RES/polar.png" || failed+=("polar-plot")
else
  echo "main: polar failed: $(tail -n 1 "$TMP/polar.err")" >&2
  failed+=("polar")
fi

step 5 "foil studies (foilcat-analysis studies all; [k/n] per study's runs)"
"$ANALYSIS" studies all --out "$RES/studies" --jobs 2 || failed+=("studies")

step 6 "report page (foilcat-analysis report)"
"$ANALYSIS" report "$RES" || failed+=("report")

echo "main: results in $RES; the report: $RES/report.html (and report.md)"
if [ "${#failed[@]}" -gt 0 ]; then
  echo "main: failed: ${failed[*]}" >&2
  exit 1
fi
