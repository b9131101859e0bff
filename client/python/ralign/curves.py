"""Curve documents (shared/bench/README.md, the CLI's format) to ralign.v1 messages.

A step's curves may be given as

* a curve document: ``{"curves": [...], "plane": {...}}`` (``step``, ``time``
  and unknown keys are ignored here);
* a list of curve dicts (``id``, ``points``, ``closed``, ``corners``,
  ``prescribed``, ``plane``), where ``points`` may be a list of [x, y]
  (or [x, y, z]) or a numpy array of shape (n, 2) or (n, 3);
* a path (``str`` or ``os.PathLike``) of a JSON curve document.

Types are checked here, field by field, so that a message names the curve and
the field (CurveError). The rules of the spline (enough points, indices in
range, unique ids) are the server's: a step whose curves break them is
REJECTED with the server's message, as in the C++ client.
"""

import itertools
import json
import numbers
import os

import numpy as np

from .errors import CurveError
from .v1 import ralign_pb2 as pb


def load_curves(path):
    """The curve document in a JSON file, as a dict (CurveError names the file)."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise CurveError(f"cannot open {path}: {e.strerror}") from None
    return _parse_json(text, str(path))


def read_frames(path):
    """The curve documents of a .jsonl stream (one a line, blank lines skipped), as dicts."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise CurveError(f"cannot open {path}: {e.strerror}") from None
    return [_parse_json(line, f"{path}:{number}")
            for number, line in enumerate(lines, start=1) if line.strip()]


def curve_set(curves, source="curves", message=None):
    """A ralign.v1.CurveSet from any of the forms above (filled into message when given)."""
    if isinstance(curves, (str, os.PathLike)):
        source = str(curves)
        curves = load_curves(curves)
    message = pb.CurveSet() if message is None else message
    if isinstance(curves, dict):
        if "curves" not in curves:
            raise CurveError(f'{source}: missing "curves"')
        plane = curves.get("plane")
        if plane is not None:
            _fill_plane(message.plane, plane, source)
        curves = curves["curves"]
    if isinstance(curves, (str, bytes)) or not hasattr(curves, "__iter__"):
        raise CurveError(f"{source}: the curves are not a list")
    for index, curve in enumerate(curves):
        _fill_curve(message.curves.add(), curve, index, source)
    return message


def _parse_json(text, source):
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise CurveError(f"{source}: invalid JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    if not isinstance(doc, dict):
        raise CurveError(f'{source}: a curve document is a JSON object with "curves"')
    curve_set(doc, source)  # the types, checked now so that the message names the file
    return doc


def _curve_name(curve, index):
    name = curve.get("id")
    return f"curve '{name}'" if isinstance(name, str) and name else f"curve {index}"


def _fill_curve(out, curve, index, source):
    if not isinstance(curve, dict):
        raise CurveError(f"{source}: curve {index} is not an object")
    where = f"{source}: {_curve_name(curve, index)}"
    name = curve.get("id", "")
    if not isinstance(name, str):
        raise CurveError(f"{where}: id is not a string")
    out.id = name
    if "points" not in curve:
        raise CurveError(f'{where}: missing "points"')
    out.xy.extend(_points_xy(curve["points"], where))
    closed = curve.get("closed", False)
    if not isinstance(closed, (bool, np.bool_)):
        raise CurveError(f"{where}: closed is not true or false")
    out.closed = bool(closed)
    out.corners.extend(_indices(curve, "corners", where))
    out.prescribed.extend(_indices(curve, "prescribed", where))
    if curve.get("plane") is not None:
        _fill_plane(out.plane, curve["plane"], where)


def _is_number(v):
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _points_xy(points, where):
    """x0, y0, x1, y1, ... as a list of floats (z, when given, is dropped: the plane's job)."""
    if not isinstance(points, (str, bytes, dict)) and hasattr(points, "__len__"):
        try:
            array = np.asarray(points)
        except ValueError:  # ragged
            array = None
        if array is not None and array.ndim == 2 and array.shape[1] in (2, 3) \
                and array.dtype.kind in "fiu" and (isinstance(points, np.ndarray) or not _has_bool(points)):
            return array[:, :2].astype(float).ravel().tolist()
    return _checked_points_xy(points, where)  # the slow way, to say what is wrong


def _has_bool(points):
    """True and False become numbers in numpy.asarray: look for them."""
    types = set(map(type, itertools.chain.from_iterable(points)))
    return bool in types or np.bool_ in types


def _checked_points_xy(points, where):
    if isinstance(points, (str, bytes)) or not hasattr(points, "__iter__"):
        raise CurveError(f"{where}: points is not an array")
    xy = []
    for i, p in enumerate(points):
        if isinstance(p, (str, bytes, dict)) or not hasattr(p, "__len__"):
            raise CurveError(f"{where} point {i}: not an array [x, y]")
        if len(p) not in (2, 3):
            raise CurveError(f"{where} point {i}: has {len(p)} coordinates, expected [x, y] or [x, y, z]")
        for name, v in zip("xyz", p):
            if not _is_number(v):
                raise CurveError(f"{where} point {i}: {name} is not a number")
        xy += [float(p[0]), float(p[1])]
    return xy


def _indices(curve, key, where):
    values = curve.get(key, [])
    if isinstance(values, (str, bytes, dict)) or not hasattr(values, "__iter__"):
        raise CurveError(f"{where}: {key} is not an array of point indices")
    result = []
    for i, v in enumerate(values):
        if not isinstance(v, numbers.Integral) or isinstance(v, (bool, np.bool_)):
            raise CurveError(f"{where}: {key}[{i}] is not an integer")
        if not -2**31 <= v < 2**31:
            raise CurveError(f"{where}: {key}[{i}] = {v} is out of range")
        result.append(int(v))
    return result


def _fill_plane(out, plane, where):
    """"plane": {"origin": [x, y, z], "normal": [nx, ny, nz]}; both optional."""
    if not isinstance(plane, dict):
        raise CurveError(f"{where}: plane is not an object with origin and normal")
    origin = _vec3(plane.get("origin", (0.0, 0.0, 0.0)), where, "origin")
    normal = _vec3(plane.get("normal", (0.0, 0.0, 1.0)), where, "normal")
    if not (np.all(np.isfinite(origin)) and np.all(np.isfinite(normal))) or not any(normal):
        raise CurveError(f"{where}: plane normal is zero or not finite")
    out.origin.extend(origin)
    out.normal.extend(normal)


def _vec3(v, where, name):
    if isinstance(v, (str, bytes, dict)) or not hasattr(v, "__len__") or len(v) != 3 \
            or not all(_is_number(c) for c in v):
        raise CurveError(f"{where}: plane {name} is not 3 numbers")
    return [float(c) for c in v]
