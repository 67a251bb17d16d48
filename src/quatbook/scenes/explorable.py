"""Explorables: scenes with parameters the reader changes, played offline by a small generic player.

A scene module declares an :class:`Explorable`: its parameters (each a finite grid of values, e.g.
β from -90° to 90° in steps of 15°), a camera, and its elements, each with the parameters it
depends on and a function that computes it from the numeric core for one combination of their
values. At build time :func:`write_explorable` evaluates every element on its own grid (so a ring
that depends on α only is computed for every α, not for every (α, β, γ)), and writes

* ``<name>.png``: the state at the default values, rendered by pyvista (print and no-JavaScript
  fallback; its alt text is the registry's);
* ``<name>.states.json.gz``: every state (gzipped JSON), read by ``explorable.js`` only when the reader opens the
  explorable.

The player (``explorable.js``, written next to the scene files with ``vtk.js``) draws with vtk.js,
which applies the matrices computed here (``actor.setUserMatrix``); the JavaScript only looks up
the state of the values chosen and never computes a rotation. Labels are HTML placed at the
projection of their 3D anchor (vtk.js's ``vtkPixelSpaceCallbackMapper``) so they stay visible
when the scene turns; the camera is the one of the PNG, so the view fills its frame like the
picture.

Declaring an explorable
-----------------------
>>> ex = Explorable("demo", [Parameter("t", "t", (0.0, 0.5, 1.0), 0.5, unit="")],
...                 camera=[(3.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)])
>>> ex.value("twice", lambda t: [2 * t], depends=("t",))
>>> ex.message(lambda t: "at the end" if t == 1.0 else "", depends=("t",))
>>> data = ex.states()
>>> data["values"]["twice"]["table"]
[[0.0], [1.0], [2.0]]
>>> data["parameters"][0]["default"]
1

Elements: :meth:`Explorable.transform` (a 3x3 rotation matrix, from the numeric core, shared by
meshes), :meth:`Explorable.mesh` (a pyvista mesh, fixed or per state, optionally moved by a
transform), :meth:`Explorable.label` (text at a 3D point), :meth:`Explorable.message` (a sentence
read out when it changes, ``aria-live``), :meth:`Explorable.plot` (a 2D chart drawn as SVG beside the
view), :meth:`Explorable.value` (numbers for tests, e.g. the quaternion of the state).

Embedding: a chapter shows it with the same cell as any scene (``show_scene("<name>")``); the
figure holds the PNG, an "Explore" button, and, once opened, the controls (labelled range inputs
with ``aria-valuetext``), the 3D view, the message line and the plots.
"""

from __future__ import annotations

import hashlib
import html
import itertools
import json
import math
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from ._text import _

import numpy as np

from . import _render

__all__ = ["Parameter", "Explorable", "write_explorable", "scene_data", "write_player_assets",
           "write_json_gz", "read_json_gz",
           "explorable_html", "PLAYER_JS", "VTK_JS", "STATES_SUFFIX", "PLAYER_PAGE"]

#: File names of the player's assets next to the scene files.
PLAYER_JS = "explorable.js"
VTK_JS = "vtk.js"
PLAYER_PAGE = "player.html"
STATES_SUFFIX = ".states.json.gz"
#: Decimals kept in the data files: points, values and rotation matrices 1e-4, label anchors 1e-3
#: (for a scene of unit size drawn 960 px wide, 1e-3 is half a pixel).
DECIMALS = 4
MATRIX_DECIMALS = 4
LABEL_DECIMALS = 3

_ASSETS = Path(__file__).resolve().parent / "player"


