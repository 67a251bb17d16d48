"""Rendering, embedding and the palette shared by every scene.

This is the only place that knows how a scene becomes files and HTML:

* :func:`new_plotter` makes an off-screen :class:`pyvista.Plotter` with the
  book's fixed window size, background, lighting and anti-aliasing, so the
  same code gives the same image;
* :func:`write_scene_files` renders a plotter to a PNG and writes its meshes,
  labels and camera as ``<name>.scene.json.gz`` for the book's vtk.js player
  (:mod:`quatbook.scenes.explorable`);
* :func:`scene_html` writes the HTML that a figure shows: the PNG (with alt
  text) and, one click away, an ``<iframe>`` with a ``title`` that opens the
  scene in the player page (``player.html``): the PNG's camera, so the view
  fills its frame like the picture, and the labels kept as HTML.

Colours are the Okabe–Ito palette, which stays distinguishable under the
common colour-vision deficiencies and prints on white.
"""

from __future__ import annotations

import html
import importlib.util
import os
from pathlib import Path

import numpy as np

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402
from vtkmodules.vtkCommonCore import VTK_FONT_FILE  # noqa: E402

from ._text import _  # noqa: E402

__all__ = [
    "PALETTE",
    "WINDOW_SIZE",
    "LABEL_FONT_SIZE",
    "VIEWER_NAME",
    "new_plotter",
    "add_label",
    "add_arrow",
    "arrow_mesh",
    "add_polyline",
    "polyline",
    "add_points",
    "write_scene_files",
    "body_parts",
    "add_body",
    "label_font",
    "SCENE_SUFFIX",
    "scene_html",
    "find_book_root",
    "default_output_dir",
    "default_url_prefix",
]

#: Okabe & Ito (2008), "Color Universal Design": eight colours that remain
#: distinct for the common colour-vision deficiencies.
PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "grey": "#999999",
    "light": "#DDDDDD",
}

#: Pixel size of every static render: 3:2, sharp on a projector at full width.
WINDOW_SIZE = (960, 640)

#: Font size (points) of labels in the static renders; readable from the back
#: of a lecture room when the figure fills the screen's width.
LABEL_FONT_SIZE = 30

#: File name of the shared player page (``quatbook.scenes.explorable``), next to the scene files.
VIEWER_NAME = "player.html"


def viewer_name() -> str:
    """The player page in the language in use: ``player.html``, or ``player.<lang>.html``."""
    from ._text import scene_stem

    return scene_stem(VIEWER_NAME[:-len(".html")]) + ".html"


def new_plotter(window_size=WINDOW_SIZE, *, lights="light_kit"):
    """Create the book's off-screen plotter: white background, fixed size.

    Parameters
    ----------
    window_size : tuple of int, optional
        Width and height in pixels.
    lights : str, optional
        pyvista lighting preset.

    Returns
    -------
    pyvista.Plotter
        An off-screen plotter, anti-aliased, with a white background.

    Examples
    --------
    Skipped as doctests: they open an OpenGL context (``tests/scenes`` renders).

    >>> p = new_plotter()  # doctest: +SKIP
    >>> p.window_size  # doctest: +SKIP
    [960, 640]
    """
    plotter = pv.Plotter(off_screen=True, window_size=list(window_size), lighting=lights)
    plotter.set_background("white")
    plotter.enable_anti_aliasing("ssaa")
    return plotter


