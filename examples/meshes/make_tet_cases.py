#!/usr/bin/python3
"""ralign's 3-D cases (issue 25, item 5), made with Gmsh's Python API (Debian: python3-gmsh):

  cube.msh                 the unit cube, unstructured tetrahedra of size h (Gmsh's Delaunay,
                           Mesh.Algorithm3D 1) that conform to no surface; MSH 4.1 with the
                           physical groups domain (the tetrahedra) and xmin ... zmax (the six
                           faces' triangles)
  <id>_coarse.obj, _fine   each interior surface as its own triangulation: coarse (edges about
                           2 h) and fine (about h / 3), both at most 2 pi rho / 8 (rho the
                           smallest radius of curvature, so a coarse torus keeps its tube);
                           every vertex on the exact surface (tet_cases.py) to rounding, an
                           open surface's border exactly on the cube's faces
  <case>_coarse.json, ...  the surface document of each case and level (docs/formats.md of the
                           io layer): the files by id, feature_angle 70, and an "analytic" entry
                           (ralign ignores it) that tests/tets/check_alignment.py reads
  <case>_fitted.msh        with --body-fitted: a Gmsh mesh of size h that conforms to the
                           case's surfaces (the reference a solver would have remeshed to)
  cases.json               what was made: h, node and tetrahedron counts, triangulation sizes

The cases are tet_cases.CASE_NAMES: sphere, torus, two_spheres (1.5 h apart), box (sharp
edges and corners, turned), sheet (open, wall to wall), cut_sphere (cut by the face x = 1),
hemisphere (on the face z = 0).

The output depends only on h, the options and Gmsh's version (Debian 12: 4.8.0): one
thread, Mesh.RandomSeed 1, coordinates written in the shortest form that reads back exactly.

  make_tet_cases.py [--h 0.1] [--cases sphere torus ...] [--out-dir DIR]
                    [--levels coarse fine] [--format obj|stl] [--body-fitted] [--no-cube]
                    [--optimize-threshold T]
  make_tet_cases.py --bench [--out-dir build/tets_bench]

--bench: the inputs of the issue's speed target, the sphere case on cubes of about 100 k and
1 M tetrahedra (100k/ and 1m/, each with cube.msh and sphere_{coarse,fine}.{json,obj}); made on
demand, never committed (the 1 M cube: 1,014,275 tetrahedra, 46 MB, a minute or more of Gmsh).
"""

import argparse
import contextlib
import json
import math
import os
import struct
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tet_cases  # noqa: E402

SKIP = 77
# Dihedral angles (and turns of a border) above this are creases: the box's edges and the
# sheet's border corners (90 degrees), not the coarse triangulations' own angles (up to 47
# degrees, the torus's and the hemisphere's), which ralign's default of 40 would crease.
FEATURE_ANGLE = 70.0
LEVELS = {"coarse": 2.0, "fine": 1.0 / 3.0}  # edge length / h
# Gmsh's triangles: MeshAdapt for the coarse ones (the evenest edges: 0.25 at most for a
# size of 0.2 on the sphere, where Frontal-Delaunay leaves 0.35 by its poles); Frontal-Delaunay
# for the fine ones (as even by then, and five times faster).
ALGORITHM = {"coarse": 1, "fine": 6}
MIN_EDGES_PER_CIRCLE = 8
# Mesh size for about that many tetrahedra in the unit cube (Gmsh 4.8, Delaunay: 4.6 to 4.9 / h^3).
BENCH = {"100k": 0.0366, "1m": 0.0166}


def import_gmsh():
    try:
        import gmsh
    except ImportError:
        print("skipped: no gmsh module (Debian: python3-gmsh; run with /usr/bin/python3)")
        sys.exit(SKIP)
    return gmsh


@contextlib.contextmanager
def gmsh_model(name, algorithm=6):
    """A Gmsh session with one model; algorithm: Mesh.Algorithm for its triangles."""
    gmsh = import_gmsh()
    gmsh.initialize(["make_tet_cases"], readConfigFiles=False)
    try:
        for option, value in (("General.Terminal", 0), ("General.NumThreads", 1),
                              ("Mesh.RandomSeed", 1), ("Mesh.MeshSizeFromCurvature", 0),
                              ("Mesh.MeshSizeExtendFromBoundary", 1),
                              ("Mesh.Algorithm", algorithm),
                              ("Mesh.Algorithm3D", 1),    # Delaunay tetrahedra
                              ("Mesh.MshFileVersion", 4.1), ("Mesh.Binary", 0)):
            gmsh.option.setNumber(option, value)
        gmsh.model.add(name)
        yield gmsh
    finally:
        gmsh.finalize()


