#!/usr/bin/python3
"""The 3-D cases and their checker, before ralign aligns anything: make_tet_cases.py makes what
it says (deterministically), and check_alignment.py calls a body-fitted Gmsh mesh of every case
aligned, the cube as given not aligned, and notices a node off its surface, a crossing, a hole,
an inverted tetrahedron, in MSH, VTU and legacy VTK files.

    test_check_alignment.py [-v]      (unittest; exit 77 without Gmsh's Python API)
"""

import io
import json
import os
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
MESHES = os.path.join(REPO, "examples", "meshes")
sys.path[:0] = [HERE, MESHES]
try:
    import gmsh  # noqa: F401
except ImportError:
    print("skipped: no gmsh module (Debian: python3-gmsh; run with /usr/bin/python3)")
    sys.exit(77)
import check_alignment as ca  # noqa: E402
import make_tet_cases  # noqa: E402
import tet_cases  # noqa: E402

H = 0.2  # the cheapest size every case still makes sense at


def _vtu_array(name, values, kind="Float64", components=1):
    text = " ".join(map(repr, np.asarray(values).ravel().tolist()))
    return (f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{components}" '
            f'format="ascii">{text}</DataArray>')


def write_vtu(path, nodes, tets, point_data=None):
    arrays = "".join(_vtu_array(name, np.asarray(v, dtype=float)) for name, v in (point_data or {}).items())
    cells = (_vtu_array("connectivity", tets, "Int64") + _vtu_array("offsets", 4 * np.arange(1, len(tets) + 1), "Int64")
             + _vtu_array("types", np.full(len(tets), 10), "UInt8"))
    with open(path, "w") as f:
        f.write(f'<?xml version="1.0"?><VTKFile type="UnstructuredGrid" version="0.1"><UnstructuredGrid>'
                f'<Piece NumberOfPoints="{len(nodes)}" NumberOfCells="{len(tets)}">'
                f'<PointData>{arrays}</PointData><Points>{_vtu_array("points", nodes, components=3)}</Points>'
                f'<Cells>{cells}</Cells></Piece></UnstructuredGrid></VTKFile>\n')


def write_vtk(path, nodes, tets, point_data=None):
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\ntest\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write(f"POINTS {len(nodes)} double\n" + "\n".join(" ".join(map(repr, p)) for p in nodes.tolist()))
        f.write(f"\nCELLS {len(tets)} {5 * len(tets)}\n" + "\n".join("4 " + " ".join(map(str, t)) for t in tets))
        f.write(f"\nCELL_TYPES {len(tets)}\n" + "\n".join(["10"] * len(tets)) + "\n")
        if point_data:
            f.write(f"POINT_DATA {len(nodes)}\n")
            for name, v in point_data.items():
                f.write(f"SCALARS {name} double 1\nLOOKUP_TABLE default\n" + " ".join(map(repr, map(float, v))) + "\n")


def check(mesh, case, *extra):
    """check_alignment's exit code and JSON summary."""
    out = io.StringIO()
    with redirect_stdout(out):
        code = ca.main(["--mesh", mesh, "--case", case, "--h", str(H), "--level", "fine", "--json", *extra])
    return code, json.loads(out.getvalue())


