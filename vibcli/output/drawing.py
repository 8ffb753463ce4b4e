"""How a model is drawn: what each element is drawn as, and the points of a model of bodies.

Elements name their drawing kind (``element.drawing``: ``"spring"``, ``"damper"``, ``"shaft"``,
``"beam"``, ``"mass"``, ``"disc"``, ``"body"``, ``"node"``); :data:`LINKS` is the one registry of
how a two-ended kind is drawn — its figure style (colour, line style and width in matplotlib's
terms) and its animated shape (a zig-zag that stretches, a dashpot that slides, a straight line) —
so a new element with a new kind is one entry here.  :class:`BodyDrawing` holds the points of a
model of rigid bodies (their reference points and the points where springs attach) and how a
shape ``q`` moves them; the figures (:mod:`vibcli.output.plot_bodies`) and the animations
(:mod:`vibcli.output.animation_shapes`) both draw from it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Link", "LINKS", "link", "BodyDrawing", "hull", "outline", "SCALE", "CURVE_POINTS"]

#: The largest drawn displacement of a mode, as a fraction of the drawing's size.
SCALE = 0.15

#: Points along each beam element's drawn deflected curve.
CURVE_POINTS = 21


@dataclass(frozen=True)
class Link:
    """How a two-ended element is drawn: ``shape`` in animations (``"zigzag"``, ``"dashpot"``,
    ``"line"``) and its figure style."""

    shape: str
    color: str
    linestyle: str = "-"
    linewidth: float = 1.1


#: Drawing kind → how it is drawn.
LINKS = {
    "spring": Link("zigzag", "C1"),
    "damper": Link("dashpot", "C2", ":"),
    "shaft": Link("line", "C0"),
    "beam": Link("line", "0.25", "-", 2.0),
}


def link(kind: str) -> Link:
    """The drawing of a two-ended element of ``kind`` (a spring's when the kind is not drawn
    otherwise)."""
    return LINKS.get(kind, LINKS["spring"])


class BodyDrawing:
    """The points of a model of bodies and how a mode shape moves them."""

    def __init__(self, system) -> None:
        geometry = system.geometry
        self.system = system
        self.bodies = geometry.bodies
        #: The members drawn between their nodes (beams, bars, shafts: elements with ``nodes``).
        self.members = [e for e in system.elements if getattr(e, "nodes", None) is not None
                        and getattr(e, "drawing", "") in ("beam", "bar", "shaft")]
        self.index = {b.name: {c: system.dofs.index(f"{b.name}.{c}") for c in b.dofs} for b in self.bodies}
        self.points: dict[str, list[np.ndarray]] = {b.name: [] for b in self.bodies}
        # each link: (body, point) of both ends and the element's drawing kind
        self.links: list[tuple[tuple[str | None, np.ndarray], tuple[str | None, np.ndarray], str]] = []
        for b in self.bodies:  # a body on a pin is drawn through its pin (a pendulum's rod)
            pivot = getattr(b, "pivot", None)
            if pivot is not None:
                self.points[b.name].append(np.array([float(c) for c in pivot.at]))
        seen = set()
        for c in geometry.contributions:
            if c.points[0] is None:  # a rotational spring: nothing to draw
                continue
            ends = tuple((None if b == "ground" else b, np.array(p, float))
                         for b, p in zip(c.bodies, c.points))
            key = (c.element, c.drawing, *(tuple(p) for _, p in ends))
            for body, point in ends:
                if body is not None and not any(np.array_equal(point, q) for q in self.points[body]):
                    self.points[body].append(point)
            if key not in seen:
                seen.add(key)
                self.links.append((ends[0], ends[1], c.drawing))
        every = [np.array(b.position, float) for b in self.bodies] + [p for _, p in
                                                                     ((e[0], e[1]) for link in self.links
                                                                      for e in link[:2])]
        span = np.ptp(np.array(every), axis=0)
        self.size = float(np.linalg.norm(span)) or 1.0

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        """The lowest and highest coordinates of every drawn point, each (3,)."""
        every = [np.array(b.position, float) for b in self.bodies] + \
            [p for b in self.bodies for p in self.points[b.name]] + \
            [e[1] for link in self.links for e in link[:2]]
        return np.min(every, axis=0), np.max(every, axis=0)

    def aspect(self) -> float:
        """Width over height of the planar drawing with its margins."""
        lo, hi = self.extent()
        pad = 2 * (SCALE + 0.12) * self.size
        return float((hi[0] - lo[0] + pad) / (hi[1] - lo[1] + pad))

    def move(self, body: str | None, point: np.ndarray, phi: np.ndarray) -> np.ndarray:
        """The displacement u + θ × (r − p) of ``point`` of ``body`` (ground: 0) in the shape ``phi``."""
        if body is None:
            return np.zeros(3)
        index = self.index[body]
        poses = self.system.geometry.poses
        if poses is not None:  # bodies on pins: the body moves with the pins above it
            q = poses[body] @ phi
        else:
            q = np.array([phi[index[c]] if c in index else 0.0 for c in ("x", "y", "z", "rx", "ry", "rz")])
        position = np.array(next(b.position for b in self.bodies if b.name == body), float)
        return q[:3] + np.cross(q[3:], point - position)

    def is_mesh_node(self, body) -> bool:
        """A node the mesh made inside a member (``arm.3``): a point of the member's curve, drawn
        small and not named."""
        return body.name in self.system.mesh_nodes

    def curve(self, element, count: int = CURVE_POINTS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A member's drawn line and how a shape moves it, linearly.

        A planar beam element is its deflected curve: the Hermite cubics of its end displacements and
        rotations (the element's own shape functions) across it, the axial motion linear; a bar, a
        shaft and a member in space are the straight line between their moved ends.

        Returns
        -------
        rest : ndarray, shape (P, 3)
            The points at rest (m): ``count`` along a planar beam, else its two ends.
        coefficients : ndarray, shape (P, 3, K)
            Each point's displacement per unit of each of the K DOFs in ``dofs``.
        dofs : ndarray of int, shape (K,)
            Indices into ``system.dofs``: the point ``p`` moves by ``coefficients[p] @ q[dofs]``.
        """
        a, b = element.nodes
        pa, pb = (np.array(next(x.position for x in self.bodies if x.name == n), float) for n in (a, b))
        d = pb - pa
        length = float(np.linalg.norm(d))
        planar_beam = self.system.geometry.planar and element.what == "beam" and length > 0
        xi = np.linspace(0.0, 1.0, count) if planar_beam else np.array([0.0, 1.0])
        dofs, columns = [], []
        if planar_beam:
            t = d / length
            n = np.array([-t[1], t[0], 0.0])
            h = (1 - 3 * xi**2 + 2 * xi**3, length * (xi - 2 * xi**2 + xi**3),
                 3 * xi**2 - 2 * xi**3, length * (xi**3 - xi**2))
        for end, node in enumerate((a, b)):
            weight = 1 - xi if end == 0 else xi
            for c, k in self.index[node].items():
                if c in ("x", "y", "z"):
                    unit = np.eye(3)["xyz".index(c)]
                    move = (weight[:, None] * (unit @ t) * t + h[2 * end][:, None] * (unit @ n) * n
                            if planar_beam else weight[:, None] * unit)
                elif c == "rz" and planar_beam:
                    move = h[2 * end + 1][:, None] * n
                else:
                    continue
                dofs.append(k)
                columns.append(move)
        rest = pa + xi[:, None] * d
        coefficients = np.stack(columns, axis=-1) if columns else np.zeros((len(xi), 3, 0))
        return rest, coefficients, np.array(dofs, dtype=int)

    def supports(self) -> list[tuple[str, np.ndarray, str, np.ndarray]]:
        """Each node a support holds: (name, position (3,), ``"clamped"`` when every coordinate is
        held else ``"pinned"``, the unit direction away from its members (3,))."""
        coordinates = ("x", "y", "rz") if self.system.geometry.planar else ("x", "y", "z", "rx", "ry", "rz")
        out = []
        for body in self.bodies:
            held = [c for c in coordinates if c not in self.index[body.name]]
            if getattr(body, "what", "") != "node" or not held:
                continue
            position = np.array(body.position, float)
            away = np.zeros(3)
            for element in self.members:
                if body.name in element.nodes:
                    other = element.nodes[1 - element.nodes.index(body.name)]
                    d = position - np.array(next(x.position for x in self.bodies if x.name == other), float)
                    away += d / (np.linalg.norm(d) or 1.0)
            clamped = len(held) == len(coordinates)
            if not clamped or np.linalg.norm(away) < 1e-9:
                away = np.array([0.0, -1.0, 0.0])
            out.append((body.name, position, "clamped" if clamped else "pinned", away / np.linalg.norm(away)))
        return out

    def scale(self, phi: np.ndarray) -> float:
        """The factor that makes the largest drawn displacement SCALE of the drawing."""
        largest = 0.0
        for b in self.bodies:
            for p in [np.array(b.position, float), *self.points[b.name]]:
                largest = max(largest, float(np.linalg.norm(self.move(b.name, p, phi))))
        return SCALE * self.size / largest if largest > 0 else 0.0


def hull(points: np.ndarray) -> np.ndarray:
    """The convex hull (counter-clockwise, closed) of 2-D points; their extremes when in one line."""
    pts = sorted(set(map(tuple, np.round(points, 12))))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower: list = []
    upper: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    if len(hull) <= 2:  # collinear: the segment between the extremes
        return np.array([pts[0], pts[-1]])
    return np.array([*hull, hull[0]])


def outline(points: np.ndarray, planar: bool) -> np.ndarray:
    """The outline through a body's points: its hull in the plane; in space the hull of the points
    projected on their best-fit plane, in 3-D (the points in that order)."""
    if planar:
        hull2 = hull(points[:, :2])
        return np.column_stack([hull2, np.zeros(len(hull2))])
    if len(points) < 3:
        return points
    centre = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - centre)
    flat = (points - centre) @ vt[:2].T
    order = []
    for p in hull(flat):
        i = int(np.argmin(np.linalg.norm(flat - p, axis=1)))
        order.append(i)
    return points[order]
