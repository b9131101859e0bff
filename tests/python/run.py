"""Runs one test module of the Python client (ctest: run.py test_client): exit 0 when every
test passes, 1 when one fails, 77 (skipped) when Debian's grpcio, protobuf or numpy is
missing from this python3."""

import sys
import unittest

try:
    import grpc  # noqa: F401
    import google.protobuf  # noqa: F401
    import numpy  # noqa: F401
except ImportError as e:
    print(f"skipped: {e} (Debian: python3-grpcio python3-protobuf python3-numpy)")
    sys.exit(77)

result = unittest.main(module=sys.argv[1], argv=[sys.argv[0], "-v", *sys.argv[2:]], exit=False).result
sys.exit(0 if result.wasSuccessful() else 1)
