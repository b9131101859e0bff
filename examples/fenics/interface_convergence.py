#!/usr/bin/env python3
"""What alignment buys a finite element solver: an interface problem on a mesh as given
against the same mesh aligned to the interface by ralign-server.

    -div(k grad u) = -4 in the unit square, u = exact on its boundary,
    k = 10 inside the interface, 1 outside,

solved with legacy FEniCS, P1 elements, on n x n grids of right triangles, k
taken per cell from its centroid. For a level set phi with phi < 0 inside,
u = phi / k + R^2 / k_in solves it whenever the Laplacian of phi is 4: u is
continuous across phi = 0 and so is k du/dn. Two interfaces:

  circle   phi = r^2 - R^2, R = 0.3 about (0.5, 0.5): u = r^2/k inside,
           r^2/k + R^2 (1/k_in - 1/k_out) outside (r from the centre);
  trefoil  phi = r^2 - R^2 - (eps/R) r^3 cos 3(theta - alpha) (r^3 cos 3 theta
           is harmonic), eps = 0.3, about (0.47, 0.52), alpha = 0.3: a rounded
           triangle, r from 0.27 to 0.38, curvature from 0.5 on its sides to 13
           at its tips (radius 0.08, about one cell of the coarsest grid).

For each n the grid goes to ralign-server once through the Python module
(ralign.Client): one step, the interface as a closed curve through points on
phi = 0; the aligned nodes come back and the same solve runs on them. Two
errors: the L2 error ||u - u_h||, integrated against the exact u (a UFL
conditional on phi, so the true interface counts, not the mesh's) at
quadrature degree 6, and the error at the nodes ||I_h u - u_h|| (I_h: P1
interpolation), the measure of the issue's table.

    interface_convergence.py [--levels 16 32 64 128] [--cases circle trefoil]
                             [--server HOST:PORT | --start-server BINARY]
                             [--check] [--json results.json]

--check: exit 1 unless, for every case and both errors, the aligned error
falls at rate >= 1.8 between every two levels run and is at least 20 times
below the unaligned one at the finest level. Exit 77 when dolfin is missing.
"""

import argparse
import json
import math
import sys
import time
from dataclasses import dataclass

import numpy as np

import fenics_mesh as fm

K_IN, K_OUT = 10.0, 1.0
RATE_NEEDED, GAIN_NEEDED = 1.8, 20.0


@dataclass
class Interface:
    """phi < 0 inside; the Laplacian of phi is 4, so u = phi / k + R^2 / k_in."""
    name: str
    centre: tuple
    radius: float
    eps: float = 0.0      # 0: a circle
    alpha: float = 0.0    # the trefoil's turn

    def local(self, x, y):
        """Coordinates about the centre, turned by -alpha (numpy arrays or UFL)."""
        c, s = math.cos(self.alpha), math.sin(self.alpha)
        dx, dy = x - self.centre[0], y - self.centre[1]
        return c * dx + s * dy, -s * dx + c * dy

    def phi(self, x, y):
        u, v = self.local(x, y)
        return u * u + v * v - self.radius**2 - (self.eps / self.radius) * (u**3 - 3 * u * v * v)

    def exact(self, x, y, k):
        return self.phi(x, y) / k + self.radius**2 / K_IN

    def points(self, count):
        """count points on phi = 0, one every 2 pi / count in angle (Newton along each ray)."""
        theta = 2 * np.pi * np.arange(count) / count
        a, r = self.eps / self.radius * np.cos(3 * theta), np.full(count, self.radius)
        for _ in range(50):
            r -= (r * r - a * r**3 - self.radius**2) / (2 * r - 3 * a * r * r)
        c, s = math.cos(self.alpha), math.sin(self.alpha)
        u, v = r * np.cos(theta), r * np.sin(theta)
        return np.column_stack([self.centre[0] + c * u - s * v, self.centre[1] + s * u + c * v])

    def curves(self):
        return {"curves": [{"id": self.name, "points": self.points(96), "closed": True}]}


CASES = {
    "circle": Interface("circle", (0.5, 0.5), 0.3),
    "trefoil": Interface("trefoil", (0.47, 0.52), 0.3, eps=0.3, alpha=0.3),
}


def errors(df, mesh, case):
    """The P1 solution on mesh (k by cell centroid) and its errors against the exact u:
    true: ||u - u_h||, the L2 error (the exact u is a UFL conditional on phi, so the
          true interface counts, not the mesh's; quadrature degree 6);
    nodal: ||I_h u - u_h||, the L2 norm of the error at the nodes (I_h: P1 interpolation);
    interpolation: ||u - I_h u||, the best a P1 function with exact nodal values does."""
    V = df.FunctionSpace(mesh, "P", 1)
    D = df.FunctionSpace(mesh, "DG", 0)
    x = mesh.coordinates()
    inside = case.phi(*fm.centroids(mesh).T) < 0
    k = df.Function(D)
    fm.set_cell_values(k, np.where(inside, K_IN, K_OUT), fm.cell_dofs(D))

    # I_h u; its boundary values are the Dirichlet data (the boundary is never moved).
    node_inside = case.phi(x[:, 0], x[:, 1]) < 0
    interpolant = df.Function(V)
    fm.set_vertex_values(interpolant, case.exact(x[:, 0], x[:, 1], np.where(node_inside, K_IN, K_OUT)),
                         df.vertex_to_dof_map(V))
    bc = df.DirichletBC(V, interpolant, "on_boundary")

    u, v = df.TrialFunction(V), df.TestFunction(V)
    uh = df.Function(V)
    df.solve(k * df.inner(df.grad(u), df.grad(v)) * df.dx == df.Constant(-4.0) * v * df.dx,
             uh, bc, solver_parameters={"linear_solver": "mumps"})

    X = df.SpatialCoordinate(mesh)
    phi = case.phi(X[0], X[1])
    exact = df.conditional(df.lt(phi, 0), phi / K_IN, phi / K_OUT) + case.radius**2 / K_IN
    dx = df.dx(metadata={"quadrature_degree": 6})
    return {"true": math.sqrt(df.assemble((uh - exact)**2 * dx)),
            "nodal": math.sqrt(df.assemble((uh - interpolant)**2 * df.dx)),
            "interpolation": math.sqrt(df.assemble((interpolant - exact)**2 * dx))}


