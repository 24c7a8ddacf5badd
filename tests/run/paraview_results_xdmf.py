"""Opens a coupled run's results.xdmf with ParaView's Xdmf3 readers and checks it against
results.h5 (read with h5py): one time step per snapshot at the snapshot's time; at every step
the hull block has the mesh's triangles (/hull/triangles) and its points are the mesh's
vertices at the snapshot's pose, R v + t (within 1e-9 m relative); the ice block has the
snapshot's points and the arrays damage, velocity, displacement and hull_contact_force as
results.h5 holds them. Run by tests/run/test_paraview.cpp:

    /usr/bin/python3 tests/run/paraview_results_xdmf.py RUN_DIR [RUN_DIR ...]

Exit 0 when every check passes, 1 with a list of failures otherwise.
"""
import sys
from pathlib import Path

import h5py
import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

VTK_POLY_VERTEX, VTK_TRIANGLE = 2, 5
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
    return ok


def leaves(data, name=""):
    """The datasets of a composite output, with the block names on the way to them."""
    if data.IsA("vtkMultiBlockDataSet"):
        for k in range(data.GetNumberOfBlocks()):
            meta = data.GetMetaData(k) if data.HasMetaData(k) else None
            label = meta.Get(data.NAME()) if meta is not None and meta.Has(data.NAME()) else ""
            yield from leaves(data.GetBlock(k), label or name)
    elif data.IsA("vtkMultiPieceDataSet"):
        for k in range(data.GetNumberOfPieces()):
            yield from leaves(data.GetPiece(k), name)
    elif data is not None:
        yield name, data


def cell_types(grid):
    return set(vtk_to_numpy(grid.GetCellTypesArray()).tolist()) if grid.GetNumberOfCells() else set()


def check_step(where, blocks, h5, group):
    ice = [g for _, g in blocks if cell_types(g) == {VTK_POLY_VERTEX}]
    hull = [g for _, g in blocks if cell_types(g) == {VTK_TRIANGLE}]
    if not check(len(ice) == 1 and len(hull) == 1,
                 f"{where}: {len(ice)} point and {len(hull)} triangle blocks, not one each"):
        return
    ice, hull = ice[0], hull[0]
    g = h5[group]

    # The hull: the mesh's triangles, and its vertices at the snapshot's pose.
    triangles = h5["hull/triangles"][:]
    check(hull.GetNumberOfCells() == len(triangles),
          f"{where}: hull has {hull.GetNumberOfCells()} cells, the mesh {len(triangles)} triangles")
    cells = vtk_to_numpy(hull.GetCells().GetConnectivityArray()).reshape(-1, 3)
    check(np.array_equal(cells, triangles), f"{where}: hull cells are not /hull/triangles")
    rotation, translation = g["hull_rotation"][:], g["hull_translation"][:]
    expected = h5["hull/vertices"][:] @ rotation.T + translation
    points = vtk_to_numpy(hull.GetPoints().GetData())
    if check(points.shape == expected.shape, f"{where}: hull has {points.shape} points, the mesh {expected.shape}"):
        error = np.abs(points - expected).max()
        scale = max(1.0, np.abs(expected).max())
        check(error <= 1e-9 * scale, f"{where}: hull vertices {error:.3g} m from R v + t (scale {scale:.3g} m)")

    # The ice: its points and fields as results.h5 holds them.
    position = g["position"][:]
    check(ice.GetNumberOfPoints() == len(position),
          f"{where}: ice has {ice.GetNumberOfPoints()} points, the snapshot {len(position)}")
    check(np.array_equal(vtk_to_numpy(ice.GetPoints().GetData()), position), f"{where}: ice positions differ")
    for name, components in (("damage", 1), ("velocity", 3), ("displacement", 3), ("hull_contact_force", 3)):
        array = ice.GetPointData().GetArray(name)
        if not check(array is not None, f"{where}: ice has no point array {name}"):
            continue
        check(array.GetNumberOfComponents() == components,
              f"{where}: {name} has {array.GetNumberOfComponents()} components, not {components}")
        check(np.array_equal(vtk_to_numpy(array), g[name][:]), f"{where}: {name} differs from {group}/{name}")


def check_run(run):
    xdmf = str(run / "results.xdmf")
    with h5py.File(run / "results.h5", "r") as h5:
        groups = [f"snapshots/{k}" for k in sorted(h5["snapshots"])]
        times = [float(h5[g].attrs["time"]) for g in groups]
        # Xdmf3ReaderS: the reader ParaView offers first; the two grids come as pieces.
        reader = simple.Xdmf3ReaderS(FileName=[xdmf])
        reader.UpdatePipelineInformation()
        steps = list(reader.TimestepValues)
        check(len(steps) == len(groups), f"{run}: {len(steps)} time steps, {len(groups)} snapshots")
        check(steps == times, f"{run}: time steps {steps} are not the snapshots' times {times}")
        for t, group in zip(steps, groups):
            reader.UpdatePipeline(t)
            output = reader.GetClientSideObject().GetOutputDataObject(0)
            check_step(f"{run.name} t={t} (S)", list(leaves(output)), h5, group)
        simple.Delete(reader)
        # Xdmf3ReaderT keeps the spatial collection as the named blocks "ice" and "hull".
        reader = simple.Xdmf3ReaderT(FileName=[xdmf])
        reader.UpdatePipelineInformation()
        reader.UpdatePipeline(times[-1])
        blocks = list(leaves(reader.GetClientSideObject().GetOutputDataObject(0)))
        names = sorted(name.split("[")[0] for name, _ in blocks)
        check(names == ["hull", "ice"], f"{run}: the T reader's blocks are {names}, not hull and ice")
        check_step(f"{run.name} t={times[-1]} (T)", blocks, h5, groups[-1])
        simple.Delete(reader)
    print(f"{run}: {len(groups)} time steps checked")


def main(runs):
    for run in runs:
        check_run(Path(run))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
