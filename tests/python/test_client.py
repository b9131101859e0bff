"""ralign.Client against the real ralign-server: sessions, steps, windows, refusals."""

import json
import os
import tempfile
import unittest
import urllib.request

import grpc
import numpy as np

import ralign
from ralign.v1 import ralign_pb2 as pb
from ralign.v1 import ralign_pb2_grpc as pb_grpc
from support import ServerTest, circle, grid


def raw_get_mesh(address, session_id):
    """GetMesh through the generated stub alone: the server's own answer."""
    with grpc.insecure_channel(address) as channel:
        stub = pb_grpc.AlignmentServiceStub(channel)
        return stub.GetMesh(pb.GetMeshRequest(session_id=session_id), timeout=30)


class OpenTest(ServerTest):

    def test_arrays_with_two_coordinates(self):
        nodes, triangles = grid(8)
        client = self.client()
        info = client.open(mesh=(nodes, triangles))
        self.assertEqual((info.nodes, info.triangles, info.inverted, info.flipped), (81, 128, 0, 0))
        self.assertAlmostEqual(info.min_quality, np.sqrt(3) / 2, places=12)  # right triangles
        self.assertEqual(len(info.id), 32)
        self.assertEqual(client.session_id, info.id)
        self.assertEqual(client.reference.shape, (81, 3))
        np.testing.assert_array_equal(client.reference[:, :2], nodes)
        np.testing.assert_array_equal(client.reference[:, 2], 0)
        np.testing.assert_array_equal(client.base, client.reference)
        self.assertIsNone(client.window)

    def test_file_is_parsed_by_the_server(self):
        nodes, triangles = grid(6)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "grid.off")
            with open(path, "w") as f:
                f.write(f"OFF\n{len(nodes)} {len(triangles)} 0\n")
                f.writelines(f"{x!r} {y!r} 0\n" for x, y in nodes)
                f.writelines(f"3 {a} {b} {c}\n" for a, b, c in triangles)
            client = self.client()
            info = client.open(mesh=path)
        self.assertEqual((info.nodes, info.triangles), (49, 72))
        np.testing.assert_array_equal(client.reference[:, :2], nodes)
        np.testing.assert_array_equal(client.triangles, triangles)
        self.assertTrue(client.advance(circle(radius=0.25)).aligned)

    def test_a_mesh_the_server_refuses_is_bad_input(self):
        nodes, triangles = grid(4)
        triangles[3, 1] = 999
        with self.assertRaises(ralign.ClientError) as caught:
            self.client().open(mesh=(nodes, triangles))
        self.assertTrue(caught.exception.bad_input)
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("999", str(caught.exception))

    def test_arrays_of_the_wrong_shape_are_refused_here(self):
        nodes, triangles = grid(4)
        with self.assertRaisesRegex(ValueError, "nodes have shape"):
            self.client().open(mesh=(nodes.ravel(), triangles))
        with self.assertRaisesRegex(ValueError, "triangles have shape"):
            self.client().open(mesh=(nodes, triangles.astype(float)))

    def test_options_reach_the_server(self):
        with self.assertRaises(ralign.ClientError) as caught:
            self.client(options=ralign.AlignOptions(epsilon=2.0)).open(mesh=grid(4))
        self.assertTrue(caught.exception.bad_input)
        self.assertIn("epsilon", str(caught.exception))

    def test_mesh_motion_options_reach_the_server(self):
        options = ralign.AlignOptions(smoothing="global", target="reference", chain="reference")
        proto = options.to_proto()
        self.assertEqual((proto.smoothing, proto.target, proto.chain),
                         (pb.Options.GLOBAL, pb.Options.REFERENCE, pb.Options.REFERENCE_CHAIN))
        with self.assertRaisesRegex(ValueError, "smoothing"):
            ralign.AlignOptions(smoothing="everywhere").to_proto()
        self.assertTrue(ralign.AlignOptions(relax_reference=True).to_proto().relax_reference)
        self.assertFalse(options.to_proto().relax_reference)
        client = self.client(options=options)
        client.open(mesh=grid(16))
        self.assertTrue(client.advance(circle(radius=0.25)).aligned)
        step = client.advance(circle(cx=0.52, radius=0.25))
        self.assertTrue(step.aligned)
        # The motion figures: the curve moved 0.02; the largest node move is
        # the largest displacement the step returned.
        self.assertAlmostEqual(step.report.largest_curve_move, 0.02, places=9)
        self.assertAlmostEqual(step.report.largest_node_move,
                               np.linalg.norm(step.displacement, axis=1).max(), places=9)
        self.assertAlmostEqual(step.report.motion_ratio,
                               step.report.largest_node_move / 0.02, places=6)
        # The global phase's run, as the server reports it.
        self.assertEqual(step.report.global_phase.end, "converged")
        self.assertGreater(step.report.global_phase.newton_steps, 0)
        self.assertLess(step.report.global_phase.energy_after,
                        step.report.global_phase.energy_before)
        local = self.client()
        local.open(mesh=grid(16))
        self.assertEqual(local.advance(circle(radius=0.25)).report.global_phase.end, "not_run")

    def test_an_unreachable_server(self):
        with ralign.LocalServer() as gone:
            address = gone.address
        client = ralign.Client(address, deadline=1.0, retries=1, retry_backoff=0.05)
        with self.assertRaises(ralign.ClientError) as caught:
            client.open(mesh=grid(4))
        self.assertTrue(caught.exception.unreachable)
        self.assertEqual(client.reconnects, 1)


