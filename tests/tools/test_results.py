#!/usr/bin/python3
"""tools/periship_results.py and tools/hull_waterline.py against what the built periship
writes, read directly (json, yaml, h5py), and against closed forms.

usage: /usr/bin/python3 tests/tools/test_results.py PERISHIP_BINARY   (ctest: python.results)
"""
import json
import math
import struct
import unittest

import tool_test

BINARY = tool_test.start()

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

import hull_waterline  # noqa: E402
from periship_results import Run, RunError, h5_datasets  # noqa: E402

SNAPSHOTS = 4
SPEED, RAMP = 1.5, 0.3  # cases/coupling/rubble_transit.yaml's prescribed speed and ramp


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def setUpModule():
    global COUPLED, SHIP
    COUPLED = tool_test.run_case(BINARY, "coupling/rubble_transit.yaml", "coupled", "solver.end_time=1 s",
                                 f"output.snapshots={SNAPSHOTS}")
    SHIP = tool_test.run_case(BINARY, "ship/open_water.yaml", "ship", "solver.end_time=100 s")


class CoupledRun(unittest.TestCase):
    def setUp(self):
        self.run = Run(COUPLED)
        self.h5 = h5py.File(COUPLED / "results.h5", "r")
        self.summary = json.loads((COUPLED / "summary.json").read_text())

    def tearDown(self):
        self.h5.close()

    def test_summary_and_case_are_the_files(self):
        self.assertTrue(self.run.finished)
        self.assertEqual(self.run.summary, self.summary)
        self.assertEqual(self.run.case, yaml.safe_load((COUPLED / "case.resolved.yaml").read_text()))
        self.assertEqual(self.run.case["name"], self.summary["case"])

    def test_history_columns_are_the_datasets_in_order(self):
        self.assertEqual(self.run.history_names(), sorted(self.h5["history"].keys()))
        for name in self.run.history_names():
            table = self.run.history(name)
            g = self.h5["history"][name]
            self.assertEqual(list(table), [c.decode() for c in g.attrs["columns"]])
            for column, values in table.items():
                self.assertTrue(np.array_equal(values, g[column][()]), f"{name}/{column}")
            self.assertEqual(table.rows, len(g["time_s"]))

    def test_history_ends_at_the_summary_end(self):
        load, coupled = self.run.history("ice_load"), self.run.history("coupled")
        self.assertEqual(load["time_s"][-1], self.summary["sim_time_s"])
        self.assertEqual(coupled["time_s"][-1], self.summary["sim_time_s"])
        self.assertEqual(load.rows, self.summary["steps"] + 1)  # every step and step 0
        self.assertEqual(coupled["ship_x_m"][-1], self.summary["ship"]["final_x_m"])
        self.assertEqual(np.abs(load["force_N"]).max(), self.summary["ice_force_peak_N"]["total"])

    def test_snapshots(self):
        self.assertEqual(self.run.snapshot_count, SNAPSHOTS)
        times = self.run.snapshot_times()
        self.assertEqual(times[0], 0.0)
        self.assertEqual(times[-1], self.summary["sim_time_s"])
        self.assertTrue(np.all(np.diff(times) > 0))
        last = self.run.snapshot(-1)
        self.assertEqual(last.index, SNAPSHOTS - 1)
        self.assertEqual(last.step, self.summary["steps"])
        g = self.h5["snapshots"][last.name]
        for field in ("position", "displacement", "damage"):
            self.assertTrue(np.array_equal(getattr(last, field), g[field][()]), field)
        self.assertEqual(last.position.shape, (self.summary["points"], 3))
        # position - displacement is the start: the first snapshot's position, to round-off.
        first = self.run.snapshot(0)
        np.testing.assert_allclose(last.position - last.displacement, first.position, rtol=0, atol=1e-12)
        self.assertEqual(self.run.snapshot_at(times[1] + 1e-6).index, 1)
        self.assertEqual([s.index for s in self.run.snapshots()], list(range(SNAPSHOTS)))

    def test_points(self):
        self.assertTrue(np.array_equal(self.run.body, self.h5["points/body"][()]))
        # One rubble body of dx 0.25 m: every point has that spacing.
        self.assertTrue(np.all(self.run.point_spacing() == 0.25))

    def test_ship_pose_follows_the_ramped_speed(self):
        # A prescribed speed V with a half-cosine ramp of T: x = V (t - T/2) once t >= T
        # (numerics/ramp.hpp); linear, so the interpolation between history rows is exact.
        for t in self.run.snapshot_times()[1:]:
            pose = self.run.ship_pose(t)
            self.assertAlmostEqual(pose.x, SPEED * (t - 0.5 * RAMP), delta=1e-9)
            self.assertEqual((pose.y, pose.yaw), (0.0, 0.0))
        self.assertEqual(self.run.ship_pose(self.summary["sim_time_s"]).x, self.summary["ship"]["final_x_m"])

    def test_hull_outline_is_the_waterline_moved_to_the_pose(self):
        t = self.run.snapshot_times()[-1]
        (local,), (world,) = self.run.hull_waterline(), self.run.hull_outline(t)
        np.testing.assert_allclose(world, local + [self.run.ship_pose(t).x, 0.0], rtol=0, atol=1e-12)

    def test_h5_datasets_is_every_dataset(self):
        found = {}
        self.h5.visititems(lambda n, o: found.update({f"/{n}": o[()]}) if isinstance(o, h5py.Dataset) else None)
        got = h5_datasets(COUPLED / "results.h5")
        self.assertEqual(set(got), set(found))
        for name, value in found.items():
            self.assertTrue(np.array_equal(got[name], value), name)


