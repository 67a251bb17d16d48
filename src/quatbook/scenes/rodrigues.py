"""Rodrigues' formula: a vector r rotated about the unit axis n by the angle θ.

The scene draws what the lecture's derivation names: the axis n, the vector
r, its part r₁ = (r·n)n along the axis, its part r₂ = r − r₁ perpendicular to
it, the vector n × r, the arc that the tip of r sweeps, and the image r′. The
arc and r′ come from the numeric core (``rotate(from_axis_angle(n, s), r)``).
"""

from __future__ import annotations

import functools

import numpy as np

import quatbook as qb

from ._text import N_, _
from ._render import PALETTE, add_arrow, add_label, add_polyline, new_plotter

__all__ = ["DEFAULTS", "LEGEND", "LEGEND_EXPLORE", "rodrigues_geometry", "build_rodrigues",
           "axis_from_angles", "explore_quaternion", "s3_image", "explorable_rodrigues"]

#: The book's picture: an oblique axis, a vector well off it, θ = 110°.
DEFAULTS = {
    "axis": (0.0, 0.0, 1.0),
    "r": (1.0, 0.2, 0.7),
    "angle": np.deg2rad(110.0),
}

LEGEND = (
    (N_("axis n"), PALETTE["blue"]),
    (N_("r"), PALETTE["black"]),
    (N_("r₁ = (r·n)n"), PALETTE["orange"]),
    (N_("r₂ = r − r₁"), PALETTE["green"]),
    (N_("n × r"), PALETTE["vermillion"]),
    (N_("r′ and the arc swept"), PALETTE["purple"]),
)


LEGEND_EXPLORE = (
    (N_("axis n"), PALETTE["blue"]),
    (N_("r"), PALETTE["black"]),
    (N_("r′ = q r q̄ and the arc swept"), PALETTE["purple"]),
    (N_("plane of the turn"), PALETTE["sky"]),
    (N_("q and −q on S³"), PALETTE["purple"]),
    (N_("−q"), PALETTE["vermillion"]),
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


# ---------------------------------------------------------------------- the explorable r -> q r q̄
#: Grids of the explorable (degrees): the axis n by its azimuth φ and polar angle ϑ, and the angle θ.
EXPLORE_AZIMUTH = tuple(range(0, 360, 45))
EXPLORE_POLAR = tuple(range(0, 181, 30))
EXPLORE_ANGLE = tuple(range(0, 361, 15))
#: The axis starts tilted, so that each of the three controls visibly acts from the start.
EXPLORE_DEFAULTS = {"azimuth": 0.0, "polar": 30.0, "angle": 120.0}
#: The vector turned in the explorable.
EXPLORE_R = np.array([1.0, 0.2, 0.7])
#: Where the stereographic picture of S³ sits, beside the picture in R³, and its scale.
S3_CENTRE = np.array([-2.45, -0.75, 0.35])
S3_SCALE = 0.7
#: q and −q are drawn while their image is at most this far from the image of 1 (before scaling).
S3_REACH = 2.2


def axis_from_angles(azimuth, polar):
    """The unit axis with azimuth φ and polar angle ϑ (degrees), spherical coordinates.

    >>> np.round(axis_from_angles(90.0, 90.0), 12) + 0.0
    array([0., 1., 0.])
    """
    phi, theta = np.deg2rad(azimuth), np.deg2rad(polar)
    return np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])


@functools.lru_cache(maxsize=None)
def _explore_quaternion(azimuth, polar, angle):
    q = qb.from_axis_angle(axis_from_angles(azimuth, polar), np.deg2rad(angle))
    q.setflags(write=False)
    return q


def explore_quaternion(azimuth, polar, angle):
    """q = from_axis_angle(n, θ) of the explorable's controls (degrees).

    >>> np.round(explore_quaternion(0.0, 0.0, 180.0), 12) + 0.0
    array([0., 0., 0., 1.])
    """
    return _explore_quaternion(float(azimuth), float(polar), float(angle))


def s3_image(q):
    """Where q is drawn in the S³ panel: its stereographic image (from −1), scaled by
    :data:`S3_SCALE` about :data:`S3_CENTRE`, or None if it is too far out.

    >>> s3_image(np.array([1.0, 0.0, 0.0, 0.0])) is not None
    True
    >>> s3_image(np.array([-1.0, 0.0, 0.0, 0.0])) is None
    True
    """
    q = np.asarray(q, dtype=float)
    if q[0] < 0 and np.linalg.norm(q[1:]) < 1e-12:
        return None  # the pole -1 itself: the point at infinity of the view
    x = qb.stereographic(q)
    return S3_CENTRE + S3_SCALE * x if np.linalg.norm(x) <= S3_REACH else None


