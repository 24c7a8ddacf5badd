#!/usr/bin/python3
"""Draws a sweep's figures against its first varied key (paper Figs 20, 23, 26): peak and mean
ice load, one line per value of the second varied key if there is one.

usage: /usr/bin/python3 tools/plot_sweep.py SWEEP_DIR   -> SWEEP_DIR/sweep.png
"""
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from periship_results import sweep_rows  # noqa: E402


def number(text: str) -> float:
    m = re.match(r"\s*([-+0-9.eE]+)", text)
    return float(m.group(1)) if m else float("nan")


def main(sweep: Path) -> None:
    rows = sweep_rows(sweep)
    keys = [k for k in rows[0].keys() if k not in ("variant", "exit_code")][: list(rows[0].keys()).index("exit_code") - 1]
    first = keys[0]
    groups = {}
    for r in rows:
        if r["exit_code"] != "0":
            continue
        groups.setdefault(r[keys[1]] if len(keys) > 1 else "", []).append(r)
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for label, rs in groups.items():
        rs.sort(key=lambda r: number(r[first]))
        x = [number(r[first]) for r in rs]
        ax.plot(x, [float(r["ice_force_peak_N"]) / 1e3 for r in rs], "o-", label=f"peak {label}".strip())
        ax.plot(x, [float(r["ice_force_mean_N"]) / 1e3 for r in rs], "s--", label=f"mean {label}".strip())
    ax.set_xlabel(first)
    ax.set_ylabel("ice load (kN)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = sweep / "sweep.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
