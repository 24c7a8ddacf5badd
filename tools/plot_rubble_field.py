#!/usr/bin/python3
"""Draws a rubble field from above, each floe in its own colour (paper Figs 11, 21, 24), from
a snapshot of a run (the first by default, or --last).

usage: /usr/bin/python3 tools/plot_rubble_field.py OUT_DIR [--last]   -> OUT_DIR/rubble_field.png
"""
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def main(out_dir: Path, last: bool) -> None:
    run = Run(out_dir)
    summary = run.summary
    if run.snapshot_count == 0:
        raise SystemExit(f"{out_dir}: results.h5 holds no snapshot (set output.snapshots >= 1)")
    body = run.body
    snap = run.snapshot(-1 if last else 0)
    pos, time = snap.position, snap.time
    # Top layer only, so the picture shows each column once.
    top = np.zeros(len(body), dtype=bool)
    for b in np.unique(body):
        sel = body == b
        top[sel] = pos[sel, 2] >= pos[sel, 2].max() - 1e-9 - 0.5 * (pos[sel, 2].max() - pos[sel, 2].min())
    rng = np.random.default_rng(0)  # a fixed palette: the same floe keeps its colour
    colours = rng.random((body.max() + 1, 3)) * 0.75 + 0.2
    fig, ax = plt.subplots(figsize=(7.0, 5.6), dpi=130)
    size = 1.5 if top.sum() < 20000 else 0.6
    ax.scatter(pos[top, 0], pos[top, 1], s=size, c=colours[body[top]], marker="s", linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    title = f"{summary.get('case', '')}: t = {time:.3g} s"
    for r in summary.get("rubble", []):
        title += (f"\n{r['floes']} floes, C = {r['concentration']:.3f} (target {r['target_concentration']:g}), "
                  f"mean {r['mean_floe_area_m2']:.1f} m² (target {r['target_mean_floe_area_m2']:g}), {r['points']} points")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    out = out_dir / "rubble_field.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]), "--last" in sys.argv[2:])
