"""The interior surfaces of ralign's 3-D cases (issue 25, item 5) as exact geometry, numpy
only: what make_tet_cases.py triangulates and what tests/tets/check_alignment.py checks an
aligned mesh against, so that both hold the same definition and neither depends on ralign.

The domain is the unit cube [0, 1]^3. Each surface gives, for points p (#p by 3):

  signed_distance(p)  the distance to the surface as it lies in the cube (a clipped surface's
                      border counts), negative inside a closed surface, below the sheet, inside
                      the sphere of a cap; exact (closed forms, Newton for the sheet)
  project(p)          the closest surface points (#p by 3)
  area                the surface's area inside the cube
  closed, euler       closed or open, and its Euler characteristic (2 a sphere, 0 a torus, 1 a
                      disc)
  border              the cube faces an open surface's border lies on, as (axis, value) pairs
  min_radius          the smallest radius of curvature (inf where flat)

Cases (case(name, h)): one or more surfaces by id; only two_spheres depends on h (its gap).

  sphere       a sphere of radius 0.3 about the centre
  torus        a torus about the centre, axis z, R = 0.28, r = 0.1 (genus 1)
  two_spheres  spheres of radius 0.2 on the diagonal (1, 1, 1), 1.5 h apart
  box          a box 0.4 x 0.3 x 0.25 about the centre, turned by 5, 10, 15 degrees about x, y,
               z: 12 sharp edges and 8 corners, no face parallel to the cube's
  sheet        z = 0.5 + 0.1 sin(2 pi x), wall to wall (border on x = 0, 1 and y = 0, 1)
  cut_sphere   a sphere of radius 0.3 about (0.8, 0.5, 0.5) cut by the face x = 1: a cap
               larger than a hemisphere, meeting the wall at 48 degrees along a circle
  hemisphere   a sphere of radius 0.3 about (0.5, 0.5, 0) above the bottom face z = 0,
               meeting it at a right angle
"""

import math

import numpy as np

CASE_NAMES = ("sphere", "torus", "two_spheres", "box", "sheet", "cut_sphere", "hemisphere")


def _points(p):
    return np.atleast_2d(np.asarray(p, dtype=float))


def _unit(v):
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


class Sphere:
    kind, closed, euler, border = "sphere", True, 2, ()

    def __init__(self, centre, radius):
        self.centre, self.radius = np.asarray(centre, dtype=float), float(radius)

    def signed_distance(self, p):
        return np.linalg.norm(_points(p) - self.centre, axis=1) - self.radius

    def project(self, p):
        return self.centre + self.radius * _unit(_points(p) - self.centre)

    @property
    def area(self):
        return 4 * math.pi * self.radius**2

    @property
    def min_radius(self):
        return self.radius

    def to_dict(self):
        return {"kind": self.kind, "centre": self.centre.tolist(), "radius": self.radius}


class SphereCap:
    """The part of a sphere on one side of the plane x[axis] = value (a cube face): keep
    "below" (x[axis] <= value) or "above"."""
    kind, closed, euler = "sphere_cap", False, 1

    def __init__(self, centre, radius, axis, value, keep):
        self.centre, self.radius = np.asarray(centre, dtype=float), float(radius)
        self.axis, self.value, self.keep = int(axis), float(value), keep
        self.border = ((self.axis, self.value),)
        offset = self.value - self.centre[self.axis]
        if abs(offset) >= self.radius or keep not in ("below", "above"):
            raise ValueError("a sphere cap needs its plane to cut the sphere")
        self.circle_centre = self.centre.copy()
        self.circle_centre[self.axis] = self.value
        self.circle_radius = math.sqrt(self.radius**2 - offset**2)

    def _kept(self, q):
        side = q[:, self.axis] - self.value
        return side <= 0 if self.keep == "below" else side >= 0

    def _on_circle(self, p):
        d = p - self.circle_centre
        d[:, self.axis] = 0
        return self.circle_centre + self.circle_radius * _unit(d)

    def project(self, p):
        p = _points(p)
        q = self.centre + self.radius * _unit(p - self.centre)
        out = ~self._kept(q)
        q[out] = self._on_circle(p[out])
        return q

    def signed_distance(self, p):
        p = _points(p)
        sign = np.where(np.linalg.norm(p - self.centre, axis=1) < self.radius, -1.0, 1.0)
        return sign * np.linalg.norm(p - self.project(p), axis=1)

    @property
    def area(self):
        offset = self.value - self.centre[self.axis]
        height = self.radius + (offset if self.keep == "below" else -offset)
        return 2 * math.pi * self.radius * height

    @property
    def min_radius(self):
        return self.radius

    def to_dict(self):
        return {"kind": self.kind, "centre": self.centre.tolist(), "radius": self.radius,
                "axis": self.axis, "value": self.value, "keep": self.keep}


