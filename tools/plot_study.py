#!/usr/bin/python3
"""What accuracy costs in time (docs/accuracy-cost.md): each setting of `periship study` as a
point, its cost (CPU time, or wall time in older tables) against how far its mean and peak ice load lie from the reference (the
finest spacing). A user with an error budget picks the cheapest point under it.

With `periship study --seeds`, each setting is the mean over the seeds of its deviation from
that seed's own reference, with a bar from the least to the largest; the table also gives the
seed-to-seed scatter of the reference's own mean load, the floor below which a deviation
cannot be told from the draw of the field.

usage: /usr/bin/python3 tools/plot_study.py STUDY_DIR   -> STUDY_DIR/study.png, STUDY_DIR/study.md
"""
import math
import statistics
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import sweep_rows  # noqa: E402


def cost_of(r):
    """The run's CPU time when the table has it (steadier than the wall time on a shared
    machine; the same as the wall time for one thread on a quiet one), else its wall time."""
    return float(r.get("cpu_time_s") or r["wall_time_s"])


def settings_of(rows):
    """setting -> list of its rows (one per seed), in the table's order."""
    out = {}
    for r in rows:
        out.setdefault(r["setting"], []).append(r)
    return out


def percent(values):
    """'mean (least .. largest)' of fractions, in %; one value when there is one seed. A seed
    whose reference met no ice (deviation not a number) is left out."""
    values = [100 * v for v in values if math.isfinite(v)]
    if not values:
        return "n/a"
    if len(values) == 1:
        return f"{values[0]:+.1f} %"
    return f"{statistics.mean(values):+.1f} % ({min(values):+.1f} .. {max(values):+.1f})"


def write_table(study: Path, settings, seeds) -> Path:
    lines = [f"# {study.name}: accuracy against cost", ""]
    if len(seeds) > 1:
        lines += [f"Seeds {', '.join(seeds)}; each deviation against the same seed's reference, "
                  "mean over the seeds (least .. largest).", ""]
    lines += ["| setting | wall (s) | CPU (s) | mean ice load (kN) | mean vs reference | peak vs reference | damage |",
              "|---|---|---|---|---|---|---|"]
    for name, rs in settings.items():
        wall = statistics.mean(float(r["wall_time_s"]) for r in rs)
        cpu = statistics.mean(cost_of(r) for r in rs)
        load = statistics.mean(float(r["ice_force_mean_N"]) for r in rs) / 1e3
        damage = statistics.mean(float(r["damage_fraction"]) for r in rs)
        lines.append(f"| {name} | {wall:.1f} | {cpu:.1f} | {load:.2f} | {percent([float(r['mean_vs_reference']) for r in rs])} | "
                     f"{percent([float(r['peak_vs_reference']) for r in rs])} | {100 * damage:.1f} % |")
    if len(seeds) > 1:
        reference = next(iter(settings.values()))
        means = [float(r["ice_force_mean_N"]) for r in reference]
        peaks = [float(r["ice_force_peak_N"]) for r in reference]
        lines += ["", "Seed-to-seed scatter of the reference itself (standard deviation over mean): "
                  f"mean load {100 * statistics.stdev(means) / statistics.mean(means):.1f} %, "
                  f"peak {100 * statistics.stdev(peaks) / statistics.mean(peaks):.1f} %."]
    out = study / "study.md"
    out.write_text("\n".join(lines) + "\n")
    return out


def main(study: Path) -> None:
    rows = sweep_rows(study, finished_only=True)
    if not rows:
        raise SystemExit(f"{study}: no finished variant in sweep.csv")
    seeds = sorted({r.get("seed", "") for r in rows})
    settings = settings_of(rows)
    fig, ax = plt.subplots(figsize=(7.6, 4.8), dpi=120)
    for name, rs in settings.items():
        wall = statistics.mean(cost_of(r) for r in rs)
        for key, marker, colour in (("mean_vs_reference", "o", "tab:blue"), ("peak_vs_reference", "^", "tab:orange")):
            dev = [100 * abs(float(r[key])) for r in rs if math.isfinite(float(r[key]))]
            if not dev:
                continue
            centre = statistics.mean(dev)
            ax.errorbar(wall, centre, yerr=[[centre - min(dev)], [max(dev) - centre]], fmt=marker, color=colour,
                        capsize=2, lw=0.8)
        dev = [100 * abs(float(r["mean_vs_reference"])) for r in rs if math.isfinite(float(r["mean_vs_reference"]))]
        if dev:
            ax.annotate(name, (wall, statistics.mean(dev)), fontsize=7, xytext=(4, 3), textcoords="offset points")
    ax.scatter([], [], marker="o", color="tab:blue", label="mean ice load")
    ax.scatter([], [], marker="^", color="tab:orange", label="peak ice load")
    ax.set_xscale("log")
    ax.set_xlabel("CPU time (s)" if rows[0].get("cpu_time_s") else "wall time (s)")
    ax.set_ylabel("deviation from the reference (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    title = f"{study.name}: accuracy against cost"
    if len(seeds) > 1:
        title += f" ({len(seeds)} seeds; bars: least to largest)"
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    out = study / "study.png"
    fig.savefig(out)
    print(out)
    print(write_table(study, settings, seeds))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
