"""Animation: a body moving between two poses by SLERP and by naive Euler-angle interpolation.

Left, ``slerp(q0, q1, t)``: one steady turn about one axis. Right, the
lecture's Euler angles interpolated linearly,
``from_euler("lecture", (1 − t) E0 + t E1)`` between the angle triples E0
and E1 that define the two poses: the same two end poses, but a detour with a changing axis. Each panel
leaves the trail of the nose; a faded copy shows the target pose.

Written as a looping GIF (imageio, Pillow plugin), plus a PNG still of the
last frame at full size for print.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyvista as pv

import quatbook as qb

from ._text import N_, _
from ._render import PALETTE, WINDOW_SIZE, add_body, body_parts, polyline

__all__ = ["E0", "E1", "Q0", "Q1", "N_FRAMES", "GIF_SIZE", "LEGEND", "paths", "SideBySide",
           "render_frames", "build_animation", "write_animation", "orientation", "explorable_animation",
           "EXPLORE_T", "PANEL_OFFSETS"]

#: The end poses, given by the lecture's Euler angles (α, β, γ) in radians.
E0 = np.deg2rad([10.0, 0.0, 0.0])
E1 = np.deg2rad([160.0, 55.0, -140.0])
Q0 = qb.from_euler("lecture", E0)
Q1 = qb.from_euler("lecture", E1)
#: Frames of the motion (plus a pause at each end).
N_FRAMES = 36
PAUSE_FRAMES = 6
FRAME_SECONDS = 0.08
#: Pixel size of the GIF (smaller than the stills: GIF frames are stored whole).
GIF_SIZE = (600, 400)
NOSE = np.array([0.6, 0.0, 0.0])
NEAR_WHITE = 245

LEGEND = (
    (N_("left: SLERP"), PALETTE["blue"]),
    (N_("right: Euler angles interpolated linearly"), PALETTE["vermillion"]),
    (N_("target pose (faded)"), PALETTE["grey"]),
)


def paths(e0=E0, e1=E1, n=N_FRAMES):
    """Orientations along both interpolations at n equal steps of t.

    Parameters
    ----------
    e0, e1 : array_like, shape (3,)
        The lecture's Euler angles of the two poses, in radians.
    n : int, optional
        Number of steps.

    Returns
    -------
    dict
        ``t`` (n,), ``slerp`` and ``euler`` (n, 4) unit quaternions.

    Examples
    --------
    >>> g = paths()
    >>> bool(qb.angle_between(g["slerp"][-1], g["euler"][-1]) < 1e-9)
    True
    """
    e0 = np.asarray(e0, dtype=float)
    e1 = np.asarray(e1, dtype=float)
    t = np.linspace(0.0, 1.0, n)
    angles = (1.0 - t)[:, None] * e0 + t[:, None] * e1
    q0 = qb.from_euler("lecture", e0)
    q1 = qb.from_euler("lecture", e1)
    return {"t": t, "slerp": qb.slerp(q0, q1, t), "euler": qb.from_euler("lecture", angles)}


def _trail(qs):
    """Tube along the nose's positions under the rotations `qs` (at least two)."""
    return polyline(qb.rotate(qs, NOSE)).tube(radius=0.02, n_sides=10, capping=True)