class Torus:
    """Axis z through centre; R from the axis to the tube's centre line, r the tube's."""
    kind, closed, euler, border = "torus", True, 0, ()

    def __init__(self, centre, major, minor):
        self.centre, self.major, self.minor = np.asarray(centre, dtype=float), float(major), float(minor)

    def _ring(self, p):
        d = p - self.centre
        d[:, 2] = 0
        return self.centre + self.major * _unit(d)

    def signed_distance(self, p):
        p = _points(p)
        return np.linalg.norm(p - self._ring(p), axis=1) - self.minor

    def project(self, p):
        p = _points(p)
        k = self._ring(p)
        return k + self.minor * _unit(p - k)

    @property
    def area(self):
        return 4 * math.pi**2 * self.major * self.minor

    @property
    def min_radius(self):
        return self.minor

    def to_dict(self):
        return {"kind": self.kind, "centre": self.centre.tolist(), "major": self.major,
                "minor": self.minor}


def rotation(degrees_x, degrees_y, degrees_z):
    """Rz Ry Rx: turn about x, then y, then z (the order make_tet_cases gives Gmsh)."""
    ax, ay, az = (math.radians(a) for a in (degrees_x, degrees_y, degrees_z))
    rx = np.array([[1, 0, 0], [0, math.cos(ax), -math.sin(ax)], [0, math.sin(ax), math.cos(ax)]])
    ry = np.array([[math.cos(ay), 0, math.sin(ay)], [0, 1, 0], [-math.sin(ay), 0, math.cos(ay)]])
    rz = np.array([[math.cos(az), -math.sin(az), 0], [math.sin(az), math.cos(az), 0], [0, 0, 1]])
    return rz @ ry @ rx


class Box:
    """A box of the given sizes about centre, turned by angles (degrees about x, y, z)."""
    kind, closed, euler, border = "box", True, 2, ()
    min_radius = math.inf

    def __init__(self, centre, sizes, angles):
        self.centre, self.sizes = np.asarray(centre, dtype=float), np.asarray(sizes, dtype=float)
        self.angles = tuple(float(a) for a in angles)
        self.half = self.sizes / 2
        self.rotation = rotation(*self.angles)  # columns: the box's axes in the world

    def local(self, p):
        return (_points(p) - self.centre) @ self.rotation

    def world(self, q):
        return self.centre + q @ self.rotation.T

    def signed_distance(self, p):
        q = np.abs(self.local(p)) - self.half
        outside = np.linalg.norm(np.maximum(q, 0), axis=1)
        inside = np.minimum(q.max(axis=1), 0)
        return outside + inside

    def project(self, p):
        q = self.local(p)
        clamped = np.clip(q, -self.half, self.half)
        inner = np.all(np.abs(q) < self.half, axis=1)
        # Inside: the nearest face, the axis with the least room.
        axis = np.argmin(self.half - np.abs(q[inner]), axis=1)
        rows = np.nonzero(inner)[0]
        clamped[rows, axis] = np.where(q[rows, axis] < 0, -1, 1) * self.half[axis]
        return self.world(clamped)

    @property
    def area(self):
        a, b, c = self.sizes
        return 2 * (a * b + b * c + c * a)

    def to_dict(self):
        return {"kind": self.kind, "centre": self.centre.tolist(), "sizes": self.sizes.tolist(),
                "angles": list(self.angles)}


