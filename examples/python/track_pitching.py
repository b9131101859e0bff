#!/usr/bin/env python3
"""Streams a pitching NACA0012 profile to ralign-server and checks every step.

The paper's first application (section 5): a uniform plane mesh of 8364
right triangles, and a NACA0012 profile pitching nose-up about its quarter
chord from 0 to 30 degrees and back, one degree a step (61 steps). Each step
is one frame of a Track stream (explicit coupling: frame k is window k).

Checks, for every step: status ALIGNED, no inverted triangle, and applying
the step's displacements to the committed mesh reproduces the positions the
server reports (1e-12 relative); at the end, the applied mesh equals the
server's (GetMesh). Exit status 0 when all hold, 1 otherwise, 2 for bad
usage, 77 when grpcio or protoc is missing.

    track_pitching.py --server 127.0.0.1:50051 [--mesh grid.msh] [--frames pitching.jsonl]
    track_pitching.py --start-server build/server/ralign-server

Without --mesh and --frames the script makes both itself (the same grid and
motion as shared/bench/naca0012). Python stubs are generated at run time from
proto/ with protoc and /usr/bin/grpc_python_plugin.
"""

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


def generate_stubs(proto_dir, protoc, plugin, out_dir):
    """ralign/v1/ralign.proto -> ralign_pb2.py and ralign_pb2_grpc.py under out_dir."""
    subprocess.run(
        [protoc, f"--proto_path={proto_dir}", f"--python_out={out_dir}",
         f"--grpc_python_out={out_dir}", f"--plugin=protoc-gen-grpc_python={plugin}",
         os.path.join(proto_dir, "ralign", "v1", "ralign.proto")],
        check=True)
    sys.path.insert(0, out_dir)
    from ralign.v1 import ralign_pb2, ralign_pb2_grpc  # noqa: E402 (generated just now)
    return ralign_pb2, ralign_pb2_grpc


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


def curve_set(pb, doc):
    cs = pb.CurveSet()
    for c in doc["curves"]:
        cs.curves.add(id=c["id"], xy=[v for p in c["points"] for v in p],
                      closed=c.get("closed", False), corners=c.get("corners", []),
                      prescribed=c.get("prescribed", []))
    return cs


def relative_difference(a, b):
    if len(a) != len(b):
        return math.inf
    scale = max([1.0] + [abs(v) for v in b])
    return max([0.0] + [abs(x - y) for x, y in zip(a, b)]) / scale


def start_server(binary, state_dir):
    proc = subprocess.Popen([binary, "--listen", "127.0.0.1:0", "--log-level", "warn",
                             "--state-dir", state_dir],
                            stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if not line.startswith("listening on "):
        proc.kill()
        raise RuntimeError(f"{binary} did not print its address: {line!r}")
    return proc, line.split()[-1]


def track(pb, pb_grpc, address, mesh_path, docs):
    import grpc
    failures = []
    opts = [("grpc.max_send_message_length", 256 << 20),
            ("grpc.max_receive_message_length", 256 << 20)]
    with grpc.insecure_channel(address, options=opts) as channel:
        stub = pb_grpc.AlignmentServiceStub(channel)
        if mesh_path:
            with open(mesh_path, "rb") as f:
                request = pb.CreateSessionRequest(file=pb.MeshFile(
                    content=f.read(), format=os.path.splitext(mesh_path)[1][1:],
                    name=os.path.basename(mesh_path)))
        else:
            xyz, tris = plane_grid()
            request = pb.CreateSessionRequest(mesh=pb.Mesh(node_xyz=xyz, triangles=tris))
        created = stub.CreateSession(request, timeout=60)
        sid = created.session_id
        s = created.summary
        print(f"session {sid}: {s.nodes} nodes, {s.triangles} triangles, "
              f"quality min {s.min_quality:.3f} mean {s.mean_quality:.3f}")

        base = list(stub.GetMesh(pb.GetMeshRequest(session_id=sid), timeout=60).reference_xyz)
        pending = None

        def frames():
            for k, doc in enumerate(docs):
                yield pb.Frame(session_id=sid if k == 0 else "", window=k,
                               time=doc.get("time", 0.0), curves=curve_set(pb, doc),
                               include_positions=True)

        for k, r in enumerate(stub.Track(frames(), timeout=600)):
            if pending is not None:  # window k committed window k-1's aligned result
                base = pending
                pending = None
            applied = list(base)
            for n, node in enumerate(r.moved_nodes):
                for c in range(3):
                    applied[3 * node + c] += r.displacement[3 * n + c]
            status = pb.StepResult.Status.Name(r.status)
            q = r.report.quality_after
            print(f"step {k:2d}: {status:10s} {len(r.moved_nodes):5d} moved, quality min "
                  f"{q.min:.3f} mean {q.mean:.3f}, {r.report.compute_seconds * 1e3:.0f} ms")
            if r.status != pb.StepResult.ALIGNED:
                failures.append(f"step {k}: {status} {r.message}")
            if q.inverted:
                failures.append(f"step {k}: {q.inverted} inverted triangles")
            if relative_difference(applied, list(r.positions)) > 1e-12:
                failures.append(f"step {k}: applied deltas differ from the positions")
            if r.status == pb.StepResult.ALIGNED:
                pending = applied
        final = pending if pending is not None else base
        current = list(stub.GetMesh(pb.GetMeshRequest(session_id=sid), timeout=60).current_xyz)
        if relative_difference(final, current) > 1e-12:
            failures.append("the applied mesh differs from the server's (GetMesh)")
        stub.CloseSession(pb.CloseSessionRequest(session_id=sid), timeout=60)
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--server", help="address of a running ralign-server")
    where.add_argument("--start-server", metavar="BINARY",
                       help="start this ralign-server on a free loopback port, stop it at the end")
    ap.add_argument("--mesh", help="reference mesh file, sent as bytes (default: generated)")
    ap.add_argument("--frames", help="curve documents, one a line (default: generated)")
    ap.add_argument("--proto-dir", default=os.path.join(HERE, "..", "..", "proto"))
    ap.add_argument("--protoc", default="protoc")
    ap.add_argument("--plugin", default="/usr/bin/grpc_python_plugin")
    args = ap.parse_args()

    try:
        import grpc  # noqa: F401
    except ImportError:
        print("skipped: python3 has no grpc module (Debian: python3-grpcio)")
        return SKIP
    if not shutil.which(args.protoc) or not os.path.exists(args.plugin):
        print(f"skipped: need {args.protoc} and {args.plugin}")
        return SKIP

    if args.frames:
        with open(args.frames) as f:
            docs = [json.loads(line) for line in f if line.strip()]
    else:
        docs = pitching_frames()

    import grpc
    failures = []
    with tempfile.TemporaryDirectory(prefix="ralign_py_") as tmp:
        pb, pb_grpc = generate_stubs(os.path.abspath(args.proto_dir), args.protoc, args.plugin, tmp)
        state_dir = os.path.join(tmp, "state")  # the server's sessions, gone with tmp
        server, address = (start_server(args.start_server, state_dir) if args.start_server
                           else (None, args.server))
        try:
            failures += track(pb, pb_grpc, address, args.mesh, docs)
        except grpc.RpcError as e:
            failures.append(f"RPC failed: {e.code().name}: {e.details()}")
        finally:
            if server:
                server.send_signal(signal.SIGTERM)
                code = server.wait(timeout=30)
                if code != 0:
                    failures.append(f"ralign-server exited with status {code}")
    for f in failures:
        print("FAILED", f)
    print(f"{len(docs)} steps, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
