"""The waterline of a case's hull, seen from above, in the hull frame (x towards the bow, y to
port, origin midship on the keel): closed polygons (n x 2, m) at the design waterline, the
height `draft` above the keel, where a level ship floats.

results.h5 holds no hull, so the outline comes from the case's `ship` section
(case.resolved.yaml): the built-in hulls by their formulas, as src/ship builds their meshes,
and a hull file by cutting its triangles at the waterline.
"""
import math
import struct
from pathlib import Path

import numpy as np

STATIONS = 201  # points along each side of a formula hull


def waterline(ship):
    """Closed waterline polygons of the hull of a resolved case's `ship` section."""
    hull, draft = ship["hull"], float(ship["draft"])
    kind = hull["kind"]
    if kind == "wigley":
        return [wigley(float(hull["length"]), float(hull["breadth"]))]
    if kind in ("container", "container_bow"):
        bow = float(hull.get("bow_length", 0.0)) if kind == "container_bow" else 0.0
        return [container(float(hull["length"]), float(hull["breadth"]), draft, bow)]
    if kind == "file":
        vertices, triangles = read_mesh(Path(hull["path"]))
        vertices = vertices * float(hull.get("scale", 1.0))
        vertices[:, 2] -= vertices[:, 2].min()  # keel at z = 0, as periship puts it
        return cut(vertices, triangles, draft)
    raise ValueError(f"hull kind '{kind}': no waterline known")


def _closed(x, half_breadth):
    """The polygon of a hull symmetric about y = 0: starboard (y < 0) aft to fore, port back."""
    side = np.column_stack((x, -half_breadth))
    port = np.column_stack((x[::-1], half_breadth[::-1]))
    return np.vstack((side, port))


def wigley(length, breadth):
    """The Wigley hull's waterline, y = ±(B/2)(1 - (2x/L)^2) (src/ship/wigley_hull.hpp; its
    T is the draft, so the waterline is the widest section)."""
    x = 0.5 * length * -np.cos(np.linspace(0.0, math.pi, STATIONS))  # denser at the ends
    return _closed(x, 0.5 * breadth * (1.0 - (2.0 * x / length) ** 2))


# The container hull's lines (src/ship/parametric_hull.hpp, ContainerHullParams), scaled with
# the length as ContainerHullParams::table1 scales them: these shape parameters are fixed.
CONTAINER_DRAFT_PER_LENGTH = 10.8 / 230.0
CONTAINER_STEM_RAKE_DEG = 30.0
CONTAINER_ENTRANCE_FRACTION = 0.40
CONTAINER_RUN_FRACTION = 0.44
CONTAINER_ENTRANCE_EXPONENT = 1.8
CONTAINER_RUN_EXPONENT = 1.7
CONTAINER_TRANSOM_FRACTION = 0.25
CONTAINER_SECTION_EXPONENT = 10.0


def container(length, breadth, height, bow_length=0.0):
    """The container hull's waterline at `height` above the keel: the run, the parallel body
    and the entrance stretched to the raked stem at that height; the section factor
    1 - (1 - z/T)^q below the lines' own draft T = L x 10.8/230. With bow_length, only the
    hull forward of x = L/2 - bow_length, closed by the flat cut."""
    L, T = length, CONTAINER_DRAFT_PER_LENGTH * length
    x_aft = -0.5 * L
    x_f = 0.5 * L - CONTAINER_ENTRANCE_FRACTION * L
    x_m = x_aft + CONTAINER_RUN_FRACTION * L
    x_start = 0.5 * L - bow_length if bow_length > 0 else x_aft
    x_stem = 0.5 * L + (height - T) * math.tan(math.radians(CONTAINER_STEM_RAKE_DEG))
    section = 1.0 if height >= T else 1.0 - (1.0 - height / T) ** CONTAINER_SECTION_EXPONENT
    xb = np.linspace(x_start, x_f, STATIONS // 2, endpoint=False) if x_f > x_start else np.empty(0)
    r = np.where(xb < x_m, (x_m - xb) / (x_m - x_aft), 0.0)
    body = 1.0 - (1.0 - CONTAINER_TRANSOM_FRACTION) * r ** CONTAINER_RUN_EXPONENT
    s = np.linspace(0.0, 1.0, STATIONS // 2 + 1)
    xe = x_f + s * (x_stem - x_f)
    entrance = 1.0 - s ** CONTAINER_ENTRANCE_EXPONENT
    x = np.concatenate((xb, xe))
    return _closed(x, 0.5 * breadth * section * np.concatenate((body, entrance)))


def read_mesh(path):
    """Vertices (n x 3) and triangles (m x 3 indices) of an OBJ or STL (ASCII or binary) file,
    polygons split into fans; vertices at the same coordinates merged into one."""
    data = path.read_bytes()
    if path.suffix.lower() == ".obj":
        vertices, faces = [], []
        for line in data.decode().splitlines():
            words = line.split()
            if words and words[0] == "v":
                vertices.append([float(w) for w in words[1:4]])
            elif words and words[0] == "f":
                idx = [int(w.split("/")[0]) for w in words[1:]]
                idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
                faces += [[idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1)]
        corners = np.asarray(vertices, dtype=float)[np.asarray(faces)].reshape(-1, 3)
    elif len(data) >= 84 and len(data) == 84 + 50 * struct.unpack_from("<I", data, 80)[0]:
        n = struct.unpack_from("<I", data, 80)[0]
        records = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=n, offset=84)
        corners = records["v"].reshape(-1, 3).astype(float)
    else:
        corners = np.array([[float(w) for w in line.split()[1:4]] for line in data.decode().splitlines()
                            if line.split()[:1] == ["vertex"]])
    vertices, index = np.unique(corners, axis=0, return_inverse=True)
    return vertices, index.reshape(-1, 3)


def cut(vertices, triangles, height):
    """The closed loops where the plane z = height cuts a closed triangle mesh. A vertex
    counts as above the plane when z >= height, so every cut triangle has exactly two cut
    edges, and the loops follow the edges the triangles share."""
    above = vertices[:, 2] >= height
    point_of = {}  # edge (i, j), i < j -> its crossing point
    links = {}     # edge -> the edges it shares a cut triangle with
    for tri in triangles:
        cut_edges = []
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            if above[a] != above[b]:
                e = (min(a, b), max(a, b))
                if e not in point_of:
                    p, q = vertices[e[0]], vertices[e[1]]
                    w = (height - p[2]) / (q[2] - p[2])
                    point_of[e] = p[:2] + w * (q[:2] - p[:2])
                cut_edges.append(e)
        if len(cut_edges) == 2:
            links.setdefault(cut_edges[0], []).append(cut_edges[1])
            links.setdefault(cut_edges[1], []).append(cut_edges[0])
    loops, seen = [], set()
    for start in links:
        if start in seen:
            continue
        loop, previous, edge = [], None, start
        while edge not in seen:
            seen.add(edge)
            loop.append(point_of[edge])
            nxt = [e for e in links[edge] if e != previous and e not in seen]
            if not nxt:
                break
            previous, edge = edge, nxt[0]
        if len(loop) >= 3:
            loops.append(np.asarray(loop))
    if not loops:
        raise ValueError(f"the hull does not cross its waterline at {height} m above the keel")
    return loops