def set_size(gmsh, size, optimize_threshold=None):
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    if optimize_threshold is not None:  # tetrahedra below it (Gmsh's gamma) are optimised
        gmsh.option.setNumber("Mesh.OptimizeThreshold", optimize_threshold)


# --- The cube --------------------------------------------------------------------------------

def _cube_groups(gmsh, volumes):
    """Physical groups: "domain" (the volumes), and each face of the cube by name."""
    gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, volumes, 1), "domain")
    names = {(0, 0.0): "xmin", (0, 1.0): "xmax", (1, 0.0): "ymin", (1, 1.0): "ymax",
             (2, 0.0): "zmin", (2, 1.0): "zmax"}
    faces = {name: [] for name in names.values()}
    for _, tag in gmsh.model.getEntities(2):
        lo, hi = np.split(np.array(gmsh.model.getBoundingBox(2, tag)), 2)
        for (axis, value), name in names.items():
            if abs(lo[axis] - value) < 1e-6 and abs(hi[axis] - value) < 1e-6:
                faces[name].append(tag)
    for k, (name, tags) in enumerate(faces.items()):
        gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, tags, 10 + k), name)


def _mesh_counts(gmsh):
    types, tags, _ = gmsh.model.mesh.getElements(3)
    tets = sum(len(t) for ty, t in zip(types, tags) if ty == 4)
    return {"nodes": len(gmsh.model.mesh.getNodes()[0]), "tets": int(tets)}


def cube(path, h, optimize_threshold=None):
    """The unit cube meshed with tetrahedra of size h, conforming to nothing inside.
    optimize_threshold: Gmsh's Mesh.OptimizeThreshold (None: Gmsh's own, 0.3)."""
    with gmsh_model("cube") as gmsh:
        box = gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
        gmsh.model.occ.synchronize()
        set_size(gmsh, h, optimize_threshold)
        gmsh.model.mesh.generate(3)
        _cube_groups(gmsh, [box])
        gmsh.write(path)
        return _mesh_counts(gmsh)


# --- The surfaces ----------------------------------------------------------------------------

def _occ_shape(gmsh, surface, extend=0.0):
    """The surface in Gmsh's OpenCASCADE kernel: (dimTags made, transform) where transform maps
    the shape's own coordinates to the world's (the caps and the box are made in their own
    frame). extend > 0 makes the sheet and the caps reach past the cube (for fragment)."""
    occ = gmsh.model.occ
    identity = (np.eye(3), np.zeros(3))
    if isinstance(surface, tet_cases.Sphere):
        return [(3, occ.addSphere(*surface.centre, surface.radius))], identity
    if isinstance(surface, tet_cases.Torus):
        return [(3, occ.addTorus(*surface.centre, surface.major, surface.minor))], identity
    if isinstance(surface, tet_cases.Box):
        a, b, c = surface.sizes
        return [(3, occ.addBox(-a / 2, -b / 2, -c / 2, a, b, c))], (surface.rotation, surface.centre)
    if isinstance(surface, tet_cases.SphereCap):
        # Made about the origin with the cut plane normal to its own z, then turned so that
        # its z is the cube's axis: the kept side is z <= offset ("below") or z >= offset.
        offset = surface.value - surface.centre[surface.axis]
        if extend > 0:
            return [(3, occ.addSphere(*surface.centre, surface.radius))], identity
        cut = math.asin(offset / surface.radius)
        lo, hi = (-math.pi / 2, cut) if surface.keep == "below" else (cut, math.pi / 2)
        turn = {2: np.eye(3), 0: np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]]),
                1: np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]])}[surface.axis]
        return [(3, occ.addSphere(0, 0, 0, surface.radius, angle1=lo, angle2=hi))], \
            (turn.astype(float), surface.centre)
    if isinstance(surface, tet_cases.Sheet):
        x = np.linspace(-extend, 1 + extend, 201)
        points = [occ.addPoint(xi, -extend, float(surface.f(xi))) for xi in x]
        curve = occ.addSpline(points)
        occ.remove([(0, p) for p in points[1:-1]])  # else they stay, as nodes in no element
        made = occ.extrude([(1, curve)], 0, 1 + 2 * extend, 0)
        return [dt for dt in made if dt[0] == 2], identity
    raise TypeError(f"no Gmsh shape for {surface.kind}")


