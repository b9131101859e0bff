#!/usr/bin/env python3
"""What alignment buys a 3-D finite element solver: an interface problem on Gmsh's tetrahedra as
given, against the same mesh aligned to the interface by `ralign align`, and against a mesh
Gmsh fitted to it.

    -div(k grad u) = -6 in the unit cube, u = exact on its boundary,
    k = 10 inside the sphere of radius R = 0.3 about the centre, 1 outside,

solved with legacy FEniCS, P1 elements, k taken per cell from its centroid. With
phi = r^2 - R^2 (negative inside, Laplacian 6), u = phi / k + R^2 / k_in: r^2 / 10 inside,
r^2 + R^2 (1/10 - 1) outside, continuous across the sphere and so is k du/dn.

For each mesh size h (examples/meshes/make_tet_cases.py makes every file, into a temporary
folder or --work-dir):

  given    the unit cube in Gmsh's unstructured tetrahedra of size h (Delaunay), which
           conform to nothing inside;
  aligned  the same mesh aligned to the sphere by the ralign binary,
               ralign align --mesh cube.msh --surfaces sphere_fine.json --out aligned.msh
           (the sphere as a triangulation with edges about h / 3, or 2 h with --surface
           coarse; ralign aligns to the smooth surface through its vertices); same nodes,
           same tetrahedra, nodes moved;
  fitted   a Gmsh mesh of the same size that conforms to the sphere: the remeshing alignment
           saves a solver.

Two errors, as in interface_convergence.py: the L2 error ||u - u_h|| against the exact u (a
UFL conditional on phi, so the true interface counts, not the mesh's; quadrature degree 6),
and the error at the nodes ||I_h u - u_h|| (I_h: P1 interpolation). Rates between levels are
taken against the nominal h.

    interface_convergence_3d.py [--levels 0.2 0.1 0.05] [--meshes given aligned fitted]
                                [--surface fine|coarse] [--ralign PATH] [--work-dir DIR]
                                [--check] [--json results.json]

--check: exit 1 unless every alignment succeeded without inverted tetrahedra, the aligned L2
error falls at rate >= 1.8 between every two levels run and, at the finest level, is at least
2 times below the error on the mesh as given (issue 25's targets). Exit 77 when dolfin or Gmsh
is missing, and with --check when the ralign binary cannot align tetrahedral meshes (its align
has no --surfaces).
"""

import argparse
import contextlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import fenics_mesh as fm

sys.path.insert(0, os.path.join(fm.REPO, "examples", "meshes"))
import make_tet_cases  # noqa: E402

K_IN, K_OUT = 10.0, 1.0
CENTRE, RADIUS = np.array([0.5, 0.5, 0.5]), 0.3
RATE_NEEDED, GAIN_NEEDED = 1.8, 2.0
MESHES = ("given", "aligned", "fitted")
MEASURES = {"true": "L2 error ||u - u_h||", "nodal": "error at the nodes ||I_h u - u_h||"}


def phi(x, y, z):
    """r^2 - R^2 (numpy arrays or UFL)."""
    return (x - CENTRE[0])**2 + (y - CENTRE[1])**2 + (z - CENTRE[2])**2 - RADIUS**2


def exact(x, y, z, k):
    return phi(x, y, z) / k + RADIUS**2 / K_IN


def errors(df, mesh):
    """The P1 solution on mesh (k by cell centroid) and its errors against the exact u:
    true: ||u - u_h|| (quadrature degree 6); nodal: ||I_h u - u_h||; interpolation:
    ||u - I_h u||, the best a P1 function with exact nodal values does."""
    V = df.FunctionSpace(mesh, "P", 1)
    D = df.FunctionSpace(mesh, "DG", 0)
    x = mesh.coordinates()
    k = df.Function(D)
    fm.set_cell_values(k, np.where(phi(*fm.centroids(mesh).T) < 0, K_IN, K_OUT), fm.cell_dofs(D))

    # I_h u; its boundary values are the Dirichlet data (the cube's faces are outside the sphere).
    interpolant = df.Function(V)
    node_k = np.where(phi(*x.T) < 0, K_IN, K_OUT)
    fm.set_vertex_values(interpolant, exact(*x.T, node_k), df.vertex_to_dof_map(V))
    bc = df.DirichletBC(V, interpolant, "on_boundary")

    u, v = df.TrialFunction(V), df.TestFunction(V)
    uh = df.Function(V)
    df.solve(k * df.inner(df.grad(u), df.grad(v)) * df.dx == df.Constant(-6.0) * v * df.dx,
             uh, bc, solver_parameters={"linear_solver": "mumps"})

    X = df.SpatialCoordinate(mesh)
    p = phi(X[0], X[1], X[2])
    u_exact = df.conditional(df.lt(p, 0), p / K_IN, p / K_OUT) + RADIUS**2 / K_IN
    dx = df.dx(metadata={"quadrature_degree": 6})
    return {"true": math.sqrt(df.assemble((uh - u_exact)**2 * dx)),
            "nodal": math.sqrt(df.assemble((uh - interpolant)**2 * df.dx)),
            "interpolation": math.sqrt(df.assemble((interpolant - u_exact)**2 * dx))}


