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

from ._text import N_, _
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
    (N_("SLERP: dots at equal steps of t"), SLERP_COLOR),
    (N_("NLERP: rings at equal steps of t"), NLERP_COLOR),
    (N_("LERP's chord"), PALETTE["grey"]),
    (N_("start and end (q₀, q₁)"), PALETTE["black"]),
)
LEGEND_EXPLORE = (
    (N_("SLERP: dots at equal steps of t, the aeroplane"), SLERP_COLOR),
    (N_("NLERP: rings at equal steps of t, the faded twin"), NLERP_COLOR),
    (N_("the nose's path"), PALETTE["grey"]),
)
LEGEND_SHORT_LONG = (
    (N_("short arc: q₀ to q₁"), SLERP_COLOR),
    (N_("long arc: q₀ to −q₁"), LONG_COLOR),
    (N_("q₀, q₁, −q₁"), PALETTE["black"]),
)
LEGEND_SEQUENCE = (
    (N_("piecewise SLERP (kinks at the keys)"), NLERP_COLOR),
    (N_("C¹ spline (squad)"), SLERP_COLOR),
    (N_("key poses"), PALETTE["black"]),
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
    add_label(p, centre + np.array([0.0, 0.0, 1.3]), _("S²: the nose's path"), PALETTE["black"],
              font_size=24)


def _circle_panel(p, label=None):
    label = _("plane of q₀, q₁ in S³") if label is None else label
    s = np.linspace(0.0, 2 * np.pi, 121)
    add_polyline(p, _plane_points(np.stack([np.cos(s), np.sin(s)], axis=-1)), PALETTE["grey"],
                 radius=0.006, closed=True, name="unit-circle")
    add_points(p, PLANE_CENTRE, PALETTE["black"], radius=0.03, name="origin")
    add_label(p, PLANE_CENTRE + np.array([0.0, -0.9, 1.62 * PLANE_RADIUS]), label,
              PALETTE["black"], font_size=24)


#: Inner and outer radius of NLERP's ring markers: a ring around the path, so that a SLERP dot at
#: the same place shows through it and both sets of markers sit ON the path.
RING_RADII = (0.05, 0.08)


def ring_markers(centres, normals, inner=RING_RADII[0], outer=RING_RADII[1]):
    """Flat rings centred at `centres` (shape (n, 3)), facing along `normals` ((n, 3) or (3,)).

    Each ring's points are symmetric about its centre, so the mean of a ring's points is its
    centre (the tests read the markers' positions that way).
    """
    centres = np.asarray(centres, dtype=float).reshape(-1, 3)
    normals = np.broadcast_to(np.asarray(normals, dtype=float), centres.shape)
    rings = [pv.Disc(center=c, inner=inner, outer=outer, normal=n, r_res=1, c_res=24)
             for c, n in zip(centres, normals)]
    return pv.merge(rings, merge_points=False)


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
    add_points(p, SPHERE_CENTRE + g["slerp_nose"], SLERP_COLOR, radius=0.04,
               name="slerp-markers")
    p.add_mesh(ring_markers(SPHERE_CENTRE + g["nlerp_nose"], g["nlerp_nose"]), color=NLERP_COLOR,
               name="nlerp-markers", smooth_shading=False)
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
    add_points(p, _plane_points(g["slerp_xy"]), SLERP_COLOR, radius=0.03,
               name="slerp-plane-markers")
    p.add_mesh(ring_markers(_plane_points(g["nlerp_xy"]), np.array([1.0, 0.0, 0.0]),
                            inner=0.04, outer=0.065),
               color=NLERP_COLOR, name="nlerp-plane-markers", smooth_shading=False)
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

    _circle_panel(p, _("plane of q₀, q₁, −q₁ in S³"))
    add_polyline(p, _plane_points(g["short_xy"]), SLERP_COLOR, radius=0.025, name="short-arc")
    add_polyline(p, _plane_points(g["long_xy"]), LONG_COLOR, radius=0.025, name="long-arc")
    ends = np.array([g["short_xy"][0], g["short_xy"][-1], g["long_xy"][-1]])
    add_points(p, _plane_points(ends), PALETTE["black"], radius=0.05, name="ends")
    for xy, text in zip(ends, ("q₀", "q₁", "−q₁")):
        add_label(p, _plane_points(1.2 * xy), text, PALETTE["black"])
    add_label(p, _plane_points(0.55 * g["short_xy"][48]), _("short"), SLERP_COLOR, font_size=24)
    add_label(p, _plane_points(0.5 * g["long_xy"][48]), _("long"), LONG_COLOR, font_size=24)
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


# ---------------------------------------------------------------------- the explorable
#: Grids of the explorable: t, and the angle φ (degrees) of the rotation from q₀ to q₁.
EXPLORE_T = tuple(np.round(np.linspace(0.0, 1.0, 21), 10))
EXPLORE_ANGLE = tuple(range(20, 181, 20))
EXPLORE_DEFAULTS = {"t": 0.25, "angle": 160.0}
#: The axis of the rotation from q₀ to q₁ (the book's example's).
EXPLORE_AXIS = np.array([0.7, 0.0, 0.7]) / np.linalg.norm([0.7, 0.0, 0.7])
#: Points of the curves of the angle against t.
CURVE_POINTS = 81
#: The explorable's sphere sits at the origin.
EXPLORE_CENTRE = np.zeros(3)


def explore_keys(angle):
    """The explorable's keys: q₀ = Q0 and q₁ = (turn by `angle` degrees about the axis) q₀."""
    return Q0, qb.multiply(qb.from_axis_angle(EXPLORE_AXIS, np.deg2rad(angle)), Q0)


def turned_angles(angle, t):
    """Angles (degrees) from q₀ of SLERP and of NLERP at `t` (array): ``angle_between``.

    >>> s, n = turned_angles(160.0, np.array([0.0, 0.5, 1.0]))
    >>> np.round(s, 9).tolist(), np.round(n, 9).tolist()
    ([0.0, 80.0, 160.0], [0.0, 80.0, 160.0])
    """
    q0, q1 = explore_keys(angle)
    t = np.asarray(t, dtype=float)
    return (np.rad2deg(qb.angle_between(q0, qb.slerp(q0, q1, t))),
            np.rad2deg(qb.angle_between(q0, qb.nlerp(q0, q1, t))))


def nlerp_lag(angle):
    """The largest lag (degrees) of NLERP behind SLERP for keys `angle` degrees apart, and where.

    >>> lag, t = nlerp_lag(160.0)
    >>> bool(lag > 5) and bool(0 < t < 0.5)
    True
    """
    t = np.linspace(0.0, 0.5, 501)
    s, n = turned_angles(angle, t)
    k = int(np.argmax(s - n))
    return float(s[k] - n[k]), float(t[k])


def interpolation_message(t, angle):
    """The sentence under the explorable: how far each has turned, and NLERP's largest lag."""
    s, n = (float(a) for a in turned_angles(angle, t))
    lag, at = nlerp_lag(angle)
    gap = s - n
    fields = dict(t=t, angle=angle, s=s, percent=100 * t, n=n, gap=abs(gap), lag=lag, at=at)
    if gap > 0.05:
        text = _("t = {t:.2f}, keys {angle:g}° apart: SLERP has turned {s:.1f}° ({percent:.0f} % of "
                 "the way), NLERP {n:.1f}°, {gap:.1f}° behind SLERP. At this angle NLERP lags "
                 "at most {lag:.1f}° (at t = {at:.2f}); the lag grows with the angle.")
    elif gap < -0.05:
        text = _("t = {t:.2f}, keys {angle:g}° apart: SLERP has turned {s:.1f}° ({percent:.0f} % of "
                 "the way), NLERP {n:.1f}°, {gap:.1f}° ahead of SLERP. At this angle NLERP lags "
                 "at most {lag:.1f}° (at t = {at:.2f}); the lag grows with the angle.")
    else:
        text = _("t = {t:.2f}, keys {angle:g}° apart: SLERP has turned {s:.1f}° ({percent:.0f} % of "
                 "the way), NLERP {n:.1f}°, {gap:.1f}° level with SLERP. At this angle NLERP lags "
                 "at most {lag:.1f}° (at t = {at:.2f}); the lag grows with the angle.")
    return text.format(**fields)


def explorable_interpolation():
    """SLERP and NLERP: controls for t and the angle between the keys; the angle-versus-t curves.

    On S² the nose's path from q₀ to q₁ with eleven SLERP dots and eleven NLERP rings at equal
    steps of t (both on the path: they trace the same rotations), and the aeroplane at SLERP(t)
    with its NLERP(t) twin faded; beside it, the angle turned from q₀ against t for both.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    from ._render import body_parts, polyline, BODY_COLORS
    from .explorable import Explorable, Parameter

    params = [
        Parameter("t", "t", EXPLORE_T, EXPLORE_DEFAULTS["t"], unit="", symbol="t", play=True),
        Parameter("angle", _("angle between the keys"), EXPLORE_ANGLE, EXPLORE_DEFAULTS["angle"],
                  symbol=_("angle")),
    ]
    ex = Explorable("slerp-nlerp-explore", params,
                    camera=[(4.6, -1.2, 2.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)], zoom=1.25)
    both = ("t", "angle")
    ex.mesh("sphere", pv.Sphere(radius=0.985, theta_resolution=48, phi_resolution=32),
            PALETTE["light"], opacity=0.3)
    fine = np.linspace(0.0, 1.0, 97)
    steps = np.linspace(0.0, 1.0, N_STEPS + 1)

    def keys(angle):
        return explore_keys(angle)

    ex.mesh("nose-path", lambda angle: polyline(nose(qb.slerp(*keys(angle), fine))).tube(
        radius=0.008, n_sides=8), PALETTE["grey"], depends=("angle",), smooth=False)
    sphere = pv.Sphere(radius=0.035, theta_resolution=12, phi_resolution=12)
    ex.mesh("slerp-steps", lambda angle: pv.PolyData(nose(qb.slerp(*keys(angle), steps))).glyph(
        geom=sphere, scale=False, orient=False), SLERP_COLOR, depends=("angle",))
    ex.mesh("nlerp-steps", lambda angle: ring_markers(nose(qb.nlerp(*keys(angle), steps)),
                                                      nose(qb.nlerp(*keys(angle), steps))),
            NLERP_COLOR, depends=("angle",), smooth=False)
    for key, fn in (("slerp", qb.slerp), ("nlerp", qb.nlerp)):
        ex.transform(key, (lambda fn: lambda t, angle: qb.as_matrix(fn(*keys(angle), t)))(fn),
                     depends=both)
        ex.value(key, (lambda fn: lambda t, angle: fn(*keys(angle), t))(fn), depends=both)
    for part, mesh in body_parts(0.9).items():
        ex.mesh(f"body-{part}", mesh, BODY_COLORS[part], transform="slerp", smooth=False)
        ex.mesh(f"ghost-{part}", mesh, NLERP_COLOR, transform="nlerp", opacity=0.35, smooth=False)
    big = pv.Sphere(radius=0.06, theta_resolution=14, phi_resolution=14)
    ex.mesh("slerp-now", lambda t, angle: pv.PolyData(nose(qb.slerp(*keys(angle), t))[None]).glyph(
        geom=big, scale=False, orient=False), SLERP_COLOR, depends=both)
    ex.mesh("nlerp-now", lambda t, angle: ring_markers(nose(qb.nlerp(*keys(angle), t)),
                                                       nose(qb.nlerp(*keys(angle), t)),
                                                       inner=0.075, outer=0.11),
            NLERP_COLOR, depends=both, smooth=False)
    ex.label("q0", lambda angle: (1.18 * nose(keys(angle)[0]), "q₀"), PALETTE["black"],
             depends=("angle",))
    ex.label("q1", lambda angle: (1.18 * nose(keys(angle)[1]), "q₁"), PALETTE["black"],
             depends=("angle",))
    ex.label("title", lambda: (np.array([0.0, 0.0, 1.32]), _("S²: the nose's path")),
             PALETTE["black"], font_size=24)
    ex.message(interpolation_message, depends=both)
    tt = np.linspace(0.0, 1.0, CURVE_POINTS)
    ex.plot("angle-vs-t", title=_("angle turned from q₀"), xlabel="t", ylabel=_("degrees"),
            xlim=(0.0, 1.0), ylim=(0.0, 180.0), xticks=(0, 0.25, 0.5, 0.75, 1),
            yticks=(0, 45, 90, 135, 180), size=(380, 320), series=[
                (_("SLERP: uniform"), SLERP_COLOR, lambda angle: (tt, turned_angles(angle, tt)[0]),
                 ("angle",), "line"),
                ("NLERP", NLERP_COLOR, lambda angle: (tt, turned_angles(angle, tt)[1]),
                 ("angle",), "dash"),
                ("SLERP(t)", SLERP_COLOR,
                 lambda t, angle: ([t], [turned_angles(angle, t)[0]]), both, "point"),
                ("NLERP(t)", NLERP_COLOR,
                 lambda t, angle: ([t], [turned_angles(angle, t)[1]]), both, "point"),
            ])
    return ex
