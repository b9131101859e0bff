"""What the server answers, as plain Python objects (dataclasses and numpy arrays).

Arrays of node data are (#nodes, 3) float64 arrays in the solver's own node
numbering (the order of the mesh given to Client.open); node lists are int
arrays. The fields follow proto/ralign/v1/ralign.proto, where each is
documented.
"""

import enum
from dataclasses import dataclass, field, fields
from typing import List, Optional

import numpy as np

from .v1 import ralign_pb2 as pb


class Status(enum.Enum):
    """How a step ended."""
    ALIGNED = "aligned"        # every curve interpolated by mesh edges, no inverted triangle
    INCOMPLETE = "incomplete"  # a valid mesh, but some curve not fully covered; session unchanged
    REJECTED = "rejected"      # refused, or no valid mesh reached; nothing changed


_STATUS = {pb.StepResult.ALIGNED: Status.ALIGNED, pb.StepResult.INCOMPLETE: Status.INCOMPLETE}


@dataclass
class AlignOptions:
    """Parameters of projecting/smoothing sent with Client.open; 0 (False) is the server's default."""
    n: int = 0                  # exponent n of |K'_eta|_n: 1 to 8 (the paper's: 1 or 2)
    epsilon: float = 0.0        # admissibility sigma > epsilon * local size, in (0, 1)
    max_iterations: int = 0     # projecting/smoothing sweeps a step
    slide_boundary: bool = False  # boundary nodes slide along straight boundary edges
    tolerance: float = 0.0      # a move below tolerance * local size does not wake neighbours
    feature_angle: float = 0.0  # surfaces: nodes on edges sharper than this (degrees) stay fixed
    surface_tolerance: float = 0.0
    min_quality: float = 0.0    # a result below this minimum quality is not aligned; 0 = no floor
    smoothing: str = ""         # "local" or "global" ("" = the server's default)
    target: str = ""            # "ideal" or "reference" (keeps a graded mesh's grading)
    chain: str = ""             # "projected" or "reference" (the mesh depends on the curves only)
    relax_reference: bool = False  # every solve starts from the reference relaxed once, no curves

    def to_proto(self):
        """Every field by its name, so that a field added here without its
        proto field (or the other way round, tests/python) fails. The
        values are the server's to check: it refuses what the CLI does, in
        the same words."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        for name, choices in (("smoothing", _SMOOTHING), ("target", _TARGET), ("chain", _CHAIN)):
            values[name] = _choice(values[name], name, choices)
        return pb.Options(**values)


_SMOOTHING = {"": pb.Options.SMOOTHING_UNSPECIFIED, "local": pb.Options.LOCAL,
              "global": pb.Options.GLOBAL}
_TARGET = {"": pb.Options.TARGET_UNSPECIFIED, "ideal": pb.Options.IDEAL,
           "reference": pb.Options.REFERENCE}
_CHAIN = {"": pb.Options.CHAIN_UNSPECIFIED, "projected": pb.Options.PROJECTED,
          "reference": pb.Options.REFERENCE_CHAIN}


def _choice(value, name, choices):
    try:
        return choices[value.lower()]
    except (KeyError, AttributeError):
        raise ValueError("AlignOptions.%s must be one of %s, got %r"
                         % (name, ", ".join(repr(k) for k in choices if k), value)) from None


@dataclass
class SessionInfo:
    """What the server loaded (CreateSession)."""
    id: str
    nodes: int
    triangles: int
    inverted: int        # triangles of the reference mesh with mean ratio <= 0
    flipped: int         # triangles re-oriented for consistent orientation
    min_quality: float   # mean ratio: 1 equilateral, 0 degenerate
    mean_quality: float
    warnings: List[str] = field(default_factory=list)


@dataclass
class QualitySummary:
    """Mean-ratio quality of the triangles of a mesh."""
    count: int = 0
    inverted: int = 0
    min: float = 0.0
    mean: float = 0.0
    max: float = 0.0
    histogram: List[int] = field(default_factory=list)  # q in [0, 0.1), ..., [0.9, 1.0]


@dataclass
class CurveGap:
    """A section of a curve that no mesh edge interpolates (-1: an uncovered open end)."""
    from_node: int
    to_node: int
    arc_from: float
    arc_to: float
    from_point: tuple
    to_point: tuple


@dataclass
class CurveReport:
    """How well one curve is interpolated by mesh edges."""
    id: str
    length: float
    coverage: float        # fraction of the arc length on mesh edges (1 = aligned)
    nodes_on_curve: int
    pinned_total: int      # ends, corners and prescribed points that must be nodes ...
    pinned_met: int        # ... and how many are
    gaps: List[CurveGap]
    nodes: np.ndarray      # the on-curve nodes in curve order


@dataclass
class GlobalPhase:
    """What the global phase did (options smoothing="global", or reference chains' band).

    end: "not_run", "converged", "no_descent" (a minimum to rounding),
    "step_limit" (valid but not at the minimum) or "tangled" (left as given).
    """
    end: str = "not_run"
    dofs: int = 0            # unknowns: two a free node, one a sliding node
    newton_steps: int = 0
    cg_iterations: int = 0
    coarse_level: bool = False
    energy_before: float = 0.0
    energy_after: float = 0.0


@dataclass
class StepReport:
    """What a step's solve did (empty when the step was refused before solving)."""
    curves: List[CurveReport] = field(default_factory=list)
    quality_before: QualitySummary = field(default_factory=QualitySummary)
    quality_after: QualitySummary = field(default_factory=QualitySummary)
    iterations: int = 0
    nodes_moved: int = 0
    forced_projections: int = 0
    warm_start: bool = False
    fell_back_to_cold: bool = False
    # Solved with epsilon relaxed: the given one left a curve uncovered or ended below
    # min_quality, and a looser one did better; relaxed_reason says which.
    relaxed_epsilon: bool = False
    relaxed_reason: str = ""
    compute_seconds: float = 0.0   # the server's compute time of the solve
    # The step's motion (mesh units): the largest node move, the largest move
    # of a curve point, and their ratio (0 when the curves did not move).
    largest_node_move: float = 0.0
    largest_curve_move: float = 0.0
    motion_ratio: float = 0.0
    global_phase: GlobalPhase = field(default_factory=GlobalPhase)

    @property
    def coverage(self):
        """The smallest coverage over the curves (1.0 when every curve is aligned)."""
        return min((c.coverage for c in self.curves), default=0.0)


@dataclass
class Step:
    """One step's answer (Client.advance).

    positions: where every node is after the step (the base when REJECTED).
    displacement: positions - base, where base is the mesh at the start of the
    step's window as after the call; with explicit coupling that is the
    previous step's aligned mesh, so displacement / dt is the mesh velocity.
    moved: the nodes with a nonzero displacement, ascending.
    """
    window: int
    iteration: int
    time: float
    status: Status
    message: str
    positions: np.ndarray
    displacement: np.ndarray
    moved: np.ndarray
    report: StepReport

    @property
    def aligned(self):
        return self.status is Status.ALIGNED


@dataclass
class SessionMesh:
    """The server's view of a session (GetMesh)."""
    current: np.ndarray    # the open window's pending iteration, else the committed state
    committed: np.ndarray  # the mesh at the start of the open window
    reference: np.ndarray
    triangles: np.ndarray  # (#triangles, 3), consistently oriented
    window: Optional[int]  # the open window, None for a new or reset session
    has_pending: bool


def status_of(result):
    return _STATUS.get(result.status, Status.REJECTED)


def session_info(response):
    s = response.summary
    return SessionInfo(id=response.session_id, nodes=s.nodes, triangles=s.triangles,
                       inverted=s.inverted, flipped=s.flipped, min_quality=s.min_quality,
                       mean_quality=s.mean_quality, warnings=list(s.warnings))


def step_report(r):
    return StepReport(curves=[_curve_report(c) for c in r.curves],
                      quality_before=_quality(r.quality_before),
                      quality_after=_quality(r.quality_after), iterations=r.iterations,
                      nodes_moved=r.nodes_moved, forced_projections=r.forced_projections,
                      warm_start=r.warm_start, fell_back_to_cold=r.fell_back_to_cold,
                      relaxed_epsilon=r.relaxed_epsilon, relaxed_reason=r.relaxed_reason,
                      compute_seconds=r.compute_seconds,
                      largest_node_move=r.largest_node_move,
                      largest_curve_move=r.largest_curve_move, motion_ratio=r.motion_ratio,
                      global_phase=_global_phase(r.global_phase))


def _global_phase(g):
    end = pb.GlobalPhase.End.Name(g.end).lower()
    return GlobalPhase(end="not_run" if end == "end_unspecified" else end, dofs=g.dofs,
                       newton_steps=g.newton_steps, cg_iterations=g.cg_iterations,
                       coarse_level=g.coarse_level, energy_before=g.energy_before,
                       energy_after=g.energy_after)


def session_mesh(response):
    return SessionMesh(current=xyz_array(response.current_xyz),
                       committed=xyz_array(response.committed_xyz),
                       reference=xyz_array(response.reference_xyz),
                       triangles=np.array(response.triangles, dtype=np.int64).reshape(-1, 3),
                       window=response.window if response.has_window else None,
                       has_pending=response.has_pending)


def xyz_array(values):
    """A packed repeated double of 3 numbers a node as a (#nodes, 3) array."""
    return np.array(values, dtype=float).reshape(-1, 3)


def _quality(q):
    return QualitySummary(count=q.count, inverted=q.inverted, min=q.min, mean=q.mean, max=q.max,
                          histogram=list(q.histogram))


def _curve_report(c):
    gaps = [CurveGap(g.from_node, g.to_node, g.arc_from, g.arc_to, (g.from_x, g.from_y),
                     (g.to_x, g.to_y)) for g in c.gaps]
    return CurveReport(id=c.id, length=c.length, coverage=c.coverage,
                       nodes_on_curve=c.nodes_on_curve, pinned_total=c.pinned_total,
                       pinned_met=c.pinned_met, gaps=gaps,
                       nodes=np.array(c.nodes, dtype=np.int64))
