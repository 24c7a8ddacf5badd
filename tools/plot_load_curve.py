#!/usr/bin/python3
"""Draws the load curve of a calibration run: stress-strain for compression (paper Fig 4),
load and bending stress against time for three-point bending (Fig 6).

usage: /usr/bin/python3 tools/plot_load_curve.py OUT_DIR   -> OUT_DIR/load_curve.png
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def main(out_dir: Path) -> None:
    run = Run(out_dir)
    summary = run.summary
    cols = run.history("loads")
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    if "stress_Pa" in cols:
        ax.plot(cols["strain"] * 1e3, cols["stress_Pa"] / 1e6, lw=1.6, label="periship")
        ax.axhline(5.6, color="grey", ls="--", lw=1, label="paper: 5.6 MPa")
        ax.set_xlabel("strain (1e-3)")
        ax.set_ylabel("stress F / a^2 (MPa)")
        title = "uniaxial compression"
    elif "bending_stress_Pa" in cols:
        ax.plot(cols["time_s"] * 1e3, cols["bending_stress_Pa"] / 1e6, lw=1.6, label="periship")
        ax.axhline(1.125, color="grey", ls="--", lw=1, label="paper: 1.125 MPa")
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("bending stress 3PL/(2bh^2) (MPa)")
        title = "three-point bending"
    else:
        raise SystemExit(f"{out_dir}: no compression or bending history in results.h5")
    ax.set_title(f"{title}: strength {summary['strength_Pa'] / 1e6:.3g} MPa")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "load_curve.png")
    print(out_dir / "load_curve.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