class SideBySide:
    """The two-panel animation in one off-screen plotter, redrawn frame by frame.

    Parameters
    ----------
    e0, e1 : array_like, shape (3,)
        The lecture's Euler angles of the two poses.
    n : int, optional
        Number of steps.
    window_size : tuple of int, optional
        Pixel size.

    Notes
    -----
    One plotter for all frames (a new off-screen window per frame costs about
    a second); each frame moves the bodies' points and replaces the trails.
    """

    def __init__(self, e0=E0, e1=E1, n=N_FRAMES, window_size=GIF_SIZE, anti_aliasing=True):
        self.n = n
        self.paths = paths(e0, e1, n)
        q1 = qb.from_euler("lecture", e1)
        self.plotter = pv.Plotter(off_screen=True, window_size=list(window_size), shape=(1, 2),
                                  border=False, lighting="light_kit")
        if anti_aliasing:
            self.plotter.enable_anti_aliasing("ssaa")
        self.bodies = {}
        for column, key, title, color in ((0, "slerp", "SLERP", PALETTE["blue"]),
                                          (1, "euler", _("Euler angles, linear"),
                                           PALETTE["vermillion"])):
            self.plotter.subplot(0, column)
            self.plotter.set_background("white")
            add_body(self.plotter, q1, opacity=0.22, name=f"{key}-target",
                     colors={"fuselage": PALETTE["grey"], "wings": PALETTE["grey"],
                             "fin": PALETTE["grey"]})
            trail = _trail(self.paths[key][:2])
            self.plotter.add_mesh(trail, color=color, name=f"{key}-trail", smooth_shading=True)
            self.bodies[key] = (trail, add_body(self.plotter, self.paths[key][0],
                                                name=f"{key}-body"))
            self.plotter.add_text(title, position="upper_edge", color=color, name=f"{key}-title",
                                  font_size=max(10, round(15 * window_size[0] / WINDOW_SIZE[0])))
            self.plotter.camera_position = [(2.6, -2.2, 1.6), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)]
            self.plotter.camera.zoom(1.1)
        self._rest = {part: mesh.points.copy() for part, mesh in body_parts().items()}

    def set_frame(self, k):
        """Move both bodies to step k and draw their nose trails up to it."""
        for key, (trail, meshes) in self.bodies.items():
            q = self.paths[key][k]
            for part, mesh in meshes.items():
                mesh.points = qb.rotate(q, self._rest[part])
            # Updated in place: replacing an actor would render the window again.
            trail.copy_from(_trail(self.paths[key][: max(k, 1) + 1]))

    def image(self):
        """The current frame as an RGB array (h, w, 3), uint8."""
        self.plotter.render()
        return self.plotter.screenshot(return_img=True)

    def close(self):
        """Release the plotter."""
        self.plotter.close()


def build_animation(e0=E0, e1=E1, n=N_FRAMES):
    """The animation as a factory: ``factory(window_size) -> SideBySide``."""
    def factory(window_size=GIF_SIZE):
        return SideBySide(e0, e1, n, window_size)

    return factory


def render_frames(animation):
    """Render every step of `animation` (a :class:`SideBySide`) to RGB arrays."""
    images = []
    for k in range(animation.n):
        animation.set_frame(k)
        images.append(animation.image())
    return images


def write_animation(builder, png_path, gif_path):
    """Write the animation as a looping GIF and its last frame as a full-size PNG.

    Parameters
    ----------
    builder : callable
        ``builder() -> factory`` with ``factory(window_size) -> SideBySide``
        (as :func:`build_animation`).
    png_path, gif_path : path-like
        Output files.
    Returns
    -------
    tuple of pathlib.Path
        ``(png_path, gif_path)``.
    """
    import imageio.v3 as iio
    from PIL import Image

    factory = builder()
    animation = factory(GIF_SIZE)
    images = render_frames(animation)
    animation.close()
    images = [images[0]] * PAUSE_FRAMES + images + [images[-1]] * PAUSE_FRAMES
    # One shared 64-colour palette: smaller file, and no colour flicker between frames.
    strip = Image.fromarray(np.concatenate(images[::6], axis=0))
    palette = strip.quantize(colors=64, method=Image.Quantize.MEDIANCUT)
    frames = [np.asarray(Image.fromarray(im).quantize(palette=palette, dither=Image.Dither.NONE)
                         .convert("RGB")).copy() for im in images]
    for f in frames:
        f[(f >= NEAR_WHITE).all(axis=-1)] = 255  # the palette's near-white back to the page's white
    gif_path = Path(gif_path)
    iio.imwrite(gif_path, np.stack(frames), extension=".gif", plugin="pillow",
                duration=int(FRAME_SECONDS * 1000), loop=0, optimize=True)
    still = factory(WINDOW_SIZE)
    still.set_frame(still.n - 1)
    still.plotter.render()
    png_path = Path(png_path)
    still.plotter.screenshot(str(png_path), return_img=False)
    still.close()
    return png_path, gif_path


#: The explorable's values of t (the reader steps or plays them; nothing plays by itself).
EXPLORE_T = tuple(np.round(np.linspace(0.0, 1.0, 41), 4))
_VIEW = np.array([2.6, -2.2, 1.6]) / np.linalg.norm([2.6, -2.2, 1.6])
_RIGHT = np.cross(-_VIEW, [0.0, 0.0, 1.0]) / np.linalg.norm(np.cross(-_VIEW, [0.0, 0.0, 1.0]))
#: Where each body is drawn: SLERP on the left, Euler angles on the right (in screen terms).
PANEL_OFFSETS = {"slerp": -1.15 * _RIGHT, "euler": 1.15 * _RIGHT}


