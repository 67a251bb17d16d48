"""Interpolation of orientations: SLERP against NLERP, the short and the long arc, sequences.

Each scene has up to two panels:

* the unit sphere S^2 with the path of the body's nose (the image
  ``rotate(q(t), e_x)`` of one point), markers at equal steps of t;
* the plane of S^3 through q0 and q1 (coordinates ``(q·e1, q·e2)`` in the
  orthonormal basis ``e1 ∝ q0 + q1``, ``e2 ∝ q1 − q0``), where the
  quaternion path is a circular arc drawn without distortion: LERP's chord,
  NLERP's radial projection of it, SLERP's arc.

All interpolants come from the numeric core (``lerp``, ``nlerp``, ``slerp``,
``piecewise_slerp``, ``spline``).
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import quatbook as qb

from ._render import (PALETTE, add_body, add_label, add_points, add_polyline, new_plotter)

__all__ = ["Q0", "Q1", "N_STEPS", "LEGEND_SLERP_NLERP", "LEGEND_SHORT_LONG", "LEGEND_SEQUENCE",
           "KEYS", "nose", "plane_coordinates", "slerp_nlerp_geometry", "short_long_geometry",
           "sequence_geometry", "build_slerp_vs_nlerp", "build_short_long_arc",
           "build_sequence_interpolation"]

#: Start and end poses: 160° apart, so that NLERP's uneven pace is plain to see.
Q0 = qb.from_axis_angle([0.0, 0.0, 1.0], np.deg2rad(-30.0))
Q1 = qb.multiply(qb.from_axis_angle([0.7, 0.0, 0.7], np.deg2rad(160.0)), Q0)
#: Number of equal steps of t (markers at t = 0, 1/N_STEPS, ..., 1).
N_STEPS = 10
NOSE = np.array([1.0, 0.0, 0.0])
SPHERE_CENTRE = np.array([0.0, -1.3, 0.0])
PLANE_CENTRE = np.array([0.0, 1.45, -0.1])
PLANE_RADIUS = 1.05
SLERP_COLOR = PALETTE["blue"]
NLERP_COLOR = PALETTE["orange"]
LONG_COLOR = PALETTE["vermillion"]

LEGEND_SLERP_NLERP = (
    ("SLERP, equal steps of t", SLERP_COLOR),
    ("NLERP, equal steps of t", NLERP_COLOR),
    ("LERP's chord", PALETTE["grey"]),
    ("start and end (q₀, q₁)", PALETTE["black"]),
)
LEGEND_SHORT_LONG = (
    ("short arc: q₀ to q₁", SLERP_COLOR),
    ("long arc: q₀ to −q₁", LONG_COLOR),
    ("q₀, q₁, −q₁", PALETTE["black"]),
)
LEGEND_SEQUENCE = (
    ("piecewise SLERP (kinks at the keys)", NLERP_COLOR),
    ("C¹ spline (squad)", SLERP_COLOR),
    ("key poses", PALETTE["black"]),
)


def nose(q):
    """Image of the body's nose direction e_x under the rotations `q` (shape (..., 4))."""
    return qb.rotate(q, NOSE)


def plane_coordinates(q, q0, q1):
    """Coordinates of quaternions `q` in the plane of S^3 through 0, `q0` and `q1`.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions in (or projected onto) that plane.
    q0, q1 : array_like, shape (4,)
        Unit quaternions, not parallel.

    Returns
    -------
    numpy.ndarray, shape (..., 2)
        ``(q·e1, q·e2)`` with ``e1`` the unit vector along ``q0 + q1`` and
        ``e2`` along ``q1 − q0`` (orthonormal for unit q0, q1): q0 and q1
        sit symmetrically about e1.

    Examples
    --------
    >>> plane_coordinates([0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 1, 0]) * np.sqrt(2)
    array([1., 1.])
    """
    q0 = np.asarray(q0, dtype=float)
    q1 = np.asarray(q1, dtype=float)
    e1 = (q0 + q1) / np.linalg.norm(q0 + q1)
    e2 = (q1 - q0) / np.linalg.norm(q1 - q0)
    q = np.asarray(q, dtype=float)
    return np.stack([q @ e1, q @ e2], axis=-1)


