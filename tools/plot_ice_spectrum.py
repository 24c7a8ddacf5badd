#!/usr/bin/python3
"""Draws the frequency content of the ice load of a coupled run (paper Fig 17): the amplitude
spectrum of each force component, from /history/ice_load (one row per step).

usage: /usr/bin/python3 tools/plot_ice_spectrum.py OUT_DIR [--fmax HZ]   -> OUT_DIR/ice_spectrum.png
"""
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402


def main(out_dir: Path, fmax: float) -> None:
    run = Run(out_dir)
    summary = run.summary
    g = run.history("ice_load")
    t = g["time_s"]
    comps = {c: g[f"force_{c}_N"] for c in ("x", "y", "z")}
    dt = float(np.median(np.diff(t)))
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for c, v in comps.items():
        v = v - v.mean()
        amp = 2.0 * np.abs(np.fft.rfft(v * np.hanning(len(v)))) / (0.5 * len(v))  # Hann-corrected amplitude
        freq = np.fft.rfftfreq(len(v), dt)
        keep = (freq > 0) & (freq <= fmax)
        ax.semilogy(freq[keep], amp[keep] / 1e3, lw=0.8, label=c)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("amplitude (kN)")
    ax.set_title(f"{summary['case']}: ice load spectrum (step {dt:.2g} s)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    out = out_dir / "ice_spectrum.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    args = sys.argv[1:]
    fmax = float(args[args.index("--fmax") + 1]) if "--fmax" in args else 50.0
    main(Path(args[0]), fmax)
