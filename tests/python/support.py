"""What the Python client's tests share: meshes, curves and a real ralign-server on loopback
($RALIGN_SERVER, set by ctest), started on port 0 for each test class."""

import math
import unittest

import numpy as np

import ralign


def grid(n):
    """n x n squares over the unit square, each split along its lower-left to upper-right
    diagonal: nodes (#nodes, 2), triangles (#triangles, 3)."""
    x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    nodes = np.column_stack([x.ravel(), y.ravel()])
    a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    b, c, d = a + 1, a + n + 2, a + n + 1
    return nodes, np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])


def circle(cx=0.5, cy=0.5, radius=0.3, points=48, name="circle"):
    """A curve document: one closed curve through points on a circle."""
    t = 2 * math.pi * np.arange(points) / points
    xy = np.column_stack([cx + radius * np.cos(t), cy + radius * np.sin(t)])
    return {"curves": [{"id": name, "points": xy.tolist(), "closed": True}]}


class ServerTest(unittest.TestCase):
    """A test class with its own ralign-server (self.address) for all its tests."""

    server_args = ()

    @classmethod
    def setUpClass(cls):
        cls.server = ralign.LocalServer(args=cls.server_args)
        cls.address = cls.server.address

    @classmethod
    def tearDownClass(cls):
        code = cls.server.stop()
        if code != 0:
            raise AssertionError(f"ralign-server exited with status {code}")

    def client(self, **kwargs):
        c = ralign.Client(self.address, **kwargs)
        self.addCleanup(c.__exit__, None, None, None)
        return c

    def assertAligned(self, step):
        self.assertTrue(step.aligned, f"{step.status.value}: {step.message}")
        self.assertEqual(step.report.quality_after.inverted, 0)
        self.assertEqual(step.report.coverage, 1.0)