@dataclass(frozen=True)
class Parameter:
    """One control: a name, a label, the grid of values and the default.

    Parameters
    ----------
    name : str
        Keyword passed to the element functions (``alpha``).
    label : str
        Visible label of the control (``α, outer ring``).
    values : sequence of float
        The values the control steps through, in order (``range`` input over their indices).
    default : float
        Initial value; must be one of `values`.
    unit : str, optional
        Unit shown after the value (``°``).
    symbol : str, optional
        Name in ``aria-valuetext`` (``α = 35°``); default `name`.
    play : bool, optional
        Whether the control has a Play button that steps through the values (started by the
        reader only: nothing plays by itself).
    """

    name: str
    label: str
    values: tuple
    default: float
    unit: str = "°"
    symbol: str | None = None
    play: bool = False

    def __post_init__(self):
        values = tuple(float(v) for v in self.values)
        object.__setattr__(self, "values", values)
        if len(values) < 2:
            raise ValueError(f"Expected `values` of {self.name!r} to hold at least 2 values, "
                             f"got {len(values)}.")
        if self.default_index is None:
            raise ValueError(f"Expected `default` of {self.name!r} to be one of its values, "
                             f"got {self.default!r}.")

    @property
    def default_index(self):
        for i, v in enumerate(self.values):
            if math.isclose(v, float(self.default), abs_tol=1e-9):
                return i
        return None

    def text(self, value):
        """``aria-valuetext`` of `value`: ``"α = 35°"``.

        >>> Parameter("beta", "β", (0, 45, 90), 0, symbol="β").text(90.0)
        'β = 90°'
        """
        return f"{self.symbol or self.name} = {_fmt(value)}{self.unit}"


def _fmt(value):
    v = round(float(value), 3)
    return f"{v:g}".replace("-", "−")


def _color(c):
    c = c.lstrip("#")
    return [round(int(c[i:i + 2], 16) / 255, 4) for i in (0, 2, 4)]


def _round(a, decimals=DECIMALS):
    return np.round(np.asarray(a, dtype=float), decimals).ravel().tolist()


def _affine(m):
    """A 3x3 rotation or a 3x4 ``[R | t]`` as a 3x4 array."""
    m = np.asarray(m, dtype=float)
    if m.shape == (3, 3):
        return np.hstack([m, np.zeros((3, 1))])
    if m.shape in ((3, 4), (4, 4)):
        return m[:3, :4]
    raise ValueError(f"Expected a transform of shape (3, 3) or (3, 4), got {m.shape}.")


def _geometry(mesh, normals=True):
    """A pyvista mesh as plain arrays for vtk.js (points, cells, point normals if `normals`)."""
    import pyvista as pv

    mesh = mesh if isinstance(mesh, pv.PolyData) else mesh.extract_surface()
    out = {"points": _round(mesh.points)}
    for kind, cells in (("polys", mesh.faces), ("lines", mesh.lines), ("strips", mesh.strips),
                        ("verts", mesh.verts)):
        if cells is not None and len(cells):
            out[kind] = np.asarray(cells, dtype=np.int64).tolist()
    vectors = mesh.point_data.get("Normals") if normals else None
    if vectors is not None:
        out["normals"] = np.round(np.asarray(vectors, float), 3).ravel().tolist()
    return out


