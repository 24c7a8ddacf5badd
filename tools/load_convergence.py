"""Tabulates how the ice load of a batch of runs moves with the spacing and the time step.

    /usr/bin/python3 tools/load_convergence.py DIR|CSV [DIR|CSV ...] [--seeds FIRST-LAST]
                                              [--factors F,F,...] [--csv FILE]

The DIRs hold run folders (any names, any depth) of one case that differ in `bodies[0].seed`
(the field), `bodies[0].spacing` and `solver.safety_factor`, as read from each run's
case.resolved.yaml; a CSV (a file ending .csv) holds rows an earlier --csv wrote, so a table
can be remade from the saved rows alone (docs/data/load_convergence.csv). Prints two markdown
tables:

- per spacing and safety factor: the fields, the ice resistance (minus the mean ice force
  along x) after the ramp (mean over fields with its 95 % Student t interval), the runs' own 95 % batch-means
  half-width relative to their mean, the filtered peak of |F| and the filtered force on the
  1 m² and 10 m² panels, the ledger's energy residual relative to the work (means over
  fields), and the CPU time per run;
- per spacing, the resistance at each safety factor against the small-step limit, paired field
  by field so that the field-to-field scatter cancels: against the smallest safety factor,
  and against each field's linear fit in the step extrapolated to zero step (needs three or
  more safety factors). Intervals are 95 % Student t over the fields' paired differences,
  relative to the limit's mean over fields; negative: less resistance than the limit.

--seeds keeps the fields in that range; --factors only the runs at those safety factors; --csv writes one row per run. Only fields run at every safety factor of a spacing enter the
paired table.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from periship_results import Run

COLUMNS = ["seed", "spacing_m", "safety_factor", "time_step_s", "steps", "points", "cpu_time_s",
           "mean_force_x_N", "mean_force_x_ci95_N", "raw_peak_N", "filtered_peak_N",
           "filter_width_s", "panel_1m2_filtered_N", "panel_10m2_filtered_N", "damage_fraction", "energy_residual_relative"]


def fail(message):
    print(f"load_convergence.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_run(folder):
    run = Run(folder)
    s, body = run.summary, run.case["bodies"][0]
    window = s["ice_load_statistics"]["after_ramp"]
    return {
        "seed": body["seed"], "spacing_m": body["spacing"],
        "safety_factor": run.case["solver"]["safety_factor"], "time_step_s": s["time_step_s"],
        "steps": s["steps"], "points": s["points"], "cpu_time_s": s["cpu_time_s"],
        "mean_force_x_N": window["force_x"]["mean_N"],
        "mean_force_x_ci95_N": window["force_x"]["ci95_half_width_N"],
        "raw_peak_N": window["raw_peak_N"], "filtered_peak_N": window["filtered"]["peak_N"],
        "filter_width_s": window["filtered"]["width_s"],
        "panel_1m2_filtered_N": run.hull_panel(1.0, "filtered_peak_force_N"),
        "panel_10m2_filtered_N": run.hull_panel(10.0, "filtered_peak_force_N"),
        "damage_fraction": s["damage_fraction"],
        "energy_residual_relative": s["ledger"]["energy_residual_relative"],
    }


def read_rows(path):
    """The rows of a CSV that --csv wrote; a column it lacks reads as nan."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in ("seed", "spacing_m", "safety_factor", "time_step_s", "mean_force_x_N") if c not in (reader.fieldnames or [])]
        if missing:
            fail(f"{path}: not a table of runs (no column {', '.join(missing)})")
        rows = []
        for line, raw in enumerate(reader, start=2):
            try:
                row = {c: float(raw[c]) if raw.get(c) not in (None, "") else math.nan for c in COLUMNS}
            except ValueError as e:
                fail(f"{path}:{line}: {e}")
            row["seed"] = int(row["seed"])
            rows.append(row)
    return rows


def student_t_975(dof):
    """The 97.5 % quantile of Student's t: exact to 4 digits for 1-4 degrees of freedom, above
    that the Cornish-Fisher expansion in 1/dof (Abramowitz and Stegun 26.7.5; within 1e-4)."""
    if dof <= 4:
        return (12.7062, 4.3027, 3.1824, 2.7764)[dof - 1]
    z, v = 1.959963984540054, float(dof)
    return (z + (z**3 + z) / (4 * v) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * v**2)
            + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * v**3)
            + (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / (92160 * v**4))


def mean_ci(values):
    """Mean and 95 % Student t half-width of the mean (nan for one value)."""
    v = np.asarray(values, dtype=float)
    if len(v) < 2:
        return float(v.mean()), math.nan
    return float(v.mean()), float(student_t_975(len(v) - 1) * v.std(ddof=1) / math.sqrt(len(v)))


def fmt_ci(mean, half, scale=1.0, digits=0, unit="", sign=""):
    text = f"{mean * scale:{sign}.{digits}f}"
    return f"{text}{unit}" if math.isnan(half) else f"{text} ± {half * scale:.{digits}f}{unit}"


