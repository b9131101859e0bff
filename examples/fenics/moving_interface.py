#!/usr/bin/env python3
"""Heat conduction with a material jump in a moving body, on a mesh that ralign-server keeps
aligned to the body, step by step.

A NACA0012 profile (chord 1) pitches about its quarter chord from 0 to 30
degrees and back, one degree a step (dt = 0.1), inside a disk of radius 1
about the pivot. The profile is a solid heated from within (source q = 1)
that conducts ten times better than the medium around it (k = 0.1 against
0.01, rho c = 1 in both); the medium is at rest, the solid turns rigidly, and
the rim of the disk is held at T = 0. Everything starts at T = 0:

    rho c (dT/dt + v . grad T) = div(k grad T) + q chi,
    v = the solid's rotation in the body (chi = 1), 0 in the medium.

Three solutions, each P1 in space and backward Euler in time, all with the
same time step:

* aligned: the solver's own mesh (an unstructured Gmsh mesh of the disk that
  knows nothing of the body) goes to ralign-server once; each step the
  pitched profile goes over gRPC (ralign.Client.advance) and the moved nodes
  come back. The solve is ALE, in conservative form: the nodal temperatures
  ride with the nodes, the mesh velocity is w = displacement / dt from the
  step's answer, and the ALE convection term (rho c T w, grad phi) is
  integrated on the mesh halfway through the step (HeatConduction says why).
  k, q and v are set per cell from its centroid (chi = 1 when the centroid is
  inside the profile).
* mesh as given: the same mesh, never moved, the same per-cell rule: the body
  is a staircase of whole cells that changes as it turns.
* reference: the same problem in the body's frame, where the profile stands
  still and the medium turns the other way (the disk and its rim condition
  are invariant under rotations about the pivot), on a fine Gmsh mesh fitted
  to the profile.

Figures, every step: the body's mean temperature and the heat flux through
its surface (by the body's energy balance: q |body| - d/dt of its heat), and
for the aligned run the time of the mesh step (the round trip of
Client.advance) beside the time of the solve (assembly and linear solve).

    moving_interface.py [--size 0.03] [--server HOST:PORT | --start-server BINARY]
                        [--reference-size 0.006] [--reference-substeps 1]
                        [--check] [--csv series.csv]

--check: exit 1 unless every mesh step aligned, the aligned body temperature
stays within 1 % of the reference at every step and its worst error is at
most half the unaligned one's, and the mean error of the aligned heat flux is
at most a quarter of the unaligned one's. Exit 77 when dolfin or gmsh is
missing.
"""

import argparse
import math
import statistics
import sys
import time

import numpy as np

import fenics_mesh as fm
import gmsh_meshes
import naca0012

RADIUS = 1.0                 # the disk about the pivot
K_BODY, K_MEDIUM = 0.1, 0.01
RHO_C = 1.0
SOURCE = 1.0                 # heat made per unit area of the body
DT = 0.1                     # one degree a step: 0.17 rad per unit time
STEPS = 60                   # frames 1..60 of the pitching motion (frame 0 is the start)
TEMPERATURE_TOLERANCE = 0.01     # --check: the aligned body temperature, against the reference


def angular_velocity(step):
    """Of the body during step (from frame step - 1 to frame step): counter-clockwise positive,
    so nose-up pitching is negative."""
    degrees = naca0012.pitch_angle(step) - naca0012.pitch_angle(step - 1)
    return -math.radians(degrees) / DT