class Explorable:
    """An explorable scene: parameters, camera and elements (see the module docstring).

    Parameters
    ----------
    name : str
        File stem (``<name>.png``, ``<name>.states.json``).
    parameters : sequence of Parameter
        The controls, in the order shown.
    camera : list
        pyvista ``camera_position`` ``[position, focal point, view up]``.
    zoom : float, optional
        Camera zoom applied after `camera` (as the static scenes do).
    window_size : tuple of int, optional
        Size of the PNG; the view keeps its aspect ratio.
    """

    def __init__(self, name, parameters: Sequence[Parameter], *, camera, zoom=1.0,
                 window_size=_render.WINDOW_SIZE):
        self.name = name
        self.parameters = tuple(parameters)
        names = [p.name for p in self.parameters]
        if len(set(names)) != len(names):
            raise ValueError(f"Expected distinct parameter names, got {names}.")
        self.camera = camera
        self.zoom = zoom
        self.window_size = tuple(window_size)
        self.elements = []

    # ------------------------------------------------------------------ declaring
    def _check(self, depends):
        depends = tuple(depends)
        known = {p.name for p in self.parameters}
        for d in depends:
            if d not in known:
                raise ValueError(f"Expected `depends` to name parameters of {self.name!r} "
                                 f"({', '.join(sorted(known))}), got {d!r}.")
        return depends

    def transform(self, key, fn: Callable, *, depends=()):
        """A motion that meshes can be moved by: ``fn(**values)`` returns a 3x3 rotation matrix
        (from the numeric core, e.g. ``qb.as_matrix(q)``) or a 3x4 ``[R | t]`` (then ``x -> R x + t``).
        """
        self.elements.append(("transform", key, fn, self._check(depends), {}))

    def mesh(self, key, geometry, color, *, depends=(), transform=None, opacity=1.0,
             line_width=None, smooth=True):
        """A mesh: a pyvista PolyData, or ``fn(**values) -> PolyData or None`` (None: hidden).

        ``smooth=False`` draws it flat and keeps no normals (smaller: use it for thin tubes
        and boxes).
        """
        opts = {"color": color, "transform": transform, "opacity": opacity,
                "line_width": line_width, "smooth": smooth}
        fn = geometry if callable(geometry) else (lambda **_: geometry)
        self.elements.append(("mesh", key, fn, self._check(depends), opts))

    def label(self, key, fn: Callable, color, *, depends=(), font_size=_render.LABEL_FONT_SIZE):
        """A label: ``fn(**values) -> (point, text) or None``."""
        self.elements.append(("label", key, fn, self._check(depends),
                              {"color": color, "font_size": font_size}))

    def message(self, fn: Callable, *, depends=()):
        """The sentence under the controls: ``fn(**values) -> str`` (read out when it changes)."""
        self.elements.append(("message", "message", fn, self._check(depends), {}))

    def value(self, key, fn: Callable, *, depends=()):
        """Numbers of a state for tests and readers of the data: ``fn(**values) -> list``."""
        self.elements.append(("value", key, fn, self._check(depends), {}))

    def plot(self, key, *, title, xlabel, ylabel, xlim, ylim, series, xticks=(), yticks=(),
             size=(420, 300)):
        """A 2D chart beside the view (SVG).

        `series` is a sequence of ``(name, color, fn, depends, style)``: ``fn(**values)`` returns
        ``(x, y)`` arrays in data units; style ``"line"``, ``"dash"`` or ``"point"``.
        """
        checked = [(n, c, f, self._check(d), s) for n, c, f, d, s in series]
        self.elements.append(("plot", key, None, (), {
            "title": title, "xlabel": xlabel, "ylabel": ylabel, "xlim": xlim, "ylim": ylim,
            "series": checked, "xticks": tuple(xticks), "yticks": tuple(yticks), "size": size}))

    # ------------------------------------------------------------------ evaluating
    def _grid(self, depends):
        by_name = {p.name: p for p in self.parameters}
        axes = [by_name[d].values for d in depends]
        for combo in itertools.product(*axes):
            yield dict(zip(depends, combo))

    def defaults(self):
        """The default value of every parameter, ``{name: value}``."""
        return {p.name: p.values[p.default_index] for p in self.parameters}

    def _table(self, fn, depends, convert):
        return [convert(fn(**vals)) for vals in self._grid(depends)]

    def states(self):
        """Every element on its grid, as the JSON-ready dict that ``explorable.js`` reads."""
        data = {
            "version": 1,
            "name": self.name,
            "size": list(self.window_size),
            "parameters": [{"name": p.name, "label": p.label, "values": list(p.values),
                            "default": p.default_index, "play": p.play,
                            "texts": [p.text(v) for v in p.values]} for p in self.parameters],
            "transforms": {}, "meshes": [], "labels": [], "messages": None, "values": {},
            "plots": {},
        }
        geometries, index, by_object = [], {}, {}

        def geometry_id(mesh, normals=True):
            if mesh is None:
                return -1
            if id(mesh) in by_object:  # the same object again (a cached or fixed mesh)
                return by_object[id(mesh)][0]
            g = _geometry(mesh, normals)
            h = hashlib.sha1(json.dumps(g).encode()).hexdigest()
            if h not in index:
                index[h] = len(geometries)
                geometries.append(g)
            by_object[id(mesh)] = (index[h], mesh)  # keeps the object alive: ids stay unique
            return index[h]

        for kind, key, fn, depends, opts in self.elements:
            if kind == "transform":
                data["transforms"][key] = {"depends": list(depends), "table": self._table(
                    fn, depends, lambda m: _round(_affine(m), MATRIX_DECIMALS))}
            elif kind == "mesh":
                data["meshes"].append({
                    "key": key, "depends": list(depends), "table": self._table(
                        fn, depends, lambda m, smooth=opts["smooth"]: geometry_id(m, smooth)),
                    "color": _color(opts["color"]), "opacity": opts["opacity"],
                    "transform": opts["transform"], "lineWidth": opts["line_width"] or 4,
                    "smooth": opts["smooth"]})
            elif kind == "label":
                def convert(r):
                    return None if r is None else [_round(r[0], LABEL_DECIMALS), str(r[1])]
                data["labels"].append({"key": key, "depends": list(depends),
                                       "table": self._table(fn, depends, convert),
                                       "color": opts["color"], "fontSize": opts["font_size"]})
            elif kind == "message":
                data["messages"] = {"depends": list(depends),
                                    "table": self._table(fn, depends, str)}
            elif kind == "value":
                data["values"][key] = {"depends": list(depends),
                                       "table": self._table(fn, depends, _round)}
            elif kind == "plot":
                series = []
                for name, color, sfn, sdep, style in opts["series"]:
                    series.append({"name": name, "depends": list(sdep), "style": style,
                                   "table": self._table(sfn, sdep,
                                                        lambda xy: _svg_points(xy, opts))})
                data["plots"][key] = {"series": series}
        data["geometries"] = geometries
        return data

    # ------------------------------------------------------------------ the still
    def state_at(self, values=None):
        """The elements at `values` (default: the defaults), for the still and for tests."""
        vals = self.defaults() if values is None else dict(values)
        out = {"transforms": {}, "meshes": [], "labels": [], "message": "", "values": {}}
        for kind, key, fn, depends, opts in self.elements:
            sub = {d: vals[d] for d in depends}
            if kind == "transform":
                out["transforms"][key] = _affine(fn(**sub))
            elif kind == "mesh":
                out["meshes"].append((key, fn(**sub), opts))
            elif kind == "label":
                r = fn(**sub)
                if r is not None:
                    out["labels"].append((key, r, opts))
            elif kind == "message":
                out["message"] = str(fn(**sub))
            elif kind == "value":
                out["values"][key] = np.asarray(fn(**sub), float)
        return out

    def plotter(self, values=None):
        """A pyvista plotter with the state at `values`: the PNG's picture."""
        state = self.state_at(values)
        p = _render.new_plotter(self.window_size)
        for key, mesh, opts in state["meshes"]:
            if mesh is None:
                continue
            mesh = mesh.copy()
            if opts["transform"]:
                m = np.eye(4)
                m[:3, :4] = state["transforms"][opts["transform"]]
                mesh = mesh.transform(m, inplace=False)
            kwargs = {"line_width": opts["line_width"]} if opts["line_width"] else {}
            p.add_mesh(mesh, color=opts["color"], opacity=opts["opacity"], name=key,
                       smooth_shading=opts["smooth"] and mesh.n_cells > mesh.n_lines, **kwargs)
        for key, (point, text), opts in state["labels"]:
            _render.add_label(p, point, text, opts["color"], font_size=opts["font_size"],
                              name=f"label-{key}")
        p.camera_position = self.camera
        p.camera.zoom(self.zoom)
        return p

    def svg(self, values=None):
        """The plots at `values` as inline SVG (shown before the player loads, and in print)."""
        vals = self.defaults() if values is None else dict(values)
        parts = []
        for kind, key, _fn, _dep, opts in self.elements:
            if kind == "plot":
                parts.append(_svg_plot(key, opts, vals))
        return "".join(parts)


