"""Hanson's ball model of SO(3): the rotation by θ ≤ π about n is the point θ n of a ball of radius π.

Every rotation has one point in the ball, except the half turns (θ = π), which
have two, ``π n`` and ``−π n`` on the boundary sphere: the model is the ball
with antipodal boundary points identified (Hanson, *Visualizing Quaternions*,
2006, ch. 5). The point of a unit quaternion q is ``θ n`` with
``(n, θ) = as_axis_angle(q)``, θ in [0, π]; it does not depend on the sign of q.

A loop of rotations is a closed path in the ball that may leave through the
boundary at a point and come back in at the antipodal point. Crossing the
boundary is where the quaternion path crosses ``w = 0`` (from q to the
hemisphere of −q), so the number of crossings is even for a loop whose
quaternions close up (a 4π turn) and odd for one whose quaternions end at −1
(a 2π turn); a deformation of the loop can only create or cancel crossings in
pairs. The loops drawn are the belts of the belt trick
(:func:`quatbook.scenes.double_cover.belt_motion`): the frame of the belt at
length u is the point u of the loop.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ._text import N_, _, ngettext
from ._render import PALETTE, add_label, add_points, add_polyline, new_plotter
from .double_cover import BELT_STAGES, belt_motion

__all__ = ["ball_point", "ball_segments", "crossings", "ball_loop", "add_ball_loop",
           "build_ball_model", "explorable_belt_trick", "LEGEND", "BALL_GRID", "EXPLORE_LAMBDA"]

#: Spacing of the static figure's columns (stages) and rows (2π, 4π), in radians of the ball.
BALL_GRID = (7.6, 7.4)
#: A step between neighbouring points of a loop longer than this is a jump to the antipode.
_JUMP = np.pi

LEGEND = (
    (N_("a loop of rotations: the frames of the belt from wall to plate"), PALETTE["vermillion"]),
    (N_("where it leaves the ball and comes back in at the opposite point"), PALETTE["black"]),
    (N_("the ball of radius π (its opposite boundary points are one rotation)"), PALETTE["light"]),
)



def _crossings_text(n, none_word=None):
    """``"1 crossing"``, ``"2 crossings"``; ``none_word=0`` says "no crossing" for none."""
    if n == 0 and none_word is not None:
        return _("no crossing")
    return ngettext("{n} crossing", "{n} crossings", n).format(n=n)

def ball_point(q):
    """The point ``θ n`` of the ball of radius π for the rotation of the unit quaternion `q`.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Nonzero quaternions.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        ``angle * axis`` from :func:`quatbook.as_axis_angle`; the same for q and −q.

    Examples
    --------
    >>> ball_point(qb.from_axis_angle([0, 0, 1], np.pi / 2)).round(12) + 0.0
    array([0.    , 0.    , 1.5708])
    >>> bool(np.allclose(ball_point([0.6, 0.8, 0, 0]), ball_point([-0.6, -0.8, 0, 0])))
    True
    """
    axis, angle = qb.as_axis_angle(q)
    return np.asarray(angle)[..., None] * axis


def ball_segments(points):
    """Split a path of ball points where it jumps to the antipodal boundary point.

    Returns
    -------
    list of numpy.ndarray
        Pieces of the path, each shape (k, 3), in order; consecutive pieces
        end and start at (nearly) opposite points of the boundary.
    """
    points = np.asarray(points, dtype=float)
    jumps = np.flatnonzero(np.linalg.norm(np.diff(points, axis=0), axis=1) > _JUMP) + 1
    return [piece for piece in np.split(points, jumps) if len(piece)]


def crossings(points):
    """How many times a path of ball points goes through the boundary (jumps to the antipode).

    Examples
    --------
    >>> u = np.linspace(0, 1, 101)
    >>> crossings(ball_point(qb.from_axis_angle([1, 0, 0], 2 * np.pi * u)))
    1
    >>> crossings(ball_point(qb.from_axis_angle([1, 0, 0], 4 * np.pi * u)))
    2
    """
    return len(ball_segments(points)) - 1


def ball_loop(turn, s, m=241):
    """The belt of :func:`~quatbook.scenes.double_cover.belt_motion` at stage `s` as a loop in the ball.

    Returns
    -------
    numpy.ndarray, shape (m, 3)
        ``ball_point`` of the belt's frames from the wall (u = 0) to the plate (u = 1).
    """
    return ball_point(belt_motion(turn, s, np.linspace(0.0, 1.0, m)))


def add_ball_loop(plotter, turn, s, shift, name, m=241):
    """Draw the ball, the loop of `turn` at stage `s`, and its boundary crossings, shifted by `shift`."""
    import pyvista as pv

    shift = np.asarray(shift, dtype=float)
    ball = pv.Sphere(radius=np.pi, center=tuple(shift), theta_resolution=40, phi_resolution=24)
    plotter.add_mesh(ball, color=PALETTE["light"], opacity=0.22, name=f"{name}-ball",
                     smooth_shading=True)
    points = ball_loop(turn, s, m)
    pieces = ball_segments(points)
    for k, piece in enumerate(pieces):
        if len(piece) > 1:
            add_polyline(plotter, piece + shift, PALETTE["vermillion"], radius=0.09,
                         name=f"{name}-loop-{k}", n_sides=8)
    ends = [np.concatenate([a[-1:], b[:1]]) for a, b in zip(pieces, pieces[1:])]
    if ends:
        add_points(plotter, np.concatenate(ends) + shift, PALETTE["black"], radius=0.22,
                   name=f"{name}-crossings")
    add_points(plotter, shift, PALETTE["black"], radius=0.14, name=f"{name}-identity")
    return points


def build_ball_model(stages=BELT_STAGES):
    """The belts of the belt trick as loops in the ball: top the 2π belt, below the 4π belt.

    Returns
    -------
    pyvista.Plotter
        Actors ``ball-<row>-<col>-*`` (row 0: 2π, row 1: 4π; columns: `stages`).
    """
    p = new_plotter()
    p.enable_depth_peeling()
    dx, dz = BALL_GRID
    for row, (turn, text) in enumerate(((2 * np.pi, "360°"), (4 * np.pi, "720°"))):
        for col, s in enumerate(stages):
            shift = np.array([col * dx, 0.0, -row * dz])
            pts = add_ball_loop(p, turn, s, shift, f"ball-{row}-{col}")
            add_label(p, shift + np.array([0.6, 0.0, -4.1]), _crossings_text(crossings(pts)),
                      PALETTE["black"], font_size=20)
        add_label(p, np.array([-4.2, 0.0, -row * dz + 3.0]), text, PALETTE["black"], font_size=24)
    for col, s in enumerate(stages):
        add_label(p, np.array([col * dx, 0.0, 4.0]), f"λ = {s:g}", PALETTE["black"], font_size=22)
    p.enable_parallel_projection()
    p.camera_position = [(0.0, -1.0, 0.28), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
    p.reset_camera()
    p.camera.zoom(1.35)
    return p


#: The belt explorable's stages λ (41 values, 0 to 1).
EXPLORE_LAMBDA = tuple(np.round(np.linspace(0.0, 1.0, 21), 4))  # steps of 0.05: the states stay light
#: Where the explorable draws things: the 360° and 720° belts side by side, each ball below its belt.
_BELT_SHIFT = {2 * np.pi: np.array([0.0, 0.0, 0.0]), 4 * np.pi: np.array([4.8, 0.0, 0.0])}
_BALL_SCALE = 0.42
_BALL_DROP = np.array([1.6, 0.0, -4.2])


def explorable_belt_trick():
    """The belt trick as a motion the reader plays or steps through, with both belts' loops in the ball.

    One parameter λ (0 to 1, a Play button the reader starts; nothing moves by itself). Top: the
    360° and 720° belts of :func:`~quatbook.scenes.double_cover.belt_motion` at stage λ, with the
    plate's path so far; below each, its loop of frames in the ball of radius π (scaled), with the
    boundary crossings marked.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    import pyvista as pv

    from ._render import polyline
    from .double_cover import _ribbon, belt_shape
    from .explorable import Explorable, Parameter

    params = [Parameter("lam", _("λ: stage of the trick"), EXPLORE_LAMBDA, 0.0, unit="", symbol="λ",
                        play=True)]
    ex = Explorable("belt-trick-explore", params,
                    camera=[(4.3, -26.0, 8.0), (4.3, 0.0, -2.3), (0.0, 0.0, 1.0)], zoom=2.1)
    u = np.linspace(0.0, 1.0, 65)
    half = 0.38
    plate = pv.Box(bounds=(0.0, 0.08, -half, half, -half, half)).triangulate()
    mark = pv.Box(bounds=(0.0, 0.09, -0.12, 0.12, half - 0.12, half)).triangulate()
    dot = pv.Sphere(radius=0.11, theta_resolution=10, phi_resolution=10)
    for turn, text in ((2 * np.pi, "360°"), (4 * np.pi, "720°")):
        shift = _BELT_SHIFT[turn]
        tag = f"{round(np.degrees(turn))}"

        def shape(lam, turn=turn):
            return belt_shape(belt_motion(turn, lam, u))

        for side, colour in ((0, PALETTE["orange"]), (1, PALETTE["blue"])):
            ex.mesh(f"belt-{tag}-{'ab'[side]}",
                    (lambda side, turn, shift: lambda lam: _ribbon(belt_motion(turn, lam, u))[side]
                     .translate(shift, inplace=False))(side, turn, shift),
                    colour, depends=("lam",))
        wall = pv.Box(bounds=(-0.08, 0.0, -half, half, -half, half)).translate(shift, inplace=False)
        ex.mesh(f"wall-{tag}", wall, PALETTE["grey"])
        # The plate never turns (its frame is ±1): it is moved, not rotated.
        ex.transform(f"plate-{tag}", (lambda shape, shift: lambda lam: np.hstack(
            [qb.as_matrix(shape(lam)["plate_q"]), (shape(lam)["plate"] + shift)[:, None]]))(shape, shift),
            depends=("lam",))
        ex.mesh(f"plate-{tag}", plate, PALETTE["grey"], transform=f"plate-{tag}")
        ex.mesh(f"plate-mark-{tag}", mark, PALETTE["black"], transform=f"plate-{tag}")

        def trail(lam, turn=turn, shift=shift):
            if lam <= 0:
                return None
            stages = np.linspace(0.0, lam, max(2, int(round(lam * 40)) + 1))
            pts = np.array([belt_shape(belt_motion(turn, s, u))["plate"] for s in stages])
            return polyline(pts + shift).tube(radius=0.02, n_sides=6)

        ex.mesh(f"plate-path-{tag}", trail, PALETTE["black"], depends=("lam",))
        ex.label(f"title-{tag}", (lambda shift, text: lambda: (shift + np.array([0.3, 0.0, 0.85]),
                                                               text))(shift, text),
                 PALETTE["black"], font_size=24)
        # The loop in the ball.
        centre = shift + _BALL_DROP
        ball = pv.Sphere(radius=np.pi * _BALL_SCALE, center=tuple(centre), theta_resolution=32,
                         phi_resolution=20)
        ex.mesh(f"ball-{tag}", ball, PALETTE["light"], opacity=0.25)
        ex.mesh(f"ball-centre-{tag}", pv.Sphere(radius=0.07, center=tuple(centre)), PALETTE["black"])

        def pieces(lam, turn=turn):
            return ball_segments(ball_loop(turn, lam, m=121))

        for k in range(3):
            ex.mesh(f"loop-{tag}-{k}", (lambda k, pieces, centre: lambda lam: (
                None if len(pieces(lam)) <= k or len(pieces(lam)[k]) < 2 else
                polyline(centre + _BALL_SCALE * pieces(lam)[k]).tube(radius=0.05, n_sides=6)))(
                    k, pieces, centre), PALETTE["vermillion"], depends=("lam",))

        def crossing_dots(lam, pieces=pieces, centre=centre):
            p = pieces(lam)
            if len(p) < 2:
                return None
            ends = np.concatenate([np.concatenate([a[-1:], b[:1]]) for a, b in zip(p, p[1:])])
            return pv.PolyData(centre + _BALL_SCALE * ends).glyph(geom=dot, scale=False, orient=False)

        ex.mesh(f"crossings-{tag}", crossing_dots, PALETTE["black"], depends=("lam",))
        ex.value(f"crossings-{tag}", (lambda turn: lambda lam: [crossings(ball_loop(turn, lam))])(turn),
                 depends=("lam",))
        ex.value(f"plate-{tag}", (lambda shape: lambda lam: shape(lam)["plate"])(shape),
                 depends=("lam",))
        ex.label(f"ball-title-{tag}", (lambda centre: lambda: (
            centre + np.array([0.0, 0.0, np.pi * _BALL_SCALE + 0.45]), _("its loop in the ball")))(centre),
            PALETTE["black"], font_size=20)

    def message(lam):
        c360, c720 = (crossings(ball_loop(t, lam)) for t in (2 * np.pi, 4 * np.pi))
        end = (" " + _("The 720° belt lies flat; the 360° belt is twisted once, the other way.")
               if lam == 1.0 else " " + _("Both belts are twisted, once and twice.") if lam == 0.0 else "")
        return _("λ = {lam:g}: both plates carried along the same path, not turned. "
                 "360° belt: {c360}; 720° belt: {c720}.").format(
            lam=lam, c360=_crossings_text(c360, 0), c720=_crossings_text(c720, 0)) + end

    ex.message(message, depends=("lam",))
    return ex