class StepTest(ServerTest):

    def setUp(self):
        self.nodes, self.triangles = grid(24)
        self.c = self.client()
        self.c.open(mesh=(self.nodes, self.triangles))

    def test_explicit_coupling_steps_from_the_previous_step(self):
        reference = self.c.reference.copy()
        total = np.zeros_like(reference)
        previous = None
        for k in range(4):
            step = self.c.advance(circle(cx=0.5 + 0.01 * k), time=0.1 * k)
            self.assertAligned(step)
            self.assertEqual((step.window, step.iteration, step.time), (k, 0, 0.1 * k))
            self.assertEqual(self.c.window, k)
            self.assertEqual(step.positions.shape, (len(self.nodes), 3))
            self.assertEqual(step.positions.dtype, np.float64)
            if previous is not None:  # the base is the previous step's aligned mesh
                np.testing.assert_array_equal(self.c.base, previous)
            np.testing.assert_allclose(step.positions - self.c.base, step.displacement, atol=1e-15)
            moved = np.flatnonzero(np.any(step.displacement != 0, axis=1))
            np.testing.assert_array_equal(step.moved, moved)
            self.assertGreater(len(step.moved), 0)
            total += step.displacement
            previous = step.positions
        np.testing.assert_allclose(reference + total, previous, atol=1e-12)

    def test_a_steps_arrays_are_the_callers_own(self):
        step = self.c.advance(circle())
        kept = step.positions.copy()
        step.positions[:] = 0      # the solver moves its own copy about
        step.displacement[:] = 1
        np.testing.assert_array_equal(self.c.get_mesh().current, kept)
        following = self.c.advance(circle(cx=0.51))
        np.testing.assert_array_equal(self.c.base, kept)
        np.testing.assert_allclose(following.positions - kept, following.displacement, atol=1e-15)
        with self.assertRaises(ValueError):
            self.c.base[0, 0] = 1.0  # the client's state is read-only

    def test_on_curve_nodes_sit_on_the_curve(self):
        step = self.c.advance(circle(cx=0.52, cy=0.47, radius=0.31))
        self.assertAligned(step)
        (curve,) = step.report.curves
        self.assertEqual(curve.id, "circle")
        self.assertEqual(curve.nodes_on_curve, len(curve.nodes))
        self.assertGreater(curve.nodes_on_curve, 20)
        self.assertAlmostEqual(curve.length, 2 * np.pi * 0.31, places=3)
        self.assertEqual(curve.gaps, [])
        r = np.hypot(step.positions[curve.nodes, 0] - 0.52, step.positions[curve.nodes, 1] - 0.47)
        np.testing.assert_allclose(r, 0.31, atol=1e-4)  # the spline through 48 points
        q = step.report.quality_after
        self.assertEqual((q.count, q.inverted), (len(self.triangles), 0))
        self.assertEqual(sum(q.histogram), q.count)
        self.assertGreater(q.min, 0.3)
        self.assertGreater(step.report.compute_seconds, 0)

    def test_iterations_of_a_window_start_from_its_base(self):
        first = self.c.advance(circle(radius=0.28), window=5, iteration=0)
        second = self.c.advance(circle(radius=0.30), window=5, iteration=1)
        self.assertAligned(first)
        self.assertAligned(second)
        self.assertEqual((second.window, second.iteration), (5, 1))
        np.testing.assert_array_equal(self.c.base, self.c.reference)  # window 5 not committed
        np.testing.assert_allclose(second.positions - self.c.reference, second.displacement, atol=1e-15)
        mesh = self.c.get_mesh()
        self.assertEqual((mesh.window, mesh.has_pending), (5, True))
        np.testing.assert_array_equal(mesh.current, second.positions)
        np.testing.assert_array_equal(mesh.committed, self.c.reference)
        # Window 6 commits window 5's last aligned iteration.
        third = self.c.advance(circle(radius=0.30, cx=0.51), window=6)
        self.assertAligned(third)
        np.testing.assert_array_equal(self.c.base, second.positions)
        np.testing.assert_array_equal(self.c.get_mesh().committed, second.positions)

    def test_get_mesh_is_the_servers_view(self):
        step = self.c.advance(circle())
        mesh = self.c.get_mesh()
        np.testing.assert_array_equal(mesh.current, step.positions)
        np.testing.assert_array_equal(mesh.reference, self.c.reference)
        self.assertEqual(mesh.triangles.shape, self.triangles.shape)
        raw = raw_get_mesh(self.address, self.c.session_id)
        np.testing.assert_array_equal(mesh.current.ravel(), np.array(raw.current_xyz))

    def test_curves_the_server_refuses_leave_the_session_unchanged(self):
        self.assertAligned(self.c.advance(circle()))
        good = self.c.advance(circle(cx=0.505))  # window 1
        self.assertAligned(good)
        outside = self.c.advance(circle(cx=1.2))
        self.assertEqual(outside.status, ralign.Status.REJECTED)
        self.assertIn("circle", outside.message)
        np.testing.assert_array_equal(outside.positions, self.c.base)
        np.testing.assert_array_equal(outside.displacement, 0)
        self.assertEqual(len(outside.moved), 0)
        one_point = self.c.advance({"curves": [{"id": "dot", "points": [[0.5, 0.5]]}]})
        self.assertEqual(one_point.status, ralign.Status.REJECTED)
        self.assertIn("dot", one_point.message)
        lower = self.c.advance(circle(), window=0)
        self.assertEqual(lower.status, ralign.Status.REJECTED)
        self.assertEqual(self.c.window, 1)
        np.testing.assert_array_equal(self.c.get_mesh().current, good.positions)
        self.assertAligned(self.c.advance(circle(cx=0.51)))

    def test_wrong_types_are_refused_before_a_call(self):
        with self.assertRaisesRegex(ralign.CurveError, "curve 'c': missing \"points\""):
            self.c.advance({"curves": [{"id": "c"}]})
        self.assertIsNone(self.c.window)

    def test_a_path_a_dict_and_a_list_give_the_same_step(self):
        doc = circle(cx=0.49)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "circle.json")
            with open(path, "w") as f:
                json.dump(doc, f)
            by_path = self.c.advance(path, window=0, iteration=0)
        by_dict = self.c.advance(doc, window=0, iteration=1)
        by_list = self.c.advance(doc["curves"], window=0, iteration=2)
        np.testing.assert_array_equal(by_path.positions, by_dict.positions)
        np.testing.assert_array_equal(by_list.positions, by_dict.positions)

    def test_reset_goes_back_to_the_reference(self):
        self.c.advance(circle())
        self.c.advance(circle(cx=0.51))
        self.c.reset()
        self.assertIsNone(self.c.window)
        np.testing.assert_array_equal(self.c.base, self.c.reference)
        mesh = self.c.get_mesh()
        self.assertIsNone(mesh.window)
        np.testing.assert_array_equal(mesh.current, self.c.reference)
        step = self.c.advance(circle())
        self.assertEqual(step.window, 0)
        self.assertAligned(step)

    def test_close_ends_the_session(self):
        session = self.c.session_id
        self.c.close()
        self.assertEqual(self.c.session_id, "")
        with self.assertRaises(ralign.ClientError) as caught:
            self.c.advance(circle())
        self.assertEqual(caught.exception.code, grpc.StatusCode.FAILED_PRECONDITION)
        with self.assertRaises(grpc.RpcError) as raw:
            raw_get_mesh(self.address, session)
        self.assertEqual(raw.exception.code(), grpc.StatusCode.NOT_FOUND)
        self.c.open(mesh=(self.nodes, self.triangles))  # the same client opens another
        self.assertAligned(self.c.advance(circle()))

    def test_leaving_the_with_block_closes_the_session(self):
        with ralign.Client(self.address) as c:
            c.open(mesh=grid(6))
            session = c.session_id
        with self.assertRaises(grpc.RpcError) as raw:
            raw_get_mesh(self.address, session)
        self.assertEqual(raw.exception.code(), grpc.StatusCode.NOT_FOUND)





