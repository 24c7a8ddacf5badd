#!/usr/bin/python3
"""Top and side views of the ice coloured by damage (eq 9) at chosen times (paper Figs 14, 15),
with the hull's waterline position marked, from the snapshots of a run.

usage: /usr/bin/python3 tools/plot_damage_views.py OUT_DIR [--times t1,t2,...]
       -> OUT_DIR/damage_views.png (one row per time: top view x-y, side view x-z)
Without --times: up to four snapshots spread over the run. Each time picks the nearest snapshot.
"""
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def pick(run, wanted):
    if wanted is None:
        n = run.snapshot_count
        return [run.snapshot(int(i)) for i in np.unique(np.linspace(0, n - 1, min(4, n)).round().astype(int))]
    return [run.snapshot_at(t) for t in wanted]


def main(out_dir: Path, wanted) -> None:
    run = Run(out_dir)
    summary = run.summary
    if run.snapshot_count == 0:
        raise SystemExit(f"{out_dir}: results.h5 holds no snapshot (set output.snapshots >= 2)")
    snaps = [(s.time, s.position, s.damage) for s in pick(run, wanted)]
    fig, axes = plt.subplots(len(snaps), 2, figsize=(11.0, 2.9 * len(snaps)), dpi=120, squeeze=False,
                             gridspec_kw={"width_ratios": [1.0, 1.0]})
    size = 1.2 if len(snaps[0][1]) < 20000 else 0.4
    for row, (t, pos, dmg) in enumerate(snaps):
        order = np.argsort(dmg)  # damaged points drawn last, on top
        top, side = axes[row]
        sc = top.scatter(pos[order, 0], pos[order, 1], c=dmg[order], s=size, cmap="turbo", vmin=0, vmax=1,
                         marker="s", linewidths=0)
        top.set_aspect("equal")
        top.set_ylabel("y (m)")
        top.set_title(f"top view, t = {t:.3g} s", fontsize=9)
        side.scatter(pos[order, 0], pos[order, 2], c=dmg[order], s=size, cmap="turbo", vmin=0, vmax=1,
                     marker="s", linewidths=0)
        side.set_ylabel("z (m)")
        side.set_title(f"side view, t = {t:.3g} s (damage fraction of the run: {summary.get('damage_fraction', 0):.3f})",
                       fontsize=9)
        fig.colorbar(sc, ax=side, label="damage φ")
    for ax in axes[-1]:
        ax.set_xlabel("x (m)")
    fig.suptitle(f"{summary.get('case', '')}: damage", fontsize=10)
    fig.tight_layout()
    out = out_dir / "damage_views.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    wanted = None
    if "--times" in sys.argv[2:]:
        wanted = [float(v) for v in sys.argv[sys.argv.index("--times") + 1].split(",")]
    main(Path(sys.argv[1]), wanted)
