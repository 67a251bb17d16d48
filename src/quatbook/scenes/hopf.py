"""The Hopf fibration S^3 -> S^2, seen through stereographic projection.

Over each chosen point b of the base sphere S^2, the fibre
``{q : hopf(q) = b}`` is a great circle of S^3 (``quatbook.hopf_fiber``);
``quatbook.stereographic`` (from the pole −1) maps it to a circle of R^3 (or
a line, for the fibre through −1). Fibres over one circle of latitude fill a
torus; the tori are nested and any two fibres are linked once.

The base points are measured from the pole ``−e_x``: the fibre over ``−e_x``
projects to the unit circle in the yz-plane, the fibres over the latitude
at polar angle φ fill the torus around it, and the fibre over ``+e_x``
(which contains ±1) projects to the x-axis.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ._render import PALETTE, add_label, add_points, add_polyline, new_plotter

__all__ = ["LATITUDES", "LEGEND", "base_points", "fibre_points", "build_hopf_fibration"]

#: (polar angle from −e_x in degrees, number of fibres, colour) of each latitude.
LATITUDES = ((35.0, 5, PALETTE["blue"]), (70.0, 7, PALETTE["orange"]),
             (100.0, 7, PALETTE["green"]))
POLE_COLOR = PALETTE["black"]
AXIS_COLOR = PALETTE["purple"]
BASE_RADIUS = 1.5
#: The camera looks at the fibres obliquely to their common axis (the x-axis).
VIEW_DIRECTION = np.array([0.9, -1.3, 0.8]) / np.linalg.norm([0.9, -1.3, 0.8])
_UP = np.array([0.0, 0.0, 1.0])
_RIGHT = np.cross(-VIEW_DIRECTION, _UP) / np.linalg.norm(np.cross(-VIEW_DIRECTION, _UP))
_SCREEN_UP = np.cross(_RIGHT, -VIEW_DIRECTION)
#: The base sphere sits to the right of the fibres, a little higher, in screen terms.
BASE_CENTRE = 5.6 * _RIGHT + 0.9 * _SCREEN_UP

LEGEND = (
    ("latitude 35° from −eₓ and its fibres (inner torus)", PALETTE["blue"]),
    ("latitude 70° and its fibres (middle torus)", PALETTE["orange"]),
    ("latitude 100° and its fibres (outer torus)", PALETTE["green"]),
    ("the point −eₓ and its fibre, the unit circle", POLE_COLOR),
    ("the point +eₓ and its fibre, through −1: the x-axis", AXIS_COLOR),
)


def _shade(color, k, n):
    """`color` blended towards white by up to 45 % as k runs over 0..n-1."""
    rgb = np.array([int(color[i:i + 2], 16) for i in (1, 3, 5)], dtype=float)
    f = 0.45 * k / max(n - 1, 1)
    mixed = np.round(rgb + f * (255 - rgb)).astype(int)
    return "#" + "".join(f"{c:02X}" for c in mixed)


def base_points():
    """The base points of the picture and their colours.

    Returns
    -------
    list of (numpy.ndarray, str, str)
        ``(b, colour, group)`` with b a unit vector of shape (3,); group is
        ``"latitude-<deg>"``, ``"pole"`` (−e_x) or ``"axis"`` (+e_x).

    Examples
    --------
    >>> pts = base_points()
    >>> bool(np.allclose([np.linalg.norm(b) for b, _, _ in pts], 1))
    True
    """
    out = [(np.array([-1.0, 0.0, 0.0]), POLE_COLOR, "pole"),
           (np.array([1.0, 0.0, 0.0]), AXIS_COLOR, "axis")]
    for phi, count, color in LATITUDES:
        f = np.deg2rad(phi)
        for k in range(count):
            t = 2 * np.pi * (k + 0.5 * (count % 4 == 0)) / count
            b = np.array([-np.cos(f), np.sin(f) * np.cos(t), np.sin(f) * np.sin(t)])
            out.append((b, _shade(color, k, count), f"latitude-{phi:g}"))
    return out


def fibre_points(b, n=120):
    """Points of the fibre over `b` in S^3 and their stereographic images.

    Parameters
    ----------
    b : array_like, shape (3,)
        A point of S^2.
    n : int, optional
        Number of points.

    Returns
    -------
    q : numpy.ndarray, shape (n, 4)
        ``hopf_fiber(b, t)`` for n values of t: the whole circle, except for
        the fibre over +e_x, where t stays away from the pole −1.
    x : numpy.ndarray, shape (n, 3)
        ``stereographic(q)``.

    Examples
    --------
    >>> q, x = fibre_points([0.0, 1.0, 0.0])
    >>> bool(np.allclose(qb.hopf(q), [0, 1, 0]))
    True
    """
    b = np.asarray(b, dtype=float)
    if np.allclose(b, [1.0, 0.0, 0.0]):
        t = np.linspace(-0.8 * np.pi, 0.8 * np.pi, n)
    else:
        t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    q = qb.hopf_fiber(b, t)
    return q, qb.stereographic(q)


def build_hopf_fibration(n=96):
    """The fibres over the base points of :func:`base_points`, and the base sphere beside them.

    Returns
    -------
    pyvista.Plotter
        One actor ``fibre-<i>`` per fibre (same order as :func:`base_points`),
        the base sphere ``base-sphere``, its points ``base-<i>`` and
        latitude circles ``base-latitude-<deg>``.
    """
    p = new_plotter()
    for i, (b, color, group) in enumerate(base_points()):
        q, x = fibre_points(b, n)
        closed = group != "axis"
        add_polyline(p, x, color, radius=0.035 if group == "pole" else 0.025, closed=closed,
                     name=f"fibre-{i}", n_sides=6)
        add_points(p, BASE_CENTRE + BASE_RADIUS * b, color, radius=0.07, name=f"base-{i}",
                   resolution=10)
    import pyvista as pv

    sphere = pv.Sphere(radius=BASE_RADIUS * 0.985, center=BASE_CENTRE, theta_resolution=36,
                       phi_resolution=24)
    p.add_mesh(sphere, color=PALETTE["light"], opacity=0.35, name="base-sphere",
               smooth_shading=True)
    s = np.linspace(0.0, 2 * np.pi, 73)
    for phi, _, color in LATITUDES:
        f = np.deg2rad(phi)
        circle = np.stack([np.full_like(s, -np.cos(f)), np.sin(f) * np.cos(s),
                           np.sin(f) * np.sin(s)], axis=-1)
        add_polyline(p, BASE_CENTRE + BASE_RADIUS * circle, color, radius=0.012,
                     name=f"base-latitude-{phi:g}", n_sides=6)
    add_label(p, BASE_CENTRE + np.array([0.0, 0.0, 1.35 * BASE_RADIUS]), "S² (base)",
              PALETTE["black"], font_size=26)
    add_label(p, BASE_CENTRE + BASE_RADIUS * np.array([-1.15, 0, 0]) + 0.35 * _SCREEN_UP, "−eₓ", POLE_COLOR,
              font_size=24)
    add_label(p, np.array([3.2, 0.0, -0.45]), "fibre over +eₓ", AXIS_COLOR, font_size=24)
    focal = 0.5 * BASE_CENTRE - 0.5 * _SCREEN_UP
    p.camera_position = [tuple(focal + 16.0 * VIEW_DIRECTION), tuple(focal), tuple(_UP)]
    p.camera.zoom(1.1)
    return p