# ---------------------------------------------------------------------- plots (SVG)
_PAD = (48, 14, 40, 30)  # left, right, bottom, top


def _to_svg(x, y, opts):
    w, h = opts["size"]
    (x0, x1), (y0, y1) = opts["xlim"], opts["ylim"]
    left, right, bottom, top = _PAD
    sx = left + (np.asarray(x, float) - x0) / (x1 - x0) * (w - left - right)
    sy = top + (y1 - np.asarray(y, float)) / (y1 - y0) * (h - top - bottom)
    return sx, sy


def _svg_points(xy, opts):
    x, y = xy
    sx, sy = np.atleast_1d(*_to_svg(x, y, opts))
    if len(sx) == 1:  # a marker: a zero-length segment, drawn as a dot by its round cap
        sx, sy = np.repeat(sx, 2), np.repeat(sy, 2)
        sx[1] += 0.01
    return " ".join(f"{a:.2f},{b:.1f}" for a, b in zip(sx, sy))


def _svg_plot(key, opts, vals):
    w, h = opts["size"]
    left, right, bottom, top = _PAD
    esc = html.escape
    out = [f'<svg class="quatbook-plot" data-plot="{esc(key)}" viewBox="0 0 {w} {h}" '
           f'role="img" aria-label="{esc(opts["title"])}">',
           f'<text x="{w / 2}" y="18" text-anchor="middle" font-weight="bold">'
           f'{esc(opts["title"])}</text>',
           f'<rect x="{left}" y="{top}" width="{w - left - right}" height="{h - top - bottom}" '
           'fill="none" stroke="#555"/>']
    for t in opts["xticks"]:
        sx, _sy = _to_svg(t, opts["ylim"][0], opts)
        out.append(f'<line x1="{sx:.1f}" x2="{sx:.1f}" y1="{h - bottom}" y2="{h - bottom + 5}" '
                   f'stroke="#555"/><text x="{sx:.1f}" y="{h - bottom + 18}" '
                   f'text-anchor="middle" font-size="13">{_fmt(t)}</text>')
    for t in opts["yticks"]:
        _sx, sy = _to_svg(opts["xlim"][0], t, opts)
        out.append(f'<line x1="{left - 5}" x2="{left}" y1="{sy:.1f}" y2="{sy:.1f}" stroke="#555"/>'
                   f'<text x="{left - 8}" y="{sy + 4:.1f}" text-anchor="end" font-size="13">'
                   f'{_fmt(t)}</text>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 6}" text-anchor="middle" '
               f'font-size="14">{esc(opts["xlabel"])}</text>')
    out.append(f'<text x="14" y="{(top + h - bottom) / 2}" text-anchor="middle" font-size="14" '
               f'transform="rotate(-90 14 {(top + h - bottom) / 2})">{esc(opts["ylabel"])}</text>')
    for i, (name, color, fn, depends, style) in enumerate(opts["series"]):
        pts = _svg_points(fn(**{d: vals[d] for d in depends}), opts)
        if style == "point":
            out.append(f'<polyline data-series="{i}" points="{pts}" fill="none" stroke="{color}" '
                       'stroke-width="12" stroke-linecap="round">'
                       f'<title>{esc(name)}</title></polyline>')
        else:
            dash = ' stroke-dasharray="6 4"' if style == "dash" else ""
            out.append(f'<polyline data-series="{i}" points="{pts}" fill="none" stroke="{color}" '
                       f'stroke-width="3"{dash}><title>{esc(name)}</title></polyline>')
    # the key
    y = top + 16
    for name, color, _f, _d, style in opts["series"]:
        dash = ' stroke-dasharray="6 4"' if style == "dash" else ""
        sw = 10 if style == "point" else 3
        out.append(f'<line x1="{left + 10}" x2="{left + 30}" y1="{y}" y2="{y}" stroke="{color}" '
                   f'stroke-width="{sw}"{dash} stroke-linecap="round"/>'
                   f'<text x="{left + 36}" y="{y + 5}" font-size="13">{esc(name)}</text>')
        y += 18
    out.append("</svg>")
    return "".join(out)


