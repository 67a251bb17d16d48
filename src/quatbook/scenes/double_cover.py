"""Double cover: q and −q give one rotation; a full turn is a path from 1 to −1.

Three scenes:

* ``double-cover-antipodal``: the body turned by q (axis n, angle θ) and by
  −q (axis −n, angle 2π − θ): the same final pose, reached the short way
  round one axis and the long way round the opposite one.
* ``double-cover-full-turn``: the path ``q(s) = (cos s/2, n sin s/2)`` in S^3,
  drawn in its plane (through 1 and n) as a unit circle; at points of the
  path, the body turned by q(s). Half the circle (1 to −1) is already a full
  turn of the body; the whole circle is two.
* ``belt-trick``: a belt (ribbon) from a wall to a plate, its frame at length u
  being a quaternion path and its centreline following the frames' direction;
  the plate is carried round a loop without turning (:func:`belt_motion`): a
  720° twist (a loop from 1 to 1) becomes a flat belt, a 360° twist (a path from
  1 to −1), moved the same way, becomes a 360° twist the other way.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import quatbook as qb

from ._text import N_, _
from ._render import (PALETTE, add_arrow, add_body, add_label, add_points, add_polyline,
                      new_plotter)

__all__ = ["LEGEND_ANTIPODAL", "LEGEND_FULL_TURN", "LEGEND_BELT", "antipodal_paths",
           "build_double_cover_antipodal", "full_turn_path", "build_double_cover_full_turn",
           "belt_frames", "belt_loops", "belt_motion", "belt_shape", "plate_path", "add_belt",
           "build_belt_trick", "BELT_STAGES", "BELT_GRID"]

AXIS = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
ANGLE = np.deg2rad(100.0)
NOSE = np.array([0.45, 0.0, 0.0])
PANEL_SHIFT = np.array([0.0, 2.4, 0.0])
BODY_SCALE = 1.3

LEGEND_ANTIPODAL = (
    (N_("left: q, axis n, angle θ"), PALETTE["blue"]),
    (N_("right: −q, axis −n, angle 2π − θ"), PALETTE["vermillion"]),
    (N_("nose's path"), PALETTE["black"]),
    (N_("start pose"), PALETTE["grey"]),
)
LEGEND_FULL_TURN = (
    (N_("path q(s), 0 ≤ s ≤ 2π, in the plane of 1 and n"), PALETTE["blue"]),
    (N_("its second half (−1 back to 1)"), PALETTE["sky"]),
    (N_("the body turned by q(s)"), PALETTE["blue"]),
)
LEGEND_BELT = (
    (N_("one side of the belt"), PALETTE["orange"]),
    (N_("the other side"), PALETTE["blue"]),
    (N_("wall and plate (black mark: the plate's top edge)"), PALETTE["grey"]),
    (N_("the plate's path so far"), PALETTE["black"]),
)


def antipodal_paths(axis=AXIS, angle=ANGLE, point=NOSE, n=64):
    """Paths of `point` turned about n by s ≤ θ, and about −n by s ≤ 2π − θ.

    Parameters
    ----------
    axis : array_like, shape (3,)
        Unit axis n.
    angle : float
        θ in radians.
    point : array_like, shape (3,)
        A point of the body.
    n : int, optional
        Points per path.

    Returns
    -------
    dict
        ``q`` and ``minus_q`` (shape (4,)): ``from_axis_angle(n, θ)`` and
        ``from_axis_angle(−n, 2π − θ)``, which is ``−q``; ``short`` and
        ``long`` (shape (n, 3)): the paths, ending at the same point.

    Examples
    --------
    >>> g = antipodal_paths()
    >>> bool(np.allclose(g["minus_q"], -g["q"]))
    True
    >>> bool(np.allclose(g["short"][-1], g["long"][-1]))
    True
    """
    axis = np.asarray(axis, dtype=float)
    s = np.linspace(0.0, 1.0, n)
    q = qb.from_axis_angle(axis, angle)
    minus_q = qb.from_axis_angle(-axis, 2 * np.pi - angle)
    return {
        "q": q,
        "minus_q": minus_q,
        "short": qb.rotate(qb.from_axis_angle(axis, s * angle), point),
        "long": qb.rotate(qb.from_axis_angle(-axis, s * (2 * np.pi - angle)), point),
    }


def build_double_cover_antipodal(axis=AXIS, angle=ANGLE):
    """Two panels: the body turned by q (left) and by −q (right), the same pose.

    Returns
    -------
    pyvista.Plotter
        Actors ``q-*`` (left) and ``minus-q-*`` (right), paths ``path-short``
        and ``path-long``.
    """
    g = antipodal_paths(axis, angle)
    p = new_plotter()
    identity = np.array([1.0, 0.0, 0.0, 0.0])
    for side, shift, q, path, axis_sign, color, text in (
        ("q", -PANEL_SHIFT / 2, g["q"], g["short"], 1.0, PALETTE["blue"], _("q:  θ about n")),
        ("minus-q", PANEL_SHIFT / 2, g["minus_q"], g["long"], -1.0, PALETTE["vermillion"],
         _("−q:  2π − θ about −n")),
    ):
        a = axis_sign * np.asarray(axis, dtype=float)
        add_polyline(p, shift + np.array([-0.9 * a, 0.9 * a]), PALETTE["grey"], radius=0.01,
                     name=f"{side}-axis-line")
        add_arrow(p, shift, 0.85 * a, color, name=f"{side}-axis")
        add_label(p, shift + 0.95 * a, "n" if axis_sign > 0 else "−n", color)
        add_body(p, identity, offset=shift, opacity=0.25, name=f"{side}-start", scale=BODY_SCALE,
                 colors={"fuselage": PALETTE["grey"], "wings": PALETTE["grey"],
                         "fin": PALETTE["grey"]})
        add_body(p, q, offset=shift, name=f"{side}-body", scale=BODY_SCALE)
        add_polyline(p, shift + 1.4 * path, color, radius=0.025,
                     name="path-short" if side == "q" else "path-long")
        add_points(p, shift + 1.4 * path[[0, -1]], PALETTE["black"], radius=0.05,
                   name=f"{side}-ends")
        add_label(p, shift + np.array([0.0, -0.7, -1.0]), text, color, font_size=26)
    p.camera_position = [(5.4, 0.0, 2.4), (0.0, 0.0, -0.05), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.2)
    return p


def full_turn_path(axis=(0.0, 1.0, 0.0), n=9):
    """Quaternions ``q(s) = from_axis_angle(axis, s)`` at n equal steps of s in [0, 2π].

    Parameters
    ----------
    axis : array_like, shape (3,)
        Rotation axis n.
    n : int, optional
        Number of points; the last is ``q(2π) = −1``.

    Returns
    -------
    s : numpy.ndarray, shape (n,)
    q : numpy.ndarray, shape (n, 4)

    Examples
    --------
    >>> s, q = full_turn_path()
    >>> q[-1].round(12) + 0.0
    array([-1.,  0.,  0.,  0.])
    """
    s = np.linspace(0.0, 2 * np.pi, n)
    return s, qb.from_axis_angle(np.asarray(axis, dtype=float), s)


#: Arrows on the full-turn circle: (s, colour); s in (0, 2π) is the first turn, (2π, 4π) the second.
FULL_TURN_ARROWS = ((0.5 * np.pi, PALETTE["blue"]), (1.5 * np.pi, PALETTE["blue"]),
                    (2.5 * np.pi, PALETTE["sky"]), (3.5 * np.pi, PALETTE["sky"]))


def full_turn_arrow(s, scale=2.0):
    """Point and unit direction of travel of the path q(s) in the picture's plane (w, n·v), at s.

    The point is ``scale · (cos s/2, sin s/2)`` drawn as (x, z); the direction is its derivative in s,
    normalised.

    Examples
    --------
    >>> point, direction = full_turn_arrow(np.pi)
    >>> (point.round(12) + 0.0, direction.round(12) + 0.0)
    (array([0., 0., 2.]), array([-1.,  0.,  0.]))
    """
    q = qb.from_axis_angle([0.0, 1.0, 0.0], np.array([s, s + 1e-6]))
    pts = scale * np.stack([q[:, 0], np.zeros(2), q[:, 2]], axis=-1)
    d = pts[1] - pts[0]
    return pts[0], d / np.linalg.norm(d)


def build_double_cover_full_turn(n=9):
    """The path from 1 to −1 in S^3 and, along it, the body making one full turn.

    The circle is drawn in the plane of 1 and n with coordinates ``(w, n·v)``,
    scaled by 2; the body at each of the n points is turned by q(s).
    """
    # The body turns about the viewing direction, so that it turns in the picture's plane.
    axis = np.array([0.0, 1.0, 0.0])
    s, q = full_turn_path(axis, n)
    scale = 2.0
    # A point q of the plane span(1, n) has coordinates (w, v·n): horizontal, vertical.
    where = scale * np.stack([q[:, 0], np.zeros(n), q[:, 1:] @ axis], axis=-1)
    theta = np.linspace(0.0, 2 * np.pi, 181)
    circle = qb.from_axis_angle(axis, 2 * theta)
    ring = scale * np.stack([circle[:, 0], np.zeros(len(theta)), circle[:, 1:] @ axis], axis=-1)
    half = len(theta) // 2 + 1
    p = new_plotter()
    add_polyline(p, ring[:half], PALETTE["blue"], radius=0.025, name="path-first-half")
    add_polyline(p, ring[half - 1:], PALETTE["sky"], radius=0.012, name="path-second-half")
    add_points(p, where, PALETTE["black"], radius=0.05, name="path-points")
    for k in range(n):
        add_body(p, q[k], offset=where[k] * 1.0 + np.array([0.0, 0.0, 0.0]), scale=0.55,
                 name=f"body-{k}")
    for sigma, color in FULL_TURN_ARROWS:
        point, tangent = full_turn_arrow(sigma, scale)
        add_arrow(p, point + np.array([0.0, -0.05, 0.0]), 0.45 * tangent, color,
                  name=f"arrow-{sigma / np.pi:g}pi", shaft_radius=0.03, tip_length=0.2,
                  tip_radius=0.08)
    add_label(p, where[0] + np.array([0.2, 0, -0.3]), "1 (s = 0, 4π)", PALETTE["black"],
              font_size=24)
    add_label(p, where[-1] + np.array([-1.5, 0, -0.3]), "−1 (s = 2π)", PALETTE["black"],
              font_size=24)
    add_label(p, np.array([0.35, 0.0, scale + 0.35]), "n (s = π)", PALETTE["black"], font_size=24,
              name="label-n")
    add_label(p, np.array([0.15, 0.0, -scale - 0.25]), "−n (s = 3π)", PALETTE["black"],
              font_size=24, name="label-minus-n")
    add_label(p, np.array([-1.2, 0, -0.6]), _("q(s) = (cos s/2, n sin s/2)"), PALETTE["blue"],
              font_size=24)
    add_label(p, np.array([-1.2, 0, -1.0]), _("axis n: towards you"), PALETTE["black"], font_size=20)
    p.camera_position = [(0.0, -9.0, 0.1), (0.0, 0.0, 0.1), (0.0, 0.0, 1.0)]
    p.camera.zoom(0.86)
    return p


def belt_loops(lam, u):
    """Frames of a 720° belt deformed into a flat one, with both ends at 1.

    For ``λ = 0`` the belt's frame at length u is ``(cos 2πu, sin 2πu n)``
    with n = e_x (two full turns about the belt's direction); it is a great
    circle of S^3 through 1. For λ in (0, 1) it is the small circle through 1
    with the same tangent, of angular radius ``ρ = (1 − λ) π/2``, centred at
    ``cos ρ · 1 + sin ρ · j``; for ``λ = 1`` the point 1 (a flat belt).

    Parameters
    ----------
    lam : float
        Deformation parameter in [0, 1].
    u : array_like, shape (m,)
        Positions along the belt in [0, 1].

    Returns
    -------
    numpy.ndarray, shape (m, 4)
        Unit quaternions; the first and last are 1.

    Examples
    --------
    >>> f = belt_loops(0.4, np.linspace(0, 1, 5))
    >>> bool(np.allclose(np.linalg.norm(f, axis=1), 1) and np.allclose(f[[0, -1]], [1, 0, 0, 0]))
    True
    """
    u = np.asarray(u, dtype=float)
    rho = (1.0 - lam) * np.pi / 2
    one = np.array([1.0, 0.0, 0.0, 0.0])
    j = np.array([0.0, 0.0, 1.0, 0.0])
    n = np.array([0.0, 1.0, 0.0, 0.0])
    centre = np.cos(rho) * one + np.sin(rho) * j
    if np.sin(rho) < 1e-12:
        return np.tile(one, (len(u), 1))
    toward_one = (one - np.cos(rho) * centre) / np.sin(rho)
    c, s = np.cos(2 * np.pi * u)[:, None], np.sin(2 * np.pi * u)[:, None]
    return qb.normalize(np.cos(rho) * centre + np.sin(rho) * (c * toward_one + s * n))


def belt_frames(turn, u):
    """Frames of a belt twisted by `turn` radians about its direction e_x.

    Returns ``from_axis_angle(e_x, turn · u)``, shape (m, 4): a path from 1
    to the plate's orientation.
    """
    return qb.from_axis_angle([1.0, 0.0, 0.0], turn * np.asarray(u, dtype=float))


#: Length and width of the belt, in scene units.
BELT_LENGTH = 3.2
BELT_WIDTH = 0.5
#: The stages of the trick drawn in the static figure (s = 0: twisted, s = 1: done).
BELT_STAGES = (0.0, 0.3, 0.55, 1.0)
#: Spacing of the static figure's columns (stages, along x) and rows (360°, 720°, down z).
BELT_GRID = (4.1, 3.3)
_EX = np.array([1.0, 0.0, 0.0])
_EY = np.array([0.0, 1.0, 0.0])


def belt_motion(turn, s, u):
    """Frames of the belt at stage `s` of the trick, for a plate turned by `turn`.

    The belt starts twisted, ``belt_frames(turn, u)``, and at stage s its frame
    at length u is ``belt_loops(1 − s, 1 − u) · belt_frames(turn, u)``. For
    ``s = 0`` the loop factor is ``belt_frames(−4π, u)``, which takes away two
    full turns; for ``s = 1`` it is 1. So the motion takes a 720° belt to a flat
    one and a 360° belt to a 360° belt twisted the other way. The second
    factor turns about ``e_x``, which it does not move, so the belt's direction
    at u, ``rotate(frames, e_x)``, is the same for both turns: both belts take
    the same shape in space at every stage and their plates travel the same path.

    Parameters
    ----------
    turn : float
        The plate's turn in radians (``2π`` or ``4π`` in the book).
    s : float
        Stage of the trick in [0, 1].
    u : array_like, shape (m,)
        Positions along the belt in [0, 1].

    Returns
    -------
    numpy.ndarray, shape (m, 4)
        Unit quaternions from 1 (the wall) to ``from_axis_angle(e_x, turn)``
        (the plate: 1 or −1, the plate's orientation unchanged).

    Examples
    --------
    >>> u = np.linspace(0, 1, 5)
    >>> bool(np.allclose(belt_motion(4 * np.pi, 1.0, u), belt_frames(4 * np.pi, u)))
    False
    >>> bool(np.allclose(belt_motion(4 * np.pi, 0.0, u), belt_frames(4 * np.pi, u)))
    True
    >>> bool(np.allclose(belt_motion(4 * np.pi, 1.0, u), [1, 0, 0, 0]))
    True
    """
    u = np.asarray(u, dtype=float)
    s = float(s)
    if not 0.0 <= s <= 1.0:
        raise ValueError(f"Expected `s` in [0, 1], got {s!r}.")
    return qb.multiply(belt_loops(1.0 - s, 1.0 - u), belt_frames(turn, u))


def belt_shape(frames, length=BELT_LENGTH, width=BELT_WIDTH):
    """The belt in space: its centreline follows the direction of its frames.

    A belt is a ribbon: at length u its cross-section is turned by ``frames[u]``,
    its direction (tangent) is ``rotate(frames[u], e_x)`` and its width
    ``rotate(frames[u], e_y)``. The centreline is the integral of the tangent
    from the wall at the origin (trapezoidal rule), so where the frames tip out
    of the x direction the belt bends and the plate at its end moves.

    Parameters
    ----------
    frames : array_like, shape (m, 4)
        Unit quaternions along the belt, from the wall to the plate.
    length, width : float, optional
        Size of the belt.

    Returns
    -------
    dict
        ``centre`` (m, 3), ``side`` (m, 3) half-width vectors, ``plate``
        (the centreline's last point, shape (3,)) and ``plate_q`` (the last frame).

    Examples
    --------
    >>> g = belt_shape(belt_frames(2 * np.pi, np.linspace(0, 1, 9)))
    >>> g["plate"].round(12) + 0.0
    array([3.2, 0. , 0. ])
    """
    frames = np.asarray(frames, dtype=float)
    tangent = qb.rotate(frames, _EX)
    m = len(frames)
    du = length / (m - 1)
    steps = 0.5 * (tangent[1:] + tangent[:-1]) * du
    centre = np.concatenate([np.zeros((1, 3)), np.cumsum(steps, axis=0)])
    return {"centre": centre, "side": qb.rotate(frames, 0.5 * width * _EY),
            "plate": centre[-1], "plate_q": frames[-1]}


def plate_path(turn=4 * np.pi, n=49, m=97):
    """The plate's position at n equal stages of the trick (the same for both turns)."""
    u = np.linspace(0.0, 1.0, m)
    return np.array([belt_shape(belt_motion(turn, s, u))["plate"]
                     for s in np.linspace(0.0, 1.0, n)])


def _ribbon(frames, length=BELT_LENGTH, width=BELT_WIDTH):
    """The two half-width strips of the belt of :func:`belt_shape`, as surfaces."""
    g = belt_shape(frames, length, width)
    centre, side = g["centre"], g["side"]
    m = len(frames)
    strips = []
    for sign in (1.0, -1.0):
        pts = np.concatenate([centre, centre + sign * side])
        faces = []
        for k in range(m - 1):
            faces += [4, k, k + 1, m + k + 1, m + k]
        strips.append(pv.PolyData(pts, faces=np.array(faces)))
    return strips


def _plate(plotter, g, shift, name):
    """The plate at the belt's end, turned by the last frame, with a dark mark on its top edge."""
    half = 0.38
    box = pv.Box(bounds=(0.0, 0.08, -half, half, -half, half))
    mark = pv.Box(bounds=(0.0, 0.09, -0.12, 0.12, half - 0.12, half))
    for mesh, color, part in ((box, PALETTE["grey"], "plate"), (mark, PALETTE["black"], "mark")):
        mesh = mesh.triangulate()
        mesh.points = qb.rotate(g["plate_q"], mesh.points) + g["plate"] + shift
        plotter.add_mesh(mesh, color=color, name=f"{name}-{part}")


def add_belt(plotter, turn, s, shift, name, m=97, trail=True):
    """Draw the belt of `turn` at stage `s` (wall, two-coloured belt, plate, plate's path so far)."""
    u = np.linspace(0.0, 1.0, m)
    frames = belt_motion(turn, s, u)
    g = belt_shape(frames)
    a, b = _ribbon(frames)
    for strip, color, part in ((a, PALETTE["orange"], "a"), (b, PALETTE["blue"], "b")):
        strip.points += shift
        plotter.add_mesh(strip, color=color, name=f"{name}-{part}", smooth_shading=True)
    wall = pv.Box(bounds=(-0.08, 0.0, -0.38, 0.38, -0.38, 0.38))
    wall.points += shift
    plotter.add_mesh(wall, color=PALETTE["grey"], name=f"{name}-wall")
    _plate(plotter, g, shift, name)
    if trail and s > 0:
        k = max(2, int(round(48 * s)) + 1)
        path = plate_path(turn, n=49)[:k] if s == 1.0 else np.array(
            [belt_shape(belt_motion(turn, x, u))["plate"] for x in np.linspace(0, s, k)])
        add_polyline(plotter, path + shift, PALETTE["black"], radius=0.015,
                     name=f"{name}-plate-path")
    return g


def build_belt_trick(stages=BELT_STAGES):
    """The belt trick in stages: top a 360° belt, below a 720° belt, the plate moved alike.

    In each column both plates have been carried along the same path (black)
    without turning; the 720° belt ends flat, the 360° belt ends twisted the
    other way (:func:`belt_motion`).

    Returns
    -------
    pyvista.Plotter
        Actors ``belt-<row>-<col>-*`` (row 0: 360°, row 1: 720°).
    """
    p = new_plotter()
    dx, dz = BELT_GRID
    for row, (turn, text) in enumerate(((2 * np.pi, "360°"), (4 * np.pi, "720°"))):
        for col, s in enumerate(stages):
            shift = np.array([col * dx, 0.0, -row * dz])
            add_belt(p, turn, s, shift, f"belt-{row}-{col}")
        add_label(p, np.array([0.35, 0.0, -row * dz + 0.75]), text, PALETTE["black"], font_size=24)
    for col, s in enumerate(stages):
        add_label(p, np.array([col * dx + 2.0, 0.0, 1.35]), f"λ = {s:g}", PALETTE["black"],
                  font_size=22)
    # Parallel projection: the four stages are seen alike, side by side.
    p.enable_parallel_projection()
    p.camera_position = [(0.1, -1.0, 0.35), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    p.reset_camera()
    p.camera.zoom(1.5)
    return p


# ------------------------------------------------------------------------------------ explorables
#: The double-cover explorable: the body starts in pose Q_START and turns about the vertical axis.
EXPLORE_AXIS = np.array([0.0, 0.0, 1.0])
Q_START = qb.from_axis_angle([1.0, 0.0, 0.0], np.deg2rad(35.0))
EXPLORE_S = tuple(range(0, 721, 10))
#: Centre and radius of the quaternion circle, to the right of the body.
CIRCLE_CENTRE = np.array([0.0, 3.3, 0.0])
CIRCLE_RADIUS = 1.3


def double_cover_path(s_degrees, axis=EXPLORE_AXIS, q_start=Q_START):
    """The quaternion after turning the start pose by s degrees about `axis`: ``from_axis_angle(axis, s) q_start``.

    Examples
    --------
    >>> bool(np.allclose(double_cover_path(360.0), -Q_START))
    True
    >>> bool(np.allclose(double_cover_path(720.0), Q_START))
    True
    """
    turn = qb.from_axis_angle(axis, np.deg2rad(np.asarray(s_degrees, dtype=float)))
    return qb.multiply(turn, q_start)


def circle_point(q, axis=EXPLORE_AXIS, q_start=Q_START):
    """Where the quaternion q of the path is drawn: coordinates (q·q_start, q·(n q_start)) in the picture.

    The path lies in the plane of q_start and ``n q_start`` (n the pure quaternion of `axis`); the
    first coordinate is drawn along the picture's y, the second along z, about :data:`CIRCLE_CENTRE`.
    """
    n = np.concatenate([[0.0], np.asarray(axis, dtype=float)])
    e1, e2 = np.asarray(q_start, dtype=float), qb.multiply(n, q_start)
    q = np.asarray(q, dtype=float)
    a, b = q @ e1, q @ e2
    return CIRCLE_CENTRE + CIRCLE_RADIUS * np.stack([np.zeros_like(a), a, b], axis=-1)


def explorable_double_cover():
    """A path of rotations from 0 to 4π and its quaternion path from q to −q to q.

    Left: the body in the pose ``R(q(s))``, turned by s about the vertical axis n from the start
    pose, with the trail of its nose (first turn dark, second light). Right: the path q(s) on the
    great circle of S³ through q and n q, with the current point, ``q`` and ``−q`` marked. A plot
    shows the four components of q(s) against s.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    from ._render import body_parts, polyline
    from .explorable import Explorable, Parameter

    params = [Parameter("s", _("s: angle turned about n"), EXPLORE_S, 150, symbol="s", play=True)]
    ex = Explorable("double-cover-explore", params,
                    camera=[(10.5, 1.75, 2.6), (0.0, 1.75, 0.1), (0.0, 0.0, 1.0)], zoom=1.0)
    ex.transform("body", lambda s: qb.as_matrix(double_cover_path(s)), depends=("s",))
    colours = {"fuselage": PALETTE["blue"], "wings": PALETTE["sky"], "fin": PALETTE["vermillion"]}
    for part, mesh in body_parts(1.3).items():
        ex.mesh(f"body-{part}", mesh, colours[part], transform="body", smooth=False)
    ghost = {}
    for part, mesh in body_parts(1.3).items():
        g = mesh.copy()
        g.points = qb.rotate(Q_START, np.asarray(mesh.points))
        ex.mesh(f"start-{part}", g, PALETTE["grey"], opacity=0.25, smooth=False)
        ghost[part] = g
    ex.mesh("axis-n", polyline([-1.2 * EXPLORE_AXIS, 1.25 * EXPLORE_AXIS]).tube(radius=0.02, n_sides=10),
            PALETTE["black"])
    ex.label("n", lambda: (1.4 * EXPLORE_AXIS, "n"), PALETTE["black"], font_size=26)
    nose = 0.65 * 1.3 * np.array([1.0, 0.0, 0.0])

    def trail(lo, hi):
        def fn(s):
            if s <= lo:
                return None
            grid = np.linspace(lo, min(s, hi), max(2, int((min(s, hi) - lo) / 5) + 1))
            return polyline(qb.rotate(double_cover_path(grid), nose)).tube(
                radius=0.025 if lo == 0 else 0.045, n_sides=8)
        return fn

    ex.mesh("trail-first-turn", trail(0.0, 360.0), PALETTE["blue"], depends=("s",))
    ex.mesh("trail-second-turn", trail(360.0, 720.0), PALETTE["sky"], depends=("s",), opacity=0.7)
    # The quaternion circle.
    full = double_cover_path(np.linspace(0.0, 720.0, 181))
    ring = circle_point(full)
    ex.mesh("circle-first-half", polyline(ring[:91]).tube(radius=0.03, n_sides=8), PALETTE["blue"])
    ex.mesh("circle-second-half", polyline(ring[90:]).tube(radius=0.02, n_sides=8), PALETTE["sky"])
    import pyvista as pv

    dot = pv.Sphere(radius=0.11, theta_resolution=14, phi_resolution=14)
    ends = pv.PolyData(circle_point(np.array([Q_START, -Q_START]))).glyph(
        geom=pv.Sphere(radius=0.07, theta_resolution=10, phi_resolution=10), scale=False, orient=False)
    ex.mesh("q-and-minus-q", ends, PALETTE["black"])
    ex.mesh("q-now", lambda s: dot.translate(circle_point(double_cover_path(s)), inplace=False),
            PALETTE["vermillion"], depends=("s",))
    ex.label("q", lambda: (circle_point(Q_START) + np.array([0.0, 0.35, -0.1]), "q"),
             PALETTE["black"], font_size=26)
    ex.label("minus-q", lambda: (circle_point(-Q_START) + np.array([0.0, -0.45, -0.1]), "−q"),
             PALETTE["black"], font_size=26)
    ex.label("q-s", lambda s: (circle_point(double_cover_path(s)) + np.array([0.0, 0.0, 0.3]),
                               "q(s)"), PALETTE["vermillion"], depends=("s",), font_size=24)
    ex.label("s3", lambda: (CIRCLE_CENTRE + np.array([0.0, 0.0, CIRCLE_RADIUS + 0.55]),
                            _("great circle of S³ through q and nq")), PALETTE["black"], font_size=20)

    def message(s):
        if s == 0:
            return _("s = 0°: the start pose; its quaternion is q.")
        if s == 360:
            return _("s = 360°: one full turn. The body is back in its start pose, "
                     "but its quaternion is −q.")
        if s == 720:
            return _("s = 720°: two full turns; the quaternion is back at q.")
        if s < 360:
            return _("s = {s:g}°: the body has turned by {s:g}° about n; the quaternion has moved "
                     "{half:g}° along its great circle, towards −q.").format(s=s, half=s / 2)
        return _("s = {s:g}°: the body has turned by {s:g}° about n; the quaternion has moved "
                 "{half:g}° along its great circle, back towards q.").format(s=s, half=s / 2)

    ex.message(message, depends=("s",))
    ex.value("q", lambda s: double_cover_path(s), depends=("s",))
    ex.value("matrix", lambda s: qb.as_matrix(double_cover_path(s)), depends=("s",))
    grid = np.linspace(0.0, 720.0, 145)
    path = double_cover_path(grid)
    comp_colours = (PALETTE["black"], PALETTE["vermillion"], PALETTE["green"], PALETTE["blue"])
    series = []
    for k, (name, colour) in enumerate(zip(("w", "x", "y", "z"), comp_colours)):
        series.append((name, colour, (lambda k: lambda: (grid, path[:, k]))(k), (), "line"))
    series.append((_("now"), PALETTE["grey"], lambda s: ([s, s], [-1.05, 1.05]), ("s",), "dash"))
    ex.plot("components", title=_("the components of q(s)"), xlabel=_("s (degrees)"), ylabel=_("value"),
            xlim=(0, 720), ylim=(-1.05, 1.05), xticks=(0, 180, 360, 540, 720), yticks=(-1, 0, 1),
            series=series)
    return ex