class HeatConduction:
    """One backward Euler step of the heat equation above on a dolfin mesh that may move, in
    the conservative ALE form (test functions ride with the nodes, w is the mesh velocity):

        d/dt (rho c T, phi) + (rho c T w, grad phi) + (rho c v . grad T, phi)
            + (k grad T, grad phi) = (q chi, phi),

    with d/dt (rho c T, phi) ~ [(rho c T, phi) on the new mesh - (rho c T_old, phi) on the old
    one] / dt and the w term on the mesh halfway between: then a uniform T stays uniform
    whatever the nodes do (the discrete geometric conservation law), which matters here
    because ralign's nodes may jump by about an element in one step (a chain that slips, a
    step that kept a cold alignment). chi per cell (1 in the body); v = spin omega x (x -
    pivot), spin = body_spin in the body and medium_spin in the medium (lab frame: 1 and 0;
    the body's frame: 0 and -1)."""

    def __init__(self, df, nodes, triangles, body_spin, medium_spin, dt):
        self.df = df
        self.mesh = fm.dolfin_mesh(df, nodes, triangles)
        V = df.FunctionSpace(self.mesh, "P", 1)
        W = df.VectorFunctionSpace(self.mesh, "P", 1)
        D = df.FunctionSpace(self.mesh, "DG", 0)
        self.w2d, self.cell_dofs = df.vertex_to_dof_map(W), fm.cell_dofs(D)
        self.T, self.T_old = df.Function(V), df.Function(V)
        self.w, self.chi = df.Function(W), df.Function(D)
        self.omega = df.Constant(0.0)

        x = df.SpatialCoordinate(self.mesh)
        around = df.as_vector((-(x[1] - naca0012.PIVOT[1]), x[0] - naca0012.PIVOT[0]))
        # Constants, so that both frames share one compiled form.
        spin = df.Constant(body_spin) * self.chi + df.Constant(medium_spin) * (1 - self.chi)
        v = self.omega * spin * around
        k = K_MEDIUM + (K_BODY - K_MEDIUM) * self.chi
        T, phi = df.TrialFunction(V), df.TestFunction(V)
        idt = df.Constant(1.0 / dt)
        self.a_new = (RHO_C * idt * T * phi + RHO_C * df.dot(v, df.grad(T)) * phi
                      + k * df.inner(df.grad(T), df.grad(phi))) * df.dx
        self.a_halfway = RHO_C * T * df.dot(self.w, df.grad(phi)) * df.dx
        self.L_old = RHO_C * idt * self.T_old * phi * df.dx
        self.L_new = df.Constant(SOURCE) * self.chi * phi * df.dx
        self.bc = df.DirichletBC(V, df.Constant(0.0), "on_boundary")
        self.body_heat_form = RHO_C * self.chi * self.T * df.dx
        self.body_area_form = self.chi * df.dx
        self.old = self.halfway = None  # node positions, while a move is pending
        self.lu = None

    def set_body(self, inside):
        fm.set_cell_values(self.chi, inside.astype(float), self.cell_dofs)

    def place(self, positions):
        """The nodes to these positions, before the first step (no motion to account for)."""
        self.mesh.coordinates()[:] = positions[:, :2]

    def compile(self):
        """Every form once, so that the first timed step does not include compiling them."""
        for form in (self.a_new, self.a_halfway, self.L_old, self.L_new, self.body_heat_form):
            self.df.assemble(form)

    def move(self, positions, displacement, dt):
        """The nodes to their new positions, with mesh velocity displacement / dt."""
        coordinates = self.mesh.coordinates()
        self.old = coordinates.copy()
        self.halfway = positions[:, :2] - 0.5 * displacement[:, :2]
        coordinates[:] = positions[:, :2]
        fm.set_vertex_values(self.w, displacement[:, :2] / dt, self.w2d)

    def centroids(self):
        return fm.centroids(self.mesh)

    def step(self, omega, operator_changed=True):
        """T_old = T, then T at the new time (on the mesh as moved since the last step). A mesh
        that stands still, with operator_changed False, solves with the last LU factors."""
        df = self.df
        self.T_old.assign(self.T)
        self.omega.assign(omega)
        coordinates = self.mesh.coordinates()
        new = coordinates.copy()
        if self.old is not None:
            coordinates[:] = self.old
            b = df.assemble(self.L_old)
            coordinates[:] = self.halfway
            A_halfway = df.assemble(self.a_halfway)
            coordinates[:] = new
        else:
            b = df.assemble(self.L_old)
        b += df.assemble(self.L_new)
        if self.old is None and not operator_changed and self.lu is not None:
            self.bc.apply(b)
            self.lu.solve(self.T.vector(), b)
            return
        A = df.assemble(self.a_new)
        if self.old is not None:
            A.axpy(1.0, A_halfway, False)
        self.bc.apply(A, b)
        if self.old is None:  # standing still: factorise once, solve many times
            self.lu = df.PETScLUSolver(df.as_backend_type(A), "mumps")
            self.lu.solve(self.T.vector(), b)
        else:
            solver = df.PETScKrylovSolver("gmres", "ilu")
            solver.parameters["relative_tolerance"] = 1e-10
            solver.set_operator(A)
            solver.solve(self.T.vector(), b)
        self.old = self.halfway = None

    def body_heat(self):
        return self.df.assemble(self.body_heat_form)

    def body_area(self):
        return self.df.assemble(self.body_area_form)


