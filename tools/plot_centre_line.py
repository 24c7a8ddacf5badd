#!/usr/bin/python3
"""Draws the centre-line displacement of a quasi-static (ADR) run against the analytic
solution (paper Figs 9 and 10).

usage: /usr/bin/python3 tools/plot_centre_line.py OUT_DIR   -> OUT_DIR/centre_line.png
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
    g = run.history("centre_line")
    x, pd, exact = g["position_m"], g["computed_m"], g["exact_m"]
    timoshenko = g.get("exact_timoshenko_m")
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    ax.plot(x * 1e3, exact * 1e6, "k-", lw=1.2, label="Euler-Bernoulli" if timoshenko is not None else "analytic")
    if timoshenko is not None:
        ax.plot(x * 1e3, timoshenko * 1e6, "k--", lw=1.0, label="Timoshenko (with shear)")
    ax.plot(x * 1e3, pd * 1e6, "o", ms=3.5, label="periship (ADR)")
    ax.set_xlabel("position along the centre line (mm)")
    ax.set_ylabel("displacement (um)")
    title = f"{summary['case']}: max rel. error {100 * summary['max_rel_error']:.2f} % away from the ends"
    if "max_rel_error_timoshenko" in summary:
        title += f"\n({100 * summary['max_rel_error_timoshenko']:.2f} % against Timoshenko)"
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "centre_line.png")
    print(out_dir / "centre_line.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
