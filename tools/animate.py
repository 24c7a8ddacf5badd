#!/usr/bin/python3
"""An animated GIF of a run from above over its snapshots: the picture of plot_top_view.py
(the ice by damage, the hull at its pose, the ice load below with the time marked), one frame
per snapshot, the view fixed to hold the ice and the hull of every frame.

usage: /usr/bin/python3 tools/animate.py OUT_DIR [--fps N] [--dpi D]   -> OUT_DIR/top_view.gif
(defaults: 8 frames per second, 80 dots per inch). A run writes output.snapshots snapshots
(3 in the demo case); for a smooth film give it more, e.g. --set output.snapshots=41.
Written by matplotlib's Pillow writer (Debian's python3-pil).
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

from periship_results import Run  # noqa: E402
from plot_top_view import figure, view_limits  # noqa: E402


def main(out_dir: Path, fps: float, dpi: float) -> None:
    run = Run(out_dir)
    if run.snapshot_count < 2:
        raise SystemExit(f"{out_dir}: results.h5 holds {run.snapshot_count} snapshot(s); a film needs 2 or more "
                         "(set output.snapshots)")
    fig, view, panel = figure(run, view_limits(run, list(run.snapshots())))
    fig.set_dpi(dpi)
    fig.tight_layout()

    def frame(i):
        snap = run.snapshot(i)
        return view.show(snap) + (panel.show(snap.time) if panel else [])

    film = FuncAnimation(fig, frame, frames=run.snapshot_count, blit=False)
    out = out_dir / "top_view.gif"
    film.save(out, writer=PillowWriter(fps=fps), dpi=dpi)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    args = sys.argv[1:]
    option = lambda name, default: float(args[args.index(name) + 1]) if name in args else default  # noqa: E731
    main(Path(args[0]), option("--fps", 8.0), option("--dpi", 80.0))