class ShipAloneRun(unittest.TestCase):
    def test_pose_from_the_ship_history(self):
        run = Run(SHIP)
        h = run.history("ship")
        end = run.summary["sim_time_s"]
        self.assertEqual(h["time_s"][-1], end)
        pose = run.ship_pose(end)
        self.assertEqual((pose.x, pose.y, pose.yaw), (h["x_m"][-1], h["y_m"][-1], h["yaw_rad"][-1]))
        self.assertAlmostEqual(pose.x - h["x_m"][0], run.summary["distance_m"], delta=1e-9 * run.summary["distance_m"])
        self.assertEqual(run.snapshot_count, 0)
        with self.assertRaisesRegex(RunError, "no snapshot"):
            run.snapshot(0)


class Errors(unittest.TestCase):
    def test_missing_things_are_named(self):
        with self.assertRaisesRegex(RunError, "no such run folder"):
            Run(tool_test.temp_dir() / "absent")
        run = Run(COUPLED)
        with self.assertRaisesRegex(RunError, r"no history table 'ship' \(tables: coupled, ice_load\)"):
            run.history("ship")
        with self.assertRaisesRegex(RunError, f"no snapshot {SNAPSHOTS} \\(it holds {SNAPSHOTS}\\)"):
            run.snapshot(SNAPSHOTS)
        empty = tool_test.temp_dir() / "empty"
        empty.mkdir()
        self.assertFalse(Run(empty).finished)
        with self.assertRaisesRegex(RunError, "summary.json: no such file .the run is unfinished"):
            Run(empty).summary


