#!/usr/bin/env bash
# The free-running resistance study (docs/free-running.md) as one command:
#
#   bash tools/run_free_running.sh OUT_DIR [--overwrite | --continue] [CASE.yaml ...]
#
# For each case (default: cases/free_running/c60.yaml and c80.yaml), one run at a time on one
# thread (PERISHIP_THREADS to change it), into OUT_DIR/<case name>/:
#   1. free_<k>: thrust mode at thrust T_k, starting at speed V_k (the pairs "T_k:V_k" below, or
#      PAIRS_<case name>="T1:V1 T2:V2 ..." in the environment); V_k is a guess of where T_k
#      balances (from trial runs, docs/free-running.md), so the start transient is short;
#   2. prescribed_<k>: prescribed speed at the mean speed free_<k> kept over the window;
# then OUT_DIR/free_running.csv and .md (tools/free_running.py) and the plots
# (tools/plot_free_running.py). OUT_DIR must be absent or empty unless --overwrite is given,
# so earlier results are never lost; --continue keeps every finished run (one with a
# summary.json) and runs only the missing ones. The free run's end time is its start speed's
# time to the window's end times FREE_MARGIN (default 1.25; a ship started below its steady
# speed gains speed, so 1.05 is enough there).
set -euo pipefail
source "$(dirname "$0")/locate.sh"
PY=/usr/bin/python3
THREADS=${PERISHIP_THREADS:-1}

out="" overwrite=0 keep=0 cases=()
FREE_MARGIN=${FREE_MARGIN:-1.25}
for a in "$@"; do
  case "$a" in
    --overwrite) overwrite=1 ;;
    --continue) keep=1 ;;
    -*) echo "run_free_running.sh: unknown option $a" >&2; exit 2 ;;
    *) if [ -z "$out" ]; then out=$a; else cases+=("$a"); fi ;;
  esac
done
[ -n "$out" ] || { echo "usage: bash tools/run_free_running.sh OUT_DIR [--overwrite | --continue] [CASE.yaml ...]" >&2; exit 2; }
[ ${#cases[@]} -gt 0 ] || cases=("$PERISHIP_CASES"/free_running/c60.yaml "$PERISHIP_CASES"/free_running/c80.yaml)
if [ $keep = 0 ] && [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  [ $overwrite = 1 ] || { echo "run_free_running.sh: $out is not empty; give --overwrite to replace it" >&2; exit 2; }
  rm -rf "$out"
fi
mkdir -p "$out"

# summary.json's resistance figure KEY of run DIR.
figure() { $PY -c "import json,sys; print(json.load(open(sys.argv[1]))['resistance'][sys.argv[2]])" "$1/summary.json" "$2"; }
# end_time that takes a ship starting at speed V from its start to the window's end (to_x),
# with MARGIN for a free ship that settles slower than it started.
end_time() { $PY -c "import sys; v, x, m = map(float, sys.argv[1:]); print(f'{m * (x + 0.25) / v:.3f}')" "$1" "$2" "$3"; }
run() {  # run DIR CASE --set ...
  local dir=$1 case=$2; shift 2
  if [ $keep = 1 ] && [ -f "$dir/summary.json" ]; then echo "run_free_running.sh: $dir is done, kept" >&2; return; fi
  if [ $keep = 1 ]; then rm -rf "$dir"; fi
  echo "run_free_running.sh: $dir" >&2
  "$PERISHIP" run "$case" --out "$dir" --threads "$THREADS" --quiet "$@"
}
prescribed() { echo --set ship.mode=prescribed_speed --set ship.thrust=~ --set "ship.speed=$1"; }

# Start speeds: the first pairs were guesses (c80 3600:1.5 and 3600:2.1 and c60 4400:2.5 started too
# low and were not steady; kept as rows), the later ones 0.2-0.5 m/s under where they settle.
declare -A PAIRS=([c60]="2400:1.5 3400:2.0 4400:2.5 4400:2.7" [c80]="3600:1.5 3600:2.1 5100:3.2 6600:3.9 3600:2.5")
for case in "${cases[@]}"; do
  name=$(basename "$case" .yaml)
  dir=$out/$name
  to_x=$($PY -c "import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))['analysis']['to_x'].split()[0])" "$case")
  pairs_var="PAIRS_$name"
  pairs=${!pairs_var:-${PAIRS[$name]:-}}
  [ -n "$pairs" ] || { echo "run_free_running.sh: no thrusts for $name: set $pairs_var=\"T1:V1 T2:V2 ...\"" >&2; exit 2; }
  k=0
  for pair in $pairs; do
    thrust=${pair%%:*} v0=${pair##*:}
    run "$dir/free_$k" "$case" --set "ship.thrust=$thrust N" --set "ship.speed=$v0" \
      --set "solver.end_time=$(end_time "$v0" "$to_x" "$FREE_MARGIN")"
    if [ "$(figure "$dir/free_$k" window_complete)" = "True" ]; then
      vs=$(figure "$dir/free_$k" window_mean_speed_m_per_s)
      # shellcheck disable=SC2046
      run "$dir/prescribed_$k" "$case" $(prescribed "$vs") --set "solver.end_time=$(end_time "$vs" "$to_x" 1.0)"
    else
      echo "run_free_running.sh: $dir/free_$k did not reach the window's end; no partner run" >&2
    fi
    k=$((k + 1))
  done
done
$PY "$PERISHIP_TOOLS/free_running.py" "$out"
$PY "$PERISHIP_TOOLS/plot_free_running.py" "$out"