def read_tets(path):
    """The tetrahedra of an MSH file: nodes (#nodes, 3), tets (#tets, 4), nodes in no
    tetrahedron left out (dolfin would give them a dof no equation holds)."""
    gmsh = make_tet_cases.import_gmsh()
    gmsh.initialize(["interface_convergence_3d"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(path)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        types, _, nodes = gmsh.model.mesh.getElements(3)
        connectivity = np.concatenate([n for t, n in zip(types, nodes) if t == 4]).astype(int)
    finally:
        gmsh.finalize()
    index = np.full(int(tags.max()) + 1, -1)
    index[tags.astype(int)] = np.arange(len(tags))
    tets = index[connectivity].reshape(-1, 4)
    used = np.unique(tets)
    renumber = np.full(len(tags), -1)
    renumber[used] = np.arange(len(used))
    return xyz.reshape(-1, 3)[used], renumber[tets]


def quality(nodes, tets):
    """Min and mean of the mean ratio 12 (3|V|)^(2/3) / sum of squared edges (signed)."""
    p = nodes[tets]
    volume = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6
    squares = sum(np.sum((p[:, i] - p[:, j])**2, axis=1)
                  for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)))
    q = np.sign(volume) * 12 * np.cbrt(3 * np.abs(volume))**2 / squares
    return float(q.min()), float(q.mean())


def can_align_tets(binary):
    """Whether this ralign's align takes a surface document (the 3-D driver)."""
    try:
        out = subprocess.run([binary, "align", "--help"], capture_output=True, text=True, timeout=60)
    except OSError:
        return False
    return "--surfaces" in out.stdout + out.stderr


