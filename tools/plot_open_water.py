#!/usr/bin/python3
"""Draws an open-water ship run (cases/ship): speed against time with the speed where
thrust = resistance, and thrust against the speed reached at the end of each thrust level,
on the resistance curve R(V).

usage: /usr/bin/python3 tools/plot_open_water.py OUT_DIR   -> OUT_DIR/open_water.png
"""
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def main(out_dir: Path) -> None:
    run = Run(out_dir)
    summary = run.summary
    c = run.history("ship")
    t, v, thrust, res, target = (c["time_s"], c["surge_speed_m_per_s"], c["thrust_N"], c["resistance_N"],
                                 c["target_speed_m_per_s"])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10.5, 4.2), dpi=120)
    a1.plot(t, v, lw=1.6, label="periship (Bullet)")
    a1.plot(t, target, color="grey", ls="--", lw=1, label="V where T = R(V)")
    a1.set_xlabel("time (s)")
    a1.set_ylabel("surge speed (m/s)")
    a1.grid(alpha=0.3)
    a1.legend()
    # End of each thrust level: the last row before the thrust changes.
    ends = [i for i in range(1, len(t)) if i == len(t) - 1 or thrust[i + 1] != thrust[i]]
    ends = [i for i in ends if thrust[i] > 0]
    order = np.argsort(v)
    a2.plot(v[order], res[order], lw=1.4, label="resistance R(V) (ITTC-1957, 1 + k)")
    a2.plot(v[ends], thrust[ends], "o", label="thrust vs. settled speed")
    a2.set_xlabel("speed (m/s)")
    a2.set_ylabel("force (N)")
    a2.grid(alpha=0.3)
    a2.legend()
    fig.suptitle(f"{summary['case']}: final speed {summary['final_speed_m_per_s']:.4g} m/s, "
                 f"T = R at {summary['target_speed_m_per_s']:.4g} m/s ({100 * summary['speed_rel_error']:+.3f} %)")
    fig.tight_layout()
    fig.savefig(out_dir / "open_water.png")
    print(out_dir / "open_water.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
