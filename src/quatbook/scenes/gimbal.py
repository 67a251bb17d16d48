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

import functools

import numpy as np

import quatbook as qb

from ._text import N_, _
from ._render import (BODY_COLORS, PALETTE, add_body, add_label, add_points, add_polyline,
                      new_plotter)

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
#: Half-length of each drawn ring axis, as a multiple of the ring's radius.
AXIS_REACH = 1.22
#: Size of the aeroplane in the rings (its wings span 0.9 of it: inside the inner ring).
BODY_SCALE = 1.0
#: The right wing tip in the body frame (the point whose path the lost-freedom figure draws).
WING_TIP = np.array([0.0, 0.45, 0.0])

LEGEND = (
    (N_("outer ring: α about z"), RING_COLORS["outer"]),
    (N_("middle ring: β about its y"), RING_COLORS["middle"]),
    (N_("inner ring: γ about its x"), RING_COLORS["inner"]),
    (N_("body (nose, wings, fin)"), PALETTE["blue"]),
)
LEGEND_FREEDOM = LEGEND + (
    (N_("wing tip's path when α changes"), PALETTE["orange"]),
    (N_("wing tip's path when γ changes"), PALETTE["purple"]),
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
        Named actors ``ring-outer``, ``ring-middle``, ``ring-inner``, their
        axes ``axis-outer`` (the z axis), ``axis-middle``, ``axis-inner``,
        ``pivots``, ``body-*``.
    """
    circles = ring_circles(angles)
    orient = ring_orientations(angles)
    p = new_plotter()
    pivots = []
    for ring in ("outer", "middle", "inner"):
        add_polyline(p, circles[ring], RING_COLORS[ring], radius=_TUBE, closed=True,
                     name=f"ring-{ring}", n_sides=12)
        # Pivots: where this ring is held (its axis meets the ring).
        axis = qb.rotate(orient[ring], _AXES[ring])
        pivots += [RADII[ring] * axis, -RADII[ring] * axis]
        # The ring's axis of rotation, drawn through the ring in its colour.
        add_polyline(p, [-AXIS_REACH * RADII[ring] * axis, AXIS_REACH * RADII[ring] * axis],
                     RING_COLORS[ring], radius=0.014, name=f"axis-{ring}")
        if labels:
            tip = qb.rotate(orient[ring], RADII[ring] * (np.cos(0.6) * _AXES[ring]
                                                         + np.sin(0.6) * _IN_PLANE[ring]))
            add_label(p, 1.08 * tip, _ANGLE_NAMES[ring], RING_COLORS[ring])
    add_points(p, np.array(pivots), PALETTE["black"], radius=0.045, name="pivots")
    add_body(p, orient["inner"], scale=BODY_SCALE, opacity=body_opacity)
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
        ``alpha`` and ``gamma``: the right wing tip (:data:`WING_TIP` at
        :data:`BODY_SCALE`) along each change; at β = π/2 they
        coincide. (The nose points along the locked axis there, so it
        would not move at all.)
    """
    a, b, g = np.asarray(angles, dtype=float)
    s = np.linspace(0.0, step, n)
    tip = BODY_SCALE * WING_TIP
    alpha = qb.from_euler("lecture", np.stack([a + s, np.full(n, b), np.full(n, g)], axis=-1))
    gamma = qb.from_euler("lecture", np.stack([np.full(n, a), np.full(n, b),
                                               g + lock_sign() * s], axis=-1))
    return {"alpha": qb.rotate(alpha, tip), "gamma": qb.rotate(gamma, tip)}


#: How far the lost-freedom label sits outside the rings (beyond the outer radius).
LABEL_CLEARANCE = 0.35


def label_clear_of_body(path):
    """Anchor of the "α + δ or γ ± δ" label: beside the end of the wing tip's path, outside the rings.

    The end of the path is pushed radially out, away from the vertical axis, past the outer
    ring, so the text does not lie over the aeroplane (issue 12).

    >>> p = label_clear_of_body(freedom_paths()["alpha"])
    >>> bool(np.hypot(p[0], p[1]) > RADII["outer"])
    True
    """
    end = np.asarray(path[-1], dtype=float)
    radial = np.array([end[0], end[1], 0.0])
    radial /= np.linalg.norm(radial)
    return (RADII["outer"] + LABEL_CLEARANCE) * radial + np.array([0.0, 0.0, end[2] - 0.15])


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
    add_body(p, qb.from_euler("lecture", [a + step, b, g]), scale=BODY_SCALE, opacity=0.35,
             name="ghost")
    sign = "+" if lock_sign() > 0 else "−"
    add_label(p, label_clear_of_body(paths["alpha"]), _("α + δ  or  γ {sign} δ").format(sign=sign), PALETTE["black"],
              font_size=24)
    return p


# ---------------------------------------------------------------------- the explorable
#: Grids of the explorable's controls, in degrees (β reaches ±90°, the lock).
EXPLORE_ALPHA = tuple(range(-180, 180, 15))
EXPLORE_BETA = tuple(range(-90, 91, 15))
EXPLORE_GAMMA = tuple(range(-180, 180, 15))
EXPLORE_DEFAULTS = {"alpha": 30.0, "beta": 30.0, "gamma": 45.0}
#: Below this angle (degrees) between the outer and the inner axis the page calls them coincident.
LOCK_TOLERANCE_DEG = 1e-6


def ring_axes(angles):
    """World directions of the outer, middle and inner rings' axes of rotation.

    Parameters
    ----------
    angles : array_like, shape (3,)
        ``(α, β, γ)`` in radians.

    Returns
    -------
    dict of str to numpy.ndarray, shape (3,)
        ``outer`` is z; ``middle`` the outer ring's y; ``inner`` the middle ring's x.

    Examples
    --------
    >>> ax = ring_axes(np.deg2rad([20.0, 90.0, 40.0]))
    >>> bool(abs(abs(ax["outer"] @ ax["inner"]) - 1) < 1e-12)
    True
    """
    return {ring: qb.rotate(q, _AXES[ring]) for ring, q in ring_orientations(angles).items()}


def axes_angle_deg(angles):
    """Angle in degrees between the lines of the outer and the inner axes (0 at gimbal lock).

    >>> round(axes_angle_deg(np.deg2rad([10.0, 30.0, 70.0])), 9)
    60.0
    """
    ax = ring_axes(angles)
    c = min(1.0, abs(float(ax["outer"] @ ax["inner"])))
    return float(np.rad2deg(np.arccos(c)))


def lock_message(beta):
    """The sentence the page shows for β (depends on β only: the axes' angle is 90° − |β|)."""
    beta_deg = beta
    angle = axes_angle_deg(np.deg2rad([0.0, beta_deg, 0.0]))
    if angle < LOCK_TOLERANCE_DEG:
        return _("Gimbal lock at β = {beta:g}°: the inner ring's axis (purple) now lies along "
                 "the outer ring's axis (orange). α and γ turn the body about the same axis, so one "
                 "direction of turning is lost.").format(beta=beta_deg).replace("-", "−")
    return _("β = {beta:g}°: the outer and inner axes are {angle:.0f}° apart; the three axes "
             "point three different ways, and α, β, γ turn the body about three independent "
             "axes.").format(beta=beta_deg, angle=angle).replace("-", "−")


def _local_ring(ring, n=72):
    s = np.linspace(0.0, 2 * np.pi, n, endpoint=False)[:, None]
    return RADII[ring] * (np.cos(s) * _AXES[ring] + np.sin(s) * _IN_PLANE[ring])


def explorable_gimbal():
    """The gimbal with α, β, γ controls: rings, their axes, the body, and the lock message.

    Every ring (with its axis and pivots) is drawn in its own frame and moved by its orientation
    matrix ``as_matrix(ring_orientations(...)[ring])``; the body is moved by the inner ring's.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    import pyvista as pv

    from ._render import body_parts, polyline
    from .explorable import Explorable, Parameter

    params = [
        Parameter("alpha", _("α: outer ring, about z"), EXPLORE_ALPHA, EXPLORE_DEFAULTS["alpha"],
                  symbol="α"),
        Parameter("beta", _("β: middle ring, about its y"), EXPLORE_BETA, EXPLORE_DEFAULTS["beta"],
                  symbol="β"),
        Parameter("gamma", _("γ: inner ring, about its x"), EXPLORE_GAMMA, EXPLORE_DEFAULTS["gamma"],
                  symbol="γ"),
    ]
    ex = Explorable("gimbal-explore", params,
                    camera=[(4.2, -1.2, 2.0), (0.0, 0.0, 0.05), (0.0, 0.0, 1.0)], zoom=0.9)

    angles = {"outer": lambda a, b, g: (a, 0.0, 0.0), "middle": lambda a, b, g: (a, b, 0.0),
              "inner": lambda a, b, g: (a, b, g)}

    @functools.lru_cache(maxsize=None)
    def _orient(ring, alpha, beta, gamma):
        return qb.from_euler("lecture", np.deg2rad(angles[ring](alpha, beta, gamma)))

    def orient(ring, alpha=0.0, beta=0.0, gamma=0.0):
        """``ring_orientations(...)[ring]``, computed once per state."""
        return _orient(ring, alpha, beta, gamma)

    deps = {"outer": ("alpha",), "middle": ("alpha", "beta"), "inner": ("alpha", "beta", "gamma")}
    for ring in ("outer", "middle", "inner"):
        ex.transform(ring, (lambda ring: lambda **v: qb.as_matrix(orient(ring, **v)))(ring),
                     depends=deps[ring])
    for ring in ("outer", "middle", "inner"):
        color = RING_COLORS[ring]
        tube = polyline(_local_ring(ring), closed=True).tube(radius=_TUBE, n_sides=10,
                                                             capping=False)
        ex.mesh(f"ring-{ring}", tube, color, transform=ring)
        reach = AXIS_REACH * RADII[ring] * _AXES[ring]
        axis = polyline([-reach, reach]).tube(radius=0.016, n_sides=10)
        ex.mesh(f"axis-{ring}", axis, color, transform=ring)
        pivots = pv.PolyData(np.array([RADII[ring] * _AXES[ring], -RADII[ring] * _AXES[ring]]))
        ex.mesh(f"pivots-{ring}", pivots.glyph(geom=pv.Sphere(radius=0.05, theta_resolution=12,
                                                               phi_resolution=12), scale=False,
                                                orient=False), PALETTE["black"], transform=ring)

        def ring_label(ring=ring, **v):
            tip = RADII[ring] * (np.cos(0.6) * _AXES[ring] + np.sin(0.6) * _IN_PLANE[ring])
            return 1.12 * qb.rotate(orient(ring, **v), tip), _ANGLE_NAMES[ring]

        ex.label(f"ring-{ring}", ring_label, color, depends=deps[ring])

        def axis_label(ring=ring, **v):
            end = (AXIS_REACH * RADII[ring] + 0.08) * _AXES[ring]
            return qb.rotate(orient(ring, **v), end), f"{ring} axis"

        ex.label(f"axis-{ring}", axis_label, color, depends=deps[ring], font_size=26)
    for part, mesh in body_parts(BODY_SCALE).items():
        ex.mesh(f"body-{part}", mesh, BODY_COLORS[part], transform="inner", smooth=False)
    ex.message(lock_message, depends=("beta",))
    ex.value("axes_angle_deg", lambda beta: [axes_angle_deg(np.deg2rad([0.0, beta, 0.0]))],
             depends=("beta",))
    return ex
