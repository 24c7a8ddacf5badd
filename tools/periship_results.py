"""Reads a periship run folder from Python: summary.json, the history tables and snapshots of
results.h5, the case as run (case.resolved.yaml) and the ship's pose and waterline.

The scripts in tools/ import it from beside them. From elsewhere, put tools/ on the path:
`PYTHONPATH=/path/to/periship/tools /usr/bin/python3 my_script.py`, or in the script
`sys.path.insert(0, "/path/to/periship/tools")` before the import.

    from periship_results import Run
    run = Run("out/rubble_transit")
    run.summary["ice_force_peak_N"]["total"]       # summary.json as a dict
    load = run.history("ice_load")                 # a Table: column name -> numpy array
    t, fx = load["time_s"], load["force_x_N"]
    snap = run.snapshot(-1)                        # the last snapshot
    snap.time, snap.position[:, 0], snap.damage    # points x 3 and per-point arrays
    run.case["ship"]["hull"]["kind"]               # case.resolved.yaml as a dict
    run.ship_pose(snap.time).x                     # the hull frame's origin at that time
    run.hull_outline(snap.time)                    # the waterline polygons, world x-y

Each call reads the file again (nothing is held open), except `summary`, `case`, the
snapshot index, the ship's pose history and the hull's waterline, which are read once. A missing file or table raises RunError naming it.
"""
import csv
import json
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import h5py
import numpy as np
import yaml

import hull_waterline


class RunError(Exception):
    """A run folder lacks the file, table or snapshot asked for."""


class Table(dict):
    """One history table of results.h5: column name -> 1-D numpy array, in the file's order
    (the group's `columns` attribute). `name` is the table's name, `rows` its length."""

    def __init__(self, name, columns):
        super().__init__(columns)
        self.name = name

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0


@dataclass(frozen=True)
class Snapshot:
    """One /snapshots/NNNNNN group: `index` in the run's order, its `step` and `time` (s),
    `position` and `displacement` (points x 3, m) and `damage` (φ per point, eq 9)."""
    index: int
    name: str
    step: int
    time: float
    position: np.ndarray
    displacement: np.ndarray
    damage: np.ndarray