def _surface_faces(gmsh, surface):
    """The faces of the model that are the surface (not a cap's flat disc)."""
    faces = [tag for _, tag in gmsh.model.getEntities(2)]
    if isinstance(surface, tet_cases.SphereCap):
        faces = [f for f in faces if gmsh.model.getType(2, f) != "Plane"]
    return faces


def triangulate(surface, size, algorithm=6):
    """The surface as triangles of about size: vertices (#V by 3) on the exact surface,
    triangles (#F by 3) oriented consistently (closed: outwards; the sheet: up, the caps: away
    from their centre). algorithm: Gmsh's Mesh.Algorithm."""
    with gmsh_model(surface.kind, algorithm) as gmsh:
        _, (turn, shift) = _occ_shape(gmsh, surface)
        gmsh.model.occ.synchronize()
        set_size(gmsh, size)
        gmsh.model.mesh.generate(2)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        triangles = []
        for face in _surface_faces(gmsh, surface):
            types, _, nodes = gmsh.model.mesh.getElements(2, face)
            triangles += [n.reshape(-1, 3) for t, n in zip(types, nodes) if t == 2]
    index = np.full(int(tags.max()) + 1, -1)
    index[tags.astype(int)] = np.arange(len(tags))
    triangles = index[np.concatenate(triangles).astype(int)]
    vertices = xyz.reshape(-1, 3) @ turn.T + shift
    used = np.unique(triangles)
    renumber = np.full(len(vertices), -1)
    renumber[used] = np.arange(len(used))
    vertices, triangles = vertices[used], renumber[triangles]
    vertices = snap(surface, vertices, triangles)
    return vertices, orient(surface, vertices, triangles)


def snap(surface, vertices, triangles):
    """Vertices onto the exact surface, border vertices exactly onto their cube face."""
    vertices[:] = surface.project(vertices)
    for v in border_vertices(triangles):
        for axis, value in surface.border:
            if abs(vertices[v, axis] - value) < 1e-6:
                vertices[v, axis] = value
    return vertices


def edges_of(triangles):
    """Unique edges (#E by 2, sorted pairs) and how many triangles share each."""
    e = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    return np.unique(e, axis=0, return_counts=True)


def border_vertices(triangles):
    edges, count = edges_of(triangles)
    return np.unique(edges[count == 1])


def orient(surface, vertices, triangles):
    """Consistent orientation across edges (breadth first), then the outward (upward) sense."""
    t = triangles.copy()
    directed = {}
    for f, tri in enumerate(t):
        for k in range(3):
            directed.setdefault(tuple(sorted((tri[k], tri[(k + 1) % 3]))), []).append(f)
    done = np.zeros(len(t), dtype=bool)
    for seed in range(len(t)):
        if done[seed]:
            continue
        done[seed], queue = True, [seed]
        while queue:
            f = queue.pop()
            for k in range(3):
                a, b = t[f, k], t[f, (k + 1) % 3]
                for g in directed[tuple(sorted((a, b)))]:
                    if g == f or done[g]:
                        continue
                    # g agrees when it runs the edge b -> a.
                    if any(t[g, j] == a and t[g, (j + 1) % 3] == b for j in range(3)):
                        t[g] = t[g, [0, 2, 1]]
                    done[g] = True
                    queue.append(g)
    p = vertices[t]
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    if isinstance(surface, tet_cases.Sheet):
        outward = normal[:, 2].sum()
    elif isinstance(surface, tet_cases.SphereCap):
        outward = np.einsum("ij,ij->", normal, p.mean(axis=1) - surface.centre)
    else:
        outward = np.einsum("ij,ij->", normal, p[:, 0])  # 6 x the enclosed volume
    return t if outward > 0 else t[:, [0, 2, 1]]


def max_dihedral(vertices, triangles):
    """The largest angle (degrees) between the normals of two triangles sharing an edge."""
    p = vertices[triangles]
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    by_edge = {}
    for f, t in enumerate(triangles):
        for k in range(3):
            by_edge.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(f)
    pairs = np.array([fs for fs in by_edge.values() if len(fs) == 2])
    cos = np.einsum("ij,ij->i", normal[pairs[:, 0]], normal[pairs[:, 1]])
    return float(np.degrees(np.arccos(np.clip(cos, -1, 1))).max())


