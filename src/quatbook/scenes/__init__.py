"""Scenes: the book's 3D pictures, static and interactive, built with pyvista.

This subpackage is the only part of :mod:`quatbook` that imports pyvista. Each
scene is fed by the numeric core (:mod:`quatbook`); no scene does rotation
math of its own.

Using a scene in a chapter
--------------------------
A chapter (a MyST notebook in ``book/``) shows a scene with exactly this cell::

    ```{code-cell} ipython3
    ---
    mystnb:
      figure:
        caption: <caption text>
        name: fig-<scene-name>
    tags: [remove-input]
    ---
    from quatbook.scenes import show_scene
    show_scene("<scene-name>")
    ```

and refers to it with ``{numref}`fig-<scene-name>```. Nothing else is needed
in the chapter: no ``image: alt`` (the alt text comes from the registry) and
no extra cell.

What the cell produces
----------------------
:func:`show_scene` renders the scene while the notebook executes and writes
its files to ``<static>/scenes/`` (``<static>`` = the first
``html_static_path`` of ``_config.yml``, i.e. ``book/_static``; the directory
is gitignored): ``<name>.png``, ``<name>.scene.json.gz`` and the shared
player (``player.html``, ``explorable.js``, ``vtk.js``; see
:mod:`quatbook.scenes.explorable`). It then displays ONE output (one output, so myst-nb wraps it
in ONE figure with the caption and the label), a mime bundle of

* ``text/html`` (chosen by the HTML builder): the PNG as ``<img alt=...>``,
  a "Rotate in 3D" button that swaps it for an ``<iframe title=...>`` showing
  the scene in the book's vtk.js player (same camera as the PNG, labels kept),
  a "Full window" link, and a colour key of the objects. An explorable
  (``kind="explorable"``) shows the PNG and an "Explore" button that loads the
  player into the page with the parameter controls. All URLs are
  relative to the page (``../_static/scenes/...`` from ``book/x.html``);
  nothing is requested from another host; the player needs http, not
  ``file://``. Printing shows the PNG.
* ``image/png`` (chosen by LaTeX/PDF builders): the same PNG.
* ``text/plain``: the alt text.

In another language than English (:mod:`quatbook.i18n`: the Czech edition's kernels run with
``QUATBOOK_LANGUAGE=cs``) every text of a scene is translated (domain ``"scenes"``, see
:mod:`quatbook.scenes._text`) and its files carry the language: ``<name>.cs.png``,
``<name>.cs.scene.json.gz``, ``<name>.cs.states.json.gz`` and the player page ``player.cs.html``, beside the
English ones, so that neither edition shows the other's labels. ``python -m quatbook.scenes`` writes the
files of the language in use.

The animation ``animation-slerp-vs-euler`` is a looping GIF (``<img alt>``)
with a PNG still for print; it has no interactive view.

Build requirements
------------------
* ``book/_static`` must exist when Sphinx starts (Sphinx drops an
  ``html_static_path`` entry that does not exist, and then the scene files
  are not copied into ``_build/html/_static/scenes``); it does, it holds
  MathJax.
* Off-screen rendering through EGL: importing this package sets
  ``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow`` unless it is set already.
  No cell writes to stderr (the book builds with ``stderr_output: error``).
* No network and no server: the player's data are plain JSON written here;
  vtk.js is copied from ``node_modules/vtk.js`` (``npm ci``).
* Time: all twelve scenes render in about 20 s in one process; in the book
  (four chapter kernels, each importing pyvista) they add about 40 s to a
  clean build. The slowest cell is the animation (about 10-17 s).

The execution cache: a cached notebook does not re-run its cells, so the
files must still be in ``book/_static/scenes/``. They stay there between
builds; after deleting that directory, either run ``jupyter-book clean`` (so
the notebooks execute again) or rewrite every scene's files with
``python -m quatbook.scenes`` (run from the repository root). The figure's
HTML and the player are part of the cached output too: the book's build
(``tools/build_book.py``) executes every page again when the package's code,
catalogues or player (``scenes/player``) changed.

Registry
--------
:data:`SCENES` maps each scene name to a :class:`Scene`: its builder (with the
book's defaults), its alt text, the chapter that uses it and its colour key.
"""

from __future__ import annotations

import base64
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from . import _render
from ._render import default_output_dir, default_url_prefix, scene_html
from ._text import scene_stem, tr, tr_legend

__all__ = ["Scene", "SCENES", "get_scene", "write_scene", "write_all", "scene_output",
           "show_scene", "SceneOutput"]


@dataclass(frozen=True)
class Scene:
    """One registered scene.

    Attributes
    ----------
    name : str
        Registry key, also the file stem and the figure label ``fig-<name>``.
    builder : callable
        ``builder() -> pyvista.Plotter`` for a 3D scene; for an animation,
        ``builder() -> (frames, still)`` with ``frames`` a list of RGB arrays;
        for an explorable, ``builder() ->``
        :class:`~quatbook.scenes.explorable.Explorable`.
    alt : str
        Alt text: what the picture shows.
    chapter : str
        The chapter file (``book/<chapter>.md``) that shows it.
    legend : tuple of (str, str)
        Label and colour of each object, for the interactive view's key.
    kind : {"3d", "animation", "explorable"}
        How it is written and embedded.
    """

    name: str
    builder: Callable
    alt: str
    chapter: str
    legend: tuple = field(default=())
    kind: str = "3d"


