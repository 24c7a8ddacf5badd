#!/usr/bin/env bash
# Runs the paper's section 5 cases (cases/paper) one after another into OUT/<case name> and
# draws the peak-against-parameter figures (paper Figs 20, 23, 26) with plot_paper_cases.py.
# A case whose folder already holds a finished run (summary.json) is skipped, so the command
# can be started again after an interruption; an unfinished one is continued (--resume).
#
#   bash tools/run_paper_cases.sh OUT [PATTERN] [-- extra periship run options]
#   bash tools/run_paper_cases.sh out/paper '5_[234]_*' -- --set sleeping.enabled=true
#
# PATTERN (default '5_*') picks case files by name; extra options go to every run.
set -euo pipefail
source "$(dirname "$0")/locate.sh"
out=${1:?usage: bash tools/run_paper_cases.sh OUT [PATTERN] [-- extra options]}
pattern=${2:-5_*}
shift $(( $# >= 2 ? 2 : 1 ))
[[ ${1:-} == "--" ]] && shift
for case in "$PERISHIP_CASES"/paper/${pattern}.yaml; do
  name=$(basename "$case" .yaml)
  dir="$out/$name"
  if [[ -f "$dir/summary.json" ]]; then
    echo "periship: $name: done already ($dir/summary.json)"
    continue
  fi
  resume=()
  [[ -f "$dir/checkpoint.h5" ]] && resume=(--resume)
  echo "periship: $name -> $dir"
  "$PERISHIP" run "$case" --out "$dir" --quiet "${resume[@]}" "$@"
done
/usr/bin/python3 "$PERISHIP_TOOLS/plot_paper_cases.py" "$out"
