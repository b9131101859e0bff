"""The two errors the module raises."""

import grpc


class ClientError(RuntimeError):
    """A call to the server failed for good (after the retries the client makes).

    ``code`` is the ``grpc.StatusCode``; the message says which call and why.
    """

    def __init__(self, code, message):
        super().__init__(message)
        self.code = code

    @property
    def unreachable(self):
        """The server could not be reached in time."""
        return self.code in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED)

    @property
    def bad_input(self):
        """The server refused the input (a malformed mesh, or one over its limits)."""
        return self.code in (grpc.StatusCode.INVALID_ARGUMENT, grpc.StatusCode.RESOURCE_EXHAUSTED)


class CurveError(ValueError):
    """A curve document that is not one: the message names the source, the curve and the field."""