def align(client, nodes, triangles, case):
    """The grid aligned to the interface by ralign-server: (nodes, the step's report)."""
    client.open(mesh=(nodes, triangles))
    step = client.advance(case.curves())
    if not step.aligned:
        raise RuntimeError(f"{case.name}: ralign did not align the grid: {step.status.value}, "
                           f"{step.message}")
    return step.positions[:, :2], step


def run_case(df, client, case, levels):
    rows = []
    for n in levels:
        nodes, triangles = fm.grid(n)
        start = time.perf_counter()
        aligned, step = align(client, nodes, triangles, case)
        seconds = time.perf_counter() - start
        q = step.report.quality_after
        rows.append({"n": n, "unknowns": len(nodes),
                     "given": errors(df, fm.dolfin_mesh(df, nodes, triangles), case),
                     "aligned": errors(df, fm.dolfin_mesh(df, aligned, triangles), case),
                     "min_quality": q.min, "mean_quality": q.mean,
                     "coverage": step.report.coverage, "align_seconds": seconds})
    for prev, row in zip(rows, rows[1:]):
        h = math.log(row["n"] / prev["n"])
        row["rates"] = {mesh: {e: math.log(prev[mesh][e] / row[mesh][e]) / h for e in MEASURES}
                        for mesh in ("given", "aligned")}
    return rows


MEASURES = {"true": "L2 error ||u - u_h||", "nodal": "error at the nodes ||I_h u - u_h||"}


def print_table(case, rows):
    print(f"\n{case.name}: P1, k = {K_IN:g} inside / {K_OUT:g} outside by cell centroid; "
          "mesh as given / aligned by ralign")
    print(f"{'':15}" + "".join(f"{title:^40}" for title in MEASURES.values()))
    print(f"{'n':>5} {'unknowns':>9}" + f" {'given':>10} {'rate':>5} {'aligned':>10} {'rate':>5} "
          f"{'ratio':>5}" * len(MEASURES) + "  aligned mesh: min q / mean q, align time")
    for r in rows:
        line = f"{r['n']:5d} {r['unknowns']:9d}"
        for e in MEASURES:
            rate = {m: f"{r['rates'][m][e]:5.2f}" if "rates" in r else "" for m in ("given", "aligned")}
            line += (f" {r['given'][e]:10.3e} {rate['given']:>5} {r['aligned'][e]:10.3e} "
                     f"{rate['aligned']:>5} {r['given'][e] / r['aligned'][e]:5.0f}")
        print(line + f"  {r['min_quality']:.3f} / {r['mean_quality']:.3f}, "
                     f"{1e3 * r['align_seconds']:.0f} ms")


def check(name, rows):
    """The targets, for both measures: the aligned error falls at rate >= 1.8 between every
    two levels and is at least 20 times below the unaligned one at the finest level."""
    failures = []
    for e in MEASURES:
        for r in rows[1:]:
            if r["rates"]["aligned"][e] < RATE_NEEDED:
                failures.append(f"{name}, {e} error: aligned rate {r['rates']['aligned'][e]:.2f} "
                                f"< {RATE_NEEDED} at n = {r['n']}")
        last = rows[-1]
        gain = last["given"][e] / last["aligned"][e]
        if gain < GAIN_NEEDED:
            failures.append(f"{name}, {e} error: at n = {last['n']} the aligned error is only "
                            f"{gain:.1f} times smaller (< {GAIN_NEEDED:g})")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[16, 32, 64, 128])
    ap.add_argument("--cases", nargs="+", choices=sorted(CASES), default=["circle", "trefoil"])
    ap.add_argument("--check", action="store_true", help="exit 1 unless the targets are met")
    ap.add_argument("--json", help="write the table to this file")
    fm.add_server_arguments(ap)
    args = ap.parse_args()
    if args.check and len(args.levels) < 2:
        ap.error("--check needs at least two levels")

    df = fm.import_dolfin()
    ralign = fm.import_ralign()
    results, failures = {}, []
    with fm.server_address(args) as address, ralign.Client(address) as client:
        for name in args.cases:
            rows = run_case(df, client, CASES[name], args.levels)
            print_table(CASES[name], rows)
            results[name] = rows
            failures += check(name, rows) if len(rows) > 1 else []
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)
    if args.check:
        for f in failures:
            print("FAILED", f)
        print(f"check: {len(failures)} failures")
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