class Sheet:
    """z = height + amplitude sin(2 pi x) for x, y in [0, 1]: an open sheet from wall to wall,
    its border on the faces x = 0, x = 1, y = 0, y = 1."""
    kind, closed, euler = "sheet", False, 1
    border = ((0, 0.0), (0, 1.0), (1, 0.0), (1, 1.0))

    def __init__(self, height, amplitude):
        self.height, self.amplitude = float(height), float(amplitude)

    def f(self, x):
        return self.height + self.amplitude * np.sin(2 * np.pi * x)

    def _closest_x(self, px, pz):
        """argmin over x in [0, 1] of (x - px)^2 + (f(x) - pz)^2: the best of 65 samples, then
        clamped Newton (the minimum is unique within the reach, min_radius, of the curve)."""
        a, w = self.amplitude, 2 * np.pi
        samples = np.linspace(0.0, 1.0, 65)
        best = np.empty_like(px)
        for start in range(0, len(px), 8192):
            s = slice(start, start + 8192)
            g = (samples[None, :] - px[s, None])**2 + (self.f(samples)[None, :] - pz[s, None])**2
            best[s] = samples[np.argmin(g, axis=1)]
        x = best
        for _ in range(30):
            fx, d1, d2 = self.f(x), a * w * np.cos(w * x), -a * w * w * np.sin(w * x)
            grad = (x - px) + (fx - pz) * d1
            hess = 1 + d1 * d1 + (fx - pz) * d2
            step = np.where(hess > 0, grad / np.where(hess > 0, hess, 1), 0.0)
            x = np.clip(x - step, 0.0, 1.0)
        return x

    def project(self, p):
        p = _points(p)
        x = self._closest_x(p[:, 0], p[:, 2])
        return np.column_stack([x, np.clip(p[:, 1], 0.0, 1.0), self.f(x)])

    def signed_distance(self, p):
        p = _points(p)
        sign = np.where(p[:, 2] < self.f(p[:, 0]), -1.0, 1.0)
        return sign * np.linalg.norm(p - self.project(p), axis=1)

    @property
    def area(self):
        x = (np.arange(4096) + 0.5) / 4096  # midpoint rule on a smooth periodic integrand
        return float(np.mean(np.sqrt(1 + (self.amplitude * 2 * np.pi * np.cos(2 * np.pi * x))**2)))

    @property
    def min_radius(self):
        return 1 / (self.amplitude * (2 * np.pi)**2)

    def to_dict(self):
        return {"kind": self.kind, "height": self.height, "amplitude": self.amplitude}


KINDS = {"sphere": Sphere, "sphere_cap": SphereCap, "torus": Torus, "box": Box, "sheet": Sheet}


def from_dict(d):
    """The inverse of to_dict (the "analytic" entry make_tet_cases writes in a document)."""
    args = {k: v for k, v in d.items() if k != "kind"}
    return KINDS[d["kind"]](**args)


def two_spheres_gap(h):
    return 1.5 * h


def case(name, h):
    """{surface id: surface} of a case for mesh size h."""
    mid = (0.5, 0.5, 0.5)
    if name == "sphere":
        return {"sphere": Sphere(mid, 0.3)}
    if name == "torus":
        return {"torus": Torus(mid, 0.28, 0.1)}
    if name == "two_spheres":
        radius = 0.2
        d = (radius + two_spheres_gap(h) / 2) / math.sqrt(3)
        return {"sphere_a": Sphere((0.5 - d,) * 3, radius), "sphere_b": Sphere((0.5 + d,) * 3, radius)}
    if name == "box":
        return {"box": Box(mid, (0.4, 0.3, 0.25), (5.0, 10.0, 15.0))}
    if name == "sheet":
        return {"sheet": Sheet(0.5, 0.1)}
    if name == "cut_sphere":
        return {"cut_sphere": SphereCap((0.8, 0.5, 0.5), 0.3, 0, 1.0, "below")}
    if name == "hemisphere":
        return {"hemisphere": SphereCap((0.5, 0.5, 0.0), 0.3, 2, 0.0, "above")}
    raise KeyError(f"unknown case '{name}' (cases: {', '.join(CASE_NAMES)})")