SCENES: dict[str, Scene] = {}


def _register(scene: Scene) -> None:
    SCENES[scene.name] = scene


def get_scene(name) -> Scene:
    """Look up a registered scene.

    Parameters
    ----------
    name : str
        Scene name.

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If `name` is not a registered scene; the message lists the known ones.

    Examples
    --------
    >>> get_scene("rodrigues").chapter
    'rotation'
    >>> get_scene("no-such-scene")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: Expected `name` to be one of ..., got 'no-such-scene'.
    """
    try:
        return SCENES[name]
    except (KeyError, TypeError):
        known = ", ".join(repr(k) for k in SCENES)
        raise ValueError(f"Expected `name` to be one of {known}, got {name!r}.") from None


def write_scene(name, output_dir=None):
    """Render scene `name` and write its files into `output_dir`.

    Parameters
    ----------
    name : str
        Scene name.
    output_dir : path-like, optional
        Directory of the scene files; default
        :func:`~quatbook.scenes._render.default_output_dir`.

    Returns
    -------
    dict
        ``{"png": Path, "scene": Path}`` for a 3D scene, ``{"png": Path,
        "states": Path}`` for an explorable, ``{"png": Path, "gif": Path}``
        for an animation, plus ``"viewer": Path`` (the player page).
    """
    from .explorable import write_explorable, write_player_assets

    scene = get_scene(name)
    out = Path(output_dir) if output_dir is not None else default_output_dir()
    out.mkdir(parents=True, exist_ok=True)
    assets = write_player_assets(out)
    viewer = _render.viewer_name()
    files = {"viewer": assets[viewer]} if viewer in assets else {}
    stem = scene_stem(name)  # the language's own files: a picture's labels are drawn in it
    if scene.kind == "explorable":
        files["png"], files["states"] = write_explorable(scene.builder(), out, name=stem)
    elif scene.kind == "animation":
        from .animation import write_animation

        files["png"], files["gif"] = write_animation(scene.builder, out / f"{stem}.png",
                                                     out / f"{stem}.gif")
    else:
        plotter = scene.builder()
        files["png"], files["scene"] = _render.write_scene_files(
            plotter, out / f"{stem}.png", out / f"{stem}{_render.SCENE_SUFFIX}")
    return files


def write_all(output_dir=None):
    """Write the files of every registered scene; returns ``{name: files}``."""
    return {name: write_scene(name, output_dir) for name in SCENES}


class SceneOutput:
    """A rendered scene, displayed by Jupyter as one mime bundle.

    Parameters
    ----------
    scene : Scene
        The scene.
    files : dict
        Its files, as returned by :func:`write_scene`.
    url_prefix : str
        URL of the scene directory relative to the page.
    """

    def __init__(self, scene, files, url_prefix):
        self.scene = scene
        self.files = files
        self.url_prefix = url_prefix

    def html(self) -> str:
        """The figure's HTML (see the module docstring)."""
        stem, alt, legend = scene_stem(self.scene.name), tr(self.scene.alt), tr_legend(self.scene.legend)
        if self.scene.kind == "explorable":
            from .explorable import explorable_html

            return explorable_html(self.scene.builder(), alt, self.url_prefix, legend=legend,
                                   name=self.scene.name, stem=stem)
        animation = self.scene.kind == "animation"
        return scene_html(self.scene.name, alt, self.url_prefix, stem=stem,
                          legend=legend, interactive=not animation,
                          media="gif" if animation else "png")

    def _repr_mimebundle_(self, include=None, exclude=None):
        png = Path(self.files["png"]).read_bytes()
        return {
            "text/html": self.html(),
            "image/png": base64.b64encode(png).decode("ascii"),
            "text/plain": tr(self.scene.alt),
        }

    def __repr__(self):
        return f"SceneOutput({self.scene.name!r})"


def scene_output(name, *, output_dir=None, url_prefix=None) -> SceneOutput:
    """Render scene `name`, write its files, and return its displayable output.

    Parameters
    ----------
    name : str
        Scene name (see :data:`SCENES`).
    output_dir : path-like, optional
        Where to write the files (default: the book's ``_static/scenes``).
    url_prefix : str, optional
        Their URL relative to the page (default: computed from the cwd).

    Returns
    -------
    SceneOutput
    """
    scene = get_scene(name)
    files = write_scene(name, output_dir)
    prefix = url_prefix if url_prefix is not None else default_url_prefix()
    return SceneOutput(scene, files, prefix)


def show_scene(name, *, output_dir=None, url_prefix=None) -> None:
    """Render scene `name` and display it (static PNG + interactive view).

    Displays one output, so that a cell's ``mystnb: figure`` wraps it in one
    figure; returns None (so that it is not displayed twice).

    Parameters
    ----------
    name : str
        Scene name (see :data:`SCENES`).
    output_dir : path-like, optional
        Where to write the files (default: the book's ``_static/scenes``).
    url_prefix : str, optional
        Their URL relative to the page (default: computed from the cwd).

    Raises
    ------
    ValueError
        If `name` is not a registered scene.

    Examples
    --------
    Rendering needs an OpenGL context and writes files, so it is not run as a
    doctest (the tests in ``tests/scenes`` render every scene):

    >>> show_scene("rodrigues")  # doctest: +SKIP
    """
    from IPython.display import display

    display(scene_output(name, output_dir=output_dir, url_prefix=url_prefix))


from . import registry as _registry  # noqa: E402,F401  (fills SCENES)
