"""The pitching NACA0012 of the paper's first application (section 5): the profile, its curve
documents for ralign, and where its inside is."""

import math

import numpy as np

PIVOT = (0.25, 0.0)  # the quarter chord


def half_thickness(x):
    """NACA0012 with a closed trailing edge (the last coefficient -0.1036), chord 1."""
    x = np.clip(x, 0.0, 1.0)
    return 0.6 * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)


def profile(points_per_side=18):
    """Index 0 the trailing edge, over the upper side to the leading edge at index
    points_per_side, back along the lower side; cosine spacing (the points of
    shared/bench/naca0012)."""
    i = np.arange(2 * points_per_side)
    j = np.where(i <= points_per_side, i, 2 * points_per_side - i)
    x = 0.5 * (1 + np.cos(np.pi * j / points_per_side))
    y = np.where(i <= points_per_side, 1.0, -1.0) * half_thickness(x)
    return np.column_stack([x, y])


def pitched(points, degrees):
    """Rotated nose-up (clockwise) by degrees about the pivot."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    d = np.asarray(points) - PIVOT
    return np.column_stack([PIVOT[0] + c * d[:, 0] + s * d[:, 1], PIVOT[1] - s * d[:, 0] + c * d[:, 1]])


def pitch_angle(step):
    """0 to 30 degrees and back, one degree a step: steps 0 to 60."""
    return step if step <= 30 else 60 - step


def curves(degrees):
    """The curve document of the profile at this angle: sharp trailing edge (a corner), the
    leading edge a prescribed point."""
    return {"curves": [{"id": "naca0012", "points": pitched(profile(), degrees), "closed": True,
                        "corners": [0], "prescribed": [18]}]}


def inside(xy, degrees):
    """True where the points (n, 2) lie inside the profile pitched by degrees."""
    body = pitched(xy, -degrees)  # back to the profile's own frame
    return (body[:, 0] > 0) & (body[:, 0] < 1) & (np.abs(body[:, 1]) < half_thickness(body[:, 0]))