class Waterlines(unittest.TestCase):
    """Each hull's waterline polygon against periship's own waterplane area and waterline
    length of the hull's mesh (ship.derived of the resolved case, `periship check`)."""

    def resolved_ship(self, case, *sets):
        options = [a for s in sets for a in ("--set", s)]
        return yaml.safe_load(tool_test.periship(BINARY, "check", tool_test.CASES / case, *options))["ship"]

    def check(self, ship, area_tolerance):
        loops = hull_waterline.waterline(ship)
        self.assertEqual(len(loops), 1)
        area = polygon_area(loops[0])
        self.assertLess(abs(area / ship["derived"]["waterplane_area"] - 1.0), area_tolerance)
        x = loops[0][:, 0]
        self.assertAlmostEqual(x.max() - x.min(), ship["derived"]["waterline_length"], delta=1e-9 * x.max())
        self.assertLess(abs(loops[0][:, 1].sum()), 1e-9 * area)  # symmetric about y = 0
        return area

    def test_wigley_is_two_thirds_of_l_b(self):
        ship = self.resolved_ship("coupling/rubble_transit.yaml")
        area = self.check(ship, 2e-4)  # the mesh's 100 stations and the polygon's 201 points
        length, breadth = ship["hull"]["length"], ship["hull"]["breadth"]
        self.assertLess(abs(area / (2.0 / 3.0 * length * breadth) - 1.0), 2e-4)

    def test_container(self):
        self.check(self.resolved_ship("ship/open_water.yaml"), 1e-4)

    def test_container_bow(self):
        self.check(self.resolved_ship("paper/5_1_concentration80_30m2_7kn.yaml"), 1e-4)

    def test_container_at_other_drafts(self):
        # Below the lines' own draft (0.2051 m here) the sections narrow; above it the raked
        # stem reaches forward: the waterline is periship's at that draft either way. The
        # mesh is linear between its layers, so the fine one (0.1 m: 1e-3 off at 30 mm, 1e-5
        # at 5 mm).
        for draft in ("0.1 m", "0.25 m"):
            self.check(self.resolved_ship("ship/open_water.yaml", f"ship.draft={draft}", "ship.hull.triangle_size=5 mm"), 1e-4)

    def test_hull_files_obj_and_stl(self):
        ship = self.resolved_ship("coupling/floe_impact.yaml")
        self.assertEqual(self.check(ship, 1e-12), 8.0)  # the 2 m x 4 m box of flat_bow.obj
        # The same mesh written as binary and as ASCII STL, read by periship and by the tool.
        vertices, triangles = hull_waterline.read_mesh(tool_test.CASES / "coupling/flat_bow.obj")
        binary = tool_test.temp_dir() / "flat_bow.stl"
        with binary.open("wb") as f:
            f.write(b"\0" * 80 + struct.pack("<I", len(triangles)))
            for t in triangles:
                f.write(struct.pack("<12fH", 0, 0, 0, *vertices[t].ravel(), 0))
        ascii_stl = tool_test.temp_dir() / "flat_bow_ascii.stl"
        facets = "".join("facet normal 0 0 0\n outer loop\n" + "".join(f"  vertex {p[0]} {p[1]} {p[2]}\n" for p in vertices[t])
                         + " endloop\nendfacet\n" for t in triangles)
        ascii_stl.write_text(f"solid box\n{facets}endsolid box\n")
        for path in (binary, ascii_stl):
            stl_ship = self.resolved_ship("coupling/floe_impact.yaml", f"ship.hull.path={path}")
            self.check(stl_ship, 1e-12)

    def test_mesh_cut_of_a_tilted_square(self):
        # An octahedron with vertices at ±a on each axis: the cut at height z is the square
        # |x| + |y| = a - |z|, of area 2 (a - |z|)^2.
        a, z = 1.0, 0.25
        v = np.array([[a, 0, 0], [0, a, 0], [-a, 0, 0], [0, -a, 0], [0, 0, a], [0, 0, -a]], dtype=float)
        t = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 5], [2, 1, 5], [3, 2, 5], [0, 3, 5]])
        (loop,) = hull_waterline.cut(v, t, z)
        self.assertEqual(len(loop), 4)
        self.assertAlmostEqual(polygon_area(loop), 2 * (a - z) ** 2, delta=1e-14)
        self.assertTrue(np.allclose(np.abs(loop).sum(axis=1), a - z))

    def test_wigley_formula(self):
        (p,) = [hull_waterline.wigley(10.0, 1.0)]
        self.assertAlmostEqual(p[:, 1].max(), 0.5, delta=1e-12)  # the half-beam at midship
        inside = np.abs(p[:, 0]) < 5.0
        np.testing.assert_allclose(np.abs(p[inside, 1]), 0.5 * (1 - (p[inside, 0] / 5.0) ** 2), rtol=0, atol=1e-15)
        self.assertTrue(math.isclose(p[:, 0].min(), -5.0) and math.isclose(p[:, 0].max(), 5.0))


if __name__ == "__main__":
    tool_test.main()
