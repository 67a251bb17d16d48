"""Rodrigues' formula: a vector r rotated about the unit axis n by the angle θ.

The scene draws what the lecture's derivation names: the axis n, the vector
r, its part r₁ = (r·n)n along the axis, its part r₂ = r − r₁ perpendicular to
it, the vector n × r, the arc that the tip of r sweeps, and the image r′. The
arc and r′ come from the numeric core (``rotate(from_axis_angle(n, s), r)``).
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ._render import PALETTE, add_arrow, add_label, add_polyline, new_plotter

__all__ = ["DEFAULTS", "LEGEND", "rodrigues_geometry", "build_rodrigues"]

#: The book's picture: an oblique axis, a vector well off it, θ = 110°.
DEFAULTS = {
    "axis": (0.0, 0.0, 1.0),
    "r": (1.0, 0.2, 0.7),
    "angle": np.deg2rad(110.0),
}

LEGEND = (
    ("axis n", PALETTE["blue"]),
    ("r", PALETTE["black"]),
    ("r₁ = (r·n)n", PALETTE["orange"]),
    ("r₂ = r − r₁", PALETTE["green"]),
    ("n × r", PALETTE["vermillion"]),
    ("r′ and the arc swept", PALETTE["purple"]),
)


def rodrigues_geometry(axis, r, angle, n_arc=64):
    """The vectors of the Rodrigues picture.

    Parameters
    ----------
    axis : array_like, shape (3,)
        Axis of rotation (normalised here).
    r : array_like, shape (3,)
        The vector rotated.
    angle : float
        Angle θ in radians (counter-clockwise seen from the tip of n).
    n_arc : int, optional
        Number of points on the arc.

    Returns
    -------
    dict
        ``n, r, r1, r2, n_x_r, r_rotated`` (shape (3,)) and ``arc``
        (shape (n_arc, 3)), the tip of ``rotate(from_axis_angle(n, s), r)``
        for s from 0 to θ.

    Examples
    --------
    >>> g = rodrigues_geometry((0, 0, 1), (1, 0, 1), np.pi / 2)
    >>> np.round(g["r_rotated"], 12) + 0.0
    array([0., 1., 1.])
    >>> np.round(g["r1"], 12) + 0.0
    array([0., 0., 1.])
    """
    axis = np.asarray(axis, dtype=float)
    n = axis / np.linalg.norm(axis)
    r = np.asarray(r, dtype=float)
    r1 = np.dot(r, n) * n
    s = np.linspace(0.0, angle, n_arc)
    arc = qb.rotate(qb.from_axis_angle(n, s), r)
    return {
        "n": n,
        "r": r,
        "r1": r1,
        "r2": r - r1,
        "n_x_r": np.cross(n, r),
        "r_rotated": qb.rotate(qb.from_axis_angle(n, angle), r),
        "arc": arc,
    }


def build_rodrigues(axis=DEFAULTS["axis"], r=DEFAULTS["r"], angle=DEFAULTS["angle"]):
    """Build the Rodrigues scene.

    Parameters
    ----------
    axis, r : array_like, shape (3,)
        Axis and vector (see :func:`rodrigues_geometry`).
    angle : float
        Rotation angle θ in radians.

    Returns
    -------
    pyvista.Plotter
        Off-screen plotter with named actors ``axis, n, r, r1, r2, n_x_r,
        r_rotated, arc, circle``.
    """
    g = rodrigues_geometry(axis, r, angle)
    n, r1 = g["n"], g["r1"]
    p = new_plotter()
    add_polyline(p, [-0.2 * n, 1.4 * n], PALETTE["blue"], radius=0.008, name="axis")
    add_arrow(p, (0, 0, 0), 0.95 * n, PALETTE["blue"], name="n")
    full = qb.rotate(qb.from_axis_angle(n, np.linspace(0, 2 * np.pi, 121)), g["r"])
    add_polyline(p, full, PALETTE["grey"], radius=0.005, closed=True, name="circle")
    add_arrow(p, (0, 0, 0), g["r"], PALETTE["black"], name="r")
    add_arrow(p, (0, 0, 0), r1, PALETTE["orange"], name="r1", shaft_radius=0.025)
    add_arrow(p, r1, g["r2"], PALETTE["green"], name="r2")
    add_arrow(p, r1, g["n_x_r"], PALETTE["vermillion"], name="n_x_r")
    add_arrow(p, (0, 0, 0), g["r_rotated"], PALETTE["purple"], name="r_rotated")
    add_polyline(p, g["arc"], PALETTE["purple"], radius=0.014, name="arc")

    add_label(p, 1.42 * n, "n", PALETTE["blue"])
    add_label(p, 1.08 * g["r"], "r", PALETTE["black"])
    add_label(p, 0.45 * r1 + np.array([-0.3, -0.27, 0]), "r₁", PALETTE["orange"])
    add_label(p, r1 + 0.6 * g["r2"] + np.array([0, 0, 0.08]), "r₂", PALETTE["green"])
    add_label(p, r1 + 1.12 * g["n_x_r"], "n × r", PALETTE["vermillion"])
    add_label(p, 1.1 * g["r_rotated"], "r′", PALETTE["purple"])
    mid = g["arc"][len(g["arc"]) // 2]
    add_label(p, r1 + 1.2 * (mid - r1), "θ", PALETTE["purple"])

    p.camera_position = [(3.2, -3.4, 2.6), (0.0, 0.15, 0.62), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.3)
    return p
