#!/usr/bin/python3
"""Draws a coupled run's pressure-area curve from summary.json's hull_pressure_area: per nominal
panel area A the largest panel force over the run divided by A, and the largest pressure over a
panel's own hull area, beside the local design curve p = 7.4 A^-0.7 MPa the summary carries.

usage: /usr/bin/python3 tools/plot_pressure_area.py OUT_DIR [OUT_DIR ...]  -> OUT_DIR/pressure_area.png
(several folders: one figure, in the first, with a curve per run)
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def curve(out_dir: Path):
    rows = Run(out_dir).summary.get("hull_pressure_area")
    if not rows:
        sys.exit(f"{out_dir / 'summary.json'}: no hull_pressure_area (not a coupled run?)")
    return ([r["area_m2"] for r in rows], [r["nominal_pressure_Pa"] / 1e6 for r in rows],
            [r["peak_panel_pressure_Pa"] / 1e6 for r in rows], [r["masterson_frederking_Pa"] / 1e6 for r in rows])


def main(dirs) -> None:
    fig, ax = plt.subplots(figsize=(6.0, 4.5), dpi=120)
    for d in dirs:
        area, nominal, panel, reference = curve(d)
        ax.loglog(area, nominal, "o-", label=f"{d.name}: peak force / A")
        ax.loglog(area, panel, "s--", ms=4, alpha=0.7, label=f"{d.name}: peak force / panel's hull area")
    ax.loglog(area, reference, "k-", lw=1.2, label="7.4 A^-0.7 MPa (local design curve)")
    ax.set_xlabel("panel area A (m²)")
    ax.set_ylabel("pressure (MPa)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    out = dirs[0] / "pressure_area.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main([Path(a) for a in sys.argv[1:]])
