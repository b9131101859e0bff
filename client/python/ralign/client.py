"""ralign.Client: a solver's side of ralign-server, in Python.

The same contract as the C++ ralign::Client (client/include/ralign/client.hpp):
a solver opens a session on its mesh, then calls advance() once a time step
(explicit coupling) or once an iteration of a time window (implicit coupling,
advance(curves, window, iteration)), and gets every node's position and
displacement back as (#nodes, 3) numpy arrays in its own node numbering.
Displacements are measured from ``base``, the mesh at the start of the
step's window (proto/ralign/v1/ralign.proto states the window rules); a step
for a new window first commits the previous window's last aligned iteration.

Every step is one unary Align call with its own deadline. When the connection
is lost (UNAVAILABLE) the client makes a new channel and retries; when the
server no longer knows the session (it restarted, or reaped it) the client
creates it again from its copy of the reference mesh and replays the curves
of every committed window and of the open window's pending iteration.

Not thread-safe: one Client a thread.
"""

import os
import secrets
import time as _time
from dataclasses import dataclass
from typing import Optional

import grpc
import numpy as np

from . import results, wire
from .curves import curve_set
from .errors import ClientError
from .results import AlignOptions, Status, Step, StepReport
from .v1 import ralign_pb2 as pb
from .v1 import ralign_pb2_grpc as pb_grpc


# The header naming the session a call is for, on every call of a session: a proxy in front
# of several replicas routes by it (docker/README.md, "Scaled out").
SESSION_HEADER = "x-ralign-session"

_MOVED_NODES = pb.StepResult.MOVED_NODES_FIELD_NUMBER
_DISPLACEMENT = pb.StepResult.DISPLACEMENT_FIELD_NUMBER


@dataclass
class Tls:
    """TLS to the server, as PEM bytes. ca None: the system's roots; cert and key go together
    (for servers that require client certificates)."""
    ca: Optional[bytes] = None
    cert: Optional[bytes] = None
    key: Optional[bytes] = None

    @classmethod
    def from_files(cls, ca=None, cert=None, key=None):
        if (cert is None) != (key is None):
            raise ValueError("TLS: a client certificate and its key go together")
        return cls(*(_read_file(p) if p is not None else None for p in (ca, cert, key)))


def _read_file(path):
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError as e:
        raise ClientError(grpc.StatusCode.INVALID_ARGUMENT, f"cannot read {path}: {e.strerror}") from None


class _Window:
    """The window state of ralign.proto: the committed mesh (start of the open window) and the
    pending (last aligned) iteration of the open window."""

    def __init__(self, committed):
        self.window = None
        self.committed = committed
        self.pending = None

    def open(self, window):
        """A step for a greater window opens it and commits the pending iteration; True when
        it did commit one."""
        if self.window is not None and window <= self.window:
            return False
        self.window = window
        if self.pending is None:
            return False
        self.committed, self.pending = self.pending, None
        return True