class Cases(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        with redirect_stdout(io.StringIO()):
            cls.cube = make_tet_cases.cube(os.path.join(cls.dir, "cube.msh"), H)
            cls.fitted = {name: make_tet_cases.body_fitted(os.path.join(cls.dir, f"{name}_fitted.msh"), name, H)
                          for name in tet_cases.CASE_NAMES}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def test_body_fitted_meshes_are_aligned(self):
        for name in tet_cases.CASE_NAMES:
            with self.subTest(case=name):
                code, s = check(self.path(f"{name}_fitted.msh"), name)
                self.assertEqual(code, 0, s["problems"])
                self.assertEqual(s["inverted"], 0)
                for surface in s["surfaces"]:
                    self.assertEqual(surface["crossing_tets"], 0)
                    self.assertLess(surface["max_distance"], 1e-6)  # Gmsh's nodes are on the geometry
                    self.assertGreater(surface["area_fraction"], 0.8)  # facets at h = 0.2
                    self.assertEqual(surface["topology"]["euler"], tet_cases.case(name, H)[surface["id"]].euler)

    def test_cube_as_given_is_not_aligned(self):
        for name in tet_cases.CASE_NAMES:
            with self.subTest(case=name):
                code, s = check(self.path("cube.msh"), name)
                self.assertEqual(code, 1)
                self.assertTrue(all(x["crossing_tets"] > 0 for x in s["surfaces"]))

    def marked_sphere(self):
        """The body-fitted sphere mesh with its on_surface field, as ralign writes one."""
        nodes, tets, _ = ca.read_msh(self.path("sphere_fitted.msh"))
        sphere = tet_cases.case("sphere", H)["sphere"]
        marks = np.where(np.abs(sphere.signed_distance(nodes)) < 1e-9, 0, -1).astype(float)
        return nodes, tets, marks

    def test_vtu_and_vtk_with_the_surface_field(self):
        nodes, tets, marks = self.marked_sphere()
        for writer, ext in ((write_vtu, "vtu"), (write_vtk, "vtk")):
            with self.subTest(format=ext):
                path = self.path(f"marked.{ext}")
                writer(path, nodes, tets, {"on_surface": marks, "role": np.zeros(len(nodes))})
                code, s = check(path, "sphere")
                self.assertEqual(code, 0, s["problems"])
                self.assertEqual(s["on_surface_from"], "field on_surface")
                self.assertEqual(s["surfaces"][0]["on_surface_nodes"], int(np.sum(marks == 0)))

    def test_a_marked_node_off_the_surface(self):
        nodes, tets, marks = self.marked_sphere()
        v = int(np.nonzero(marks == 0)[0][0])
        moved = nodes.copy()
        moved[v] = 0.5 + (moved[v] - 0.5) * 0.9  # 0.03 inside, still marked
        write_vtu(self.path("off.vtu"), moved, tets, {"on_surface": marks})
        code, s = check(self.path("off.vtu"), "sphere")
        self.assertEqual(code, 1)
        self.assertEqual(s["surfaces"][0]["nodes_off_surface"], 1)
        self.assertAlmostEqual(s["surfaces"][0]["max_distance"], 0.03, places=9)

    def test_an_unmarked_node_is_a_hole(self):
        nodes, tets, marks = self.marked_sphere()
        marks[np.nonzero(marks == 0)[0][0]] = -1
        write_vtu(self.path("hole.vtu"), nodes, tets, {"on_surface": marks})
        code, s = check(self.path("hole.vtu"), "sphere")
        self.assertEqual(code, 1)
        self.assertGreater(s["surfaces"][0]["topology"]["border_edges"], 0)
        self.assertTrue(any("holes" in p for p in s["problems"]), s["problems"])

    def test_a_node_pushed_across_makes_crossings(self):
        nodes, tets, marks = self.marked_sphere()
        sphere = tet_cases.case("sphere", H)["sphere"]
        outer = int(np.argmin(np.abs(sphere.signed_distance(nodes) - 0.1)))  # about 0.1 outside
        moved = nodes.copy()
        moved[outer] = 0.5 + (moved[outer] - 0.5) * (0.3 - 0.01) / np.linalg.norm(moved[outer] - 0.5)
        write_vtu(self.path("cross.vtu"), moved, tets, {"on_surface": marks})
        _, s = check(self.path("cross.vtu"), "sphere")
        self.assertGreater(s["surfaces"][0]["crossing_tets"], 0)

    def test_an_inverted_tetrahedron(self):
        nodes, tets, marks = self.marked_sphere()
        tets = tets.copy()
        tets[0, [0, 1]] = tets[0, [1, 0]]
        write_vtu(self.path("inverted.vtu"), nodes, tets, {"on_surface": marks})
        code, s = check(self.path("inverted.vtu"), "sphere")
        self.assertEqual(code, 1)
        self.assertEqual(s["inverted"], 1)
        self.assertLess(s["quality"]["min"], 0)

    def test_a_boundary_node_off_the_wall(self):
        nodes, tets, marks = self.marked_sphere()
        moved = nodes.copy()
        inside_face = (moved[:, 0] == 1.0) & np.all((moved[:, 1:] > 0) & (moved[:, 1:] < 1), axis=1)
        wall = int(np.nonzero(inside_face)[0][0])
        moved[wall, 0] = 1 - 1e-6
        write_vtu(self.path("wall.vtu"), moved, tets, {"on_surface": marks})
        code, s = check(self.path("wall.vtu"), "sphere")
        self.assertEqual(code, 1)
        self.assertAlmostEqual(s["boundary"]["max_distance"], 1e-6, delta=1e-12)

    def test_bad_input(self):
        with redirect_stdout(io.StringIO()):
            self.assertEqual(ca.main(["--mesh", self.path("none.vtu"), "--case", "sphere"]), 2)
            self.assertEqual(ca.main(["--mesh", self.path("cube.msh"), "--case", "two_spheres"]), 2)


class Topology(unittest.TestCase):
    """surface_topology on hand-made face sets."""
    octahedron = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                           [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    nodes = np.array([[.8, .5, .5], [.2, .5, .5], [.5, .8, .5], [.5, .2, .5], [.5, .5, .8], [.5, .5, .2]])
    sphere = tet_cases.Sphere((0.5, 0.5, 0.5), 0.3)

    def test_closed(self):
        t = ca.surface_topology(self.nodes, self.octahedron, self.sphere, 1e-9)
        self.assertTrue(t["ok"], t.get("problem"))
        self.assertEqual((t["euler"], t["pieces"], t["border_edges"]), (2, 1, 0))

    def test_hole_and_extra_face(self):
        t = ca.surface_topology(self.nodes, self.octahedron[1:], self.sphere, 1e-9)
        self.assertFalse(t["ok"])
        self.assertEqual(t["border_edges"], 3)
        t = ca.surface_topology(self.nodes, np.vstack([self.octahedron, [[0, 1, 4]]]), self.sphere, 1e-9)
        self.assertEqual(t["nonmanifold_edges"], 2)

    def test_bowtie(self):
        # Two octahedra sharing one vertex: every edge in two faces, the vertex in two fans.
        other = self.octahedron + 6
        other[other == 6] = 0
        nodes = np.vstack([self.nodes, self.nodes + [0.6, 0, 0]])
        t = ca.surface_topology(nodes, np.vstack([self.octahedron, other]), self.sphere, 1e-9)
        self.assertEqual(t["bowtie_vertices"], 1)
        self.assertFalse(t["ok"])

    def test_open_border_on_the_walls(self):
        sheet = tet_cases.Sheet(0.5, 0.0)
        nodes = np.array([[0, 0, .5], [1, 0, .5], [1, 1, .5], [0, 1, .5]], dtype=float)
        t = ca.surface_topology(nodes, np.array([[0, 1, 2], [0, 2, 3]]), sheet, 1e-9)
        self.assertTrue(t["ok"], t.get("problem"))
        self.assertEqual((t["euler"], t["border_edges"]), (1, 4))
        nodes[2] = [0.9, 0.9, 0.5]  # a corner off the walls
        self.assertFalse(ca.surface_topology(nodes, np.array([[0, 1, 2], [0, 2, 3]]), sheet, 1e-9)["ok"])


class Surfaces(unittest.TestCase):
    def test_distances_and_projections(self):
        rng = np.random.default_rng(1)
        p = rng.random((2000, 3))
        for name in tet_cases.CASE_NAMES:
            for sid, s in tet_cases.case(name, H).items():
                with self.subTest(surface=sid):
                    q = s.project(p)
                    d = s.signed_distance(p)
                    np.testing.assert_allclose(np.abs(s.signed_distance(q)), 0, atol=1e-12)
                    np.testing.assert_allclose(np.linalg.norm(p - q, axis=1), np.abs(d), atol=1e-12)
                    # No surface point is nearer than the projection (sampled).
                    v, _ = make_tet_cases.triangulate(s, 0.05)
                    nearest = np.min(np.linalg.norm(p[:200, None] - v[None], axis=2), axis=1)
                    self.assertTrue(np.all(np.abs(d[:200]) <= nearest + 1e-12))

    def test_generated_triangulations(self):
        with tempfile.TemporaryDirectory() as d:
            made = make_tet_cases.write_surfaces("two_spheres", H, d, ["coarse", "fine"], "obj")
            with open(os.path.join(d, "two_spheres_coarse.json")) as f:
                doc = json.load(f)
            self.assertEqual([s["id"] for s in doc["surfaces"]], ["sphere_a", "sphere_b"])
            a, b = (tet_cases.from_dict(s["analytic"]) for s in doc["surfaces"])
            gap = np.linalg.norm(a.centre - b.centre) - a.radius - b.radius
            self.assertAlmostEqual(gap, 1.5 * H, places=12)
            for level, size in (("coarse", 2 * H), ("fine", H / 3)):
                for figures in made[level].values():
                    self.assertLess(figures["vertex_distance"], 1e-15)
                    self.assertLess(abs(figures["edge_mean"] / min(size, figures["size"]) - 1), 0.35)


class Generator(unittest.TestCase):
    def run_script(self, out):
        subprocess.run([sys.executable, os.path.join(MESHES, "make_tet_cases.py"), "--h", str(H),
                        "--cases", "sphere", "sheet", "--out-dir", out], check=True, capture_output=True)

    def test_deterministic(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            self.run_script(a)
            self.run_script(b)
            self.assertEqual(sorted(os.listdir(a)), sorted(os.listdir(b)))
            for name in os.listdir(a):
                with open(os.path.join(a, name), "rb") as fa, open(os.path.join(b, name), "rb") as fb:
                    self.assertEqual(fa.read(), fb.read(), name)

    def test_shipped_cases_are_the_scripts(self):
        """examples/meshes/tets is what make_tet_cases.py makes there (with this Gmsh)."""
        shipped = os.path.join(MESHES, "tets")
        with open(os.path.join(shipped, "cases.json")) as f:
            summary = json.load(f)
        if summary["gmsh"] != gmsh.__version__:
            self.skipTest(f"made with Gmsh {summary['gmsh']}, this is {gmsh.__version__}")
        with tempfile.TemporaryDirectory() as d:
            threshold = summary.get("optimize_threshold")
            options = ["--optimize-threshold", str(threshold)] if threshold is not None else []
            subprocess.run([sys.executable, os.path.join(MESHES, "make_tet_cases.py"), "--h", str(summary["h"]),
                            "--levels", *summary["levels"], *options, "--out-dir", d],
                           check=True, capture_output=True)
            for name in sorted(os.listdir(d)):
                with open(os.path.join(d, name), "rb") as fa, open(os.path.join(shipped, name), "rb") as fb:
                    self.assertEqual(fa.read(), fb.read(), name)


if __name__ == "__main__":
    unittest.main()
