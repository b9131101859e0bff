"""Packed numeric fields of a serialized message straight into numpy arrays.

A step's answer carries thousands of numbers in packed repeated fields
(StepResult.moved_nodes, .displacement, .positions). Read through the
protobuf runtime they cost about 0.1 us a number, more than the rest of a
client step together; read from the serialized bytes they are one
numpy.frombuffer (doubles) or a few vector operations (varints).
"""

import numpy as np

_VARINT, _FIXED64, _LENGTH, _FIXED32 = 0, 1, 2, 5


def _varint(data, at):
    value = shift = 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        if byte < 0x80:
            return value, at
        shift += 7


def length_delimited(data, wanted):
    """{field number: (start, end)} of the top-level length-delimited fields in wanted (the
    last occurrence of each, as protobuf merges them)."""
    spans, at, end = {}, 0, len(data)
    while at < end:
        tag, at = _varint(data, at)
        number, kind = tag >> 3, tag & 7
        if kind == _VARINT:
            _, at = _varint(data, at)
        elif kind == _FIXED64:
            at += 8
        elif kind == _FIXED32:
            at += 4
        elif kind == _LENGTH:
            size, at = _varint(data, at)
            if number in wanted:
                spans[number] = (at, at + size)
            at += size
        else:
            raise ValueError(f"unsupported wire type {kind} of field {number} at byte {at}")
    return spans


def doubles(data, span):
    """A packed repeated double as a float64 array (a copy, independent of data)."""
    if span is None:
        return np.zeros(0)
    start, end = span
    return np.frombuffer(data, dtype="<f8", count=(end - start) // 8, offset=start).astype(float)


def int32s(data, span):
    """A packed repeated int32 (non-negative values: node indices) as an int64 array."""
    if span is None:
        return np.zeros(0, dtype=np.int64)
    start, end = span
    b = np.frombuffer(data, dtype=np.uint8, count=end - start, offset=start).astype(np.int64)
    last = b < 0x80                              # the last byte of each varint
    group = np.cumsum(last) - last               # which varint each byte belongs to
    first = np.flatnonzero(np.concatenate(([True], last[:-1])))
    place = np.arange(len(b)) - first[group]     # 7-bit digit of each byte
    return np.bincount(group, weights=(b & 0x7F) << (7 * place), minlength=len(first)).astype(np.int64)
