#!/usr/bin/python3
"""Draws the ship-ice exchange of a coupled run: ship and ice velocities (top; with sleeping
floes also the awake share of the points) and the ice load on the hull, eq 24 (bottom),
against time.

usage: /usr/bin/python3 tools/plot_coupling.py OUT_DIR   -> OUT_DIR/coupling.png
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
    c, load = run.history("coupled"), run.history("ice_load")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.0, 6.0), dpi=120, sharex=True)
    top.plot(c["time_s"], c["ship_speed_m_per_s"], lw=1.6, label="ship surge speed")
    top.plot(c["time_s"], c["ice_mean_velocity_x_m_per_s"], lw=1.6, label="ice mean velocity (x)")
    top.set_ylabel("velocity (m/s)")
    top.grid(alpha=0.3)
    top.legend(loc="upper left")
    if summary.get("sleeping", {}).get("enabled"):  # sleeping floes: how much of the ice is awake
        awake = top.twinx()
        awake.plot(c["time_s"], 100 * c["awake_fraction"], color="0.4", lw=1.0, ls="--", label="awake points")
        awake.set_ylabel("awake points (%)")
        awake.set_ylim(0, 105)
        awake.legend(loc="upper right")
    bottom.plot(load["time_s"], load["force_x_N"] / 1e3, lw=0.8, label="x")
    bottom.plot(load["time_s"], load["force_N"] / 1e3, lw=0.8, alpha=0.7, label="magnitude")
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("ice load on the hull (kN)")
    bottom.grid(alpha=0.3)
    bottom.legend()
    peak, mean = summary["ice_force_peak_N"], summary["ice_force_mean_N"]
    ledger = summary["ledger"]
    top.set_title(f"{summary['case']}: peak {peak['total'] / 1e3:.3g} kN, mean {mean['total'] / 1e3:.3g} kN; "
                  f"energy residual {100 * ledger['energy_residual_relative']:.2g} %", fontsize=9)
    fig.tight_layout()
    out = out_dir / "coupling.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
