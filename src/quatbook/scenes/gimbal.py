"""Gimbal: three nested rings for the lecture's Euler angles, and gimbal lock.

The lecture writes a rotation as ``R(α, β, γ) = A(α) B(β) C(γ)`` (rotations
about z, y and x with the signs printed there; ``quatbook.from_euler("lecture",
...)``). A gimbal realises the product: the outer ring turns by α about the
fixed z axis, the middle ring, carried by it, by β about its own y axis, and
the inner ring, carried by the middle one, by γ about its own x axis; the body
sits in the inner ring. So the outer ring's orientation is
``from_euler("lecture", (α, 0, 0))``, the middle one's ``(α, β, 0)`` and the
inner one's (and the body's) ``(α, β, γ)``.

In its own frame each ring is a circle in the plane that contains its axis of
rotation: outer ring in the yz-plane (axis z), middle ring in the xy-plane
(axis y), inner ring in the xz-plane (axis x). At ``β = ±π/2`` the middle
ring turns into the outer ring's plane: two rings coplanar, the inner ring's
axis along the outer one's, and α and γ turn the body about the same axis
(one degree of freedom lost).
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ._render import (PALETTE, add_body, add_label, add_points, add_polyline, new_plotter)

__all__ = ["RADII", "RING_COLORS", "LEGEND", "LEGEND_FREEDOM", "ring_orientations",
           "ring_circles", "ring_normals", "lock_sign", "build_gimbal",
           "build_gimbal_general", "build_gimbal_lock", "build_gimbal_lost_freedom"]

#: Radii of the outer, middle and inner rings.
RADII = {"outer": 1.0, "middle": 0.84, "inner": 0.68}
RING_COLORS = {"outer": PALETTE["orange"], "middle": PALETTE["green"], "inner": PALETTE["purple"]}
_AXES = {"outer": np.array([0.0, 0.0, 1.0]), "middle": np.array([0.0, 1.0, 0.0]),
         "inner": np.array([1.0, 0.0, 0.0])}
# The ring's plane in its own frame is spanned by its axis and this vector.
_IN_PLANE = {"outer": np.array([0.0, 1.0, 0.0]), "middle": np.array([1.0, 0.0, 0.0]),
             "inner": np.array([0.0, 0.0, 1.0])}
_ANGLE_NAMES = {"outer": "α", "middle": "β", "inner": "γ"}
_TUBE = 0.03

LEGEND = (
    ("outer ring: α about z", RING_COLORS["outer"]),
    ("middle ring: β about its y", RING_COLORS["middle"]),
    ("inner ring: γ about its x", RING_COLORS["inner"]),
    ("body (nose, wings, fin)", PALETTE["blue"]),
)
LEGEND_FREEDOM = LEGEND + (
    ("wing tip's path when α changes", PALETTE["orange"]),
    ("wing tip's path when γ changes", PALETTE["purple"]),
)


def ring_orientations(angles):
    """Orientation quaternions of the outer, middle and inner rings.

    Parameters
    ----------
    angles : array_like, shape (3,)
        The lecture's Euler angles ``(α, β, γ)`` in radians.

    Returns
    -------
    dict of str to numpy.ndarray, shape (4,)
        ``outer = from_euler("lecture", (α, 0, 0))``, ``middle = (α, β, 0)``,
        ``inner = (α, β, γ)``.

    Examples
    --------
    >>> r = ring_orientations((0.3, 0.2, 0.1))
    >>> bool(np.allclose(r["inner"], qb.from_euler("lecture", (0.3, 0.2, 0.1))))
    True
    """
    a, b, g = np.asarray(angles, dtype=float)
    return {
        "outer": qb.from_euler("lecture", [a, 0.0, 0.0]),
        "middle": qb.from_euler("lecture", [a, b, 0.0]),
        "inner": qb.from_euler("lecture", [a, b, g]),
    }


def ring_circles(angles, n=96):
    """Centre lines of the three rings, in world coordinates.

    Parameters
    ----------
    angles : array_like, shape (3,)
        ``(α, β, γ)`` in radians.
    n : int, optional
        Points per circle.

    Returns
    -------
    dict of str to numpy.ndarray, shape (n, 3)
        Each ring's circle of radius :data:`RADII` about the origin.
    """
    s = np.linspace(0.0, 2 * np.pi, n, endpoint=False)[:, None]
    out = {}
    for ring, q in ring_orientations(angles).items():
        local = RADII[ring] * (np.cos(s) * _AXES[ring] + np.sin(s) * _IN_PLANE[ring])
        out[ring] = qb.rotate(q, local)
    return out


def ring_normals(angles):
    """Unit normals of the rings' planes, in world coordinates.

    Parameters
    ----------
    angles : array_like, shape (3,)
        ``(α, β, γ)`` in radians.

    Returns
    -------
    dict of str to numpy.ndarray, shape (3,)

    Examples
    --------
    >>> nr = ring_normals((0.4, np.pi / 2, 0.3))
    >>> bool(abs(abs(nr["outer"] @ nr["middle"]) - 1) < 1e-12)
    True
    """
    return {ring: qb.rotate(q, np.cross(_AXES[ring], _IN_PLANE[ring]))
            for ring, q in ring_orientations(angles).items()}


def lock_sign():
    """The sign s with ``R(α + δ, π/2, γ) = R(α, π/2, γ + s δ)`` (lost freedom).

    At ``β = π/2`` the lecture's product depends on α and γ only through
    ``α + s γ``; this finds s from the numeric core instead of assuming it.

    Returns
    -------
    int
        +1 or -1.

    Examples
    --------
    >>> lock_sign() in (1, -1)
    True
    """
    a, g, d = 0.3, 0.5, 0.2
    target = qb.from_euler("lecture", [a + d, np.pi / 2, g])
    for s in (1, -1):
        other = qb.from_euler("lecture", [a, np.pi / 2, g + s * d])
        if float(qb.angle_between(target, other)) < 1e-9:
            return s
    raise RuntimeError("Expected R(α + δ, π/2, γ) to equal R(α, π/2, γ ± δ), got neither.")


def build_gimbal(angles, *, labels=True, body_opacity=1.0):
    """A gimbal with its rings at the Euler angles `angles` and the body inside.

    Parameters
    ----------
    angles : array_like, shape (3,)
        ``(α, β, γ)`` in radians.
    labels : bool, optional
        Whether to write the angle names next to the rings.
    body_opacity : float, optional
        Opacity of the body.

    Returns
    -------
    pyvista.Plotter
        Named actors ``ring-outer``, ``ring-middle``, ``ring-inner``,
        ``pivots``, ``z-axis``, ``body-*``.
    """
    circles = ring_circles(angles)
    orient = ring_orientations(angles)
    p = new_plotter()
    add_polyline(p, [(0, 0, -1.35), (0, 0, 1.35)], PALETTE["grey"], radius=0.012, name="z-axis")
    pivots = []
    for ring in ("outer", "middle", "inner"):
        add_polyline(p, circles[ring], RING_COLORS[ring], radius=_TUBE, closed=True,
                     name=f"ring-{ring}", n_sides=12)
        # Pivots: where this ring is held (its axis meets the ring).
        axis = qb.rotate(orient[ring], _AXES[ring])
        pivots += [RADII[ring] * axis, -RADII[ring] * axis]
        if labels:
            tip = qb.rotate(orient[ring], RADII[ring] * (np.cos(0.6) * _AXES[ring]
                                                         + np.sin(0.6) * _IN_PLANE[ring]))
            add_label(p, 1.08 * tip, _ANGLE_NAMES[ring], RING_COLORS[ring])
    add_points(p, np.array(pivots), PALETTE["black"], radius=0.045, name="pivots")
    add_body(p, orient["inner"], scale=0.75, opacity=body_opacity)
    add_label(p, (0, 0, 1.4), "z", PALETTE["grey"])
    p.camera_position = [(4.0, -0.6, 1.9), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.05)
    return p


#: The book's general pose and its locked pose (β = π/2), in radians.
GENERAL_ANGLES = np.deg2rad([35.0, 30.0, 50.0])
LOCK_ANGLES = np.deg2rad([35.0, 90.0, 50.0])
#: Change of α (and of γ) in the lost-freedom picture.
FREEDOM_STEP = np.deg2rad(120.0)


def build_gimbal_general(angles=GENERAL_ANGLES):
    """Gimbal in a general pose: three rings in three different planes."""
    return build_gimbal(angles)


def build_gimbal_lock(angles=LOCK_ANGLES):
    """Gimbal in lock (β = π/2): the outer and middle rings in one plane."""
    return build_gimbal(angles)


def freedom_paths(angles=LOCK_ANGLES, step=FREEDOM_STEP, n=48):
    """Paths of a wing tip when α changes and when γ changes, at lock.

    Parameters
    ----------
    angles : array_like, shape (3,)
        A locked pose ``(α, π/2, γ)``.
    step : float
        How far α (and γ, with the sign of :func:`lock_sign`) is changed.
    n : int, optional
        Points per path.

    Returns
    -------
    dict of str to numpy.ndarray, shape (n, 3)
        ``alpha`` and ``gamma``: the right wing tip (body point
        (0, 0.45, 0) at scale 0.75) along each change; at β = π/2 they
        coincide. (The nose points along the locked axis there, so it
        would not move at all.)
    """
    a, b, g = np.asarray(angles, dtype=float)
    s = np.linspace(0.0, step, n)
    tip = np.array([0.0, 0.75 * 0.45, 0.0])
    alpha = qb.from_euler("lecture", np.stack([a + s, np.full(n, b), np.full(n, g)], axis=-1))
    gamma = qb.from_euler("lecture", np.stack([np.full(n, a), np.full(n, b),
                                               g + lock_sign() * s], axis=-1))
    return {"alpha": qb.rotate(alpha, tip), "gamma": qb.rotate(gamma, tip)}


def build_gimbal_lost_freedom(angles=LOCK_ANGLES, step=FREEDOM_STEP):
    """Gimbal lock as lost freedom: changing α or γ moves the body the same way.

    The locked gimbal, a ghost of the body after the change, and the path of
    its wing tip under each change (orange for α, purple for γ, drawn over each
    other because they are the same curve).
    """
    a, b, g = np.asarray(angles, dtype=float)
    p = build_gimbal(angles, labels=True)
    paths = freedom_paths(angles, step)
    add_polyline(p, paths["alpha"], PALETTE["orange"], radius=0.03, name="path-alpha")
    add_points(p, paths["gamma"][::6], PALETTE["purple"], radius=0.045, name="path-gamma")
    add_body(p, qb.from_euler("lecture", [a + step, b, g]), scale=0.75, opacity=0.35,
             name="ghost")
    end = paths["alpha"][-1]
    sign = "+" if lock_sign() > 0 else "−"
    add_label(p, end + np.array([0.0, 0.0, 0.1]), f"α + δ  or  γ {sign} δ", PALETTE["black"],
              font_size=24)
    return p
