#!/usr/bin/env python3
"""One time step through the service from Python, as a solver sees it: ralign.Client.advance()
against a real ralign-server on 127.0.0.1, the pitching NACA0012 (sharp trailing edge, one
degree a step) on the paper's 8,364-triangle grid. The Python twin of ralign_bench_service.

    bench/python_roundtrip.py [--server-binary build/server/ralign-server] [--steps 240]

Prints, per step (median and 90th percentile): the round trip of Client.advance (curves to
message, the Align call, the answer to dense numpy arrays and dataclasses), the server's
compute time, the bare Align call through the generated stub on the same frames, in
alternate blocks (what gRPC Python itself costs), and the module's own Python work (advance
with the call answered from a recorded answer).
Needs the module on PYTHONPATH (build/client/python) or installed.
"""

import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "examples", "python"))
import track_pitching  # noqa: E402  (the grid and the frames of the pitching case)


def percentiles(seconds):
    ms = 1e3 * np.array(seconds)
    return f"median {np.median(ms):5.2f} ms, p90 {np.percentile(ms, 90):5.2f} ms"


def alternating_blocks(ralign, address, mesh, frames, steps):
    """The frames in blocks of 60 steps, alternately through Client.advance on one session and
    as bare Align calls through the generated stub (messages made beforehand, no module in
    the loop) on another, so that both see the same machine. (Alternating call by call
    makes both slower: the server's caches then hold two sessions.)"""
    import grpc
    from ralign.v1 import ralign_pb2 as pb
    from ralign.v1 import ralign_pb2_grpc as pb_grpc
    requests = [pb.AlignRequest(curves=ralign.curve_set(doc)) for doc in frames]
    block = len(frames) - 1
    times, bare, compute, aligned = [], [], [], 0
    with ralign.Client(address) as client, grpc.insecure_channel(address) as channel:
        stub = pb_grpc.AlignmentServiceStub(channel)
        nodes, triangles = mesh
        client.open(mesh=mesh)
        client.advance(frames[0])
        session = stub.CreateSession(pb.CreateSessionRequest(mesh=pb.Mesh(
            node_xyz=nodes.ravel().tolist(), triangles=triangles.ravel().tolist()))).session_id
        requests[0].session_id, requests[0].window = session, 0
        stub.Align(requests[0], timeout=60)
        for first in range(0, steps, block):
            for k in range(first, min(first + block, steps)):
                start = time.perf_counter()
                step = client.advance(frames[1 + k % block])
                times.append(time.perf_counter() - start)
                compute.append(step.report.compute_seconds)
                aligned += step.aligned
            for k in range(first, min(first + block, steps)):
                request = requests[1 + k % block]
                request.session_id, request.window = session, k + 1
                start = time.perf_counter()
                stub.Align(request, timeout=60)
                bare.append(time.perf_counter() - start)
        stub.CloseSession(pb.CloseSessionRequest(session_id=session))
    return times, bare, compute, aligned


def own_work(ralign, address, mesh, frames, repeat=200):
    """Client.advance with its Align call answered from a recorded answer: the module's own
    Python work a step (curves to message, answer to arrays and dataclasses). Reaches into
    the client's method table, which only a benchmark should do."""
    from ralign.v1 import ralign_pb2 as pb
    with ralign.Client(address) as client:
        client.open(mesh=mesh)
        client.advance(frames[0])
        answer = client._methods["Align"](
            pb.AlignRequest(session_id=client.session_id, window=1, curves=ralign.curve_set(frames[1])),
            timeout=60, metadata=())
        client._methods["Align"] = lambda request, timeout, metadata: answer
        times = []
        for window in range(2, repeat + 2):
            start = time.perf_counter()
            client.advance(frames[1], window=window)
            times.append(time.perf_counter() - start)
        client._methods["Align"] = None
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--server-binary", default=os.path.join(REPO, "build", "server", "ralign-server"))
    ap.add_argument("--steps", type=int, default=240)
    args = ap.parse_args()
    ralign = track_pitching.import_ralign()
    xyz, tris = track_pitching.plane_grid()
    mesh = (np.reshape(xyz, (-1, 3)), np.reshape(tris, (-1, 3)))
    frames = track_pitching.pitching_frames()
    with ralign.LocalServer(args.server_binary) as server:
        times, bare, compute, aligned = alternating_blocks(ralign, server.address, mesh, frames,
                                                          args.steps)
        own = own_work(ralign, server.address, mesh, frames)
    print(f"NACA0012 pitching, {len(mesh[1])} triangles, {args.steps} steps on loopback, "
          f"{aligned} aligned")
    print(f"  Client.advance round trip  {percentiles(times)}")
    print(f"  server compute             {percentiles(compute)}")
    print(f"  bare Align (stub)          {percentiles(bare)}")
    print(f"  the module's share         {1e3 * (np.median(times) - np.median(bare)):5.2f} ms "
          "(median advance - median bare call)")
    print(f"  the module's own work      {percentiles(own)} (the call answered from a recording)")
    return 0 if aligned == args.steps else 1


if __name__ == "__main__":
    sys.exit(main())