def _plane_points(xy, scale=PLANE_RADIUS, centre=PLANE_CENTRE):
    """Place plane coordinates in the 3D panel, facing the camera: e1 up, e2 to the right."""
    xy = np.asarray(xy, dtype=float)
    return centre + scale * np.stack([np.zeros(xy.shape[:-1]), xy[..., 1], xy[..., 0]], axis=-1)


def slerp_nlerp_geometry(q0=Q0, q1=Q1, n_steps=N_STEPS):
    """SLERP, NLERP and LERP at equal steps of t, and the nose's images.

    Returns
    -------
    dict
        ``t`` (n_steps + 1,); ``slerp``, ``nlerp``, ``lerp`` (n_steps + 1, 4);
        ``slerp_nose``, ``nlerp_nose`` (n_steps + 1, 3); and the plane
        coordinates ``slerp_xy``, ``nlerp_xy``, ``lerp_xy`` (n_steps + 1, 2).

    Examples
    --------
    >>> g = slerp_nlerp_geometry()
    >>> steps = qb.angle_between(g["slerp"][:-1], g["slerp"][1:])
    >>> bool(np.ptp(steps) < 1e-9)
    True
    """
    t = np.linspace(0.0, 1.0, n_steps + 1)
    out = {"t": t, "slerp": qb.slerp(q0, q1, t), "nlerp": qb.nlerp(q0, q1, t),
           "lerp": qb.lerp(q0, q1, t)}
    for key in ("slerp", "nlerp"):
        out[f"{key}_nose"] = nose(out[key])
    for key in ("slerp", "nlerp", "lerp"):
        out[f"{key}_xy"] = plane_coordinates(out[key], q0, q1)
    return out


def _sphere_panel(p, centre=SPHERE_CENTRE):
    sphere = pv.Sphere(radius=0.985, center=centre, theta_resolution=48, phi_resolution=32)
    p.add_mesh(sphere, color=PALETTE["light"], opacity=0.3, name="sphere", smooth_shading=True)
    add_label(p, centre + np.array([0.0, 0.0, 1.3]), "S²: the nose's path", PALETTE["black"],
              font_size=24)


def _circle_panel(p, label="plane of q₀, q₁ in S³"):
    s = np.linspace(0.0, 2 * np.pi, 121)
    add_polyline(p, _plane_points(np.stack([np.cos(s), np.sin(s)], axis=-1)), PALETTE["grey"],
                 radius=0.006, closed=True, name="unit-circle")
    add_points(p, PLANE_CENTRE, PALETTE["black"], radius=0.03, name="origin")
    add_label(p, PLANE_CENTRE + np.array([0.0, -0.9, 1.62 * PLANE_RADIUS]), label,
              PALETTE["black"], font_size=24)