class Client:
    """A connection to ralign-server and at most one session on it.

        with ralign.Client("127.0.0.1:50051") as client:
            client.open(mesh=(nodes, triangles))     # or mesh="grid.msh"
            for k in range(steps):
                step = client.advance(curves_at(k))   # window k, iteration 0
                x_new, w = step.positions, step.displacement / dt

    address: host:port. token: sent as "authorization: Bearer <token>" on every
    call. tls: None or False for plaintext, True for TLS with the system's
    roots, or a Tls. deadline: seconds a call may take, reconnects included.
    options: AlignOptions sent with every open().
    """

    def __init__(self, address="127.0.0.1:50051", token=None, tls=None, *, options=None,
                 deadline=120.0, connect_timeout=5.0, retries=3, retry_backoff=0.2, replay=True,
                 max_message_mb=256):
        self.address = address
        self.deadline = deadline
        self.connect_timeout = connect_timeout
        self.retries = retries
        self.retry_backoff = retry_backoff
        self.replay = replay
        self.options = options or AlignOptions()
        self.reconnects = 0   # channels made again after UNAVAILABLE
        self.replays = 0      # lost sessions created again and replayed
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        self._credentials = _channel_credentials(tls)
        size = max_message_mb * 1024 * 1024
        self._channel_options = [("grpc.max_send_message_length", size),
                                 ("grpc.max_receive_message_length", size),
                                 # a new channel must not reuse the old one's broken connection
                                 ("grpc.use_local_subchannel_pool", 1)]
        self._channel = None
        self._connect()
        self._forget_session()

    # ------------------------------------------------------------ context

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        try:
            if self._session_id:
                self.close()
        except ClientError:
            pass  # best effort, as the C++ client's destructor: the server reaps idle sessions
        finally:
            self._channel.close()
        return False

    # ------------------------------------------------------------ the session

    def open(self, mesh, *, format=None):
        """Opens a session on the mesh and returns its SessionInfo.

        mesh: (nodes, triangles), nodes (#nodes, 2 or 3) and triangles
        (#triangles, 3) of 0-based node indices; or the path of a mesh file the
        server parses (Gmsh MSH 2.2/4.1, legacy VTK, VTU, OBJ, OFF; format from
        the extension unless given). A session already open is closed first.
        ClientError: INVALID_ARGUMENT for a mesh the server refuses,
        RESOURCE_EXHAUSTED for its limits.
        """
        if self._session_id:
            self.close()
        if isinstance(mesh, (str, os.PathLike)):
            return self._open_file(os.fspath(mesh), format)
        nodes, triangles = _mesh_arrays(mesh)
        self._reference, self._triangles = _frozen(nodes), _frozen(triangles)
        return self._start(pb.CreateSessionRequest(mesh=_mesh_message(nodes, triangles)))

    def advance(self, curves, window=None, iteration=0, *, time=0.0):
        """One step: the mesh aligned to the curves. Returns a Step.

        curves: a curve document (dict), a list of curve dicts or a JSON file's
        path (ralign.curves). window None: the next window (explicit coupling:
        0, 1, 2, ...). Every iteration of a window starts from ``base``; a
        greater window first commits the last aligned iteration of the
        previous one. Curves the server refuses (malformed, leaving the mesh, a
        lower window) give a REJECTED step and leave the session unchanged;
        CurveError for a document whose fields have the wrong types,
        ClientError for anything else.
        """
        self._require_session()
        if window is None:
            window = 0 if self._mine.window is None else self._mine.window + 1
        request = pb.AlignRequest(window=window, iteration=iteration, time=time)
        curves = curve_set(curves, message=request.curves)
        try:
            result, positions, moved, moves = self._apply(window, self._align(request))
        except grpc.RpcError as e:
            if e.code() != grpc.StatusCode.INVALID_ARGUMENT:
                raise self._error(e, f"Align window {window}") from None
            return self._refused(window, iteration, time, e.details())

        closed = self._mine.window
        if self._mine.open(window):
            self._history.append((closed, self._pending_curves))
        status = results.status_of(result)
        if status is Status.ALIGNED:
            self._mine.pending = self._server.pending  # one read-only copy for both
            self._pending_curves = curves
        if self._mine.committed is self._server.committed:
            # The usual case: the solver's base is the server's, so the server's list of
            # moved nodes and their displacements are the whole answer.
            displacement = np.zeros_like(positions)
            displacement[moved] = moves
        else:  # after a replay the server's base may differ from the solver's in the last bits
            displacement = positions - self._mine.committed
            moved = np.flatnonzero(np.any(displacement != 0, axis=1))
        return Step(window=window, iteration=iteration, time=result.time, status=status,
                    message=result.message, positions=positions, displacement=displacement,
                    moved=moved, report=results.step_report(result.report))

    def get_mesh(self):
        """The server's view of the session (GetMesh) as a SessionMesh."""
        self._require_session()
        return results.session_mesh(self._with_session(self._get_mesh, "GetMesh"))

    def reset(self):
        """Back to the reference mesh (ResetSession); forgets the history."""
        self._require_session()
        try:
            self._call("ResetSession", pb.ResetSessionRequest(session_id=self._session_id))
        except grpc.RpcError as e:
            # A session the server lost is as good as reset: a new one starts there.
            if e.code() != grpc.StatusCode.NOT_FOUND or not self.replay:
                raise self._error(e, "ResetSession") from None
            self._create_session()
        self._mine = _Window(self._reference)
        self._server = _Window(self._reference)
        self._history, self._pending_curves = [], None

    def close(self):
        """Closes the session (CloseSession). The channel stays for another open()."""
        if not self._session_id:
            return
        try:
            self._call("CloseSession", pb.CloseSessionRequest(session_id=self._session_id))
        except grpc.RpcError as e:
            if e.code() != grpc.StatusCode.NOT_FOUND:
                raise self._error(e, "CloseSession") from None
        finally:
            self._session_id = ""

    @property
    def session_id(self):
        return self._session_id

    @property
    def base(self):
        """The mesh at the start of the open window, (#nodes, 3), read-only."""
        return self._mine.committed

    @property
    def reference(self):
        return self._reference

    @property
    def triangles(self):
        """The triangles as given to open() ((#triangles, 3); a file's as the server read them)."""
        return self._triangles

    @property
    def window(self):
        """The open window, None before the first step or after reset()."""
        return self._mine.window

    # ------------------------------------------------------------ inside

    def _connect(self):
        if self._channel is not None:
            self._channel.close()
        if self._credentials is None:
            self._channel = grpc.insecure_channel(self.address, options=self._channel_options)
        else:
            self._channel = grpc.secure_channel(self.address, self._credentials,
                                                options=self._channel_options)
        stub = pb_grpc.AlignmentServiceStub(self._channel)
        self._methods = {name: getattr(stub, name) for name in (
            "CreateSession", "GetMesh", "ResetSession", "CloseSession")}
        # Align answers as bytes: its packed arrays go straight to numpy (ralign.wire).
        self._methods["Align"] = self._channel.unary_unary(
            "/ralign.v1.AlignmentService/Align",
            request_serializer=pb.AlignRequest.SerializeToString, response_deserializer=None)

    def _forget_session(self):
        self._session_id = ""
        self._creating = ""           # the id CreateSession is opening, for its header
        self._reference = self._triangles = None
        self._mine = self._server = None
        self._history = []            # (window, CurveSet) of every committed window, for replay
        self._pending_curves = None   # the CurveSet of the open window's pending iteration

    def _call(self, name, request):
        """One RPC; after UNAVAILABLE a new channel and a retry, all within the deadline."""
        give_up = _time.monotonic() + self.deadline
        backoff = self.retry_backoff
        session = self._creating or self._session_id
        metadata = self._metadata + (((SESSION_HEADER, session),) if session else ())
        for attempt in range(self.retries + 1):
            try:
                return self._methods[name](request, timeout=max(give_up - _time.monotonic(), 1e-3),
                                           metadata=metadata)
            except grpc.RpcError as e:
                if e.code() != grpc.StatusCode.UNAVAILABLE or attempt >= self.retries \
                        or _time.monotonic() + backoff >= give_up:
                    raise
            _time.sleep(backoff)
            backoff *= 2
            self._connect()
            self.reconnects += 1
            wait = min(self.connect_timeout, give_up - _time.monotonic())
            try:
                grpc.channel_ready_future(self._channel).result(timeout=max(wait, 1e-3))
            except grpc.FutureTimeoutError:
                pass  # the next attempt says UNAVAILABLE again, or gives up

    def _error(self, e, what):
        return ClientError(e.code(), f"{what} on {self.address}: {e.details()}")

    def _require_session(self):
        if not self._session_id:
            raise ClientError(grpc.StatusCode.FAILED_PRECONDITION, "no session: call open() first")

    def _open_file(self, path, format):
        try:
            with open(path, "rb") as f:
                content = f.read()
        except OSError as e:
            raise ClientError(grpc.StatusCode.INVALID_ARGUMENT, f"cannot read {path}: {e.strerror}") from None
        fmt = format or os.path.splitext(path)[1].lstrip(".")
        request = pb.CreateSessionRequest(
            file=pb.MeshFile(content=content, format=fmt, name=os.path.basename(path)))
        info = self._start(request)
        try:
            mesh = self._get_mesh()
        except grpc.RpcError as e:
            raise self._error(e, "GetMesh") from None
        # A replay sends the mesh as arrays: the server's reading of the file.
        self._reference = _frozen(results.xyz_array(mesh.reference_xyz))
        self._triangles = _frozen(np.array(mesh.triangles, dtype=np.int64).reshape(-1, 3))
        self._mine = _Window(self._reference)
        self._server = _Window(self._reference)
        return info

    def _start(self, request):
        """CreateSession for a new mesh (the reference arrays, when known, set by the caller)."""
        self._history, self._pending_curves = [], None
        info = self._create_session(request)
        self._mine = _Window(self._reference)
        return info

    def _create_session(self, request=None):
        if request is None:
            request = pb.CreateSessionRequest(mesh=_mesh_message(self._reference, self._triangles))
        request.options.CopyFrom(self.options.to_proto())
        # The client's own id, so that a proxy routing by the session header creates the
        # session on the replica that will serve it; a server that picks its own is followed.
        request.session_id = self._creating = secrets.token_hex(16)
        try:
            response = self._call("CreateSession", request)
        except grpc.RpcError as e:
            raise self._error(e, "CreateSession") from None
        finally:
            self._creating = ""
        self._session_id = response.session_id
        self._server = _Window(self._reference)
        return results.session_info(response)

    def _get_mesh(self):
        return self._call("GetMesh", pb.GetMeshRequest(session_id=self._session_id))

    def _with_session(self, rpc, what):
        """rpc(), creating a lost session again (and replaying it) once."""
        for round_ in range(2):
            try:
                return rpc()
            except grpc.RpcError as e:
                if e.code() != grpc.StatusCode.NOT_FOUND or not self.replay or round_ > 0:
                    raise self._error(e, what) from None
            self._recover()

    def _align(self, request):
        def rpc():
            request.session_id = self._session_id
            return self._call("Align", request)
        for round_ in range(2):
            try:
                return rpc()
            except grpc.RpcError as e:
                if e.code() != grpc.StatusCode.NOT_FOUND or not self.replay or round_ > 0:
                    raise
            self._recover()

    def _recover(self):
        """A new session brought to the state the lost one had: every committed window again,
        then the open window's pending iteration."""
        self._create_session()
        steps = list(self._history)
        if self._mine.pending is not None:
            steps.append((self._mine.window, self._pending_curves))
        for window, curves in steps:
            request = pb.AlignRequest(session_id=self._session_id, window=window, curves=curves)
            try:
                result = self._apply(window, self._call("Align", request))[0]
            except grpc.RpcError as e:
                raise self._error(e, f"replaying window {window}") from None
            if result.status != pb.StepResult.ALIGNED:
                raise ClientError(grpc.StatusCode.ABORTED,
                                  f"replaying window {window} did not align: {result.message}")
        self.replays += 1

    def _apply(self, window, raw):
        """The server's mirror put through a result the server solved (a serialized
        StepResult): the result, the positions it gives, the moved nodes and their
        displacements from the server's base."""
        result = pb.StepResult.FromString(raw)
        spans = wire.length_delimited(raw, (_MOVED_NODES, _DISPLACEMENT))
        moved = wire.int32s(raw, spans.get(_MOVED_NODES))
        moves = wire.doubles(raw, spans.get(_DISPLACEMENT)).reshape(-1, 3)
        self._server.open(window)
        positions = self._server.committed.copy()
        positions[moved] += moves
        if result.status == pb.StepResult.ALIGNED:
            self._server.pending = _frozen(positions)
        return result, positions, moved, moves

    def _refused(self, window, iteration, time, message):
        base = self._mine.committed.copy()
        return Step(window=window, iteration=iteration, time=time, status=Status.REJECTED,
                    message=message, positions=base, displacement=np.zeros_like(base),
                    moved=np.zeros(0, dtype=np.int64), report=StepReport())