def add_label(plotter, point, text, color="black", *, font_size=LABEL_FONT_SIZE, name=None):
    """Write `text` at the 3D `point`, in screen space.

    The label is drawn in the PNG and recorded on the plotter
    (``plotter._quatbook_labels``), so that the interactive view places it as
    HTML at the projection of `point` (it stays visible when the scene turns).

    Parameters
    ----------
    plotter : pyvista.Plotter
        Target plotter.
    point : array_like, shape (3,)
        Anchor of the label.
    text : str
        Label text (unicode, e.g. ``"r₁"``, ``"θ"``).
    color : str, optional
        Text colour.
    font_size : int, optional
        Font size in points.
    name : str, optional
        Actor name.
    """
    actor = plotter.add_point_labels(
        np.asarray(point, dtype=float).reshape(1, 3),
        [text],
        font_size=font_size,
        text_color=color,
        bold=True,
        shape=None,
        show_points=False,
        always_visible=True,
        name=name,
    )
    if not hasattr(plotter, "_quatbook_labels"):
        plotter._quatbook_labels = []
    plotter._quatbook_labels.append((np.asarray(point, dtype=float).reshape(3), str(text),
                                     pv.Color(color).hex_rgb, font_size))
    # VTK's built-in Arial has no Greek letters, subscripts or primes.
    prop = actor.GetMapper().GetInputAlgorithm().GetTextProperty()
    prop.SetFontFamily(VTK_FONT_FILE)
    prop.SetFontFile(str(label_font()))
    return actor


def label_font():
    """Path of the labels' font: DejaVu Sans Bold, as shipped with matplotlib.

    matplotlib is a dependency of pyvista, so the file is there wherever the
    scenes run, and every machine renders the same glyphs.
    """
    spec = importlib.util.find_spec("matplotlib")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("Expected matplotlib (a pyvista dependency) to be installed, got none.")
    return Path(spec.submodule_search_locations[0]) / "mpl-data" / "fonts" / "ttf" / "DejaVuSans-Bold.ttf"


def add_arrow(plotter, start, vector, color, *, name=None, shaft_radius=0.02, tip_length=0.12,
              tip_radius=0.05):
    """Draw an arrow from `start` along `vector` with absolute radii.

    Parameters
    ----------
    plotter : pyvista.Plotter
        Target plotter.
    start, vector : array_like, shape (3,)
        Tail and direction (the length of `vector` is the arrow's length).
    color : str
        Colour.
    name : str, optional
        Actor name.
    shaft_radius, tip_length, tip_radius : float, optional
        Sizes in scene units (not relative to the length, so that short and
        long arrows look alike).
    """
    arrow = arrow_mesh(start, vector, shaft_radius=shaft_radius, tip_length=tip_length,
                       tip_radius=tip_radius)
    return plotter.add_mesh(arrow, color=color, name=name, smooth_shading=True)


def arrow_mesh(start, vector, *, shaft_radius=0.02, tip_length=0.12, tip_radius=0.05,
               resolution=20):
    """The mesh of :func:`add_arrow`: from `start` along `vector`, radii in scene units.

    Its tip is the point ``start + vector``.

    Raises
    ------
    ValueError
        If `vector` is zero.
    """
    start = np.asarray(start, dtype=float)
    vector = np.asarray(vector, dtype=float)
    length = float(np.linalg.norm(vector))
    if length == 0:
        raise ValueError("Expected `vector` to be nonzero, got a zero vector.")
    tip = min(tip_length, 0.5 * length)
    return pv.Arrow(
        start=start, direction=vector, scale=length,
        tip_length=tip / length, tip_radius=tip_radius / length,
        shaft_radius=shaft_radius / length, tip_resolution=resolution,
        shaft_resolution=max(8, resolution - 4),
    )


def polyline(points, closed=False):
    """A :class:`pyvista.PolyData` polyline through `points` (shape (n, 3))."""
    points = np.asarray(points, dtype=float)
    n = len(points)
    ids = list(range(n)) + ([0] if closed else [])
    return pv.PolyData(points, lines=np.array([len(ids)] + ids))


def add_polyline(plotter, points, color, *, name=None, width=None, radius=None, closed=False,
                 n_sides=10, opacity=1.0):
    """Draw a curve through `points`, as a tube of `radius` or a line of `width` px.

    Tubes shade like solid objects and look the same in the PNG and in vtk.js;
    plain lines keep the ``.vtksz`` small (use them for many curves).
    """
    line = polyline(points, closed=closed)
    if radius is not None:
        mesh = line.tube(radius=radius, n_sides=n_sides, capping=not closed)
        return plotter.add_mesh(mesh, color=color, name=name, smooth_shading=True,
                                opacity=opacity)
    return plotter.add_mesh(line, color=color, name=name, line_width=width or 4,
                            opacity=opacity, render_lines_as_tubes=False)


