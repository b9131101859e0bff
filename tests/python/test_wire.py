"""ralign.wire: packed arrays of a serialized StepResult read straight into numpy, against the
protobuf runtime's own reading."""

import unittest

import numpy as np

from ralign import wire
from ralign.v1 import ralign_pb2 as pb


class WireTest(unittest.TestCase):

    def test_varints_of_every_length_and_doubles(self):
        nodes = [0, 1, 127, 128, 300, 16383, 16384, 2**21, 2**28 + 5, 2**31 - 1]
        rng = np.random.default_rng(7)
        r = pb.StepResult(window=3, iteration=2, status=pb.StepResult.ALIGNED, message="m",
                          moved_nodes=nodes, displacement=rng.normal(size=3 * len(nodes)).tolist(),
                          positions=[1.5, -2.25], session_window=3, time=0.5)
        r.report.iterations = 4
        r.report.curves.add(id="c", nodes=[5, 600, 70000])  # a nested packed field, not ours
        raw = r.SerializeToString()
        spans = wire.length_delimited(raw, (5, 6, 9))
        np.testing.assert_array_equal(wire.int32s(raw, spans[5]), nodes)
        np.testing.assert_array_equal(wire.doubles(raw, spans[6]), np.array(r.displacement))
        np.testing.assert_array_equal(wire.doubles(raw, spans[9]), [1.5, -2.25])

    def test_absent_fields_are_empty(self):
        raw = pb.StepResult(status=pb.StepResult.REJECTED, message="no").SerializeToString()
        spans = wire.length_delimited(raw, (5, 6))
        self.assertEqual(spans, {})
        self.assertEqual(wire.int32s(raw, spans.get(5)).shape, (0,))
        self.assertEqual(wire.doubles(raw, spans.get(6)).shape, (0,))

    def test_the_arrays_do_not_share_the_message(self):
        raw = bytearray(pb.StepResult(displacement=[1.0, 2.0, 3.0]).SerializeToString())
        values = wire.doubles(bytes(raw), wire.length_delimited(bytes(raw), (6,))[6])
        values[0] = 9.0  # writable, a copy
        self.assertEqual(values.tolist(), [9.0, 2.0, 3.0])


if __name__ == "__main__":
    unittest.main()