def rodrigues_message(angle):
    """The sentence under the explorable: θ in R³ against θ/2 on S³."""
    half = angle / 2
    text = _("θ = {angle:g}°: r turns by θ about n, while q = (cos θ/2, n sin θ/2) lies θ/2 = "
             "{half:g}° from 1 on S³.").format(angle=angle, half=half)
    if angle == 360:
        text += " " + _("The turn is complete and r′ = r again, but q = −1: a second full turn brings q "
                        "back to 1.")
    elif angle == 180:
        text += " " + _("q is a pure quaternion: its image lies on the unit sphere (the turns by 180°).")
    return text


def explorable_rodrigues():
    """``r -> q r q̄``: an axis and an angle for q; r, its image and the plane of the turn; q on S³.

    Left: the axis n, the vector r, the plane perpendicular to n through the tip of r, the arc
    its tip sweeps and the image ``r′ = rotate(q, r)`` (the arrow of r moved by ``as_matrix(q)``).
    Right: the stereographic image of S³ (from −1): the image of 1 at the centre, of q and of −q
    on the line along n (the image of the great circle through 1 and q), and the unit sphere,
    the image of the turns by 180°. A plot shows q on that great circle at the angle θ/2 from 1.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    import pyvista as pv

    from ._render import arrow_mesh, polyline
    from .explorable import Explorable, Parameter

    params = [
        Parameter("azimuth", _("axis n: azimuth φ"), EXPLORE_AZIMUTH, EXPLORE_DEFAULTS["azimuth"],
                  symbol="φ"),
        Parameter("polar", _("axis n: angle ϑ from z"), EXPLORE_POLAR, EXPLORE_DEFAULTS["polar"],
                  symbol="ϑ"),
        Parameter("angle", _("angle θ"), EXPLORE_ANGLE, EXPLORE_DEFAULTS["angle"], symbol="θ",
                  play=True),
    ]
    focal = np.array([-0.75, -0.25, 0.4])
    view = np.array([0.3, -1.0, 0.45])
    ex = Explorable("rodrigues-explore", params,
                    camera=[tuple(focal + 7.4 * view / np.linalg.norm(view)), tuple(focal),
                            (0.0, 0.0, 1.0)], zoom=1.0)
    axis_deps = ("azimuth", "polar")
    all_deps = ("azimuth", "polar", "angle")
    r = EXPLORE_R
    purple, black, blue, grey = (PALETTE["purple"], PALETTE["black"], PALETTE["blue"],
                                 PALETTE["grey"])

    # --- R³: the axis, r, the plane of the turn, the arc and r′
    def n_of(azimuth, polar):
        return axis_from_angles(azimuth, polar)

    ex.mesh("axis-line", lambda **v: polyline([-1.3 * n_of(**v), 1.3 * n_of(**v)]).tube(
        radius=0.008, n_sides=8), blue, depends=axis_deps, smooth=False)
    ex.mesh("n", lambda **v: arrow_mesh((0, 0, 0), n_of(**v), resolution=14), blue,
            depends=axis_deps)
    ex.label("n", lambda **v: (1.42 * n_of(**v), "n"), blue, depends=axis_deps)
    ex.mesh("r", arrow_mesh((0, 0, 0), r, resolution=14), black)
    ex.label("r", lambda: (1.1 * r, "r"), black)

    def plane(**v):
        n = n_of(**v)
        r1 = (r @ n) * n
        radius = float(np.linalg.norm(r - r1))
        if radius < 1e-9:
            return None
        return pv.Disc(center=r1, inner=0.0, outer=radius, normal=n, r_res=1, c_res=48)

    ex.mesh("plane", plane, PALETTE["sky"], depends=axis_deps, opacity=0.35, smooth=False)

    def rim(**v):
        n = n_of(**v)
        full = qb.rotate(qb.from_axis_angle(n, np.linspace(0, 2 * np.pi, 73)), r)
        return polyline(full, closed=True).tube(radius=0.006, n_sides=6)

    ex.mesh("circle", rim, grey, depends=axis_deps, smooth=False)
    step = EXPLORE_ANGLE[1] - EXPLORE_ANGLE[0]

    @functools.lru_cache(maxsize=None)
    def arc_piece(k, azimuth, polar):
        """The k-th piece of the arc (from k·step to (k+1)·step about n): the same for every θ."""
        s = np.deg2rad(np.linspace(k * step, (k + 1) * step, 4))
        pts = qb.rotate(qb.from_axis_angle(n_of(azimuth, polar), s), r)
        return polyline(pts).tube(radius=0.016, n_sides=6, capping=False)

    for k in range(len(EXPLORE_ANGLE) - 1):
        def segment(k=k, **v):
            if v["angle"] < (k + 1) * step:
                return None
            return arc_piece(k, v["azimuth"], v["polar"])

        ex.mesh(f"arc-{k}", segment, purple, depends=all_deps, smooth=False)
    ex.transform("q", lambda **v: qb.as_matrix(explore_quaternion(**v)), depends=all_deps)
    ex.mesh("image", arrow_mesh((0, 0, 0), r, resolution=14), purple, transform="q")
    ex.label("image", lambda **v: (1.12 * qb.rotate(explore_quaternion(**v), r), "r′"), purple,
             depends=all_deps)

    def theta_label(**v):
        if v["angle"] < 30:
            return None
        n = n_of(v["azimuth"], v["polar"])
        r1 = (r @ n) * n
        mid = qb.rotate(qb.from_axis_angle(n, np.deg2rad(v["angle"]) / 2), r)
        return r1 + 1.25 * (mid - r1), "θ"

    ex.label("theta", theta_label, purple, depends=all_deps)

    # --- S³ in stereographic view
    c = S3_CENTRE
    k = S3_SCALE
    ex.mesh("s3-sphere", pv.Sphere(radius=k, center=c, theta_resolution=36, phi_resolution=24),
            PALETTE["light"], opacity=0.3)
    ex.label("s3-title", lambda: (c + np.array([0.0, 0.0, 1.2]), _("S³ seen from −1")), black,
             font_size=26)
    ex.label("s3-sphere", lambda: (c + np.array([0.0, 0.0, -1.05 * k]), _("turns by 180°")), grey,
             font_size=22)
    ex.mesh("great-circle", lambda **v: polyline([c - k * S3_REACH * n_of(**v),
                                                 c + k * S3_REACH * n_of(**v)]).tube(
        radius=0.01, n_sides=8), blue, depends=axis_deps, smooth=False)
    ex.mesh("one", pv.Sphere(radius=0.05, center=c, theta_resolution=14, phi_resolution=14),
            black)
    ex.label("one", lambda: (c + np.array([0.0, 0.0, 0.1]), "1"), black)
    dot = pv.Sphere(radius=0.07, theta_resolution=14, phi_resolution=14)
    for key, sign, color in (("q", 1.0, purple), ("minus-q", -1.0, PALETTE["vermillion"])):
        def place(sign=sign, **v):
            p = s3_image(sign * explore_quaternion(**v))
            return np.hstack([np.eye(3), (p if p is not None else c)[:, None]])

        def shown(sign=sign, **v):
            return dot if s3_image(sign * explore_quaternion(**v)) is not None else None

        def tag(sign=sign, key=key, **v):
            p = s3_image(sign * explore_quaternion(**v))
            return None if p is None else (p + np.array([0.0, 0.0, 0.12]),
                                           "q" if key == "q" else "−q")

        ex.transform(f"at-{key}", place, depends=all_deps)
        ex.mesh(key, shown, color, depends=all_deps, transform=f"at-{key}")
        ex.label(key, tag, color, depends=all_deps)
    ex.message(rodrigues_message, depends=("angle",))
    ex.value("q", lambda **v: explore_quaternion(**v), depends=all_deps)
    ex.value("r_rotated", lambda **v: qb.rotate(explore_quaternion(**v), r), depends=all_deps)

    # --- the plot: q on the great circle through 1 and n, at θ/2 from 1
    s = np.linspace(0, 2 * np.pi, 97)
    ex.plot("half-angle", title=_("q in the plane of 1 and n"), xlabel=_("scalar part w"),
            ylabel=_("n-component of the vector part"), xlim=(-1.25, 1.25), ylim=(-1.25, 1.25),
            xticks=(-1, 0, 1), yticks=(-1, 0, 1), size=(330, 330), series=[
                (_("great circle through 1 and q"), PALETTE["grey"],
                 lambda: (np.cos(s), np.sin(s)), (), "line"),
                (_("θ/2, from 1 to q"), purple, lambda angle: _half_arc(angle), ("angle",), "line"),
                ("q", purple, lambda angle: _on_circle(1.0, angle), ("angle",), "point"),
                ("−q", PALETTE["vermillion"], lambda angle: _on_circle(-1.0, angle), ("angle",),
                 "point"),
            ])
    return ex


def _circle_coordinates(q, n):
    """(w, v·n) of q: its coordinates in the plane of 1 and n."""
    q = np.asarray(q, dtype=float)
    return q[..., 0], q[..., 1:] @ n


def _half_arc(angle):
    n = np.array([0.0, 0.0, 1.0])
    qs = qb.from_axis_angle(n, np.deg2rad(np.linspace(0.0, angle, 33)))
    return _circle_coordinates(qs, n)


def _on_circle(sign, angle):
    n = np.array([0.0, 0.0, 1.0])
    w, y = _circle_coordinates(sign * qb.from_axis_angle(n, np.deg2rad(angle)), n)
    return np.atleast_1d(w), np.atleast_1d(y)
