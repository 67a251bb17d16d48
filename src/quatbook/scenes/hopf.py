"""The Hopf fibration S^3 -> S^2, seen through stereographic projection.

Over each chosen point b of the base sphere S^2, the fibre
``{q : hopf(q) = b}`` is a great circle of S^3 (``quatbook.hopf_fiber``);
``quatbook.stereographic`` (from the pole −1) maps it to a circle of R^3 (or
a line, for the fibre through −1). Fibres over one circle of latitude fill a
torus; the tori are nested and any two fibres are linked once.

Base points are given by two angles measured about the axis through ``±e_x``
(the Hopf map's ``h(1) = e_x``): the **polar angle** φ from ``−e_x`` (0 at
``−e_x``, 180° at ``+e_x``) and the **azimuth** λ about the x-axis, from
``e_y`` towards ``e_z``. The fibre over ``−e_x`` projects to the unit circle in
the yz-plane, the fibres over the circle of polar angle φ fill a torus around
it, and the fibre over ``+e_x`` (which contains ±1) projects to the x-axis.

Every fibre has the colour of its base point: :func:`base_colour` is one
continuous map S^2 -> colours (hue from the azimuth, lightness from the polar
angle, greyer towards the poles), and the base sphere beside the fibres is
painted with the same map.
"""

from __future__ import annotations

import colorsys

import numpy as np

import quatbook as qb

from ._text import N_, _
from ._render import PALETTE, add_label, add_points, add_polyline, new_plotter

__all__ = ["POLAR_ANGLES", "LEGEND", "base_point", "base_colour", "base_points", "fibre_points",
           "torus_points", "stage_offset", "build_hopf_fibration", "explorable_hopf", "build_hopf_build_up", "BUILD_UP"]

#: (polar angle from −e_x in degrees, number of fibres) of each drawn circle of latitude.
POLAR_ANGLES = ((40.0, 6), (70.0, 8), (100.0, 10))
BASE_RADIUS = 1.5
#: The fibre over +e_x (the x-axis) is drawn for |x| <= this.
AXIS_HALF_LENGTH = 4.5
#: The camera looks at the fibres obliquely to their common axis (the x-axis).
VIEW_DIRECTION = np.array([1.6, -1.0, 0.9]) / np.linalg.norm([1.6, -1.0, 0.9])
_UP = np.array([0.0, 0.0, 1.0])
_RIGHT = np.cross(-VIEW_DIRECTION, _UP) / np.linalg.norm(np.cross(-VIEW_DIRECTION, _UP))
_SCREEN_UP = np.cross(_RIGHT, -VIEW_DIRECTION)
#: The base sphere sits to the right of the fibres, a little higher, in screen terms.
BASE_CENTRE = 5.6 * _RIGHT + 0.9 * _SCREEN_UP
TORUS_OPACITY = 0.16
#: Points per drawn fibre (its tube has 6 sides): enough for a smooth circle, light in the browser.
FIBRE_SAMPLES = 72

LEGEND = (
    (N_("fibre over a point b of S², in the colour of b"), PALETTE["blue"]),
    (N_("torus: all fibres over one circle of latitude (polar angle 40°, 70°, 100° from −eₓ)"),
     PALETTE["light"]),
    (N_("base sphere S², painted with the same colours"), PALETTE["grey"]),
)


def base_point(polar, azimuth):
    """The point of S^2 at polar angle `polar` from ``−e_x`` and azimuth `azimuth` (radians).

    ``base_point(φ, λ) = (−cos φ, sin φ cos λ, sin φ sin λ)``.

    Examples
    --------
    >>> base_point(0.0, 1.0)
    array([-1.,  0.,  0.])
    >>> base_point(np.pi / 2, 0.0).round(12) + 0.0
    array([0., 1., 0.])
    """
    polar = np.asarray(polar, dtype=float)
    azimuth = np.asarray(azimuth, dtype=float)
    return np.stack(np.broadcast_arrays(-np.cos(polar), np.sin(polar) * np.cos(azimuth),
                                        np.sin(polar) * np.sin(azimuth)), axis=-1)


