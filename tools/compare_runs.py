#!/usr/bin/python3
"""Compares two runs to the bit: every dataset of results.h5, and summary.json without what
depends on the clocks, the thread count and the machine (wall and CPU times, rates, profile,
memory). Exit 0 when they are identical, 1 otherwise, listing what differs.

usage: /usr/bin/python3 tools/compare_runs.py RUN_A RUN_B     (two output folders of periship run)
"""
import sys
from pathlib import Path

import numpy as np

from periship_results import Run, h5_datasets

# summary.json keys that depend on the clocks, the threads or the machine, not on the arithmetic.
CLOCK_KEYS = ("wall", "time_s", "cpu", "per_second", "profile", "threads", "memory", "commit", "build",
              "updates_per", "steps_per_s")


def flat(value, prefix=""):
    if not isinstance(value, dict):
        return {prefix: value}
    out = {}
    for k, v in value.items():
        out.update(flat(v, f"{prefix}.{k}"))
    return out


def main(a: Path, b: Path) -> int:
    da, db = h5_datasets(a / "results.h5"), h5_datasets(b / "results.h5")
    bad = 0
    for name in sorted(set(da) | set(db)):
        if name not in da or name not in db:
            print(f"only in one run: {name}")
            bad += 1
        elif np.asarray(da[name]).tobytes() != np.asarray(db[name]).tobytes() or np.shape(da[name]) != np.shape(db[name]):
            print(f"differs: {name}")
            bad += 1
    print(f"results.h5: {len(da)} datasets, {bad} differ")
    sa, sb = (flat(Run(d).summary) for d in (a, b))
    keys = [k for k in sorted(set(sa) | set(sb)) if not any(c in k for c in CLOCK_KEYS)]
    differ = [k for k in keys if sa.get(k) != sb.get(k)]
    for k in differ:
        print(f"summary differs: {k}: {sa.get(k)} / {sb.get(k)}")
    print(f"summary.json: {len(keys)} keys compared, {len(differ)} differ")
    return 1 if bad or differ else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(Path(sys.argv[1]), Path(sys.argv[2])))
