# Tests of the gRPC service: they start the real ralign-server on loopback.