class Series:
    """The figures of one run, per frame 1..STEPS."""

    def __init__(self):
        self.temperature, self.flux, self.area = [], [], []
        self._heat = 0.0

    def record(self, problem, dt):
        heat, area = problem.body_heat(), problem.body_area()
        self.flux.append(SOURCE * area - (heat - self._heat) / dt)
        self.temperature.append(heat / (RHO_C * area))
        self.area.append(area)
        self._heat = heat


def reference(df, size_near, substeps=1):
    """The body's frame: a fine mesh fitted to the profile at 0 degrees, standing still (the
    profile a polygon of 400 points), substeps time steps a frame."""
    start = time.perf_counter()
    nodes, triangles, in_body = gmsh_meshes.disk_with_body(
        naca0012.PIVOT, RADIUS, naca0012.profile(200), size_near, 0.03, 0.3)
    problem = HeatConduction(df, nodes, triangles, body_spin=0.0, medium_spin=-1.0,
                             dt=DT / substeps)
    problem.set_body(in_body)
    series, last_omega = Series(), None
    for step in range(1, STEPS + 1):
        omega = angular_velocity(step)
        for _ in range(substeps):
            problem.step(omega, operator_changed=omega != last_omega)
            last_omega = omega
        series.record(problem, DT)
    print(f"reference: {len(triangles)} triangles fitted to the profile (size {size_near:g} along "
          f"it), dt / {substeps}, {time.perf_counter() - start:.1f} s")
    return series


def solver_mesh_run(df, nodes, triangles, client):
    """The solver's mesh, aligned by the server every step (client) or left as given (None)."""
    problem = HeatConduction(df, nodes, triangles, body_spin=1.0, medium_spin=0.0, dt=DT)
    series, mesh_times, solve_times, steps = Series(), [], [], []
    if client:
        client.open(mesh=(nodes, triangles))
        first = client.advance(naca0012.curves(0))
        steps.append(first)
        problem.place(first.positions)
    problem.compile()
    for step in range(1, STEPS + 1):
        degrees = naca0012.pitch_angle(step)
        if client:
            start = time.perf_counter()
            answer = client.advance(naca0012.curves(degrees), time=step * DT)
            mesh_times.append(time.perf_counter() - start)
            steps.append(answer)
        start = time.perf_counter()
        if client:
            problem.move(answer.positions, answer.displacement, DT)
        problem.set_body(naca0012.inside(problem.centroids(), degrees))
        problem.step(angular_velocity(step))
        solve_times.append(time.perf_counter() - start)
        series.record(problem, DT)
    return series, mesh_times, solve_times, steps


def relative_errors(values, reference_values):
    values, ref = np.array(values), np.array(reference_values)
    return np.abs(values - ref) / np.abs(ref).max()


def print_series(ref, aligned, given, mesh_times, solve_times):
    print(f"\n{'step':>4} {'angle':>5}   {'body mean temperature':^32}   {'heat flux out of the body':^32}"
          f"   {'aligned, ms':^15}")
    print(f"{'':10}" + f" {'reference':>10} {'aligned':>10} {'as given':>10}" * 2 + f"   {'mesh':>7} {'solve':>7}")
    for i in range(0, STEPS, 5):
        step = i + 1
        print(f"{step:4d} {naca0012.pitch_angle(step):5d}"
              f" {ref.temperature[i]:10.5f} {aligned.temperature[i]:10.5f} {given.temperature[i]:10.5f}"
              f" {ref.flux[i]:10.5f} {aligned.flux[i]:10.5f} {given.flux[i]:10.5f}"
              f"   {1e3 * mesh_times[i]:7.1f} {1e3 * solve_times[i]:7.1f}")


def summary(ref, aligned, given):
    """The errors of both runs against the reference, printed and returned."""
    figures = {}
    print("\nagainst the reference (error relative to the reference's largest value, over all steps):")
    for name, run in (("aligned", aligned), ("as given", given)):
        t = relative_errors(run.temperature, ref.temperature)
        f = relative_errors(run.flux, ref.flux)
        area = np.array(run.area)
        figures[name] = {"temperature": t.max(), "temperature_mean": t.mean(), "flux": f.max(),
                         "flux_mean": f.mean()}
        print(f"  {name:9s} body temperature: max {100 * t.max():.2f} %, mean {100 * t.mean():.2f} %;"
              f"  heat flux: max {100 * f.max():.1f} %, mean {100 * f.mean():.1f} %;"
              f"  body area {area.min():.5f} to {area.max():.5f}")
    print(f"  reference body area {ref.area[0]:.5f}")
    return figures