# ---------------------------------------------------------------------- static scenes
def scene_data(plotter):
    """A filled pyvista plotter as the player's data (one state, no parameters).

    Every mesh actor becomes a mesh with its colour and opacity; the labels of
    :func:`~quatbook.scenes._render.add_label` become HTML labels; the camera is the plotter's,
    so the interactive view is framed like the PNG.
    """
    import vtk

    data = {"version": 1, "name": "", "size": list(plotter.window_size), "parameters": [],
            "transforms": {}, "meshes": [], "labels": [], "messages": None, "values": {},
            "plots": {}, "geometries": []}
    for key, actor in plotter.renderer.actors.items():
        if not isinstance(actor, vtk.vtkActor):
            continue
        mapper = actor.GetMapper()
        if mapper is None or mapper.GetInput() is None:
            continue
        import pyvista as pv

        mesh = pv.wrap(mapper.GetInput())
        if not isinstance(mesh, pv.PolyData) or mesh.n_points == 0:
            continue
        prop = actor.GetProperty()
        data["geometries"].append(_geometry(mesh))
        data["meshes"].append({
            "key": key, "depends": [], "table": [len(data["geometries"]) - 1],
            "color": [round(c, 4) for c in prop.GetColor()], "opacity": prop.GetOpacity(),
            "transform": None, "lineWidth": prop.GetLineWidth(),
            "smooth": prop.GetInterpolation() != 0})
    for i, (point, text, color, font_size) in enumerate(getattr(plotter, "_quatbook_labels", [])):
        data["labels"].append({"key": f"label-{i}", "depends": [],
                               "table": [[_round(point), text]], "color": color,
                               "fontSize": font_size})
    data["camera"] = _camera(plotter)
    return data


