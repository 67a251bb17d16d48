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
  being a quaternion path; a 360° twist (a path from 1 to −1) and a 720° twist
  (a loop from 1 to 1) that deforms, with both ends fixed, into a flat belt.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import quatbook as qb

from ._render import (PALETTE, add_arrow, add_body, add_label, add_points, add_polyline,
                      new_plotter)

__all__ = ["LEGEND_ANTIPODAL", "LEGEND_FULL_TURN", "LEGEND_BELT", "antipodal_paths",
           "build_double_cover_antipodal", "full_turn_path", "build_double_cover_full_turn",
           "belt_frames", "belt_loops", "build_belt_trick"]

AXIS = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
ANGLE = np.deg2rad(100.0)
NOSE = np.array([0.45, 0.0, 0.0])
PANEL_SHIFT = np.array([0.0, 2.4, 0.0])
BODY_SCALE = 1.3

LEGEND_ANTIPODAL = (
    ("left: q, axis n, angle θ", PALETTE["blue"]),
    ("right: −q, axis −n, angle 2π − θ", PALETTE["vermillion"]),
    ("nose's path", PALETTE["black"]),
    ("start pose", PALETTE["grey"]),
)
LEGEND_FULL_TURN = (
    ("path q(s), 0 ≤ s ≤ 2π, in the plane of 1 and n", PALETTE["blue"]),
    ("its second half (−1 back to 1)", PALETTE["sky"]),
    ("the body turned by q(s)", PALETTE["blue"]),
)
LEGEND_BELT = (
    ("one edge of the belt", PALETTE["orange"]),
    ("the other edge", PALETTE["blue"]),
    ("wall and plate", PALETTE["grey"]),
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
        ("q", -PANEL_SHIFT / 2, g["q"], g["short"], 1.0, PALETTE["blue"], "q:  θ about n"),
        ("minus-q", PANEL_SHIFT / 2, g["minus_q"], g["long"], -1.0, PALETTE["vermillion"],
         "−q:  2π − θ about −n"),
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
    add_label(p, where[0] + np.array([0.15, 0, -0.25]), "1", PALETTE["black"])
    add_label(p, where[-1] + np.array([-0.45, 0, -0.25]), "−1", PALETTE["black"])
    add_label(p, np.array([-1.2, 0, -0.8]), "q(s) = (cos s/2, n sin s/2)", PALETTE["blue"],
              font_size=24)
    p.camera_position = [(0.0, -9.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.0)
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


def _ribbon(frames, length=3.2, width=0.5):
    """Two half-width strips of a ribbon along x whose cross-section at u is turned by frames[u]."""
    m = len(frames)
    x = np.linspace(0.0, length, m)
    centre = np.stack([x, np.zeros(m), np.zeros(m)], axis=-1)
    side = qb.rotate(frames, np.array([0.0, width / 2, 0.0]))
    strips = []
    for sign in (1.0, -1.0):
        pts = np.concatenate([centre, centre + sign * side])
        faces = []
        for k in range(m - 1):
            faces += [4, k, k + 1, m + k + 1, m + k]
        strips.append(pv.PolyData(pts, faces=np.array(faces)))
    return strips


def build_belt_trick(m=97):
    """Five belts, wall on the left and plate on the right, plate turned a whole number of times.

    Top: a 360° twist (frames from 1 to −1; cannot be undone with fixed
    ends). Below: a 720° twist (a loop from 1 to 1) and three stages of its
    deformation (:func:`belt_loops`), ending flat.
    """
    u = np.linspace(0.0, 1.0, m)
    rows = [("360°", belt_frames(2 * np.pi, u))]
    for lam, text in ((0.0, "720°"), (0.45, "720°, deformed"), (0.8, "720°, deformed"),
                      (1.0, "720°, undone")):
        rows.append((text, belt_loops(lam, u)))
    p = new_plotter()
    gap = 0.95
    for i, (text, frames) in enumerate(rows):
        z = -i * gap
        shift = np.array([0.0, 0.0, z])
        a, b = _ribbon(frames)
        a.points += shift
        b.points += shift
        p.add_mesh(a, color=PALETTE["orange"], name=f"belt-{i}-a", smooth_shading=True)
        p.add_mesh(b, color=PALETTE["blue"], name=f"belt-{i}-b", smooth_shading=True)
        wall = pv.Box(bounds=(-0.08, 0.0, -0.38, 0.38, z - 0.38, z + 0.38))
        plate = pv.Box(bounds=(3.2, 3.28, -0.38, 0.38, z - 0.38, z + 0.38))
        p.add_mesh(wall, color=PALETTE["grey"], name=f"wall-{i}")
        p.add_mesh(plate, color=PALETTE["grey"], name=f"plate-{i}")
        add_label(p, np.array([-1.7, 0.0, z - 0.08]), text, PALETTE["black"], font_size=24)
    p.camera_position = [(1.2, -7.6, 1.2), (1.1, 0.0, -1.9), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.0)
    return p
