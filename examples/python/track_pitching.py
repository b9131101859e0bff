#!/usr/bin/env python3
"""Steps a pitching NACA0012 profile through ralign-server with the Python module and checks
every step.

The paper's first application (section 5): a uniform plane mesh of 8364
right triangles, and a NACA0012 profile pitching nose-up about its quarter
chord from 0 to 30 degrees and back, one degree a step (61 steps), explicit
coupling: step k is window k (ralign.Client.advance with no window).

Checks, for every step: status ALIGNED and no inverted triangle; the solver's
own copy of the mesh, moved by each step's displacement, is the step's
positions; at the end it equals the server's mesh (GetMesh) to 1e-12. Exit 0
when all hold, 1 otherwise, 2 for bad usage, 77 when grpcio is missing.

    track_pitching.py --server 127.0.0.1:50051 [--mesh grid.msh] [--frames pitching.jsonl]
    track_pitching.py --start-server build/server/ralign-server

Without --mesh and --frames the script makes both itself (the same grid and
motion as shared/bench/naca0012). The ralign module comes from PYTHONPATH
(build/client/python), a pip install, or this checkout's build tree.
"""

import argparse
import math
import os
import sys
import time

import numpy as np

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
BUILD_TREE = os.path.join(HERE, "..", "..", "build", "client", "python")


def import_ralign():
    try:
        import ralign
    except ImportError:
        sys.path.insert(0, BUILD_TREE)
        import ralign
    return ralign


def naca0012(points_per_side=18):
    """Closed-trailing-edge NACA0012, chord 1, leading edge at the origin:
    index 0 the trailing edge, over the upper side to the leading edge at
    index points_per_side, back along the lower side (cosine spacing)."""
    def half_thickness(x):
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2
                      + 0.2843 * x**3 - 0.1036 * x**4)
    n = points_per_side
    pts = []
    for i in range(2 * n):
        j = i if i <= n else 2 * n - i
        x = 0.5 * (1 + math.cos(math.pi * j / n))
        pts.append((x, half_thickness(x) if i <= n else -half_thickness(x)))
    return pts


def pitched(points, degrees, pivot=(0.25, 0.0)):
    """Rotated nose-up (clockwise) by `degrees` about the pivot."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    px, py = pivot
    return [(px + (x - px) * c + (y - py) * s, py - (x - px) * s + (y - py) * c)
            for x, y in points]


def pitching_frames():
    """61 curve documents: 0 to 30 degrees and back, one degree a step."""
    profile = naca0012()
    docs = []
    for k in range(61):
        angle = k if k <= 30 else 60 - k
        docs.append({"step": k, "time": 0.01 * k, "curves": [{
            "id": "naca0012", "points": [list(p) for p in pitched(profile, angle)],
            "closed": True, "corners": [0], "prescribed": [18]}]})
    return docs


def plane_grid(nx=82, ny=51, h=0.025, x0=-0.5, y0=-0.6375):
    """nx x ny squares of side h, each split along its lower-left to
    upper-right diagonal (the paper's uniform mesh: 4316 nodes, 8364 triangles)."""
    xyz = []
    for j in range(ny + 1):
        for i in range(nx + 1):
            xyz += [x0 + i * h, y0 + j * h, 0.0]
    tris = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            tris += [a, b, c, a, c, d]
    return xyz, tris


def track(ralign, address, mesh, docs):
    failures = []
    with ralign.Client(address) as client:
        info = client.open(mesh=mesh)
        print(f"session {info.id}: {info.nodes} nodes, {info.triangles} triangles, "
              f"quality min {info.min_quality:.3f} mean {info.mean_quality:.3f}")
        mine = client.reference.copy()  # the solver's mesh, moved by the displacements
        for k, doc in enumerate(docs):
            start = time.perf_counter()
            step = client.advance(doc, time=doc.get("time", 0.0))
            seconds = time.perf_counter() - start
            q = step.report.quality_after
            print(f"step {k:2d}: {step.status.value:10s} {len(step.moved):5d} moved, quality min "
                  f"{q.min:.3f} mean {q.mean:.3f}, {1e3 * seconds:.1f} ms "
                  f"({1e3 * step.report.compute_seconds:.1f} ms compute)")
            if not step.aligned:
                failures.append(f"step {k}: {step.status.value} {step.message}")
                continue
            if q.inverted:
                failures.append(f"step {k}: {q.inverted} inverted triangles")
            mine += step.displacement
            if np.abs(mine - step.positions).max() > 1e-12 * max(1.0, np.abs(mine).max()):
                failures.append(f"step {k}: the displacements do not add up to the positions")
        current = client.get_mesh().current
        if np.abs(mine - current).max() > 1e-12 * max(1.0, np.abs(current).max()):
            failures.append("the solver's mesh differs from the server's (GetMesh)")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--server", help="address of a running ralign-server")
    where.add_argument("--start-server", metavar="BINARY",
                       help="start this ralign-server on a free loopback port, stop it at the end")
    ap.add_argument("--mesh", help="reference mesh file, parsed by the server (default: generated)")
    ap.add_argument("--frames", help="curve documents, one a line (default: generated)")
    args = ap.parse_args()

    try:
        ralign = import_ralign()
    except ImportError as e:
        print(f"skipped: {e} (Debian: python3-grpcio python3-protobuf; build client/python)")
        return SKIP

    docs = ralign.read_frames(args.frames) if args.frames else pitching_frames()
    if args.mesh:
        mesh = args.mesh
    else:
        xyz, tris = plane_grid()
        mesh = (np.reshape(xyz, (-1, 3)), np.reshape(tris, (-1, 3)))
    failures = []
    server = ralign.LocalServer(args.start_server) if args.start_server else None
    try:
        failures += track(ralign, server.address if server else args.server, mesh, docs)
    except ralign.ClientError as e:
        failures.append(str(e))
    finally:
        if server:
            code = server.stop()
            if code != 0:
                failures.append(f"ralign-server exited with status {code}")
    for f in failures:
        print("FAILED", f)
    print(f"{len(docs)} steps, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
