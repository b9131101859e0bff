"""The options' one check (the core's validate): the same bad values are refused by the ralign
command, by the server (its own answer, through the generated stub) and by the Python client,
in the same words."""

import os
import subprocess
import tempfile
import unittest
from dataclasses import fields

import grpc

import ralign
from ralign.v1 import ralign_pb2 as pb
from ralign.v1 import ralign_pb2_grpc as pb_grpc
from support import ServerTest, grid

# (options, the same as ralign's flags, the words every front end says)
BAD = [
    ({"epsilon": 1.5}, ["--epsilon", "1.5"], "epsilon must be in (0, 1), got 1.5"),
    ({"epsilon": -0.25}, ["--epsilon", "-0.25"], "epsilon must be in (0, 1), got -0.25"),
    ({"n": 9}, ["--n", "9"], "n must be an integer from 1 to 8, got 9"),
    ({"max_iterations": -3}, ["--max-iterations", "-3"],
     "max_iterations must be a positive integer, got -3"),
    ({"min_quality": 1.0}, ["--min-quality", "1"], "min_quality must be in [0, 1), got 1"),
    ({"relax_reference": True, "target": "reference"}, ["--relax-reference", "--target", "reference"],
     "relax_reference needs target ideal"),
]


def mesh_message():
    nodes, triangles = grid(2)
    return pb.Mesh(node_xyz=[c for p in nodes for c in (p[0], p[1], 0.0)],
                   triangles=triangles.ravel().tolist())


class OptionFieldsTest(unittest.TestCase):

    def test_the_dataclass_names_every_field_of_the_protocol(self):
        self.assertEqual({f.name for f in fields(ralign.AlignOptions)},
                         set(pb.Options.DESCRIPTOR.fields_by_name))


class SameWordsTest(ServerTest):

    def refusal_of_the_command(self, flags):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([os.environ["RALIGN_CLI"], "align", "--mesh", "m.msh", "--curves",
                                "c.json", "--out", os.path.join(d, "o.vtu"), *flags],
                               capture_output=True, text=True, cwd=d, timeout=60)
        self.assertEqual(r.returncode, 2, r.stderr)
        return r.stderr

    def refusal_of_the_server(self, options):
        with grpc.insecure_channel(self.address) as channel:
            stub = pb_grpc.AlignmentServiceStub(channel)
            request = pb.CreateSessionRequest(mesh=mesh_message(),
                                              options=ralign.AlignOptions(**options).to_proto())
            with self.assertRaises(grpc.RpcError) as caught:
                stub.CreateSession(request, timeout=30)
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        return caught.exception.details()

    def refusal_of_the_client(self, options):
        nodes, triangles = grid(2)
        client = self.client(options=ralign.AlignOptions(**options))
        with self.assertRaises(ralign.ClientError) as caught:
            client.open(mesh=(nodes, triangles))
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        return str(caught.exception)

    def test_every_front_end_refuses_the_same_values_in_the_same_words(self):
        for options, flags, words in BAD:
            with self.subTest(options=options):
                self.assertIn(words, self.refusal_of_the_command(flags))
                self.assertIn(words, self.refusal_of_the_server(options))
                self.assertIn(words, self.refusal_of_the_client(options))


if __name__ == "__main__":
    unittest.main()