def build_slerp_vs_nlerp(q0=Q0, q1=Q1, n_steps=N_STEPS):
    """SLERP's even steps against NLERP's uneven ones, on S^2 and in the plane of the arc.

    Returns
    -------
    pyvista.Plotter
        Actors ``slerp-markers``, ``nlerp-markers`` (sphere panel),
        ``slerp-plane-markers``, ``nlerp-plane-markers``, ``lerp-chord``,
        ``lerp-markers``, ``rays`` (plane panel), ``body-start``,
        ``body-end``.
    """
    g = slerp_nlerp_geometry(q0, q1, n_steps)
    p = new_plotter()
    _sphere_panel(p)
    fine = np.linspace(0.0, 1.0, 97)
    add_polyline(p, SPHERE_CENTRE + nose(qb.slerp(q0, q1, fine)), PALETTE["grey"],
                 radius=0.008, name="nose-path")
    add_points(p, SPHERE_CENTRE + g["slerp_nose"], SLERP_COLOR, radius=0.05,
               name="slerp-markers")
    add_points(p, SPHERE_CENTRE + 1.14 * g["nlerp_nose"], NLERP_COLOR, radius=0.05,
               name="nlerp-markers")
    add_body(p, q0, offset=SPHERE_CENTRE, scale=0.9, name="body-start")
    add_body(p, q1, offset=SPHERE_CENTRE, scale=0.9, name="body-end", opacity=0.35)

    _circle_panel(p)
    add_polyline(p, _plane_points(g["lerp_xy"][[0, -1]]), PALETTE["grey"], radius=0.01,
                 name="lerp-chord")
    add_points(p, _plane_points(g["lerp_xy"]), PALETTE["grey"], radius=0.025, name="lerp-markers")
    rays = []
    for xy in g["nlerp_xy"]:
        rays.append(pv.Line(PLANE_CENTRE, _plane_points(xy)))
    p.add_mesh(pv.merge(rays), color=NLERP_COLOR, line_width=2, name="rays")
    add_points(p, _plane_points(g["nlerp_xy"]), NLERP_COLOR, radius=0.04,
               name="nlerp-plane-markers")
    add_points(p, _plane_points(1.1 * g["slerp_xy"]), SLERP_COLOR, radius=0.04,
               name="slerp-plane-markers")
    add_label(p, _plane_points(1.18 * g["slerp_xy"][0]) + np.array([0, 0, 0.05]), "q₀",
              PALETTE["black"])
    add_label(p, _plane_points(1.18 * g["slerp_xy"][-1]), "q₁", PALETTE["black"])
    add_label(p, _plane_points(1.3 * g["slerp_xy"][n_steps // 2]), "SLERP", SLERP_COLOR,
              font_size=24)
    add_label(p, _plane_points(0.35 * g["nlerp_xy"][n_steps // 2]) + np.array([0, 0, -0.35]),
              "NLERP", NLERP_COLOR, font_size=24)
    p.camera_position = [(9.5, 0.1, 1.2), (0.0, 0.1, 0.15), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.45)
    return p


def short_long_geometry(q0=Q0, q1=None, n=97):
    """The short arc from q0 to q1 and the long one from q0 to −q1.

    Parameters
    ----------
    q0 : array_like, shape (4,)
        Start.
    q1 : array_like, shape (4,), optional
        End, in q0's hemisphere (``q0·q1 > 0``); default: 100° from q0 as a
        rotation.
    n : int, optional
        Points per arc.

    Returns
    -------
    dict
        ``q1``, ``short`` = ``slerp(q0, q1, t)``, ``long`` =
        ``slerp(q0, −q1, t, shortest=False)`` (shape (n, 4)), their noses
        ``short_nose``, ``long_nose`` and plane coordinates ``short_xy``,
        ``long_xy``.

    Examples
    --------
    >>> g = short_long_geometry()
    >>> bool(np.allclose(g["short_nose"][-1], g["long_nose"][-1]))
    True
    """
    if q1 is None:
        q1 = qb.multiply(qb.from_axis_angle([0.7, 0.0, 0.7], np.deg2rad(100.0)), q0)
    q1 = np.asarray(q1, dtype=float)
    t = np.linspace(0.0, 1.0, n)
    out = {"q1": q1, "short": qb.slerp(q0, q1, t), "long": qb.slerp(q0, -q1, t, shortest=False)}
    for key in ("short", "long"):
        out[f"{key}_nose"] = nose(out[key])
        out[f"{key}_xy"] = plane_coordinates(out[key], q0, q1)
    return out


def build_short_long_arc(q0=Q0, q1=None):
    """q1 and −q1 are one pose, but SLERP to −q1 takes the long way round.

    Returns
    -------
    pyvista.Plotter
        Actors ``short-nose``, ``long-nose`` (sphere), ``short-arc``,
        ``long-arc`` (plane), bodies ``body-start``, ``body-end``.
    """
    g = short_long_geometry(q0, q1)
    p = new_plotter()
    _sphere_panel(p)
    add_polyline(p, SPHERE_CENTRE + g["short_nose"], SLERP_COLOR, radius=0.025, name="short-nose")
    add_polyline(p, SPHERE_CENTRE + 1.06 * g["long_nose"], LONG_COLOR, radius=0.025,
                 name="long-nose")
    add_points(p, SPHERE_CENTRE + g["short_nose"][::12], SLERP_COLOR, radius=0.045,
               name="short-markers")
    add_points(p, SPHERE_CENTRE + 1.06 * g["long_nose"][::12], LONG_COLOR, radius=0.045,
               name="long-markers")
    add_body(p, q0, offset=SPHERE_CENTRE, scale=0.9, name="body-start")
    add_body(p, g["q1"], offset=SPHERE_CENTRE, scale=0.9, name="body-end", opacity=0.35)

    _circle_panel(p, "plane of q₀, q₁, −q₁ in S³")
    add_polyline(p, _plane_points(g["short_xy"]), SLERP_COLOR, radius=0.025, name="short-arc")
    add_polyline(p, _plane_points(g["long_xy"]), LONG_COLOR, radius=0.025, name="long-arc")
    ends = np.array([g["short_xy"][0], g["short_xy"][-1], g["long_xy"][-1]])
    add_points(p, _plane_points(ends), PALETTE["black"], radius=0.05, name="ends")
    for xy, text in zip(ends, ("q₀", "q₁", "−q₁")):
        add_label(p, _plane_points(1.2 * xy), text, PALETTE["black"])
    add_label(p, _plane_points(0.55 * g["short_xy"][48]), "short", SLERP_COLOR, font_size=24)
    add_label(p, _plane_points(0.5 * g["long_xy"][48]), "long", LONG_COLOR, font_size=24)
    p.camera_position = [(9.5, 0.1, 1.2), (0.0, 0.1, 0.15), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.45)
    return p


#: Five key poses: the nose zig-zags round the sphere (heading, latitude in degrees), so
#: that piecewise SLERP turns sharply at the keys.
KEY_HEADINGS_LATITUDES = ((0.0, 30.0), (45.0, -30.0), (90.0, 30.0), (135.0, -30.0),
                          (180.0, 30.0))
KEYS = np.array([
    qb.multiply(qb.from_axis_angle([0.0, 0.0, 1.0], np.deg2rad(heading)),
                qb.from_axis_angle([0.0, 1.0, 0.0], np.deg2rad(-latitude)))
    for heading, latitude in KEY_HEADINGS_LATITUDES
])


def sequence_geometry(keys=KEYS, per_segment=48):
    """Nose paths of piecewise SLERP and of the C¹ spline through `keys`.

    Returns
    -------
    dict
        ``t`` (knots at 0, 1, ..., n - 1), ``piecewise``, ``spline``
        (quaternions), ``piecewise_nose``, ``spline_nose``, ``key_nose``.

    Examples
    --------
    >>> g = sequence_geometry()
    >>> bool(np.allclose(g["spline_nose"][::48], g["key_nose"]))
    True
    """
    keys = np.asarray(keys, dtype=float)
    t = np.linspace(0.0, len(keys) - 1, per_segment * (len(keys) - 1) + 1)
    out = {"t": t, "piecewise": qb.piecewise_slerp(keys, t), "spline": qb.spline(keys, t)}
    out["piecewise_nose"] = nose(out["piecewise"])
    out["spline_nose"] = nose(out["spline"])
    out["key_nose"] = nose(keys)
    return out


def build_sequence_interpolation(keys=KEYS):
    """Piecewise SLERP (great-circle pieces, kinks at the keys) against the C¹ spline.

    Returns
    -------
    pyvista.Plotter
        Actors ``piecewise-nose``, ``spline-nose``, ``keys`` and small
        bodies ``key-<i>-*`` at the keys.
    """
    g = sequence_geometry(keys)
    p = new_plotter()
    centre = np.zeros(3)
    sphere = pv.Sphere(radius=0.985, center=centre, theta_resolution=48, phi_resolution=32)
    p.add_mesh(sphere, color=PALETTE["light"], opacity=0.35, name="sphere", smooth_shading=True)
    add_polyline(p, 1.0 * g["piecewise_nose"], NLERP_COLOR, radius=0.022, name="piecewise-nose")
    add_polyline(p, 1.04 * g["spline_nose"], SLERP_COLOR, radius=0.022, name="spline-nose")
    add_points(p, 1.02 * g["key_nose"], PALETTE["black"], radius=0.05, name="keys")
    for i, (q, tip) in enumerate(zip(np.asarray(keys), g["key_nose"])):
        add_body(p, q, offset=1.45 * tip, scale=0.45, name=f"key-{i}")
        add_label(p, 1.8 * tip, f"q{'₀₁₂₃₄₅₆₇₈₉'[i]}", PALETTE["black"], font_size=26)
    p.camera_position = [(0.0, 5.6, 2.2), (0.0, 0.0, -0.1), (0.0, 0.0, 1.0)]
    p.camera.zoom(1.05)
    return p