def _camera(plotter):
    cam = plotter.camera
    return {"position": _round(cam.position), "focalPoint": _round(cam.focal_point),
            "viewUp": _round(cam.up), "viewAngle": float(cam.view_angle)}


def write_player_assets(output_dir):
    """Copy the player (``explorable.js``, ``player.html``) and vtk.js into `output_dir`.

    vtk.js comes from the npm package ``vtk.js`` in the repository's ``node_modules`` (installed
    by ``npm ci``, like MathJax).

    Outside the book's repository (the package installed from its wheel, e.g. in a student's
    notebook) there is no ``node_modules``: then only what exists is copied, and the figure shows
    its PNG (the interactive view needs the book's site anyway).

    Raises
    ------
    RuntimeError
        In the book's repository, if vtk.js is not installed, naming the command that installs it.
    """
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    root = _render.find_book_root(Path(__file__))
    source = (root or Path.cwd()) / "node_modules" / "vtk.js" / "vtk.js"
    if root is not None and not source.is_file():
        raise RuntimeError(f"Expected vtk.js at {source}, got no file: run `npm ci` in {root}.")
    written = {}
    for name, src in ((VTK_JS, source), (PLAYER_JS, _ASSETS / PLAYER_JS),
                      (PLAYER_PAGE, _ASSETS / PLAYER_PAGE)):
        if not src.is_file():
            continue
        target = out / name
        if not target.exists() or target.read_bytes() != src.read_bytes():
            shutil.copyfile(src, target)
        written[name] = target
    viewer = _render.viewer_name()
    if PLAYER_PAGE in written and viewer != PLAYER_PAGE:  # the player page in the language in use
        page = player_page(written[PLAYER_PAGE].read_text(encoding="utf-8"))
        target = out / viewer
        if not target.exists() or target.read_text(encoding="utf-8") != page:
            target.write_text(page, encoding="utf-8")
        written[viewer] = target
    return written