def orientation(key, t, e0=E0, e1=E1):
    """The pose at time t of the SLERP (``key="slerp"``) or the Euler-angle (``"euler"``) motion.

    Examples
    --------
    >>> bool(qb.angle_between(orientation("slerp", 1.0), orientation("euler", 1.0)) < 1e-9)
    True
    """
    e0, e1 = np.asarray(e0, dtype=float), np.asarray(e1, dtype=float)
    if key == "slerp":
        return qb.slerp(qb.from_euler("lecture", e0), qb.from_euler("lecture", e1), t)
    if key == "euler":
        t = np.asarray(t, dtype=float)[..., None]
        return qb.from_euler("lecture", (1.0 - t) * e0 + t * e1)
    raise ValueError(f"Expected `key` to be 'slerp' or 'euler', got {key!r}.")


def explorable_animation():
    """The two motions side by side, with t the reader moves or plays, and the angle turned against t.

    Returns
    -------
    quatbook.scenes.explorable.Explorable
    """
    from .explorable import Explorable, Parameter

    params = [Parameter("t", _("t: time"), EXPLORE_T, 0.5, unit="", symbol="t", play=True)]
    ex = Explorable("animation-slerp-vs-euler", params,
                    camera=[tuple(8.0 * _VIEW), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)], zoom=1.4)
    grey = {"fuselage": PALETTE["grey"], "wings": PALETTE["grey"], "fin": PALETTE["grey"]}
    colours = {"slerp": PALETTE["blue"], "euler": PALETTE["vermillion"]}
    titles = {"slerp": "SLERP", "euler": _("Euler angles, linear")}
    for key, offset in PANEL_OFFSETS.items():
        ex.transform(key, (lambda key, offset: lambda t: np.hstack(
            [qb.as_matrix(orientation(key, t)), offset[:, None]]))(key, offset), depends=("t",))
        for part, mesh in body_parts().items():
            ex.mesh(f"{key}-{part}", mesh, {"fuselage": PALETTE["blue"], "wings": PALETTE["sky"],
                                            "fin": PALETTE["vermillion"]}[part],
                    transform=key, smooth=False)
            target = mesh.copy()
            target.points = qb.rotate(orientation(key, 1.0), np.asarray(mesh.points)) + offset
            ex.mesh(f"{key}-target-{part}", target, grey[part], opacity=0.22, smooth=False)

        def trail(t, key=key, offset=offset):
            if t <= 0:
                return None
            grid = np.linspace(0.0, t, max(2, int(round(t * 60)) + 1))
            return polyline(qb.rotate(orientation(key, grid), NOSE) + offset).tube(
                radius=0.02, n_sides=8)

        ex.mesh(f"{key}-trail", trail, colours[key], depends=("t",))
        ex.label(f"{key}-title", (lambda offset, text: lambda: (offset - 0.3 * _RIGHT + np.array([0.0, 0.0, 0.95]),
                                                                text))(offset, titles[key]),
                 colours[key], font_size=24)
        ex.value(key, (lambda key: lambda t: orientation(key, t))(key), depends=("t",))
    grid = np.linspace(0.0, 1.0, 101)
    start = orientation("slerp", 0.0)

    def turned(key):
        return lambda: (grid, np.degrees(qb.angle_between(orientation(key, grid), start)))

    ex.plot("turned", title=_("angle from the start pose"), xlabel="t", ylabel=_("degrees"),
            xlim=(0, 1), ylim=(0, 180), xticks=(0, 0.5, 1), yticks=(0, 90, 180),
            series=[("SLERP", PALETTE["blue"], turned("slerp"), (), "line"),
                    (_("Euler angles, linear"), PALETTE["vermillion"], turned("euler"), (), "line"),
                    (_("now"), PALETTE["grey"], lambda t: ([t, t], [0, 180]), ("t",), "dash")])

    def message(t):
        a, b = (np.degrees(qb.angle_between(orientation(k, t), start)) for k in ("slerp", "euler"))
        return _("t = {t:g}: SLERP has turned the body {a:.0f}° from the start pose, the Euler-angle "
                 "motion {b:.0f}°.").format(t=t, a=a, b=b)

    ex.message(message, depends=("t",))
    return ex
