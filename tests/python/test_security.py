"""Bearer tokens and TLS, against a server that requires them (certificates made by openssl)."""

import os
import shutil
import subprocess
import tempfile
import unittest

import grpc

import ralign
from ralign.v1 import ralign_pb2 as pb
from ralign.v1 import ralign_pb2_grpc as pb_grpc
from support import ServerTest, circle, grid

TOKEN_A, TOKEN_B = "token-a-0123456789", "token-b-9876543210"


def make_certificates(d):
    """ca.pem and server.pem / server.key for 127.0.0.1, in directory d; other-ca.pem."""
    key = ["openssl", "req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
    for ca in ("ca", "other-ca"):
        subprocess.run(key + ["-x509", "-days", "2", "-keyout", f"{ca}.key", "-out", f"{ca}.pem",
                              "-subj", f"/CN=ralign test {ca}", "-addext", "basicConstraints=critical,CA:TRUE",
                              "-addext", "keyUsage=critical,keyCertSign"],
                       cwd=d, check=True, capture_output=True)
    with open(os.path.join(d, "server.ext"), "w") as f:
        f.write("subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth\n")
    subprocess.run(key + ["-keyout", "server.key", "-out", "server.csr", "-subj", "/CN=ralign test server"],
                   cwd=d, check=True, capture_output=True)
    subprocess.run(["openssl", "x509", "-req", "-in", "server.csr", "-CA", "ca.pem", "-CAkey", "ca.key",
                    "-CAcreateserial", "-days", "2", "-out", "server.pem", "-extfile", "server.ext"],
                   cwd=d, check=True, capture_output=True)


class TokenTest(ServerTest):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        tokens = os.path.join(cls.tmp.name, "tokens")
        with open(tokens, "w") as f:
            f.write(f"# two callers\n{TOKEN_A}\n{TOKEN_B}\n")
        cls.server_args = ("--token-file", tokens)
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        cls.tmp.cleanup()

    def test_no_token_or_a_wrong_one_is_refused(self):
        for token in (None, "not-a-token"):
            with self.assertRaises(ralign.ClientError) as caught:
                self.client(token=token).open(mesh=grid(4))
            self.assertEqual(caught.exception.code, grpc.StatusCode.UNAUTHENTICATED)

    def test_a_session_answers_to_its_token_only(self):
        a = self.client(token=TOKEN_A)
        a.open(mesh=grid(10))
        self.assertAligned(a.advance(circle()))
        request = pb.GetMeshRequest(session_id=a.session_id)
        with grpc.insecure_channel(self.address) as channel:
            stub = pb_grpc.AlignmentServiceStub(channel)
            mine = stub.GetMesh(request, timeout=30, metadata=[("authorization", f"Bearer {TOKEN_A}")])
            self.assertEqual(len(mine.current_xyz), 3 * 121)
            with self.assertRaises(grpc.RpcError) as caught:
                stub.GetMesh(request, timeout=30, metadata=[("authorization", f"Bearer {TOKEN_B}")])
        self.assertEqual(caught.exception.code(), grpc.StatusCode.NOT_FOUND)


@unittest.skipUnless(shutil.which("openssl"), "openssl is not installed (scripts/install-deps installs it)")
class TlsTest(ServerTest):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.pki = cls.tmp.name
        make_certificates(cls.pki)
        cls.server_args = ("--tls-cert", os.path.join(cls.pki, "server.pem"),
                           "--tls-key", os.path.join(cls.pki, "server.key"))
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        cls.tmp.cleanup()

    def test_tls_with_the_servers_ca(self):
        c = self.client(tls=ralign.Tls.from_files(ca=os.path.join(self.pki, "ca.pem")))
        c.open(mesh=grid(10))
        self.assertAligned(c.advance(circle()))

    def test_plaintext_or_another_ca_does_not_connect(self):
        for tls in (None, ralign.Tls.from_files(ca=os.path.join(self.pki, "other-ca.pem"))):
            with self.assertRaises(ralign.ClientError) as caught:
                self.client(tls=tls, deadline=2.0, retries=0).open(mesh=grid(4))
            self.assertTrue(caught.exception.unreachable, caught.exception)

    def test_credential_files(self):
        with self.assertRaisesRegex(ValueError, "go together"):
            ralign.Tls.from_files(cert=os.path.join(self.pki, "server.pem"))
        with self.assertRaisesRegex(ralign.ClientError, "cannot read /nonexistent.pem"):
            ralign.Tls.from_files(ca="/nonexistent.pem")


if __name__ == "__main__":
    unittest.main()
