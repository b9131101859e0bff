"""The two meshes of moving_interface.py, made with Gmsh's Python API (Debian: python3-gmsh):
the solver's own mesh, which knows nothing of the body, and the fine reference mesh fitted to
it."""

import sys

import numpy as np

SKIP = 77


def import_gmsh():
    try:
        import gmsh
    except ImportError:
        print("skipped: no gmsh module (Debian: python3-gmsh)")
        sys.exit(SKIP)
    return gmsh


def disk(centre, radius, size):
    """An unstructured mesh of the disk, triangles of about size: nodes (n, 2), triangles."""
    return _mesh(centre, radius, size, None)


def disk_with_body(centre, radius, body, size_near, size_far, spread):
    """The disk meshed with the closed polygon body (m, 2) as an interior curve: triangles of
    size_near along it, growing to size_far at distance spread. Returns nodes (n, 2),
    triangles and, per triangle, True inside the body."""
    return _mesh(centre, radius, size_far, (np.asarray(body), size_near, spread))


def _mesh(centre, radius, size, body):
    gmsh = import_gmsh()
    gmsh.initialize(["ralign"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        surfaces, edges = _geometry(gmsh, centre, radius, None if body is None else body[0])
        if body is None:
            gmsh.option.setNumber("Mesh.MeshSizeMax", size)
            gmsh.option.setNumber("Mesh.MeshSizeMin", size)
        else:
            _size_near(gmsh, edges, body[1], size, body[2])
        gmsh.option.setNumber("Mesh.Algorithm", 6)  # Frontal-Delaunay: near-equilateral triangles
        gmsh.model.mesh.generate(2)
        return _arrays(gmsh, surfaces)
    finally:
        gmsh.finalize()


def _geometry(gmsh, centre, radius, polygon):
    """The disk (four arcs) and, when given, the polygon inside it: {name: surface tag} and
    the polygon's edges."""
    geo = gmsh.model.geo
    cx, cy = centre
    c = geo.addPoint(cx, cy, 0)
    rim = [geo.addPoint(cx + radius * np.cos(a), cy + radius * np.sin(a), 0)
           for a in (0, np.pi / 2, np.pi, 3 * np.pi / 2)]
    outer = geo.addCurveLoop([geo.addCircleArc(rim[i], c, rim[(i + 1) % 4]) for i in range(4)])
    if polygon is None:
        surfaces, edges = {"medium": geo.addPlaneSurface([outer])}, []
        geo.synchronize()
        return surfaces, edges
    points = [geo.addPoint(x, y, 0) for x, y in polygon]
    edges = [geo.addLine(points[i], points[(i + 1) % len(points)]) for i in range(len(points))]
    loop = geo.addCurveLoop(edges)
    surfaces = {"medium": geo.addPlaneSurface([outer, loop]), "body": geo.addPlaneSurface([loop])}
    geo.synchronize()
    return surfaces, edges


def _size_near(gmsh, edges, size_near, size_far, spread):
    """Element size size_near on the edges, growing linearly to size_far at distance spread."""
    field = gmsh.model.mesh.field
    distance = field.add("Distance")
    field.setNumbers(distance, "CurvesList", edges)
    field.setNumber(distance, "NumPointsPerCurve", 20)
    threshold = field.add("Threshold")
    field.setNumber(threshold, "InField", distance)
    field.setNumber(threshold, "SizeMin", size_near)
    field.setNumber(threshold, "SizeMax", size_far)
    field.setNumber(threshold, "DistMin", 0.0)
    field.setNumber(threshold, "DistMax", spread)
    field.setAsBackgroundMesh(threshold)
    for option in ("MeshSizeExtendFromBoundary", "MeshSizeFromPoints", "MeshSizeFromCurvature"):
        gmsh.option.setNumber(f"Mesh.{option}", 0)


def _arrays(gmsh, surfaces):
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    index = np.full(int(tags.max()) + 1, -1)
    index[tags.astype(int)] = np.arange(len(tags))
    nodes = xyz.reshape(-1, 3)[:, :2]
    triangles, in_body = [], []
    for name, tag in surfaces.items():
        types, _, element_nodes = gmsh.model.mesh.getElements(2, tag)
        (connectivity,) = [n for t, n in zip(types, element_nodes) if t == 2]  # 3-node triangles
        tri = index[connectivity.astype(int)].reshape(-1, 3)
        triangles.append(tri)
        in_body.append(np.full(len(tri), name == "body"))
    triangles = np.concatenate(triangles)
    # Counter-clockwise, as ralign and dolfin like them.
    p = nodes[triangles]
    area = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1])
    triangles[area < 0] = triangles[area < 0][:, [0, 2, 1]]
    used = np.unique(triangles)  # the geometry's centre point is a node of no triangle
    renumber = np.full(len(nodes), -1)
    renumber[used] = np.arange(len(used))
    return nodes[used], renumber[triangles], np.concatenate(in_body)
