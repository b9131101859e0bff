"""A lost session is created again and replayed; a lost connection is made again."""

import threading
import unittest

import grpc
import numpy as np

import ralign
from ralign.v1 import ralign_pb2 as pb
from ralign.v1 import ralign_pb2_grpc as pb_grpc
from support import ServerTest, circle, grid

FRAMES = [circle(cx=0.5 + 0.01 * k, radius=0.28) for k in range(5)]


def close_behind_its_back(address, session_id):
    with grpc.insecure_channel(address) as channel:
        pb_grpc.AlignmentServiceStub(channel).CloseSession(
            pb.CloseSessionRequest(session_id=session_id), timeout=30)


def undisturbed_run(address, mesh):
    """Every frame's positions, from a client nothing happens to."""
    with ralign.Client(address) as c:
        c.open(mesh=mesh)
        return [c.advance(f).positions for f in FRAMES]


class LostSessionTest(ServerTest):

    def test_a_closed_session_is_replayed_to_the_same_state(self):
        mesh = grid(20)
        expected = undisturbed_run(self.address, mesh)
        c = self.client()
        c.open(mesh=mesh)
        for k in range(3):
            c.advance(FRAMES[k])
        lost = c.session_id
        close_behind_its_back(self.address, lost)
        step = c.advance(FRAMES[3])
        self.assertAligned(step)
        self.assertEqual(c.replays, 1)
        self.assertNotEqual(c.session_id, lost)
        np.testing.assert_allclose(step.positions, expected[3], atol=1e-12)
        np.testing.assert_allclose(c.advance(FRAMES[4]).positions, expected[4], atol=1e-12)

    def test_the_pending_iteration_is_replayed_too(self):
        c = self.client()
        c.open(mesh=grid(20))
        c.advance(FRAMES[0])
        pending = c.advance(FRAMES[1]).positions  # window 1, pending
        close_behind_its_back(self.address, c.session_id)
        mesh = c.get_mesh()
        self.assertEqual(c.replays, 1)
        self.assertEqual((mesh.window, mesh.has_pending), (1, True))
        np.testing.assert_allclose(mesh.current, pending, atol=1e-12)

    def test_without_replay_the_loss_is_an_error(self):
        c = self.client(replay=False)
        c.open(mesh=grid(10))
        close_behind_its_back(self.address, c.session_id)
        with self.assertRaises(ralign.ClientError) as caught:
            c.advance(FRAMES[0])
        self.assertEqual(caught.exception.code, grpc.StatusCode.NOT_FOUND)

    def test_reset_of_a_lost_session_starts_a_new_one(self):
        c = self.client()
        c.open(mesh=grid(10))
        c.advance(FRAMES[0])
        close_behind_its_back(self.address, c.session_id)
        c.reset()
        self.assertIsNone(c.get_mesh().window)
        self.assertAligned(c.advance(FRAMES[0]))


class RestartTest(unittest.TestCase):
    """The server goes down after two steps and comes back on the same port."""

    def run_restart(self, delay):
        mesh = grid(20)
        first = ralign.LocalServer()
        try:
            expected = undisturbed_run(first.address, mesh)
            c = ralign.Client(first.address, retry_backoff=0.2, retries=4)
            c.open(mesh=mesh)
            c.advance(FRAMES[0])
            c.advance(FRAMES[1])
        finally:
            self.assertEqual(first.stop(), 0)
        servers = []
        later = threading.Timer(delay, lambda: servers.append(ralign.LocalServer(listen=first.address)))
        later.start()
        try:
            with c:
                step = c.advance(FRAMES[2])
        finally:
            later.join()
            for s in servers:
                self.assertEqual(s.stop(), 0)
        self.assertTrue(step.aligned, step.message)
        self.assertEqual(c.replays, 1)
        np.testing.assert_allclose(step.positions, expected[2], atol=1e-12)
        return c

    def test_back_at_once(self):
        self.run_restart(0.0)

    def test_back_after_a_while_the_client_reconnects(self):
        c = self.run_restart(0.5)
        self.assertGreaterEqual(c.reconnects, 1)


if __name__ == "__main__":
    unittest.main()