def _frozen(array):
    """A read-only copy: the client's own state, which a caller's in-place edit of a step's
    arrays must not reach."""
    array = np.array(array)
    array.flags.writeable = False
    return array


def _channel_credentials(tls):
    if tls is None or tls is False:
        return None
    if tls is True:
        tls = Tls()
    return grpc.ssl_channel_credentials(root_certificates=tls.ca, private_key=tls.key,
                                        certificate_chain=tls.cert)


def _mesh_arrays(mesh):
    """(nodes (#nodes, 3) float, triangles (#triangles, 3) int) from the caller's pair."""
    try:
        nodes, triangles = mesh
    except (TypeError, ValueError):
        raise ValueError("mesh: expected (nodes, triangles) or a file path") from None
    nodes = np.array(nodes, dtype=float)
    triangles = np.array(triangles)
    if nodes.ndim != 2 or nodes.shape[1] not in (2, 3):
        raise ValueError(f"mesh: nodes have shape {nodes.shape}, expected (#nodes, 2) or (#nodes, 3)")
    if triangles.ndim != 2 or triangles.shape[1] != 3 or not np.issubdtype(triangles.dtype, np.integer):
        raise ValueError(f"mesh: triangles have shape {triangles.shape} and type {triangles.dtype}, "
                         "expected (#triangles, 3) integer node indices")
    if nodes.shape[1] == 2:
        nodes = np.column_stack([nodes, np.zeros(len(nodes))])
    return nodes, triangles.astype(np.int64)


def _mesh_message(nodes, triangles):
    if triangles.size and (triangles.min() < -2**31 or triangles.max() >= 2**31):
        raise ValueError("mesh: a triangle's node index does not fit in 32 bits")
    return pb.Mesh(node_xyz=nodes.ravel().tolist(), triangles=triangles.ravel().tolist())