def print_mesh_steps(steps, mesh_times, solve_times):
    q = [s.report.quality_after.min for s in steps]
    print(f"\nmesh steps: {sum(s.aligned for s in steps)} of {len(steps)} aligned, "
          f"{sum(s.report.fell_back_to_cold for s in steps)} kept a cold alignment, worst min quality "
          f"{min(q):.3f}")
    print(f"per step (median / max): mesh step {1e3 * statistics.median(mesh_times):.1f} / "
          f"{1e3 * max(mesh_times):.1f} ms (server compute "
          f"{1e3 * statistics.median(s.report.compute_seconds for s in steps[1:]):.1f} ms), "
          f"solve {1e3 * statistics.median(solve_times):.1f} / {1e3 * max(solve_times):.1f} ms")


def check(figures, steps):
    """Every mesh step aligned; the aligned body temperature within 1 % of the reference at
    every step and its worst error at most half the unaligned one's; the aligned heat flux's
    mean error at most a quarter of the unaligned one's."""
    failures = [f"frame {i}: {s.status.value} {s.message}" for i, s in enumerate(steps) if not s.aligned]
    aligned, given = figures["aligned"], figures["as given"]
    if aligned["temperature"] > TEMPERATURE_TOLERANCE:
        failures.append(f"aligned body temperature off the reference by {100 * aligned['temperature']:.2f} % "
                        f"(> {100 * TEMPERATURE_TOLERANCE:g} %)")
    for figure, what, gain in (("temperature", "worst body temperature", 2), ("flux_mean", "mean heat flux", 4)):
        if given[figure] < gain * aligned[figure]:
            failures.append(f"{what} error: aligned {100 * aligned[figure]:.2f} % is not {gain} times "
                            f"below the unaligned {100 * given[figure]:.2f} %")
    return failures


def write_csv(path, ref, aligned, given, mesh_times, solve_times):
    with open(path, "w") as f:
        f.write("step,time,angle,T_reference,T_aligned,T_given,flux_reference,flux_aligned,"
                "flux_given,mesh_step_s,solve_s\n")
        for i in range(STEPS):
            f.write(f"{i + 1},{(i + 1) * DT:g},{naca0012.pitch_angle(i + 1)},{ref.temperature[i]!r},"
                    f"{aligned.temperature[i]!r},{given.temperature[i]!r},{ref.flux[i]!r},"
                    f"{aligned.flux[i]!r},{given.flux[i]!r},{mesh_times[i]!r},{solve_times[i]!r}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=float, default=0.03, help="element size of the solver's mesh")
    ap.add_argument("--reference-size", type=float, default=0.006,
                    help="element size of the reference mesh along the profile")
    ap.add_argument("--reference-substeps", type=int, default=1,
                    help="time steps of the reference a frame (1: the same time step as the others, "
                         "so that the difference is the meshes')")
    ap.add_argument("--check", action="store_true", help="exit 1 unless the targets are met")
    ap.add_argument("--csv", help="write every step's figures to this file")
    fm.add_server_arguments(ap)
    args = ap.parse_args()

    df = fm.import_dolfin()
    gmsh_meshes.import_gmsh()
    ralign = fm.import_ralign()
    nodes, triangles, _ = gmsh_meshes.disk(naca0012.PIVOT, RADIUS, args.size)
    print(f"solver's mesh: {len(triangles)} triangles of size {args.size:g} on the disk, "
          "none fitted to the body")
    with fm.server_address(args) as address, ralign.Client(address) as client:
        aligned, mesh_times, solve_times, steps = solver_mesh_run(df, nodes, triangles, client)
    given, _, _, _ = solver_mesh_run(df, nodes, triangles, None)
    ref = reference(df, args.reference_size, args.reference_substeps)

    print_series(ref, aligned, given, mesh_times, solve_times)
    figures = summary(ref, aligned, given)
    print_mesh_steps(steps, mesh_times, solve_times)
    if args.csv:
        write_csv(args.csv, ref, aligned, given, mesh_times, solve_times)
    if args.check:
        failures = check(figures, steps)
        for f in failures:
            print("FAILED", f)
        print(f"check: {len(failures)} failures")
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
