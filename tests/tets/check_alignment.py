#!/usr/bin/python3
"""Is a tetrahedral mesh aligned to a case's surfaces? An independent check of issue 25's
definition, numpy only (and Gmsh's Python API to read MSH), against the exact surfaces of
examples/meshes/tet_cases.py rather than anything ralign computes.

    check_alignment.py --mesh aligned.vtu --case sphere [--h 0.1] [--level coarse]
    check_alignment.py --mesh aligned.msh --surfaces sphere_coarse.json
        [--tol T] [--boundary-tol T] [--min-quality Q] [--json [PATH]]

The mesh: .msh (MSH 4.1 or 2.2, tetrahedra of type 4), .vtu (ASCII) or legacy .vtk (ASCII,
cell type 10). The surfaces: a case by name (tet_cases.case(name, h)), or a surface document
made by make_tet_cases.py (its "analytic" entries, its h and level).

Which nodes are on a surface: the mesh's point field on_surface (or surface), the index of the
surface in the document's order (-1 on none), when the file has one; otherwise every node within
the tolerance of a surface (an MSH output carries no point data, nor does a Gmsh mesh).

Aligned, for every surface s (exit 0 when all hold, 1 when one fails, 2 on bad input):
  on_surface   every node on s lies on the exact surface within tol: the smooth surface ralign
               interpolates through the triangulation's vertices is not the exact one, so tol
               defaults by level to about 1.5 times the interpolant's largest distance measured
               for h = 0.05 to 0.2 (tests/tets/README.md): coarse 0.15 h, fine 0.02 h; --tol
               overrides; the largest distance is reported
  crossing     no tetrahedron has nodes strictly on both sides of s (nodes on s do not count;
               the side of the others is the sign of their exact signed distance)
  topology     the faces of s -- three nodes on s, the tetrahedra on its two sides (see
               chord_faces below) -- form a 2-manifold (every edge in two such
               faces, or in one on the border; every vertex one fan), in one piece, with s's
               Euler characteristic (2 a sphere, 0 a torus, 1 a disc); a closed s has no border,
               an open one has its whole border on the cube faces s meets
and for the mesh:
  inverted     every tetrahedron has a positive signed volume
  flat         none has a mean ratio below 1e-3 (a degenerate element)
  boundary     every node of a boundary face lies on a face of the unit cube within
               boundary-tol (default 1e-9 h), and no node lies outside the cube by more
  quality      (reported; checked only with --min-quality) the mean ratio
               q = 12 (3 |V|)^(2/3) / sum of the squared edge lengths, 1 for the regular
               tetrahedron, signed (negative when inverted): min and mean
Also reported: the covered area (the faces of s: their area over the exact area), tetrahedra
with all four nodes on s, chord_faces (faces with three nodes on s whose tetrahedra are on one
side: through a part thinner than the mesh, as in a body-fitted torus at h = r, or on a wall
along a border; the issue's words "the faces whose three nodes lie on a surface" would count
them, a body-fitted mesh has them), near but unmarked nodes.

--json prints the summary as JSON on stdout (or writes it to PATH) instead of text.
"""

import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples", "meshes"))
import tet_cases  # noqa: E402

DEFAULT_TOL = {"coarse": 0.15, "fine": 0.02}  # times h (measured: 0.098 h and 0.011 h)
BOUNDARY_TOL = 1e-9  # times h
SURFACE_FIELDS = ("on_surface", "surface")
EXAMPLES = 5  # crossing tetrahedra and bad edges listed a surface


class InputError(Exception):
    pass


# --- Reading meshes --------------------------------------------------------------------------