def add_points(plotter, points, color, *, name=None, radius=0.04, resolution=12):
    """Draw small spheres at `points` (shape (n, 3)), as one mesh."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    sphere = pv.Sphere(radius=radius, theta_resolution=resolution, phi_resolution=resolution)
    cloud = pv.PolyData(points)
    glyphs = cloud.glyph(geom=sphere, scale=False, orient=False)
    return plotter.add_mesh(glyphs, color=color, name=name, smooth_shading=True)


def write_scene_files(plotter, png_path, scene_path=None):
    """Render `plotter` to a PNG and, optionally, write it as the player's ``.scene.json.gz``.

    Parameters
    ----------
    plotter : pyvista.Plotter
        A plotter made by :func:`new_plotter` and filled by a scene builder.
    png_path : path-like
        Where to write the PNG.
    scene_path : path-like, optional
        Where to write the interactive view's data (skipped when None): the
        meshes, labels and camera of :func:`quatbook.scenes.explorable.scene_data`.

    Returns
    -------
    tuple of pathlib.Path
        The paths written.
    """
    png_path = Path(png_path)
    png_path.parent.mkdir(parents=True, exist_ok=True)
    plotter.screenshot(str(png_path), return_img=False)
    _shrink_png(png_path)
    written = [png_path]
    if scene_path is not None:
        from .explorable import scene_data, write_json_gz

        written.append(write_json_gz(scene_data(plotter), scene_path))
    plotter.close()
    return tuple(written)


def _shrink_png(path):
    """Rewrite a screenshot with a 256-colour palette: about 60 % smaller, and no visible change.

    The scenes are flat-coloured (a few palette colours, shaded), so a median-cut palette without
    dithering keeps them crisp; the result is deterministic like the render itself.
    """
    from PIL import Image

    with Image.open(path) as image:
        palette = image.convert("RGB").quantize(
            colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
        )
    palette.save(path, format="PNG", optimize=True)


_STYLE = """<style>
.quatbook-scene{margin:0 auto;max-width:960px}
.quatbook-scene img,.quatbook-scene video{width:100%;height:auto;display:block}
.quatbook-scene iframe{width:100%;aspect-ratio:3/2;border:1px solid #ccc;display:block}
.quatbook-scene-bar{display:flex;flex-wrap:wrap;gap:.4em 1.2em;align-items:center;
 font-size:.95em;margin:.4em 0 0}
.quatbook-scene-bar button{font:inherit;padding:.2em .8em;border:1px solid #0072B2;
 border-radius:4px;background:#fff;color:#0072B2;cursor:pointer}
.quatbook-scene-key{display:inline-flex;align-items:center;gap:.3em}
.quatbook-scene-key i{display:inline-block;width:1em;height:1em;border:1px solid #555}
@media print{.quatbook-scene iframe,.quatbook-scene-bar button,.quatbook-scene-bar a{display:none!important}
 .quatbook-scene img{display:block!important}}
</style>"""

#: File name of the interactive view's data of a scene: ``<name>.scene.json.gz``.
SCENE_SUFFIX = ".scene.json.gz"

_TOGGLE = (
    "(function(b){var s=b.closest('.quatbook-scene'),f=s.querySelector('iframe'),"
    "i=s.querySelector('img');if(f.hidden){if(!f.src){f.src=f.dataset.src;}"
    "f.hidden=false;i.hidden=true;b.textContent='{show}';"
    "b.setAttribute('aria-pressed','true');}else{f.hidden=true;i.hidden=false;"
    "b.textContent='{rotate}';b.setAttribute('aria-pressed','false');}})(this)"
)


def _toggle() -> str:
    """The button's click handler, its two texts in the language in use (no quote in them)."""
    texts = {"show": _("Show the picture"), "rotate": _("Rotate in 3D")}
    code = _TOGGLE
    for key, text in texts.items():
        code = code.replace("{" + key + "}", text.replace("\\", "").replace("'", "’"))
    return code


def _legend_html(legend):
    items = []
    for label, color in legend:
        items.append(
            f'<span class="quatbook-scene-key"><i style="background:{html.escape(color)}">'
            f"</i>{html.escape(label)}</span>"
        )
    return "".join(items)


def scene_html(name, alt, url_prefix, *, legend=(), interactive=True, media="png", stem=None):
    """The HTML of one scene: static picture, and the interactive view on demand.

    Parameters
    ----------
    name : str
        Scene name; the files are ``<name>.png``, ``<name>.scene.json.gz`` (and
        ``<name>.gif`` for an animation) under `url_prefix`.
    alt : str
        Alt text of the picture (what it shows), also the iframe's title.
    url_prefix : str
        URL of the scene directory relative to the page, ending in ``/``.
    legend : sequence of (str, str)
        Label and colour of each object, shown under the picture.
    interactive : bool, optional
        Whether there is a ``.scene.json.gz`` and a "Rotate in 3D" button.
    media : {"png", "gif"}, optional
        The picture's file type.
    stem : str, optional
        The files' stem (default `name`; ``<name>.<lang>`` in an edition other than English, see
        :func:`quatbook.scenes._text.scene_stem`).

    Returns
    -------
    str
        An HTML fragment (no external resources; inline style and a one-line
        inline click handler, no ``<script>`` file).

    Examples
    --------
    >>> h = scene_html("rodrigues", "A vector r rotated about n", "../_static/scenes/")
    >>> 'title="Interactive 3D view: A vector r rotated about n"' in h
    True
    >>> 'src="../_static/scenes/rodrigues.png"' in h
    True
    """
    esc_alt = html.escape(alt, quote=True)
    stem = stem or name
    src = f"{url_prefix}{stem}.{media}"
    width, height = WINDOW_SIZE
    parts = [
        _STYLE,
        f'<div class="quatbook-scene" data-scene="{html.escape(name)}">',
        f'<img src="{src}" alt="{esc_alt}" width="{width}" height="{height}">',
    ]
    bar = []
    if interactive:
        viewer = f"{url_prefix}{viewer_name()}?scene={stem}{SCENE_SUFFIX}"
        title = html.escape(_("Interactive 3D view: {alt}"), quote=True).format(alt=esc_alt)
        parts.append(f'<iframe hidden data-src="{viewer}" title="{title}"></iframe>')
        bar.append(
            f'<button type="button" aria-pressed="false" onclick="{html.escape(_toggle())}">'
            + html.escape(_("Rotate in 3D")) + "</button>"
        )
        bar.append(f'<a href="{viewer}" target="_blank" rel="noopener">' + html.escape(_("Full window"))
                   + "</a>")
    if legend:
        bar.append(_legend_html(legend))
    if bar:
        parts.append('<p class="quatbook-scene-bar">' + " ".join(bar) + "</p>")
    parts.append("</div>")
    return "\n".join(parts)


def find_book_root(start=None):
    """The nearest directory at or above `start` (default: cwd) with a ``_config.yml``.

    Returns None when there is none.
    """
    here = Path(start or Path.cwd()).resolve()
    for d in (here, *here.parents):
        if (d / "_config.yml").is_file():
            return d
    return None


def _static_dir(root):
    """The book's first ``html_static_path`` (from _config.yml), or None."""
    try:
        import yaml

        config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8")) or {}
        paths = ((config.get("sphinx") or {}).get("config") or {}).get("html_static_path")
    except Exception:  # a malformed config is the build's business, not ours
        return None
    if paths:
        return root / paths[0]
    return None


def default_output_dir(cwd=None):
    """Where :func:`~quatbook.scenes.show_scene` writes files.

    ``<static>/scenes`` where ``<static>`` is the first ``html_static_path``
    of the book's ``_config.yml`` (the book's files are copied from there to
    ``_build/html/_static/``); ``<cwd>/_static/scenes`` when there is no book.
    """
    cwd = Path(cwd or Path.cwd()).resolve()
    root = find_book_root(cwd)
    static = _static_dir(root) if root is not None else None
    if static is None:
        static = cwd / "_static"
    return static / "scenes"


def default_url_prefix(cwd=None):
    """URL of the built ``_static/scenes/`` relative to the page being executed.

    A notebook executes in its own directory (``book/``) and its page is
    built at the same relative place under ``_build/html`` (``book/x.html``),
    so the prefix is the way from the notebook's directory up to the book's
    root, then ``_static/scenes/``.
    """
    cwd = Path(cwd or Path.cwd()).resolve()
    root = find_book_root(cwd) or cwd
    up = os.path.relpath(root, cwd)
    up = "" if up == "." else up.replace(os.sep, "/") + "/"
    return f"{up}_static/scenes/"


def body_parts(scale=1.0):
    """A small aeroplane in its own frame: nose along +x, wings along y, fin along +z.

    A body whose parts point three different ways shows its whole
    orientation at a glance (a ball or a cube would hide some of it).

    Parameters
    ----------
    scale : float, optional
        Length of the fuselage.

    Returns
    -------
    dict of str to pyvista.PolyData
        ``fuselage``, ``wings``, ``fin`` (body frame, centred at the origin).
    """
    fuselage = pv.Cylinder(center=(0, 0, 0), direction=(1, 0, 0), radius=0.07, height=0.8,
                           resolution=20)
    nose = pv.Cone(center=(0.5, 0, 0), direction=(1, 0, 0), height=0.2, radius=0.07,
                   resolution=20)
    wings = pv.Box(bounds=(-0.15, 0.1, -0.45, 0.45, -0.015, 0.015))
    tail = pv.Box(bounds=(-0.4, -0.3, -0.18, 0.18, -0.012, 0.012))
    fin = pv.Box(bounds=(-0.4, -0.26, -0.012, 0.012, 0.0, 0.26))
    parts = {
        "fuselage": (fuselage + nose).triangulate(),
        "wings": (wings + tail).triangulate(),
        "fin": fin.triangulate(),
    }
    for mesh in parts.values():
        mesh.points *= scale
    return parts


BODY_COLORS = {"fuselage": PALETTE["blue"], "wings": PALETTE["sky"], "fin": PALETTE["vermillion"]}


def add_body(plotter, q, *, offset=(0.0, 0.0, 0.0), scale=1.0, name="body", opacity=1.0,
             colors=None):
    """Draw the aeroplane of :func:`body_parts` turned by the unit quaternion `q`.

    The points are turned with :func:`quatbook.rotate` (``v -> q v q̄``), then
    shifted by `offset`.

    Parameters
    ----------
    plotter : pyvista.Plotter
        Target plotter.
    q : array_like, shape (4,)
        Orientation, scalar-first.
    offset : array_like, shape (3,), optional
        Position of the body's centre.
    scale : float, optional
        Size.
    name : str, optional
        Prefix of the actor names (``<name>-fuselage`` ...).
    opacity : float, optional
        Opacity (ghost poses use less than 1).
    colors : dict, optional
        Colour of each part (default :data:`BODY_COLORS`).

    Returns
    -------
    dict of str to pyvista.PolyData
        The turned parts.
    """
    import quatbook as qb

    colors = colors or BODY_COLORS
    turned = {}
    for part, mesh in body_parts(scale).items():
        mesh = mesh.copy()
        mesh.points = qb.rotate(np.asarray(q, dtype=float), mesh.points) + np.asarray(offset, float)
        plotter.add_mesh(mesh, color=colors[part], name=f"{name}-{part}", opacity=opacity,
                         smooth_shading=False)
        turned[part] = mesh
    return turned
