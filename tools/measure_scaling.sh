#!/usr/bin/env bash
# Cost per substep against the number of points (docs/performance.md): the paper's
# rubble field (C 0.8, 30 m^2 floes, dx 0.25 m, ice-ice contact, water) on four channel
# sizes spanning 16x in points, 400 steps each with --profile; prints points, the timed
# seconds per step and the log-log slope between the smallest and the largest, and the peak
# process memory split by a least-squares line into a fixed part (libraries, buffers) and
# bytes per point (the memory target is per point).
#   bash tools/measure_scaling.sh [THREADS]    (default 2)
set -euo pipefail
source "$(dirname "$0")/locate.sh"
threads="${1:-2}"
out=$(mktemp -d)
rows=""
for size in "12.5 10 -5" "25 10 -5" "25 20 -10" "50 40 -20"; do
  set -- $size
  dir="$out/L$1_W$2"
  "$PERISHIP" run "$PERISHIP_CASES"/rubble/paper_field.yaml --out "$dir" --quiet --profile --threads "$threads" \
    --set bodies[0].channel.length="$1" --set bodies[0].channel.width="$2" \
    --set bodies[0].channel.y_min="$3" --set solver.steps=400 --set solver.end_time=0 \
    --set output.snapshots=0 2> "$dir.log" || { cat "$dir.log"; exit 1; }
  rows+=$(/usr/bin/python3 -c "
import json
s = json.load(open('$dir/summary.json'))
timed = sum(v['seconds'] for k, v in s['profile'].items() if k != 'untimed')
peak = s['memory']['peak_process_bytes_per_point'] * s['points']
print(f\"{s['points']} {timed / s['steps']:.6e} {s['profile']['bonds and fracture']['seconds'] / s['steps']:.6e} {peak:.6e}\")
")$'\n'
done
/usr/bin/python3 - "$rows" <<'PY'
import math, sys
rows = [list(map(float, r.split())) for r in sys.argv[1].strip().splitlines()]
print("| points | per step (ms) | bonds per step (ms) | per point-step (ns) | peak process (MB) |")
print("|---|---|---|---|---|")
for n, t, b, m in rows:
    print(f"| {int(n):,} | {1e3 * t:.3f} | {1e3 * b:.3f} | {1e9 * t / n:.1f} | {m / 1e6:.1f} |")
(n0, t0, _, _), (n1, t1, _, _) = rows[0], rows[-1]
xs = [math.log(r[0]) for r in rows]; ys = [math.log(r[1]) for r in rows]
mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print(f"\nlog-log slope (least squares over the four sizes): {slope:.3f}; points span {n1 / n0:.1f}x")
ns = [r[0] for r in rows]; ms = [r[3] for r in rows]
mn, mm = sum(ns) / len(ns), sum(ms) / len(ms)
per_point = sum((n - mn) * (m - mm) for n, m in zip(ns, ms)) / sum((n - mn) ** 2 for n in ns)
print(f"peak process memory (least squares): {(mm - per_point * mn) / 1e6:.1f} MB fixed + {per_point:.0f} bytes per point")
PY
rm -rf "$out"