def triangulation_figures(surface, vertices, triangles):
    """What a triangulation is: sizes, edge lengths, smallest angle, its topology (and that it
    is the surface's), the largest distance of a vertex from the exact surface."""
    edges, count = edges_of(triangles)
    length = np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1)
    p = vertices[triangles]
    angles = []
    for k in range(3):
        u, w = p[:, (k + 1) % 3] - p[:, k], p[:, (k + 2) % 3] - p[:, k]
        cos = np.einsum("ij,ij->i", u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(cos, -1, 1))))
    border = edges[count == 1]
    on_faces = all(any(abs(vertices[a, ax] - val) == 0 and abs(vertices[b, ax] - val) == 0
                       for ax, val in surface.border) for a, b in border)
    figures = {
        "vertices": len(vertices), "triangles": len(triangles),
        "max_dihedral": max_dihedral(vertices, triangles),
        "edge_mean": float(length.mean()), "edge_min": float(length.min()),
        "edge_max": float(length.max()), "min_angle": float(np.min(angles)),
        "euler": int(len(vertices) - len(edges) + len(triangles)),
        "border_edges": int(len(border)), "max_shared": int(count.max()),
        "border_on_cube_faces": bool(on_faces),
        "vertex_distance": float(np.abs(surface.signed_distance(vertices)).max()),
    }
    figures = {k: float(f"{v:.4g}") if isinstance(v, float) else v for k, v in figures.items()}
    if (figures["euler"] != surface.euler or figures["max_shared"] > 2 or not on_faces
            or surface.closed != (len(border) == 0)):
        raise RuntimeError(f"{surface.kind}: the triangulation is not the surface: {figures}")
    return figures


def level_size(surface, h, level):
    return min(LEVELS[level] * h, 2 * math.pi * surface.min_radius / MIN_EDGES_PER_CIRCLE)


def write_obj(path, vertices, triangles, comment):
    with open(path, "w") as f:
        f.write(f"# {comment}\n")
        for v in vertices:
            f.write(f"v {v[0]!r} {v[1]!r} {v[2]!r}\n")
        for t in triangles + 1:
            f.write(f"f {t[0]} {t[1]} {t[2]}\n")


def write_stl(path, vertices, triangles, comment):
    """Binary STL (facet normals from the corners)."""
    p = vertices[triangles]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    with open(path, "wb") as f:
        f.write(comment.encode()[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for k in range(len(triangles)):
            f.write(struct.pack("<12fH", *n[k], *p[k].ravel(), 0))


def write_surfaces(name, h, out_dir, levels, fmt):
    """Each surface's triangulations and the case's documents: {level: {id: figures}}."""
    surfaces = tet_cases.case(name, h)
    made = {}
    for level in levels:
        entries, made[level] = [], {}
        for sid, surface in surfaces.items():
            size = level_size(surface, h, level)
            vertices, triangles = triangulate(surface, size, ALGORITHM[level])
            figures = triangulation_figures(surface, vertices, triangles)
            figures["size"] = size
            file = f"{sid}_{level}.{fmt}"
            comment = f"ralign case {name}: {sid}, {level} (edges about {size:.4g}, h = {h:g}), make_tet_cases.py"
            (write_obj if fmt == "obj" else write_stl)(os.path.join(out_dir, file), vertices, triangles, comment)
            entries.append({"id": sid, "file": file, "feature_angle": FEATURE_ANGLE,
                            "analytic": surface.to_dict()})
            made[level][sid] = figures
        write_document(os.path.join(out_dir, f"{name}_{level}.json"),
                       {"surfaces": entries, "case": name, "h": h, "level": level})
    return made


def write_document(path, document):
    """A surface a line, so that the document reads at a glance."""
    surfaces = ",\n  ".join(json.dumps(e) for e in document["surfaces"])
    rest = ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in document.items() if k != "surfaces")
    with open(path, "w") as f:
        f.write(f'{{"surfaces": [\n  {surfaces}\n ],\n {rest}}}\n')


# --- Body-fitted meshes ----------------------------------------------------------------------

def body_fitted(path, name, h, optimize_threshold=None):
    """The unit cube meshed with size h conforming to the case's surfaces (OpenCASCADE: the
    surfaces' parts inside the cube, then the cube's fragments by them)."""
    with gmsh_model(f"{name}_fitted") as gmsh:
        occ = gmsh.model.occ
        box = occ.addBox(0, 0, 0, 1, 1, 1)
        tools = []
        for surface in tet_cases.case(name, h).values():
            made, (turn, shift) = _occ_shape(gmsh, surface, extend=0.1)
            if isinstance(surface, tet_cases.Box):
                for axis, degrees in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1)), surface.angles):
                    occ.rotate(made, 0, 0, 0, *axis, math.radians(degrees))
                occ.translate(made, *shift)
            tools += made
        # The tools' parts inside the cube first, so that nothing is left outside to remove.
        inside, _ = occ.intersect(tools, [(3, occ.addBox(0, 0, 0, 1, 1, 1))])
        occ.fragment([(3, box)], inside)
        occ.synchronize()
        set_size(gmsh, h, optimize_threshold)
        gmsh.model.mesh.generate(3)
        _cube_groups(gmsh, [tag for _, tag in gmsh.model.getEntities(3)])
        gmsh.write(path)
        return _mesh_counts(gmsh)