class SessionHeaderTest(ServerTest):
    """Every call of a session names it in the x-ralign-session header, which a proxy in front
    of several replicas routes by (docs/scale-out.md): the server counts the calls that came
    without it."""

    server_args = ("--metrics-listen", "127.0.0.1:0")

    def unrouted(self):
        with urllib.request.urlopen(f"http://{self.server.metrics_address}/metrics", timeout=10) as r:
            for line in r.read().decode().splitlines():
                if line.startswith("ralign_unrouted_calls_total "):
                    return float(line.split()[1])
        self.fail("no ralign_unrouted_calls_total in /metrics")

    def test_every_call_of_the_client_carries_the_session(self):
        before = self.unrouted()
        with ralign.Client(self.address) as client:
            info = client.open(mesh=grid(8))
            self.assertEqual(len(client.session_id), 32)   # the client's own id
            self.assertEqual(info.nodes, 81)
            client.advance(circle(radius=0.25))
            client.get_mesh()
            client.reset()
        self.assertEqual(self.unrouted(), before)
        with grpc.insecure_channel(self.address) as channel:   # a bare stub sends none
            stub = pb_grpc.AlignmentServiceStub(channel)
            with self.assertRaises(grpc.RpcError):
                stub.GetMesh(pb.GetMeshRequest(session_id="f" * 32), timeout=30)
        self.assertEqual(self.unrouted(), before + 1)



if __name__ == "__main__":
    unittest.main()