def base_colour(b):
    """The colour of the point `b` of S^2, as RGB in [0, 1]: one continuous map of the sphere.

    Hue is the azimuth about the x-axis, lightness falls from 0.78 at ``−e_x``
    to 0.38 at ``+e_x`` with the polar angle, and saturation is ``sin φ``, so
    at the two poles (where the azimuth is undefined) the colour is a grey
    that does not depend on it. Different points get different colours.

    Parameters
    ----------
    b : array_like, shape (3,)
        A nonzero point (normalised onto S^2).

    Returns
    -------
    numpy.ndarray, shape (3,)

    Examples
    --------
    >>> base_colour([-1.0, 0.0, 0.0]).round(2)
    array([0.78, 0.78, 0.78])
    >>> bool(np.allclose(base_colour([0, 1, 1e-13]), base_colour([0, 1, -1e-13]), atol=1e-9))
    True
    """
    b = np.asarray(b, dtype=float)
    b = b / np.linalg.norm(b)
    polar = np.arccos(np.clip(-b[0], -1.0, 1.0))
    azimuth = np.arctan2(b[2], b[1]) % (2 * np.pi)
    lightness = 0.78 - 0.40 * polar / np.pi
    return np.array(colorsys.hls_to_rgb(azimuth / (2 * np.pi), lightness, np.sin(polar)))


def _hex(rgb):
    return "#" + "".join(f"{int(round(255 * c)):02X}" for c in np.clip(rgb, 0, 1))


