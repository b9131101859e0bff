"""What the FEniCS examples share: a ralign mesh (nodes, triangles or tetrahedra) as a dolfin
Mesh, a coefficient per cell, and the connection to ralign-server."""

import contextlib
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SKIP = 77  # ctest's "skipped"


def import_ralign():
    """The ralign module: installed, on PYTHONPATH, or from this checkout's build tree."""
    try:
        import ralign
    except ImportError:
        build_tree = os.path.join(REPO, "build", "client", "python")
        if not os.path.isdir(os.path.join(build_tree, "ralign", "v1")):
            raise
        sys.path.insert(0, build_tree)
        import ralign
    return ralign


def import_dolfin():
    """Legacy FEniCS (Debian: python3-dolfin), or exit 77 saying what is missing."""
    try:
        import dolfin
    except ImportError:
        print("skipped: no dolfin module (Debian: python3-dolfin; run with /usr/bin/python3)")
        sys.exit(SKIP)
    dolfin.set_log_level(dolfin.LogLevel.WARNING)
    return dolfin


def add_server_arguments(parser):
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--server", help="address of a running ralign-server (host:port)")
    where.add_argument("--start-server", metavar="BINARY",
                       default=os.path.join(REPO, "build", "server", "ralign-server"),
                       help="start this ralign-server on a free loopback port (default: %(default)s)")


@contextlib.contextmanager
def server_address(args):
    """The address of the server named by --server, or of one started for the run."""
    ralign = import_ralign()
    if args.server:
        yield args.server
        return
    with ralign.LocalServer(args.start_server) as server:
        yield server.address


def grid(n):
    """n x n squares over the unit square, each split along its lower-left to upper-right
    diagonal: nodes (#nodes, 2), triangles (#triangles, 3), counter-clockwise."""
    x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    nodes = np.column_stack([x.ravel(), y.ravel()])
    a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    b, c, d = a + 1, a + n + 2, a + n + 1
    triangles = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return nodes, triangles


def dolfin_mesh(dolfin, nodes, triangles):
    """A dolfin Mesh with the given node and triangle order (vertex i is node i, cell j is
    triangle j), so that ralign's arrays map onto it one to one."""
    return _dolfin_mesh(dolfin, "triangle", np.asarray(nodes, dtype=float)[:, :2], triangles)


def dolfin_tet_mesh(dolfin, nodes, tets):
    """As dolfin_mesh for tetrahedra: nodes (#nodes, 3), tets (#tets, 4)."""
    return _dolfin_mesh(dolfin, "tetrahedron", np.asarray(nodes, dtype=float), tets)


def _dolfin_mesh(dolfin, cell, nodes, cells):
    mesh = dolfin.Mesh()
    editor = dolfin.MeshEditor()
    dim = nodes.shape[1]
    editor.open(mesh, cell, dim, dim)
    editor.init_vertices(len(nodes))
    editor.init_cells(len(cells))
    for i, p in enumerate(nodes):
        editor.add_vertex(i, p)
    for j, c in enumerate(np.asarray(cells, dtype=np.uintp)):
        editor.add_cell(j, c)
    editor.close()
    return mesh


def centroids(mesh):
    """(#cells, dim): the centroid of every cell, from the mesh's current coordinates."""
    return mesh.coordinates()[mesh.cells()].mean(axis=1)


def cell_dofs(space):
    """dofs[j]: the dof of cell j in a DG0 space."""
    dofmap = space.dofmap()
    return np.array([dofmap.cell_dofs(j)[0] for j in range(space.mesh().num_cells())])


def set_cell_values(f, values, dofs):
    """A DG0 Function gets values[j] on cell j (dofs: cell_dofs of its space)."""
    array = np.empty(len(dofs))
    array[dofs] = values
    f.vector().set_local(array)
    f.vector().apply("insert")


def set_vertex_values(f, values, v2d):
    """A P1 Function gets values[i] at vertex i; values (#vertices,) or (#vertices, dim) for a
    vector space (v2d: dolfin.vertex_to_dof_map of its space, vertex i's component c at
    v2d[dim * i + c])."""
    array = np.empty(len(v2d))
    array[v2d] = np.asarray(values, dtype=float).ravel()
    f.vector().set_local(array)
    f.vector().apply("insert")
