#!/usr/bin/python3
"""What accuracy costs in time (docs/accuracy-cost.md): each setting of `periship study` as a
point, its wall time against how far its mean and peak ice load lie from the reference (the
finest spacing). A user with an error budget picks the cheapest point under it.

usage: /usr/bin/python3 tools/plot_study.py STUDY_DIR   -> STUDY_DIR/study.png
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(study: Path) -> None:
    rows = [r for r in csv.DictReader((study / "sweep.csv").open()) if r["exit_code"] == "0"]
    if not rows:
        raise SystemExit(f"{study}: no finished variant in sweep.csv")
    fig, ax = plt.subplots(figsize=(7.6, 4.8), dpi=120)
    for r in rows:
        wall = float(r["wall_time_s"])
        mean, peak = abs(float(r["mean_vs_reference"])), abs(float(r["peak_vs_reference"]))
        ax.scatter(wall, 100 * mean, marker="o", color="tab:blue")
        ax.scatter(wall, 100 * peak, marker="^", color="tab:orange")
        ax.annotate(r["setting"], (wall, 100 * mean), fontsize=7, xytext=(4, 3), textcoords="offset points")
    ax.scatter([], [], marker="o", color="tab:blue", label="mean ice load")
    ax.scatter([], [], marker="^", color="tab:orange", label="peak ice load")
    ax.set_xscale("log")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("deviation from the reference (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{study.name}: accuracy against cost", fontsize=10)
    fig.tight_layout()
    out = study / "study.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