def player_page(english: str) -> str:
    """``player.html`` in the language in use: its ``lang``, its title and its two error messages.

    Raises
    ------
    ValueError
        If the page no longer has one of the English texts it translates (the page changed).
    """
    from quatbook import i18n

    texts = {
        '<html lang="en">': f'<html lang="{i18n.language()}">',
        "<title>Interactive 3D view</title>": "<title>" + html.escape(_("Interactive 3D view")) + "</title>",
        '"No scene given (?scene=NAME.scene.json.gz)."':
            json.dumps(_("No scene given (?scene=NAME.scene.json.gz)."), ensure_ascii=False),
        '"Could not load the scene: "': json.dumps(_("Could not load the scene: "), ensure_ascii=False),
    }
    page = english
    for old, new in texts.items():
        if page.count(old) != 1:
            raise ValueError(f"Expected player.html to contain {old!r} once, got {page.count(old)}.")
        page = page.replace(old, new)
    return page


def write_explorable(explorable, output_dir, *, name=None):
    """Write ``<name>.png`` (the default state) and ``<name>.states.json``; returns their paths.

    `name` (default: the explorable's own) is the file stem, the registry's scene name.
    """
    if name is not None:
        explorable.name = name
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_player_assets(out)
    plotter = explorable.plotter()
    data = explorable.states()
    plotter.render()
    data["camera"] = _camera(plotter)
    png = out / f"{explorable.name}.png"
    _render.write_scene_files(plotter, png)
    states = out / f"{explorable.name}{STATES_SUFFIX}"
    write_json_gz(data, states)
    return png, states


def write_json_gz(data, path):
    """Write `data` as gzipped JSON (reproducible: no time stamp); the player un-gzips it.

    Gzip, not the server, so that any static host serves a few hundred KB instead of some MB.
    """
    import gzip

    raw = json.dumps(data, separators=(",", ":"), ensure_ascii=False).encode("utf-8")
    packed = gzip.compress(raw, compresslevel=9, mtime=0)
    path = Path(path)
    if not path.exists() or path.read_bytes() != packed:
        path.write_bytes(packed)
    return path


def read_json_gz(path):
    """Read a file written by :func:`write_json_gz`."""
    import gzip

    return json.loads(gzip.decompress(Path(path).read_bytes()).decode("utf-8"))


#: the player's words (explorable.js), in the language in use when it is not English
_UI = {"parameters": "Parameters of the figure", "play": "Play", "pause": "Pause", "reset": "Reset view",
       "loading": "Loading…", "view": "Interactive 3D view: {alt}",
       "failed": "Could not load the explorable ({error})"}


def _ui_texts() -> dict:
    """:data:`_UI` translated; empty when every text is the English one (the player's own defaults)."""
    texts = {"parameters": _("Parameters of the figure"), "play": _("Play"), "pause": _("Pause"),
             "reset": _("Reset view"), "loading": _("Loading…"), "view": _("Interactive 3D view: {alt}"),
             "failed": _("Could not load the explorable ({error})")}
    return {} if texts == _UI else texts