def settings_table(rows):
    groups = defaultdict(list)
    for r in rows:
        groups[(r["spacing_m"], r["safety_factor"])].append(r)
    out = ["| Δx (m) | safety factor | fields | ice resistance −F_x after the ramp (N) | one run's own interval | "
           "filtered peak (kN) | filtered panel force 1 m² / 10 m² (kN) | energy residual | CPU per run (s) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for (dx, sf), g in sorted(groups.items(), key=lambda kv: (-kv[0][0], -kv[0][1])):
        m, h = mean_ci([-r["mean_force_x_N"] for r in g])
        own = np.mean([r["mean_force_x_ci95_N"] / abs(r["mean_force_x_N"]) for r in g if r["mean_force_x_N"]])
        peak = np.mean([r["filtered_peak_N"] for r in g]) / 1e3  # nan (shown "nan") where a saved table lacks it
        p1 = np.mean([r["panel_1m2_filtered_N"] for r in g]) / 1e3
        p10 = np.mean([r["panel_10m2_filtered_N"] for r in g]) / 1e3
        cpu = np.mean([r["cpu_time_s"] for r in g])
        residual = np.mean([r["energy_residual_relative"] for r in g]) * 100
        out.append(f"| {dx:g} | {sf:g} | {len(g)} | {fmt_ci(m, h)} | ±{own * 100:.0f} % | {peak:.2f} | "
                   f"{p1:.2f} / {p10:.2f} | {residual:.1f} % | {cpu:.1f} |")
    return "\n".join(out)


def paired_table(rows):
    by_dx = defaultdict(lambda: defaultdict(dict))
    for r in rows:
        by_dx[r["spacing_m"]][r["seed"]][r["safety_factor"]] = r
    out = ["| Δx (m) | safety factor | fields | against the smallest step | against the zero-step fit |",
           "|---|---|---|---|---|"]
    for dx in sorted(by_dx, reverse=True):
        seeds = by_dx[dx]
        factors = sorted({sf for runs in seeds.values() for sf in runs}, reverse=True)
        complete = {s: runs for s, runs in seeds.items() if all(sf in runs for sf in factors)}
        if len(factors) < 2 or len(complete) < 2:
            continue
        means = {s: {sf: -runs[sf]["mean_force_x_N"] for sf in factors} for s, runs in complete.items()}
        steps = {s: {sf: runs[sf]["time_step_s"] for sf in factors} for s, runs in complete.items()}
        smallest = factors[-1]
        limit = {}
        if len(factors) >= 3:  # each field's linear fit of the mean in the step, at zero step
            for s in complete:
                limit[s] = np.polyfit([steps[s][sf] for sf in factors], [means[s][sf] for sf in factors], 1)[1]
        ref_small = np.mean([means[s][smallest] for s in complete])
        ref_fit = np.mean(list(limit.values())) if limit else math.nan
        for sf in factors:
            d_small = [means[s][sf] - means[s][smallest] for s in complete]
            m1, h1 = mean_ci(d_small)
            cell_fit = "—"
            if limit:
                m2, h2 = mean_ci([means[s][sf] - limit[s] for s in complete])
                cell_fit = fmt_ci(m2 / abs(ref_fit), h2 / abs(ref_fit), 100, 1, " %", "+")
            cell_small = "0" if sf == smallest else fmt_ci(m1 / abs(ref_small), h1 / abs(ref_small), 100, 1, " %", "+")
            out.append(f"| {dx:g} | {sf:g} | {len(complete)} | {cell_small} | {cell_fit} |")
        if limit:
            out.append(f"| {dx:g} | zero-step fit | {len(complete)} | | resistance {ref_fit:.0f} N |")
    return "\n".join(out)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", metavar="DIR|CSV")
    ap.add_argument("--seeds", help="only the fields FIRST-LAST (bodies[0].seed)")
    ap.add_argument("--factors", help="only the runs at these safety factors (comma-separated)")
    ap.add_argument("--csv", help="write one row per run to this file")
    a = ap.parse_args(argv)
    first, last = -math.inf, math.inf
    if a.seeds:
        try:
            first, last = (int(v) for v in a.seeds.split("-"))
        except ValueError:
            fail(f"--seeds {a.seeds}: expected FIRST-LAST, e.g. 1-6")
    factors = None
    if a.factors:
        try:
            factors = [float(v) for v in a.factors.split(",")]
        except ValueError:
            fail(f"--factors {a.factors}: expected safety factors separated by commas, e.g. 0.8,0.4,0.2")
    tables = [Path(d) for d in a.folders if d.endswith(".csv")]
    for t in tables:
        if not t.is_file():
            fail(f"{t}: no such file")
    folders = sorted(p.parent for d in a.folders if not d.endswith(".csv") for p in Path(d).rglob("summary.json"))
    if not folders and not tables:
        fail(f"no run folder (with summary.json) under {' '.join(a.folders)}")
    rows = [r for r in list(map(read_run, folders)) + [r for t in tables for r in read_rows(t)] if first <= r["seed"] <= last]
    if factors:
        rows = [r for r in rows if any(abs(r["safety_factor"] - f) < 1e-12 for f in factors)]
    rows.sort(key=lambda r: (-r["spacing_m"], -r["safety_factor"], r["seed"]))
    print(settings_table(rows))
    print()
    print(paired_table(rows))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
            w.writeheader()
            for r in rows:
                w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main(sys.argv[1:])
