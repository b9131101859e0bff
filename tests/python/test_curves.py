"""Curve documents in every form the client takes, and the errors that name what is wrong."""

import json
import os
import tempfile
import unittest

import numpy as np

import ralign
from ralign import CurveError, curve_set

SQUARE = [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8]]


def one(**fields):
    return {"curves": [{"id": "c", "points": SQUARE, **fields}]}


class FormsTest(unittest.TestCase):

    def test_document_list_and_numpy_points_give_the_same_message(self):
        doc = one(closed=True, corners=[0, 1, 2, 3], prescribed=[2])
        expected = curve_set(doc).SerializeToString()
        self.assertEqual(curve_set(doc["curves"]).SerializeToString(), expected)
        as_array = {"curves": [dict(doc["curves"][0], points=np.array(SQUARE))]}
        self.assertEqual(curve_set(as_array).SerializeToString(), expected)
        with_z = {"curves": [dict(doc["curves"][0], points=[p + [1.0] for p in SQUARE])]}
        self.assertEqual(curve_set(with_z).SerializeToString(), expected)

    def test_fields(self):
        (c,) = curve_set(one(closed=True, corners=[1], prescribed=[0, 2])).curves
        self.assertEqual(c.id, "c")
        self.assertEqual(list(c.xy), [v for p in SQUARE for v in p])
        self.assertTrue(c.closed)
        self.assertEqual((list(c.corners), list(c.prescribed)), ([1], [0, 2]))
        self.assertFalse(c.HasField("plane"))

    def test_planes_of_the_document_and_of_a_curve(self):
        doc = one(plane={"origin": [0, 0, 1], "normal": [0, 1, 1]})
        doc["plane"] = {"normal": [1, 0, 0]}
        message = curve_set(doc)
        self.assertEqual((list(message.plane.origin), list(message.plane.normal)), ([0, 0, 0], [1, 0, 0]))
        plane = message.curves[0].plane
        self.assertEqual((list(plane.origin), list(plane.normal)), ([0, 0, 1], [0, 1, 1]))

    def test_files_and_streams(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "doc.json")
            with open(path, "w") as f:
                json.dump(one(closed=True), f)
            self.assertEqual(curve_set(path).SerializeToString(),
                             curve_set(one(closed=True)).SerializeToString())
            self.assertEqual(ralign.load_curves(path), one(closed=True))
            stream = os.path.join(tmp, "frames.jsonl")
            with open(stream, "w") as f:
                f.write(json.dumps(dict(one(), step=0)) + "\n\n" + json.dumps(dict(one(), step=1)) + "\n")
            self.assertEqual([d["step"] for d in ralign.read_frames(stream)], [0, 1])

    def test_the_shared_naca0012_document(self):
        shared = os.environ.get("RALIGN_SHARED_DIR", "")
        path = os.path.join(shared, "bench", "naca0012", "naca0012_aoa30.json")
        if not os.path.exists(path):
            self.skipTest(f"no {path} (RALIGN_SHARED_DIR)")
        (c,) = curve_set(path).curves
        self.assertEqual((c.id, len(c.xy), c.closed), ("naca0012", 72, True))
        self.assertEqual((list(c.corners), list(c.prescribed)), ([0], [18]))


class ErrorsTest(unittest.TestCase):
    """Each message names the source, the curve (by id, or by index) and the field."""

    def assertRefused(self, curves, message):
        with self.assertRaises(CurveError) as caught:
            curve_set(curves)
        self.assertEqual(str(caught.exception), message)

    def test_documents(self):
        self.assertRefused({"curve": []}, 'curves: missing "curves"')
        self.assertRefused({"curves": 3}, "curves: the curves are not a list")
        self.assertRefused([7], "curves: curve 0 is not an object")

    def test_curves(self):
        self.assertRefused([{"id": "a", "points": SQUARE}, {"points": "abc"}],
                           "curves: curve 1: points is not an array")
        self.assertRefused([{"id": 3, "points": SQUARE}], "curves: curve 0: id is not a string")
        self.assertRefused([{"id": "w"}], 'curves: curve \'w\': missing "points"')
        self.assertRefused(one(closed="yes"), "curves: curve 'c': closed is not true or false")

    def test_points(self):
        self.assertRefused([{"id": "w", "points": [[0, 0], [1]]}],
                           "curves: curve 'w' point 1: has 1 coordinates, expected [x, y] or [x, y, z]")
        self.assertRefused([{"id": "w", "points": [[0, 0], [1, "2"]]}],
                           "curves: curve 'w' point 1: y is not a number")
        self.assertRefused([{"id": "w", "points": [[True, 0], [1, 2]]}],
                           "curves: curve 'w' point 0: x is not a number")
        self.assertRefused([{"id": "w", "points": [3, 4]}], "curves: curve 'w' point 0: not an array [x, y]")

    def test_indices(self):
        self.assertRefused(one(corners=[0, 1.0]), "curves: curve 'c': corners[1] is not an integer")
        self.assertRefused(one(prescribed=[2**31]), "curves: curve 'c': prescribed[0] = 2147483648 is out of range")
        self.assertRefused(one(corners=5), "curves: curve 'c': corners is not an array of point indices")

    def test_planes(self):
        self.assertRefused(one(plane=[0, 0, 1]), "curves: curve 'c': plane is not an object with origin and normal")
        self.assertRefused(one(plane={"normal": [0, 0]}), "curves: curve 'c': plane normal is not 3 numbers")
        self.assertRefused(one(plane={"normal": [0, 0, 0]}), "curves: curve 'c': plane normal is zero or not finite")

    def test_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "none.json")
            with self.assertRaisesRegex(CurveError, f"cannot open {missing}"):
                curve_set(missing)
            bad = os.path.join(tmp, "bad.json")
            with open(bad, "w") as f:
                f.write('{"curves": [\n  {"id": "c", "points": [[0, 0] [1, 1]]}]}')
            with self.assertRaisesRegex(CurveError, f"{bad}: invalid JSON at line 2 column"):
                curve_set(bad)
            wrong = os.path.join(tmp, "wrong.json")
            with open(wrong, "w") as f:
                json.dump(one(closed=1), f)
            with self.assertRaisesRegex(CurveError, f"{wrong}: curve 'c': closed is not true or false"):
                ralign.load_curves(wrong)
            stream = os.path.join(tmp, "frames.jsonl")
            with open(stream, "w") as f:
                f.write(json.dumps(one()) + "\n" + json.dumps(one()) + "\n" + '{"curves": [{}]}\n')
            with self.assertRaisesRegex(CurveError, f'{stream}:3: curve 0: missing "points"'):
                ralign.read_frames(stream)


if __name__ == "__main__":
    unittest.main()
