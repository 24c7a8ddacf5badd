#!/usr/bin/python3
"""Plots of the free-running resistance study (tools/run_free_running.sh, docs/free-running.md).

usage: /usr/bin/python3 tools/plot_free_running.py OUT_DIR
  OUT_DIR/resistance_speed.png: R_ice = T - R_ow(V) of every free run against its steady speed,
      with the prescribed-speed partners' mean ice force at their speeds;
  OUT_DIR/speed_history.png: surge speed of every free run against the hull origin's x, the
      measuring window and its mean speed marked.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from free_running import STEADY_INERTIA_FRACTION as STEADY  # noqa: E402
from periship_results import Run  # noqa: E402


def main(out: Path) -> None:
    rows = list(csv.DictReader(open(out / "free_running.csv")))
    cases = sorted({r["case"] for r in rows})
    colours = dict(zip(cases, plt.rcParams["axes.prop_cycle"].by_key()["color"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.5), dpi=120)
    for case in cases:
        mine = [r for r in rows if r["case"] == case]
        c = colours[case]
        label = f"C = {float(mine[0]['concentration']):.1f}"
        steady = [r for r in mine if abs(float(r["inertia_fraction"])) < STEADY]
        unsteady = [r for r in mine if r not in steady]
        for group, fill, what in ((steady, c, "steady"), (unsteady, "none", f"not steady (inertia > {STEADY:.0%})")):
            ax.plot([float(r["steady_speed_m_per_s"]) for r in group], [float(r["ice_resistance_N"]) for r in group],
                    "o", color=c, mfc=fill, ms=7, label=f"{label}: free running, T - R_ow(V), {what}")
        partners = [r for r in mine if r.get("prescribed_mean_ice_force_N")]
        ax.plot([float(r["prescribed_speed_m_per_s"]) for r in partners],
                [float(r["prescribed_mean_ice_force_N"]) for r in partners], "x", color=c, ms=9, mew=2,
                label=f"{label}: prescribed speed, mean ice force")
    ax.set_xlabel("steady speed V (m/s)")
    ax.set_ylabel("ice resistance (N)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("10 m x 2.5 m Wigley hull in rubble (0.5 m thick, 1 m² floes)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "resistance_speed.png")

    fig, ax = plt.subplots(figsize=(6.5, 4.5), dpi=120)
    for r in rows:
        run = Run(out / r["case"] / r["run"])
        h = run.history("coupled")
        x, v = h["ship_x_m"], h["ship_speed_m_per_s"]
        w = run.summary["resistance"]
        ax.plot(x, v, lw=1.0, color=colours[r["case"]], alpha=0.85)
        ax.plot([w["from_x_m"], w["to_x_m"]], [w["window_mean_speed_m_per_s"]] * 2, lw=3,
                color=colours[r["case"]], alpha=0.5)
        ax.text(x[-1], v[-1], f" {float(r['thrust_N']):.0f} N", fontsize=7, va="center")
    for case in cases:
        ax.plot([], [], color=colours[case], label=f"{case}")
    ax.plot([], [], lw=3, color="grey", alpha=0.5, label="measuring window: mean speed")
    ax.set_xlabel("hull origin x (m); the bow enters the field at 0.3 m")
    ax.set_ylabel("surge speed (m/s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "speed_history.png")
    print(f"plot_free_running.py: {out / 'resistance_speed.png'}, {out / 'speed_history.png'}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(Path(sys.argv[1]))