# --- The command -----------------------------------------------------------------------------

def make(args):
    os.makedirs(args.out_dir, exist_ok=True)
    summary = {"h": args.h, "levels": args.levels, "format": args.format,
               "optimize_threshold": args.optimize_threshold,
               "gmsh": import_gmsh().__version__, "cases": {}}
    if args.cube:
        start = time.perf_counter()
        summary["cube"] = cube(os.path.join(args.out_dir, "cube.msh"), args.h, args.optimize_threshold)
        print(f"cube.msh: {summary['cube']['nodes']} nodes, {summary['cube']['tets']} tetrahedra "
              f"({time.perf_counter() - start:.1f} s)")
    for name in args.cases:
        start = time.perf_counter()
        entry = {"surfaces": write_surfaces(name, args.h, args.out_dir, args.levels, args.format)}
        if args.body_fitted:
            entry["fitted"] = body_fitted(os.path.join(args.out_dir, f"{name}_fitted.msh"), name, args.h,
                                          args.optimize_threshold)
        summary["cases"][name] = entry
        sizes = ", ".join(f"{level} " + " + ".join(f"{f['triangles']}" for f in ids.values())
                          for level, ids in entry["surfaces"].items())
        fitted = f"; fitted {entry['fitted']['tets']} tetrahedra" if "fitted" in entry else ""
        print(f"{name}: triangles {sizes}{fitted} ({time.perf_counter() - start:.1f} s)")
    with open(os.path.join(args.out_dir, "cases.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")


def make_bench(args):
    summary = {"gmsh": import_gmsh().__version__, "meshes": {}}
    for label, h in BENCH.items():
        start = time.perf_counter()
        folder = os.path.join(args.out_dir, label)
        os.makedirs(folder, exist_ok=True)
        counts = cube(os.path.join(folder, "cube.msh"), h, args.optimize_threshold)
        write_surfaces("sphere", h, folder, list(LEVELS), args.format)
        summary["meshes"][label] = {"h": h, **counts}
        print(f"{label}/cube.msh: h = {h}, {counts['nodes']} nodes, {counts['tets']} tetrahedra "
              f"({time.perf_counter() - start:.1f} s)")
    with open(os.path.join(args.out_dir, "bench.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h", type=float, default=0.1, help="mesh size (default %(default)s)")
    ap.add_argument("--cases", nargs="+", choices=tet_cases.CASE_NAMES, default=list(tet_cases.CASE_NAMES))
    ap.add_argument("--out-dir", help="default: examples/meshes/tets, or build/tets_bench with --bench")
    ap.add_argument("--levels", nargs="+", choices=list(LEVELS), default=list(LEVELS))
    ap.add_argument("--format", choices=("obj", "stl"), default="obj", help="surface files")
    ap.add_argument("--body-fitted", action="store_true", help="also <case>_fitted.msh")
    ap.add_argument("--no-cube", dest="cube", action="store_false", help="surfaces only")
    ap.add_argument("--bench", action="store_true", help="the 100 k and 1 M tetrahedra inputs")
    ap.add_argument("--optimize-threshold", type=float,
                    help="Gmsh's Mesh.OptimizeThreshold for the tetrahedra (default Gmsh's, 0.3; 0.5 "
                         "lifts the cube's least mean ratio from 0.39 to 0.46-0.53)")
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    if args.out_dir is None:
        args.out_dir = (os.path.join(os.path.dirname(os.path.dirname(here)), "build", "tets_bench")
                        if args.bench else os.path.join(here, "tets"))
    import_gmsh()
    make_bench(args) if args.bench else make(args)


if __name__ == "__main__":
    main()