def explorable_html(explorable, alt, url_prefix, *, legend=(), name=None, stem=None):
    """The figure of an explorable: PNG (with alt) and plots, then controls once opened.

    >>> ex = Explorable("demo", [Parameter("t", "t", (0.0, 1.0), 0.0, unit="")],
    ...                 camera=[(3.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)])
    >>> h = explorable_html(ex, "A demo", "../_static/scenes/")
    >>> 'data-states="../_static/scenes/demo.states.json.gz"' in h, 'alt="A demo"' in h
    (True, True)
    """
    esc = html.escape
    name = name or explorable.name
    stem = stem or name  # the files' stem: the name, and the language when it is not English
    ui = _ui_texts()
    w, h = explorable.window_size
    names = ", ".join(p.symbol or p.name for p in explorable.parameters)
    state = explorable.state_at()
    parts = [
        _render._STYLE,
        _STYLE,
        f'<div class="quatbook-scene quatbook-explorable" data-scene="{esc(name)}" '
        f'data-states="{esc(url_prefix)}{esc(stem)}{STATES_SUFFIX}" '
        f'data-player="{esc(url_prefix)}{PLAYER_JS}"'
        + (f' data-ui="{esc(json.dumps(ui, ensure_ascii=False))}"' if ui else "") + ">",
        '<div class="quatbook-explorable-main">',
        f'<div class="quatbook-explorable-view"><img src="{esc(url_prefix)}{esc(stem)}.png" '
        f'alt="{esc(alt, quote=True)}" width="{w}" height="{h}"></div>',
    ]
    svg = explorable.svg()
    if svg:
        parts.append(f'<div class="quatbook-explorable-plots">{svg}</div>')
    parts.append("</div>")
    parts.append(f'<p class="quatbook-explorable-message" aria-live="polite">'
                 f'{esc(state["message"])}</p>')
    bar = [f'<button type="button" class="quatbook-explore" aria-expanded="false" '
           f'onclick="{esc(_OPEN)}">' + esc(_("Explore: change {names}").format(names=names)) + "</button>"]
    if legend:
        bar.append(_render._legend_html(legend))
    parts.append('<p class="quatbook-scene-bar">' + " ".join(bar) + "</p>")
    parts.append("</div>")
    return "\n".join(parts)


_STYLE = """<style>
.quatbook-explorable{max-width:100%}
.quatbook-explorable-main{display:flex;flex-wrap:wrap;gap:.6em;align-items:center}
.quatbook-explorable-view{position:relative;flex:1 1 560px;max-width:960px}
.quatbook-explorable-plots{flex:0 1 380px;min-width:260px}
.quatbook-explorable-plots svg{width:100%;height:auto;display:block;font-family:sans-serif}
.quatbook-explorable-stage{position:absolute;inset:0}
.quatbook-explorable[data-ready="true"] .quatbook-explorable-still{visibility:hidden}
.quatbook-player-gl,.quatbook-player-labels{position:absolute;inset:0}
.quatbook-player-labels{pointer-events:none;overflow:hidden}
.quatbook-player-label{position:absolute;white-space:nowrap;font-weight:bold;
 font-family:"DejaVu Sans",Verdana,sans-serif;transform:translate(-50%,-100%);
 text-shadow:0 0 3px #fff,0 0 3px #fff,0 0 2px #fff}
.quatbook-explorable-controls{display:flex;flex-wrap:wrap;gap:.3em 1.6em;align-items:center;
 margin:.3em 0 .5em}
.quatbook-explorable-control{display:flex;flex-wrap:wrap;align-items:center;gap:.3em .5em;max-width:100%}
.quatbook-explorable-control input[type=range]{width:12em;max-width:100%}
.quatbook-explorable-control input:focus-visible{outline:3px solid #0072B2;outline-offset:2px}
.quatbook-explorable-control output{min-width:5.5em;font-variant-numeric:tabular-nums}
.quatbook-explorable-controls button{font:inherit;padding:.2em .8em;border:1px solid #0072B2;
 border-radius:4px;background:#fff;color:#0072B2;cursor:pointer}
.quatbook-explorable-message{min-height:1.5em;margin:.4em 0;font-weight:600}
@media print{.quatbook-explorable-stage,.quatbook-explorable-controls,.quatbook-explore{display:none!important}
 .quatbook-explorable .quatbook-explorable-still{visibility:visible!important}}
</style>"""


# Loads the player script once per page, then opens this figure. No other inline code.
_OPEN = (
    "(function(b){var f=b.closest('.quatbook-explorable');function go(){window.quatbookExplore(f);}"
    "if(window.quatbookExplore){go();return;}var s=document.createElement('script');"
    "s.src=f.dataset.player;s.onload=go;document.head.appendChild(s);})(this)"
)