def read_msh(path):
    try:
        import gmsh
    except ImportError:
        raise InputError("reading .msh needs Gmsh's Python API (Debian: python3-gmsh)")
    gmsh.initialize(["check_alignment"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        try:
            gmsh.open(path)
        except Exception as e:
            raise InputError(f"{path}: Gmsh cannot read it: {e}")
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        types, _, nodes = gmsh.model.mesh.getElements(3)
        tets = [n for t, n in zip(types, nodes) if t == 4]
        if not tets:
            raise InputError(f"{path}: no tetrahedra (Gmsh type 4)")
        index = np.full(int(tags.max()) + 1, -1)
        index[tags.astype(int)] = np.arange(len(tags))
        fields = {}
        for view in gmsh.view.getTags():  # $NodeData sections, when a writer adds them
            name = gmsh.option.getString(f"View[{gmsh.view.getIndex(view)}].Name")
            kind, vtags, data, _, comps = gmsh.view.getModelData(view, 0)
            if kind == "NodeData" and comps == 1:
                values = np.full(len(tags), np.nan)
                values[index[np.asarray(vtags, dtype=int)]] = np.array(data).ravel()
                fields[name] = values
        return xyz.reshape(-1, 3), index[np.concatenate(tets).astype(int)].reshape(-1, 4), fields
    finally:
        gmsh.finalize()


def _vtu_array(element, path):
    if element.get("format", "ascii") != "ascii":
        raise InputError(f"{path}: DataArray {element.get('Name')} is not ASCII")
    return np.array((element.text or "").split(), dtype=float)


def read_vtu(path):
    try:
        piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    except ET.ParseError as e:
        raise InputError(f"{path}: not XML: {e}")
    if piece is None:
        raise InputError(f"{path}: no UnstructuredGrid Piece")
    points = _vtu_array(piece.find("Points/DataArray"), path).reshape(-1, 3)
    cells = {a.get("Name"): _vtu_array(a, path).astype(np.int64) for a in piece.find("Cells")}
    offsets, types = cells["offsets"], cells["types"]
    starts = np.concatenate([[0], offsets[:-1]])
    tet = types == 10
    tets = cells["connectivity"][starts[tet][:, None] + np.arange(4)[None, :]]
    fields = {}
    point_data = piece.find("PointData")
    for a in (point_data if point_data is not None else []):
        values = _vtu_array(a, path)
        if len(values) == len(points):
            fields[a.get("Name")] = values
    return points, tets, fields


def read_vtk(path):
    """Legacy ASCII VTK, UNSTRUCTURED_GRID (classic CELLS n size, or the 5.1 OFFSETS /
    CONNECTIVITY layout); POINT_DATA SCALARS and FIELD arrays of one component."""
    with open(path) as f:
        lines = f.read().split("\n")
    if len(lines) < 3 or "ASCII" not in lines[2].upper():
        raise InputError(f"{path}: not an ASCII legacy VTK file")
    tokens = " ".join(lines[3:]).split()
    pos, points, cells, types, fields, section_size = 0, None, None, None, {}, None

    def take(n, dtype=float):
        nonlocal pos
        out = np.array(tokens[pos:pos + n], dtype=dtype)
        pos += n
        return out

    while pos < len(tokens):
        word = tokens[pos].upper()
        pos += 1
        if word == "POINTS":
            n = int(tokens[pos])
            pos += 2
            points = take(3 * n).reshape(-1, 3)
        elif word == "CELLS":
            a, b = int(tokens[pos]), int(tokens[pos + 1])
            pos += 2
            if tokens[pos].upper() == "OFFSETS":  # 5.1: OFFSETS vtktypeint64 ... CONNECTIVITY ...
                pos += 2
                offsets = take(a, np.int64)
                pos += 2
                conn = take(b, np.int64)
                cells = [conn[offsets[i]:offsets[i + 1]] for i in range(a - 1)]
            else:
                flat, cells, k = take(b, np.int64), [], 0
                for _ in range(a):
                    cells.append(flat[k + 1:k + 1 + flat[k]])
                    k += 1 + flat[k]
        elif word == "CELL_TYPES":
            n = int(tokens[pos])
            pos += 1
            types = take(n, np.int64)
        elif word in ("POINT_DATA", "CELL_DATA"):
            section_size = (word, int(tokens[pos]))
            pos += 1
        elif word == "SCALARS":
            name, comps = tokens[pos], 1
            pos += 2
            if tokens[pos].isdigit():
                comps = int(tokens[pos])
                pos += 1
            if tokens[pos].upper() == "LOOKUP_TABLE":
                pos += 2
            values = take(section_size[1] * comps)
            if section_size[0] == "POINT_DATA" and comps == 1:
                fields[name] = values
        elif word == "FIELD":
            count = int(tokens[pos + 1])
            pos += 2
            for _ in range(count):
                name, comps, n = tokens[pos], int(tokens[pos + 1]), int(tokens[pos + 2])
                pos += 4
                values = take(comps * n)
                if section_size and section_size[0] == "POINT_DATA" and comps == 1:
                    fields[name] = values
    if points is None or cells is None or types is None:
        raise InputError(f"{path}: no POINTS, CELLS or CELL_TYPES")
    tets = np.array([c for c, t in zip(cells, types) if t == 10], dtype=np.int64).reshape(-1, 4)
    return points, tets, fields


def read_mesh(path):
    ext = os.path.splitext(path)[1].lower()
    readers = {".msh": read_msh, ".vtu": read_vtu, ".vtk": read_vtk}
    if ext not in readers:
        raise InputError(f"{path}: not a .msh, .vtu or .vtk file")
    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    nodes, tets, fields = readers[ext](path)
    if len(tets) == 0:
        raise InputError(f"{path}: no tetrahedra")
    if tets.min() < 0 or tets.max() >= len(nodes):
        raise InputError(f"{path}: a tetrahedron refers to a node that does not exist")
    return nodes, tets, fields


# --- Geometry of the mesh --------------------------------------------------------------------

def signed_volumes(nodes, tets):
    a, b, c, d = (nodes[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6


def mean_ratio(nodes, tets, volumes):
    """12 (3 |V|)^(2/3) / sum of squared edges, with the sign of V (1: regular)."""
    p = nodes[tets]
    squares = sum(np.sum((p[:, i] - p[:, j])**2, axis=1) for i, j in
                  ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)))
    return np.sign(volumes) * 12 * np.cbrt(3 * np.abs(volumes))**2 / squares


def tet_faces(tets):
    """Unique faces (#F by 3, sorted), how many tetrahedra share each (1 on the boundary) and
    the tetrahedra on either side (#F by 2, -1 for none)."""
    m = len(tets)
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                                    tets[:, [0, 1, 2]]]), axis=1)
    unique, inverse, count = np.unique(faces, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    owner = np.tile(np.arange(m), 4)
    order = np.argsort(inverse, kind="stable")
    first = np.searchsorted(inverse[order], np.arange(len(unique)))
    sides = np.full((len(unique), 2), -1)
    sides[:, 0] = owner[order[first]]
    two = count == 2
    sides[two, 1] = owner[order[first[two] + 1]]
    return unique, count, sides


def cube_face_distance(points):
    """(#p by 6): |x - 0|, |x - 1|, |y - 0|, ... for the planes (axis, value) of CUBE_FACES."""
    return np.abs(np.column_stack([points[:, a] - v for a, v in CUBE_FACES]))


CUBE_FACES = [(a, v) for a in range(3) for v in (0.0, 1.0)]


# --- The checks ------------------------------------------------------------------------------

def on_surface_marks(nodes, fields, surfaces, tol):
    """Per node the index of its surface (-1: none) and where that came from."""
    for name in SURFACE_FIELDS:
        if name in fields:
            marks = np.nan_to_num(fields[name], nan=-1).round().astype(int)
            if marks.max() >= len(surfaces):
                raise InputError(f"field {name} names surface {marks.max()}; there are {len(surfaces)}")
            return marks, f"field {name}"
    distance = np.column_stack([np.abs(s.signed_distance(nodes)) for s in surfaces])
    nearest = np.argmin(distance, axis=1)
    return np.where(distance[np.arange(len(nodes)), nearest] <= tol, nearest, -1), \
        f"distance <= {tol:.3g}"


def _components(count, pairs):
    parent = list(range(count))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in pairs:
        parent[find(a)] = find(b)
    return len({find(a) for a in range(count)})


def surface_topology(nodes, faces, surface, boundary_tol):
    """What the on-surface faces (#F by 3) form: manifold or not, border where, pieces, Euler
    characteristic; and whether that is the surface's."""
    out = {"faces": int(len(faces))}
    if len(faces) == 0:
        out.update(ok=False, problem="no face has its three nodes on the surface")
        return out
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, inverse, count = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    vertices = np.unique(faces)
    border = unique[count == 1]
    # Border edges must lie on one of the cube faces the surface meets.
    allowed = [CUBE_FACES.index(b) for b in surface.border]
    off_wall = []
    for a, b in border:
        d = cube_face_distance(nodes[[a, b]])
        if not any(d[0, k] <= boundary_tol and d[1, k] <= boundary_tol for k in allowed):
            off_wall.append([int(a), int(b)])
    # A vertex is one fan: its faces are connected through the edges they share at it.
    face_of_edge = {}
    for f, e in enumerate(inverse.reshape(3, -1).T):
        for k in e:
            face_of_edge.setdefault(int(k), []).append(f)
    fans_bad = 0
    by_vertex = {}
    for f, tri in enumerate(faces):
        for v in tri:
            by_vertex.setdefault(int(v), []).append(f)
    for v, around in by_vertex.items():
        local = {f: i for i, f in enumerate(around)}
        links = []
        for f in around:
            for k in inverse.reshape(3, -1).T[f]:
                a, b = unique[k]
                if v in (a, b):
                    links += [(local[f], local[g]) for g in face_of_edge[int(k)] if g in local]
        fans_bad += _components(len(around), links) > 1
    pieces = _components(len(vertices), [(np.searchsorted(vertices, a), np.searchsorted(vertices, b))
                                         for a, b in unique])
    euler = int(len(vertices) - len(unique) + len(faces))
    out.update(vertices=int(len(vertices)), edges=int(len(unique)), euler=euler, pieces=pieces,
               border_edges=int(len(border)), nonmanifold_edges=int(np.sum(count > 2)),
               bowtie_vertices=int(fans_bad), border_off_walls=len(off_wall),
               expected={"euler": surface.euler, "pieces": 1, "closed": surface.closed})
    problems = []
    if out["nonmanifold_edges"]:
        problems.append(f"{out['nonmanifold_edges']} edges in more than two on-surface faces, e.g. "
                        f"{unique[count > 2][:EXAMPLES].tolist()}")
    if fans_bad:
        problems.append(f"{fans_bad} vertices where separate fans of on-surface faces meet")
    if surface.closed and len(border):
        problems.append(f"{len(border)} edges in one on-surface face only (holes), e.g. "
                        f"{border[:EXAMPLES].tolist()}")
    if not surface.closed and len(border) == 0:
        problems.append("an open surface without a border")
    if off_wall:
        problems.append(f"{len(off_wall)} border edges not on the walls it meets, e.g. {off_wall[:EXAMPLES]}")
    if pieces != 1:
        problems.append(f"{pieces} pieces, not one")
    if euler != surface.euler:
        problems.append(f"Euler characteristic {euler}, not {surface.euler}")
    out["ok"] = not problems
    if problems:
        out["problem"] = "; ".join(problems)
    return out


def check_surface(nodes, tets, faces, sides, marks, index, sid, surface, tol, boundary_tol):
    on = marks == index
    distance = surface.signed_distance(nodes)
    result = {"id": sid, "kind": surface.kind, "on_surface_nodes": int(on.sum())}
    result["max_distance"] = float(np.abs(distance[on]).max()) if on.any() else None
    result["nodes_off_surface"] = int(np.sum(np.abs(distance[on]) > tol))
    result["near_unmarked"] = int(np.sum(~on & (np.abs(distance) <= tol) & (marks < 0)))
    side = np.where(on, 0, np.sign(distance)).astype(int)[tets]
    crossing = np.nonzero((side > 0).any(axis=1) & (side < 0).any(axis=1))[0]
    result["crossing_tets"] = int(len(crossing))
    result["crossing_examples"] = [{"tet": int(t), "centroid": nodes[tets[t]].mean(axis=0).round(4).tolist()}
                                   for t in crossing[:EXAMPLES]]
    result["tets_all_on_surface"] = int(np.sum(on[tets].all(axis=1)))
    # A face of the surface separates the sides: its nodes are on s and its two tetrahedra lie
    # on either side. Faces with three nodes on s but one side (a chord through a part of the
    # domain thinner than the mesh, a wall face along a border) are counted, not part of it.
    tet_side = np.sign(side.sum(axis=1))
    unsided = tet_side == 0
    tet_side[unsided] = np.sign(surface.signed_distance(nodes[tets[unsided]].mean(axis=1)))
    three = on[faces].all(axis=1)
    separating = three & (sides[:, 1] >= 0) & (tet_side[sides[:, 0]] * tet_side[np.maximum(sides[:, 1], 0)] < 0)
    result["chord_faces"] = int(np.sum(three & ~separating))
    surface_faces = faces[separating]
    p = nodes[surface_faces]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    result["area_fraction"] = float(area / surface.area)
    result["topology"] = surface_topology(nodes, surface_faces, surface, boundary_tol)
    problems = []
    if result["nodes_off_surface"]:
        problems.append(f"{result['nodes_off_surface']} on-surface nodes farther than {tol:.3g} "
                        f"from it (max {result['max_distance']:.3g})")
    if len(crossing):
        problems.append(f"{len(crossing)} tetrahedra cross it")
    if not result["topology"]["ok"]:
        problems.append(result["topology"]["problem"])
    result["aligned"] = not problems
    result["problems"] = problems
    return result


# Below this mean ratio a tetrahedron is flat: a degenerate element, never a success.
FLAT_QUALITY = 1e-3


def check_mesh(nodes, tets, fields, surfaces, h, tol, boundary_tol, min_quality=None):
    volumes = signed_volumes(nodes, tets)
    quality = mean_ratio(nodes, tets, volumes)
    faces, share, sides = tet_faces(tets)
    marks, marks_from = on_surface_marks(nodes, fields, list(surfaces.values()), tol)
    boundary_nodes = np.unique(faces[share == 1])
    wall = cube_face_distance(nodes[boundary_nodes]).min(axis=1)
    outside = np.maximum(np.maximum(-nodes, nodes - 1).max(axis=1), 0)
    summary = {
        "nodes": int(len(nodes)), "tets": int(len(tets)), "h": h, "tol": tol,
        "boundary_tol": boundary_tol, "on_surface_from": marks_from,
        "inverted": int(np.sum(volumes <= 0)),
        "quality": {"min": float(quality.min()), "mean": float(quality.mean())},
        "boundary": {"nodes": int(len(boundary_nodes)), "max_distance": float(wall.max()),
                     "max_outside": float(outside.max())},
        "surfaces": [check_surface(nodes, tets, faces, sides, marks, i, sid, s, tol, boundary_tol)
                     for i, (sid, s) in enumerate(surfaces.items())],
    }
    problems = [f"surface {s['id']}: {p}" for s in summary["surfaces"] for p in s["problems"]]
    if summary["inverted"]:
        problems.append(f"{summary['inverted']} inverted tetrahedra")
    flat = int(np.sum((volumes > 0) & (quality < FLAT_QUALITY)))
    summary["flat"] = flat
    if flat:
        problems.append(f"{flat} flat tetrahedra (mean ratio below {FLAT_QUALITY})")
    if wall.max() > boundary_tol or outside.max() > boundary_tol:
        problems.append(f"boundary nodes off the cube's faces by up to {max(wall.max(), outside.max()):.3g}")
    if min_quality is not None and quality.min() < min_quality:
        problems.append(f"min quality {quality.min():.3f} < {min_quality}")
    summary["problems"] = problems
    summary["aligned"] = not problems
    return summary


# --- The command -----------------------------------------------------------------------------

def median_edge(nodes, tets):
    p = nodes[tets]
    return float(np.median(np.linalg.norm(p[:, 1] - p[:, 0], axis=1)))


def load_surfaces(args, nodes, tets):
    """{id: exact surface}, h, level and where h came from."""
    if args.surfaces:
        try:
            with open(args.surfaces) as f:
                doc = json.load(f)
            surfaces = {s["id"]: tet_cases.from_dict(s["analytic"]) for s in doc["surfaces"]}
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise InputError(f"{args.surfaces}: not a document of make_tet_cases.py with "
                             f"\"analytic\" surfaces ({type(e).__name__}: {e})")
        h = args.h or doc.get("h")
        return surfaces, h or median_edge(nodes, tets), args.level or doc.get("level", "coarse"), \
            "given" if h else "median edge"
    if args.case == "two_spheres" and not args.h:
        raise InputError("two_spheres needs --h (its gap is 1.5 h) or --surfaces")
    h = args.h or median_edge(nodes, tets)
    return tet_cases.case(args.case, h), h, args.level or "coarse", "given" if args.h else "median edge"


def print_text(summary, out):
    verdict = "aligned" if summary["aligned"] else "NOT aligned"
    q = summary["quality"]
    print(f"{summary['nodes']} nodes, {summary['tets']} tetrahedra, h = {summary['h']:.4g} "
          f"({summary['h_from']}), on-surface nodes by {summary['on_surface_from']}: {verdict}", file=out)
    print(f"  quality min {q['min']:.3f} mean {q['mean']:.3f}, inverted {summary['inverted']}, "
          f"boundary nodes off the cube by {summary['boundary']['max_distance']:.2g}", file=out)
    for s in summary["surfaces"]:
        t = s["topology"]
        topo = (f"{t['faces']} faces, Euler {t.get('euler')}, {t.get('pieces')} piece(s), "
                f"{t.get('border_edges', 0)} border edges")
        md = "-" if s["max_distance"] is None else f"{s['max_distance']:.2e}"
        print(f"  {s['id']}: {s['on_surface_nodes']} nodes on it (max distance {md}, tol "
              f"{summary['tol']:.2e}), {topo}, area {100 * s['area_fraction']:.1f} %, "
              f"crossing {s['crossing_tets']}", file=out)
    for p in summary["problems"]:
        print(f"  FAILED {p}", file=out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", required=True, help=".msh, .vtu or .vtk with tetrahedra")
    which = ap.add_mutually_exclusive_group(required=True)
    which.add_argument("--case", choices=tet_cases.CASE_NAMES)
    which.add_argument("--surfaces", help="a surface document of make_tet_cases.py")
    ap.add_argument("--h", type=float, help="mesh size (default: the document's, else the median edge)")
    ap.add_argument("--level", choices=sorted(DEFAULT_TOL), help="the triangulation (for tol)")
    ap.add_argument("--tol", type=float, help="on-surface tolerance (default by level, see above)")
    ap.add_argument("--boundary-tol", type=float, help=f"default {BOUNDARY_TOL:g} h")
    ap.add_argument("--min-quality", type=float, help="also fail below this min quality")
    ap.add_argument("--json", nargs="?", const="-", metavar="PATH", help="JSON on stdout, or into PATH")
    args = ap.parse_args(argv)
    try:
        nodes, tets, fields = read_mesh(args.mesh)
        surfaces, h, level, h_from = load_surfaces(args, nodes, tets)
        tol = args.tol if args.tol is not None else DEFAULT_TOL[level] * h
        boundary_tol = args.boundary_tol if args.boundary_tol is not None else BOUNDARY_TOL * h
        summary = check_mesh(nodes, tets, fields, surfaces, h, tol, boundary_tol, args.min_quality)
    except InputError as e:
        print(f"check_alignment: error: {e}", file=sys.stderr)
        return 2
    summary.update(mesh=args.mesh, h_from=h_from, level=level)
    if args.json == "-":
        json.dump(summary, sys.stdout, indent=1)
        print()
    else:
        if args.json:
            with open(args.json, "w") as f:
                json.dump(summary, f, indent=1)
        print_text(summary, sys.stdout)
    return 0 if summary["aligned"] else 1


if __name__ == "__main__":
    sys.exit(main())