@dataclass(frozen=True)
class ShipPose:
    """The hull frame's origin (midship on the keel) in world x, y (m) and its yaw (rad)."""
    x: float
    y: float
    yaw: float

    def to_world(self, xy):
        """Hull-frame x-y points (n x 2) to world x-y."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        xy = np.asarray(xy, dtype=float)
        return np.column_stack((self.x + c * xy[:, 0] - s * xy[:, 1], self.y + s * xy[:, 0] + c * xy[:, 1]))


class Run:
    """A run's output folder (`periship run --out FOLDER`)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise RunError(f"{self.folder}: no such run folder")

    def _file(self, name):
        path = self.folder / name
        if not path.is_file():
            why = " (the run is unfinished or failed: summary.json is written at its end)" if name == "summary.json" else ""
            raise RunError(f"{path}: no such file{why}")
        return path

    @property
    def finished(self):
        """Whether the run completed (summary.json is written last, atomically)."""
        return (self.folder / "summary.json").is_file()

    @cached_property
    def summary(self):
        """summary.json as a dict."""
        return json.loads(self._file("summary.json").read_text())

    @cached_property
    def case(self):
        """case.resolved.yaml as a dict: the case as run, SI numbers, defaults filled in."""
        return yaml.safe_load(self._file("case.resolved.yaml").read_text())

    def _h5(self):
        return h5py.File(self._file("results.h5"), "r")

    # History tables ------------------------------------------------------------------------

    def history_names(self):
        """The tables under /history (e.g. ['coupled', 'ice_load'])."""
        with self._h5() as f:
            return sorted(f["history"].keys()) if "history" in f else []

    def history(self, name):
        """The table /history/NAME as a Table of numpy arrays."""
        with self._h5() as f:
            if f"history/{name}" not in f:
                have = ", ".join(sorted(f["history"].keys())) if "history" in f else "none"
                raise RunError(f"{self.folder / 'results.h5'}: no history table '{name}' (tables: {have})")
            g = f[f"history/{name}"]
            order = [c.decode() if isinstance(c, bytes) else str(c) for c in g.attrs.get("columns", [])]
            order += sorted(set(g.keys()) - set(order))
            return Table(name, {c: g[c][()] for c in order})

    # Snapshots and points ------------------------------------------------------------------

    @cached_property
    def _snapshot_index(self):
        with self._h5() as f:
            if "snapshots" not in f:
                return []
            g = f["snapshots"]
            return [(n, int(g[n].attrs["step"]), float(g[n].attrs["time"])) for n in sorted(g.keys())]

    @property
    def snapshot_count(self):
        return len(self._snapshot_index)

    def snapshot_times(self):
        """The snapshots' times (s), in order."""
        return np.array([t for _, _, t in self._snapshot_index])

    def snapshot(self, index):
        """Snapshot number `index` (negative counts from the end)."""
        count = self.snapshot_count
        if count == 0:
            raise RunError(f"{self.folder / 'results.h5'}: no snapshot (set output.snapshots >= 1)")
        if not -count <= index < count:
            raise RunError(f"{self.folder / 'results.h5'}: no snapshot {index} (it holds {count})")
        index %= count
        name, step, time = self._snapshot_index[index]
        with self._h5() as f:
            g = f["snapshots"][name]
            return Snapshot(index, name, step, time, g["position"][()], g["displacement"][()], g["damage"][()])

    def snapshot_at(self, time):
        """The snapshot nearest to `time` (s)."""
        return self.snapshot(int(np.argmin(np.abs(self.snapshot_times() - time))))

    def snapshots(self):
        """Every snapshot in order, each read when the loop reaches it."""
        for i in range(self.snapshot_count):
            yield self.snapshot(i)

    @cached_property
    def body(self):
        """Each point's body id (/points/body): one id per plain body, one per floe of a rubble body."""
        with self._h5() as f:
            if "points/body" not in f:
                raise RunError(f"{self.folder / 'results.h5'}: no /points/body (a ship alone has no points)")
            return f["points/body"][()]

    def point_spacing(self):
        """Each point's lattice spacing Δx (m), from its body in the case: the ids run over the
        case's bodies in order, one per plain body and `derived.floes` per rubble body."""
        spacing = []
        for b in self.case.get("bodies") or []:
            n = b.get("derived", {}).get("floes", 1) if b["shape"] == "rubble" else 1
            spacing += [float(b["spacing"])] * int(n)
        body = self.body
        if not spacing or body.max() >= len(spacing):
            raise RunError(f"{self.folder}: body ids up to {body.max()} but the case's bodies give {len(spacing)}")
        return np.asarray(spacing)[body]

    # The ship --------------------------------------------------------------------------------

    def ship_pose(self, time):
        """The hull frame's pose at `time` (s), or None without a ship. A ship alone stores
        x, y and yaw in /history/ship; a coupled run stores only x (/history/coupled ship_x_m),
        so y and yaw are the case's start (exact for the surge-only motions, the default and
        the only one at prescribed speed). Between history rows, linear in time."""
        ship = self.case.get("ship")
        if not ship:
            return None
        t, x, y, yaw = self._pose_history
        return ShipPose(*(float(np.interp(time, t, v)) for v in (x, y, yaw)))

    @cached_property
    def _pose_history(self):
        """Time, x, y and yaw of the hull frame's origin, from the history (read once)."""
        ship, names = self.case["ship"], self.history_names()
        if "ship" in names:
            h = self.history("ship")
            return h["time_s"], h["x_m"], h["y_m"], h["yaw_rad"]
        if "coupled" in names:
            h = self.history("coupled")
            t = h["time_s"]
            return t, h["ship_x_m"], np.full_like(t, float(ship.get("start_y", 0.0))), np.zeros_like(t)
        return np.zeros(1), np.array([float(ship.get("start_x", 0.0))]), np.array([float(ship.get("start_y", 0.0))]), np.zeros(1)

    def hull_waterline(self):
        """The hull's waterline in the hull frame: a list of closed polygons (n x 2, x-y in m),
        computed from the case (hull_waterline.py), since results.h5 holds no hull."""
        return [p.copy() for p in self._waterline]

    @cached_property
    def _waterline(self):
        ship = self.case.get("ship")
        if not ship:
            raise RunError(f"{self.folder}: the case has no ship")
        return hull_waterline.waterline(ship)

    def hull_outline(self, time):
        """The waterline polygons in world x-y at the ship's pose at `time` (s)."""
        pose = self.ship_pose(time)
        return [pose.to_world(p) for p in self.hull_waterline()]


def h5_datasets(path):
    """Every dataset of an HDF5 file, by its full path ('/history/ice_load/time_s'), read whole."""
    def walk(group, prefix):
        out = {}
        for name, item in group.items():
            full = f"{prefix}/{name}"
            out.update({full: item[()]} if isinstance(item, h5py.Dataset) else walk(item, full))
        return out
    with h5py.File(path, "r") as f:
        return walk(f, "")


def sweep_rows(folder, finished_only=False):
    """The rows of FOLDER/sweep.csv (`periship sweep` or `study`) as dicts of strings; with
    finished_only, only the variants that exited 0."""
    path = Path(folder) / "sweep.csv"
    if not path.is_file():
        raise RunError(f"{path}: no such file (not a sweep or study folder?)")
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    return [r for r in rows if r["exit_code"] == "0"] if finished_only else rows
