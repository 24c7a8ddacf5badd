#!/usr/bin/python3
"""Peak and mean ice load of the paper's section 5 cases against speed (5.2, Fig 20),
concentration (5.3, Fig 23) and floe size (5.4, Fig 26), with the paper's figures where it
gives them, from the runs under OUT (one folder per case, as tools/run_paper_cases.sh makes).

usage: /usr/bin/python3 tools/plot_paper_cases.py OUT   -> OUT/paper_cases.png, OUT/paper_cases.md
"""
import re
import sys
from pathlib import Path

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import Run  # noqa: E402

KNOT = 0.514444
# The paper's own figures (section 5.3): peak ice load at concentrations 0.4, 0.6, 0.8.
PAPER_5_3_PEAK_N = {0.4: 305400.0, 0.6: 401510.0, 0.8: 473280.0}
# Section 5.4 (Fig 26): "between 51829 N and 85813 N, with a mean value of 665740 N"; the range
# is printed a factor 10 too small (its own mean lies outside it), read as 518-858 kN, the
# upper end being 5.1's 0.858 MN peak.
PAPER_5_4_RANGE_N = (518290.0, 858130.0)
PAPER_5_4_MEAN_N = 665740.0
SECTIONS = {  # case-name prefix: (what varies, its label, how to read it from the name)
    "5_2": ("speed", "speed (kn)", lambda n: float(re.search(r"_(\d+)kn", n).group(1))),
    "5_3": ("concentration", "concentration", lambda n: float(re.search(r"concentration(\d+)", n).group(1)) / 100),
    "5_4": ("floe size", "mean floe area (m²)", lambda n: float(re.search(r"_(\d+)m2", n).group(1))),
}


# The paper counts "peaks above 1e5 N" (5.3) without saying how its load was sampled; our load
# changes every step as points touch and leave the hull. We count up-crossings of 1e5 N both on
# every step and on the load averaged over a sliding FILTER_S window, a filter chosen before
# looking at the counts (a tenth of a second: slower than the contact chatter, faster than a
# floe's passage along the bow).
FILTER_S = 0.1
THRESHOLD_N = 1e5


def filtered_load(run: Run):
    """Peak and up-crossings of THRESHOLD_N of the ice load's FILTER_S sliding mean."""
    h = run.history("ice_load")
    t, load = h["time_s"], h["force_N"]
    if len(t) < 2:
        return float("nan"), 0
    width = max(1, int(round(FILTER_S / (t[1] - t[0]))))
    mean = np.convolve(load, np.ones(width) / width, mode="valid")
    above = mean > THRESHOLD_N
    return float(mean.max()), int(np.count_nonzero(above[1:] & ~above[:-1]) + int(above[0]))


def runs(out: Path):
    found = {key: [] for key in SECTIONS}
    for summary in sorted(out.glob("5_*/summary.json")):
        name = summary.parent.name
        key = name[:3]
        if key not in SECTIONS:
            continue
        run = Run(summary.parent)
        s = run.summary
        peak_filtered, events_filtered = filtered_load(run)
        found[key].append((SECTIONS[key][2](name), s["ice_force_peak_N"]["total"], s["ice_force_mean_N"]["total"],
                           s.get("ice_load_events", 0), s.get("sleeping", {}).get("mean_awake_fraction", 1.0),
                           s["wall_time_s"], name, peak_filtered, events_filtered))
    return {k: sorted(v) for k, v in found.items() if v}


def main(out: Path) -> None:
    found = runs(out)
    if not found:
        raise SystemExit(f"no finished 5.2-5.4 runs under {out}")
    fig, axes = plt.subplots(1, len(found), figsize=(4.2 * len(found), 3.6), dpi=120, squeeze=False)
    lines = [f"| case | parameter | peak (kN) | peak of {FILTER_S:g} s mean (kN) | mean (kN) | events > 1e5 N, every step | "
             f"events > 1e5 N, {FILTER_S:g} s mean | mean awake | wall (s) |", "|---|---|---|---|---|---|---|---|---|"]
    for ax, (key, rows) in zip(axes[0], found.items()):
        what, label, _ = SECTIONS[key]
        x = [r[0] for r in rows]
        ax.plot(x, [r[1] / 1e3 for r in rows], "o-", label="periship peak")
        ax.plot(x, [r[7] / 1e3 for r in rows], "d-", label=f"periship peak of {FILTER_S:g} s mean")
        ax.plot(x, [r[2] / 1e3 for r in rows], "s--", label="periship mean")
        if key == "5_3":
            px = sorted(PAPER_5_3_PEAK_N)
            ax.plot(px, [PAPER_5_3_PEAK_N[c] / 1e3 for c in px], "k^:", label="paper peak (5.3)")
        if key == "5_4":
            ax.axhspan(PAPER_5_4_RANGE_N[0] / 1e3, PAPER_5_4_RANGE_N[1] / 1e3, color="0.85", label="paper's peaks, range (5.4)")
            ax.axhline(PAPER_5_4_MEAN_N / 1e3, color="k", ls=":", label="paper's peaks, mean (5.4)")
        ax.set_xlabel(label)
        ax.set_ylabel("ice load (kN)")
        ax.set_title(f"section {key.replace('_', '.')}: against {what}", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        for r in rows:
            lines.append(f"| {r[6]} | {r[0]:g} | {r[1] / 1e3:.0f} | {r[7] / 1e3:.0f} | {r[2] / 1e3:.1f} | {r[3]} | {r[8]} | "
                         f"{r[4]:.2f} | {r[5]:.0f} |")
    fig.tight_layout()
    fig.savefig(out / "paper_cases.png")
    (out / "paper_cases.md").write_text("\n".join(lines) + "\n")
    print(out / "paper_cases.png")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