def base_points(polar_angles=POLAR_ANGLES):
    """The base points of the picture, their colours and circles of latitude.

    Returns
    -------
    list of (numpy.ndarray, str, str)
        ``(b, colour, group)`` with b a unit vector of shape (3,), colour
        ``base_colour(b)`` as ``#RRGGBB``, group ``"polar-<deg>"``, ``"pole"``
        (−e_x) or ``"axis"`` (+e_x).

    Examples
    --------
    >>> pts = base_points()
    >>> bool(np.allclose([np.linalg.norm(b) for b, _, _ in pts], 1))
    True
    """
    out = [(np.array([-1.0, 0.0, 0.0]), _hex(base_colour([-1.0, 0.0, 0.0])), "pole"),
           (np.array([1.0, 0.0, 0.0]), _hex(base_colour([1.0, 0.0, 0.0])), "axis")]
    for k, (phi, count) in enumerate(polar_angles):
        offset = 0.5 * k / count  # stagger the fibres of neighbouring tori
        for j in range(count):
            b = base_point(np.deg2rad(phi), 2 * np.pi * (j + offset) / count)
            out.append((b, _hex(base_colour(b)), f"polar-{phi:g}"))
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
        the fibre over +e_x, where t stays away from the pole −1 (the image
        is the x-axis for ``|x| <= AXIS_HALF_LENGTH``).
    x : numpy.ndarray, shape (n, 3)
        ``stereographic(q)``.

    Examples
    --------
    >>> q, x = fibre_points([0.0, 1.0, 0.0])
    >>> bool(np.allclose(qb.hopf(q), [0, 1, 0]))
    True
    """
    b = np.asarray(b, dtype=float)
    if np.allclose(b / np.linalg.norm(b), [1.0, 0.0, 0.0]):
        # hopf_fiber(e_x, t) = (cos t, sin t, 0, 0) projects to x = tan(t/2).
        limit = 2 * np.arctan(AXIS_HALF_LENGTH)
        t = np.linspace(-limit, limit, n)
    else:
        t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    q = qb.hopf_fiber(b, t)
    return q, qb.stereographic(q)


def torus_points(polar, n_azimuth=48, n_fibre=64):
    """The torus of all fibres over the circle of latitude at `polar` (radians from −e_x).

    Returns
    -------
    numpy.ndarray, shape (n_azimuth, n_fibre, 3)
        ``stereographic(hopf_fiber(base_point(polar, λ_i), t_j))``: row i is
        the fibre over the i-th point of the circle.
    """
    lam = np.linspace(0.0, 2 * np.pi, n_azimuth, endpoint=False)
    t = np.linspace(0.0, 2 * np.pi, n_fibre, endpoint=False)
    return qb.stereographic(qb.hopf_fiber(base_point(polar, lam), t))


def _torus_mesh(polar, n_azimuth=48, n_fibre=64):
    import pyvista as pv

    x = torus_points(polar, n_azimuth, n_fibre)
    pts = x.reshape(-1, 3)
    faces = []
    for i in range(n_azimuth):
        for j in range(n_fibre):
            a, b = i * n_fibre + j, i * n_fibre + (j + 1) % n_fibre
            c, d = ((i + 1) % n_azimuth) * n_fibre + (j + 1) % n_fibre, ((i + 1) % n_azimuth) * n_fibre + j
            faces += [4, a, b, c, d]
    return pv.PolyData(pts, faces=np.array(faces))


def add_torus(plotter, polar, name, offset=(0.0, 0.0, 0.0), opacity=TORUS_OPACITY):
    """Draw the translucent torus over the circle of latitude at `polar` (radians)."""
    mesh = _torus_mesh(polar, 40, 56)
    mesh.points += np.asarray(offset, dtype=float)
    return plotter.add_mesh(mesh, color=PALETTE["grey"], opacity=opacity, name=name, smooth_shading=True)


def add_fibre(plotter, b, name, offset=(0.0, 0.0, 0.0), radius=0.03, n=FIBRE_SAMPLES):
    """Draw the fibre over `b` as a tube in the colour of `b`."""
    _q, x = fibre_points(b, n)
    closed = not np.allclose(np.asarray(b) / np.linalg.norm(b), [1.0, 0.0, 0.0])
    return add_polyline(plotter, x + np.asarray(offset, dtype=float), _hex(base_colour(b)),
                        radius=radius, closed=closed, name=name, n_sides=6)


def add_base_sphere(plotter, points, centre=BASE_CENTRE, radius=BASE_RADIUS, name="base"):
    """The base sphere S^2 painted with :func:`base_colour`, and dots at `points`."""
    import pyvista as pv

    sphere = pv.Sphere(radius=radius * 0.985, center=(0.0, 0.0, 0.0), theta_resolution=48,
                       phi_resolution=32)
    rgb = np.array([base_colour(v) for v in np.asarray(sphere.points)])
    sphere.points += np.asarray(centre, dtype=float)
    sphere.point_data["colour"] = np.round(255 * rgb).astype(np.uint8)
    plotter.add_mesh(sphere, scalars="colour", rgb=True, name=f"{name}-sphere",
                     smooth_shading=True)
    for i, b in enumerate(points):
        add_points(plotter, np.asarray(centre) + radius * np.asarray(b), PALETTE["black"],
                   radius=0.075, name=f"{name}-{i}", resolution=10)


def build_hopf_fibration(polar_angles=POLAR_ANGLES, n=FIBRE_SAMPLES):
    """Nested tori of fibres, each fibre in its base point's colour, and the base sphere.

    Returns
    -------
    pyvista.Plotter
        One actor ``fibre-<i>`` per fibre (same order as :func:`base_points`),
        ``torus-<deg>`` per circle of latitude, the painted base sphere
        ``base-sphere`` and the base points ``base-<i>``.
    """
    p = new_plotter()
    p.enable_depth_peeling()
    pts = base_points(polar_angles)
    for i, (b, _colour, group) in enumerate(pts):
        add_fibre(p, b, f"fibre-{i}", radius=0.035 if group in ("pole", "axis") else 0.025, n=n)
    for phi, _colour in polar_angles:
        add_torus(p, np.deg2rad(phi), f"torus-{phi:g}")
    add_base_sphere(p, [b for b, _c, _d in pts])
    add_label(p, BASE_CENTRE + np.array([0.0, 0.0, 1.35 * BASE_RADIUS]), _("S² (base)"),
              PALETTE["black"], font_size=26)
    add_label(p, BASE_CENTRE + BASE_RADIUS * np.array([-1.2, 0, 0]) + 0.35 * _SCREEN_UP, "−eₓ",
              PALETTE["black"], font_size=24)
    add_label(p, np.array([3.4, 0.0, -0.45]), _("fibre over +eₓ"), PALETTE["black"], font_size=24)
    focal = 0.5 * BASE_CENTRE - 0.5 * _SCREEN_UP
    p.camera_position = [tuple(focal + 16.0 * VIEW_DIRECTION), tuple(focal), tuple(_UP)]
    p.camera.zoom(1.1)
    return p


#: The build-up, one panel each: (title, base points (polar°, azimuth°), tori (polar°)).
BUILD_UP = (
    (N_("one fibre"), ((70.0, 110.0),), ()),
    (N_("two linked fibres"), ((70.0, 110.0), (70.0, 200.0)), ()),
    (N_("one torus"), tuple((70.0, 360.0 * j / 8) for j in range(8)), (70.0,)),
    (N_("nested tori"), tuple((phi, 360.0 * (j + 0.5 * k / c) / c)
                          for k, (phi, c) in enumerate(POLAR_ANGLES)
                          for j in range(c)), tuple(phi for phi, _ in POLAR_ANGLES)),
)


def stage_offset(k, gap_x=8.0, gap_y=6.0):
    """Where panel k (0..3, row by row) of the build-up is drawn: a shift of R^3, shape (3,)."""
    return (k % 2) * gap_x * _RIGHT - (k // 2) * gap_y * _SCREEN_UP


def build_hopf_build_up(stages=BUILD_UP):
    """The build-up in a 2 × 2 grid: one fibre, two linked fibres, one torus, nested tori.

    Each panel has a small base sphere (painted with :func:`base_colour`) with
    its base points marked.

    Returns
    -------
    pyvista.Plotter
        Actors ``stage-<k>-fibre-<i>``, ``stage-<k>-torus-<deg>``, ``stage-<k>-base-*``.
    """
    p = new_plotter()
    p.enable_depth_peeling()
    for k, (title, bases, tori) in enumerate(stages):
        offset = stage_offset(k)
        for i, (phi, lam) in enumerate(bases):
            add_fibre(p, base_point(np.deg2rad(phi), np.deg2rad(lam)), f"stage-{k}-fibre-{i}",
                      offset=offset, radius=0.04)
        for phi in tori:
            add_torus(p, np.deg2rad(phi), f"stage-{k}-torus-{phi:g}", offset=offset)
        points = [base_point(np.deg2rad(phi), np.deg2rad(lam)) for phi, lam in bases]
        add_base_sphere(p, points, centre=offset + 3.6 * _RIGHT + 1.3 * _SCREEN_UP, radius=1.0,
                        name=f"stage-{k}-base")
        add_label(p, offset - 1.5 * _RIGHT + 2.6 * _SCREEN_UP, f"{k + 1}. {_(title)}",
                  PALETTE["black"], font_size=22)
    focal = 0.5 * (stage_offset(0) + stage_offset(3)) + 1.0 * _RIGHT
    p.enable_parallel_projection()
    p.camera_position = [tuple(focal + 40.0 * VIEW_DIRECTION), tuple(focal), tuple(_UP)]
    p.reset_camera()
    p.camera.zoom(1.3)
    return p


#: The explorable's grid of base points: polar angle from −e_x and azimuth about the x-axis (degrees).
EXPLORE_POLAR = tuple(range(0, 181, 20))
EXPLORE_AZIMUTH = tuple(range(0, 360, 30))
EXPLORE_STAGES = (0, 1, 2, 3, 4)
EXPLORE_DEFAULTS = {"stage": 4, "polar": 60, "azimuth": 90}
#: The base sphere of the explorable is drawn in patches, each in the colour of its centre.
_PATCHES = (18, 9)
_STAGE_TEXT = (N_("your fibre only"), N_("one fibre"), N_("two linked fibres"), N_("one torus"),
               N_("nested tori"))


def _fibre_tube(b, radius, n=64):
    from ._render import polyline

    _q, x = fibre_points(b, n)
    closed = not np.allclose(np.asarray(b) / np.linalg.norm(b), [1.0, 0.0, 0.0])
    return polyline(x, closed=closed).tube(radius=radius, n_sides=6, capping=not closed)


def _sphere_patch(i, j, centre, radius, steps=3):
    """Patch (i, j) of the base sphere: polar band j, azimuth sector i, and the base point at its middle."""
    import pyvista as pv

    n_az, n_pol = _PATCHES
    pol = np.linspace(j * np.pi / n_pol, (j + 1) * np.pi / n_pol, steps + 1)
    az = np.linspace(i * 2 * np.pi / n_az, (i + 1) * 2 * np.pi / n_az, steps + 1)
    grid = base_point(pol[None, :], az[:, None])
    pts = (np.asarray(centre) + radius * grid).reshape(-1, 3)
    faces = []
    for a in range(steps):
        for c in range(steps):
            k = a * (steps + 1) + c
            faces += [4, k, k + 1, k + steps + 2, k + steps + 1]
    mesh = pv.PolyData(pts, faces=np.array(faces)).compute_normals(auto_orient_normals=True)
    middle = base_point(0.5 * (pol[0] + pol[-1]), 0.5 * (az[0] + az[-1]))
    return mesh, middle


def explorable_hopf():
    """Pick a base point b on S² (polar angle, azimuth) and see its fibre; the build-up by stages.

    Stage 0 shows only the picked fibre; stages 1 to 4 add the panels of :data:`BUILD_UP`. Every
    fibre has the colour ``base_colour`` of its base point, also the picked one (one mesh per grid
    point, shown at its own state, since a mesh's colour is fixed).

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    import pyvista as pv

    from .explorable import Explorable, Parameter

    params = [
        Parameter("stage", _("build-up stage (0: your fibre only; 4: nested tori)"), EXPLORE_STAGES,
                  EXPLORE_DEFAULTS["stage"], unit="", symbol=_("stage")),
        Parameter("polar", _("b: polar angle from −eₓ"), EXPLORE_POLAR, EXPLORE_DEFAULTS["polar"],
                  symbol=_("polar angle")),
        Parameter("azimuth", _("b: azimuth about the x-axis"), EXPLORE_AZIMUTH,
                  EXPLORE_DEFAULTS["azimuth"], symbol=_("azimuth")),
    ]
    focal = 0.5 * BASE_CENTRE - 0.5 * _SCREEN_UP
    ex = Explorable("hopf-explore", params,
                    camera=[tuple(focal + 16.0 * VIEW_DIRECTION), tuple(focal), tuple(_UP)], zoom=1.1)

    def picked(polar, azimuth):
        return base_point(np.deg2rad(polar), np.deg2rad(azimuth))

    # The build-up's fibres and tori, each shown in the stages that list it.
    context = {}
    for k, (_title, bases, tori) in enumerate(BUILD_UP, start=1):
        for phi, lam in bases:
            context.setdefault(("fibre", phi, lam % 360), set()).add(k)
        for phi in tori:
            context.setdefault(("torus", phi), set()).add(k)
    for item, stages in context.items():
        if item[0] == "fibre":
            b = base_point(np.deg2rad(item[1]), np.deg2rad(item[2]))
            tube = _fibre_tube(b, 0.022)
            ex.mesh(f"fibre-{item[1]:g}-{item[2]:g}",
                    (lambda tube, stages: lambda stage: tube if stage in stages else None)(tube, stages),
                    _hex(base_colour(b)), depends=("stage",))
        else:
            torus = _torus_mesh(np.deg2rad(item[1]), 36, 48)
            ex.mesh(f"torus-{item[1]:g}",
                    (lambda torus, stages: lambda stage: torus if stage in stages else None)(torus, stages),
                    PALETTE["grey"], depends=("stage",), opacity=TORUS_OPACITY)
    # The picked fibre: one mesh per point of the grid (its colour is its base point's).
    seen = {}
    for polar in EXPLORE_POLAR:
        for azimuth in EXPLORE_AZIMUTH:
            b = picked(polar, azimuth)
            key = tuple(np.round(b, 9))
            if key in seen:  # the poles: every azimuth is the same point
                seen[key].append((polar, azimuth))
                continue
            seen[key] = [(polar, azimuth)]
            tube = _fibre_tube(b, 0.05)
            ex.mesh(f"picked-{polar}-{azimuth}",
                    (lambda tube, same: lambda polar, azimuth:
                     tube if (polar, azimuth) in same else None)(tube, seen[key]),
                    _hex(base_colour(b)), depends=("polar", "azimuth"))
    # The base sphere, in patches of the colour map, and the picked point on it.
    for i in range(_PATCHES[0]):
        for j in range(_PATCHES[1]):
            mesh, middle = _sphere_patch(i, j, BASE_CENTRE, BASE_RADIUS * 0.985)
            ex.mesh(f"sphere-{i}-{j}", mesh, _hex(base_colour(middle)))
    dot = pv.Sphere(radius=0.09, theta_resolution=12, phi_resolution=12)
    ex.mesh("base-point", lambda polar, azimuth: dot.translate(
        BASE_CENTRE + 1.02 * BASE_RADIUS * picked(polar, azimuth), inplace=False),
        PALETTE["black"], depends=("polar", "azimuth"))
    ex.label("base", lambda: (BASE_CENTRE - 1.25 * BASE_RADIUS * _SCREEN_UP, _("S² (base)")),
             PALETTE["black"], font_size=26)
    ex.label("minus-ex", lambda: (BASE_CENTRE + BASE_RADIUS * np.array([-1.2, 0, 0])
                                  + 0.35 * _SCREEN_UP, "−eₓ"), PALETTE["black"], font_size=24)
    ex.label("b", lambda polar, azimuth: (BASE_CENTRE + 1.25 * BASE_RADIUS * picked(polar, azimuth),
                                          "b"), PALETTE["black"], depends=("polar", "azimuth"),
             font_size=26)

    def fibre_label(polar, azimuth):
        _q, x = fibre_points(picked(polar, azimuth), 64)
        top = x[np.argmax(x @ _SCREEN_UP)] if polar < 180 else np.array([3.2, 0.0, -0.45])
        return top + 0.35 * _SCREEN_UP, _("fibre over b")

    ex.label("fibre", fibre_label, PALETTE["black"], depends=("polar", "azimuth"), font_size=24)

    def message(stage, polar, azimuth):
        b = np.round(picked(polar, azimuth), 2) + 0.0  # no "-0.00
        where = (_("b = −eₓ: its fibre is the unit circle of the yz-plane.") if polar == 0 else
                 _("b = +eₓ: its fibre passes through the pole −1 and is drawn as the x-axis.")
                 if polar == 180 else
                 _("b = ({x:.2f}, {y:.2f}, {z:.2f}): its fibre is a circle, linked once "
                   "with every other fibre.").format(x=b[0], y=b[1], z=b[2]))
        return _("Stage {stage:g}, {text}.").format(stage=stage, text=_(_STAGE_TEXT[int(stage)])) + " " + where

    ex.message(message, depends=("stage", "polar", "azimuth"))
    ex.value("b", lambda polar, azimuth: picked(polar, azimuth), depends=("polar", "azimuth"))
    ex.value("colour", lambda polar, azimuth: base_colour(picked(polar, azimuth)),
             depends=("polar", "azimuth"))
    return ex