def align(binary, cube, document, out, report):
    """ralign align: (seconds, the report or {}, aligned: exit status 0)."""
    start = time.perf_counter()
    run = subprocess.run([binary, "align", "--mesh", cube, "--surfaces", document, "--out", out,
                          "--report", report], capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode not in (0, 1) or not os.path.exists(out):
        raise RuntimeError(f"ralign align failed (exit {run.returncode}): {run.stderr.strip()}")
    summary = {}
    if os.path.exists(report):
        with open(report) as f:
            summary = json.load(f)
    return seconds, summary, run.returncode == 0


def make_inputs(work, h, surface, meshes):
    """cube.msh, the sphere's document (and its triangulation), sphere_fitted.msh."""
    made = {"cube": os.path.join(work, "cube.msh"),
            "document": os.path.join(work, f"sphere_{surface}.json")}
    start = time.perf_counter()
    with contextlib.redirect_stdout(sys.stderr):
        make_tet_cases.cube(made["cube"], h)
        make_tet_cases.write_surfaces("sphere", h, work, [surface], "obj")
        if "fitted" in meshes:
            made["fitted"] = os.path.join(work, "sphere_fitted.msh")
            make_tet_cases.body_fitted(made["fitted"], "sphere", h)
    made["seconds"] = time.perf_counter() - start
    return made


def run_level(df, args, h, work):
    inputs = make_inputs(work, h, args.surface, args.meshes)
    row = {"h": h, "gmsh_seconds": inputs["seconds"]}
    files = {"given": inputs["cube"], "fitted": inputs.get("fitted")}
    if "aligned" in args.meshes:
        files["aligned"] = os.path.join(work, "aligned.msh")
        seconds, report, ok = align(args.ralign, inputs["cube"], inputs["document"], files["aligned"],
                                    os.path.join(work, "aligned.json"))
        row["align"] = {"seconds": seconds, "aligned": ok, "status": report.get("status")}
    for name in args.meshes:
        nodes, tets = read_tets(files[name])
        start = time.perf_counter()
        row[name] = errors(df, fm.dolfin_tet_mesh(df, nodes, tets))
        row[name].update(unknowns=len(nodes), tets=len(tets), solve_seconds=time.perf_counter() - start)
        row[name]["min_quality"], row[name]["mean_quality"] = quality(nodes, tets)
    return row


def add_rates(rows, meshes):
    for prev, row in zip(rows, rows[1:]):
        dh = math.log(prev["h"] / row["h"])
        row["rates"] = {m: {e: math.log(prev[m][e] / row[m][e]) / dh for e in MEASURES} for m in meshes}


def print_table(rows, meshes, surface):
    print(f"\nsphere r = {RADIUS} in the unit cube: P1, k = {K_IN:g} inside / {K_OUT:g} outside by cell "
          f"centroid; meshes: {', '.join(meshes)} (the sphere's triangulation: {surface})")
    for e, title in MEASURES.items():
        print(f"\n{title}")
        head = f"{'h':>6}" + "".join(f" {m:>10} {'rate':>5}" for m in meshes)
        head += "".join(f" {'given/' + m:>14}" for m in meshes if m != "given")
        print(head)
        for r in rows:
            line = f"{r['h']:6.3f}"
            for m in meshes:
                rate = f"{r['rates'][m][e]:5.2f}" if "rates" in r else ""
                line += f" {r[m][e]:10.3e} {rate:>5}"
            if "given" in meshes:
                line += "".join(f" {r['given'][e] / r[m][e]:14.2f}" for m in meshes if m != "given")
            print(line)
    print("\nmeshes: nodes / tetrahedra, min / mean quality; times")
    for r in rows:
        parts = [f"{m} {r[m]['unknowns']} / {r[m]['tets']}, {r[m]['min_quality']:.3f} / "
                 f"{r[m]['mean_quality']:.3f}, solve {r[m]['solve_seconds']:.1f} s" for m in meshes]
        if "align" in r:
            parts.append(f"align {r['align']['seconds']:.2f} s ({r['align']['status'] or 'no report'})")
        print(f"  h = {r['h']:g}: " + "; ".join(parts) + f"; Gmsh {r['gmsh_seconds']:.1f} s")


def check(rows):
    """Issue 25's targets: the aligned L2 error falls at rate >= 1.8 between every two levels
    and, at the finest, is at least 2 times below the error on the mesh as given."""
    failures = [f"h = {r['h']}: ralign did not align the mesh ({r['align']['status']})"
                for r in rows if not r["align"]["aligned"]]
    failures += [f"h = {r['h']}: the aligned mesh has inverted tetrahedra (min quality "
                 f"{r['aligned']['min_quality']:.3f})" for r in rows if r["aligned"]["min_quality"] <= 0]
    for r in rows[1:]:
        if r["rates"]["aligned"]["true"] < RATE_NEEDED:
            failures.append(f"aligned L2 rate {r['rates']['aligned']['true']:.2f} < {RATE_NEEDED} "
                            f"at h = {r['h']}")
    last = rows[-1]
    gain = last["given"]["true"] / last["aligned"]["true"]
    if gain < GAIN_NEEDED:
        failures.append(f"at h = {last['h']} the aligned L2 error is only {gain:.2f} times smaller "
                        f"than the mesh as given's (< {GAIN_NEEDED:g})")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=float, nargs="+", default=[0.2, 0.1, 0.05], help="mesh sizes h")
    ap.add_argument("--meshes", nargs="+", choices=MESHES, default=list(MESHES))
    ap.add_argument("--surface", choices=("fine", "coarse"), default="fine",
                    help="the sphere's triangulation: edges h / 3 or 2 h (default %(default)s)")
    ap.add_argument("--ralign", default=os.path.join(fm.REPO, "build", "core", "cli", "ralign"),
                    help="the ralign binary (default: %(default)s)")
    ap.add_argument("--work-dir", help="keep the meshes here, one folder a level (default: a temporary one)")
    ap.add_argument("--check", action="store_true", help="exit 1 unless the targets are met")
    ap.add_argument("--json", help="write the table to this file")
    args = ap.parse_args()
    args.meshes = [m for m in MESHES if m in args.meshes]
    if args.check and (len(args.levels) < 2 or not {"given", "aligned"} <= set(args.meshes)):
        ap.error("--check needs at least two levels and the given and aligned meshes")
    if "aligned" in args.meshes and not can_align_tets(args.ralign):
        message = (f"{args.ralign} cannot align tetrahedral meshes (no align --surfaces); "
                   "build it, name another with --ralign, or leave out --meshes aligned")
        if args.check:
            print(f"skipped: {message}")
            return fm.SKIP
        ap.error(message)

    df = fm.import_dolfin()
    make_tet_cases.import_gmsh()
    rows = []
    with contextlib.ExitStack() as stack:
        base = args.work_dir or stack.enter_context(tempfile.TemporaryDirectory(prefix="ralign3d-"))
        for h in sorted(args.levels, reverse=True):
            work = os.path.join(base, f"h{h:g}")
            os.makedirs(work, exist_ok=True)
            rows.append(run_level(df, args, h, work))
    add_rates(rows, args.meshes)
    print_table(rows, args.meshes, args.surface)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    if args.check:
        failures = check(rows)
        for f in failures:
            print("FAILED", f)
        print(f"check: {len(failures)} failures")
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
