"""Sphinx extension: the student edition leaves gated solutions out completely.

sphinx-exercise 1.2.1's ``hide_solutions = True`` drops a ``{solution}``
directive, but for the gated form (``{solution-start}`` ... ``{solution-end}``,
the only form that can hold code cells) it drops only the opening directive:
the prose, the code cells and their outputs between the two markers stay in
the HTML, no longer in a dropdown. This extension replaces the
``solution-start`` directive by one that, when solutions are hidden (or the
solution has ``:hidden:``), leaves a marker, and a transform removes
everything from the marker up to and including the matching ``solution-end``.

The student edition is the setting ``quatbook_solutions = "hide"`` (``tools/build_book.py
--solutions hide``). It acts when the pages are written, not when they are read
(:class:`RemoveSolutions`, for every builder: the website, the notebook downloads,
the search index, the PDF), so a student edition is written from the lecturer's
environment without reading or executing a page again. ``hide_solutions = True``
(sphinx-exercise's own setting, which acts when the pages are read) works as well.

Sphinx also copies each page's source to ``_sources/`` (the "download the
source" button); a student edition must not offer the solutions there either.
With solutions hidden, the extension rewrites those copies at the end of the
build with :func:`strip_solutions_markdown` / :func:`strip_solutions_notebook`.

The solution cells are still executed (they are part of the notebook), so a
student-edition build still fails if a solution fails its checker.

The extension also adds the ladder of hints: ``{exercise-hint} <label>`` after an
exercise gives "Hint 1", "Hint 2", ... for that exercise, each a closed
``<details>`` that the reader opens on request (keyboard accessible, no
script). Hints are not solutions: the student edition keeps them. A hint after
the exercise's solution, or for a label that is no exercise, is a warning (so
the strict build fails)::

    ````{exercise-hint} ex-rotation-compose
    Which rotation acts first, and on which side of r does its quaternion stand?
    ````

Use it in ``_config.yml`` after ``sphinx_exercise``::

    sphinx:
      extra_extensions:
        - sphinx_exercise
        - quatbook.exercises.sphinxext

Examples
--------
>>> from quatbook.exercises import sphinxext
>>> sphinxext.RemoveHiddenGatedSolutions.default_priority < 10
True
>>> from types import SimpleNamespace
>>> sphinxext.solutions_hidden(SimpleNamespace(hide_solutions=False, quatbook_solutions="hide"))
True
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import directives
from sphinx.transforms import SphinxTransform
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx_exercise.directive import SolutionStartDirective
from sphinx_exercise.nodes import solution_end_node, solution_node

from ..i18n import LANGUAGES, N_, translator

__all__ = [
    "HintDirective",
    "hidden_solution_start",
    "HidingSolutionStartDirective",
    "RemoveHiddenGatedSolutions",
    "RemoveSolutions",
    "solutions_hidden",
    "strip_solutions_markdown",
    "strip_solutions_notebook",
    "setup",
]

_OPEN = re.compile(r"^\s*(?P<fence>`{3,}|~{3,}|:{3,})\{(?P<name>solution|solution-start|solution-end)\}")


class _Stripper:
    """A line filter that drops solutions; its state carries over notebook cells."""

    def __init__(self):
        self.mode = None  # None, "block" (inside {solution}), "gated", "end-block"
        self.fence = ""

    def _closes(self, line):
        text = line.strip()
        return bool(text) and set(text) == {self.fence[0]} and len(text) >= len(self.fence)

    def keep(self, line):
        if self.mode in ("block", "end-block"):
            if self._closes(line):
                self.mode = None
            return False
        match = _OPEN.match(line)
        if self.mode == "gated":
            if match and match["name"] == "solution-end":
                self.mode, self.fence = "end-block", match["fence"]
            return False
        if match and match["name"] == "solution":
            self.mode, self.fence = "block", match["fence"]
            return False
        if match and match["name"] == "solution-start":
            self.mode = "gated-open"
            self.fence = match["fence"]
            return False
        if self.mode == "gated-open":
            if self._closes(line):
                self.mode = "gated"
            return False
        return True

    def lines(self, text):
        return [line for line in text.splitlines(keepends=True) if self.keep(line)]


def strip_solutions_markdown(text):
    """Remove every ``{solution}`` block and gated solution from MyST markdown.

    Parameters
    ----------
    text : str
        A MyST markdown page.

    Returns
    -------
    str
        The page without its solutions.

    Examples
    --------
    >>> page = "\\n".join(["Before.", "````{solution-start} ex-a", ":class: dropdown", "````",
    ...     "```{code-cell} ipython3", "answer = 42", "```", "````{solution-end}", "````",
    ...     "```{solution} ex-b", "Secret.", "```", "After."])
    >>> print(strip_solutions_markdown(page))
    Before.
    After.
    """
    return "".join(_Stripper().lines(text))


def strip_solutions_notebook(notebook):
    """Remove the solutions from a notebook (a dict in nbformat 4): cells and directive text.

    Examples
    --------
    >>> nb = {"cells": [
    ...     {"cell_type": "markdown", "source": "Intro\\n````{solution-start} ex-a\\n````\\n"},
    ...     {"cell_type": "code", "source": "answer = 42"},
    ...     {"cell_type": "markdown", "source": "````{solution-end}\\n````\\nNext."}]}
    >>> [cell["source"] for cell in strip_solutions_notebook(nb)["cells"]]
    ['Intro\\n', 'Next.']
    """
    stripper = _Stripper()
    cells = []
    for cell in notebook.get("cells", []):
        source = cell.get("source", "")
        source = "".join(source) if isinstance(source, list) else source
        if cell.get("cell_type") == "markdown":
            kept = "".join(stripper.lines(source))
            if kept.strip():
                cells.append({**cell, "source": kept})
        elif stripper.mode is None:
            cells.append(cell)
    return {**notebook, "cells": cells}


class hidden_solution_start(nodes.Element):
    """Marks where a hidden gated solution starts; removed before writing."""


_LOGGER = logging.getLogger(__name__)
#: The summary of a closed hint; ``{n}`` is its rung on the exercise's ladder.
HINT_SUMMARY = N_("Hint {n}")
_HINT_STYLE = ("border: 1px solid var(--pst-color-border, #d0d7de); border-radius: 4px; "
               "padding: 0.2em 0.8em; margin: 0.4em 0;")


def _edition_language(config):
    """The package's language for the edition being built: Czech for ``language = "cs"``, else English."""
    return config.language if config.language in LANGUAGES else "en"


def hint_summary(number, config):
    """The summary of a closed hint, "Hint 2", in the language of the edition being built (``config``:
    Sphinx's; the notebook downloads name their rungs by it too).

    >>> from types import SimpleNamespace
    >>> hint_summary(2, SimpleNamespace(language="en"))
    'Hint 2'
    """
    return translator("exercises", lang=_edition_language(config))(HINT_SUMMARY).format(n=number)


def _ladder(env):
    """Per document: the hints counted so far and the exercises whose solution has started."""
    return env.temp_data.setdefault("quatbook_hint_ladder", {"hints": {}, "solved": set()})


class HintDirective(SphinxDirective):
    """``{exercise-hint} <exercise label>``: the next rung of the exercise's ladder of hints.

    Renders as a closed ``<details>`` whose summary is "Hint n" (n counts the
    hints of that exercise on the page); its body is ordinary MyST.
    """

    required_arguments = 1
    has_content = True
    option_spec = {"class": directives.class_option}

    def run(self):
        label = self.arguments[0].strip()
        ladder = _ladder(self.env)
        known = getattr(self.env, "sphinx_exercise_registry", {})
        if label not in known:
            _LOGGER.warning(f"exercise-hint: expected the label of an exercise above, got {label!r}",
                            location=(self.env.docname, self.lineno))
        if label in ladder["solved"]:
            _LOGGER.warning(f"exercise-hint: a hint for {label!r} after its solution; the ladder is "
                            "hint 1, hint 2, ..., then the solution", location=(self.env.docname, self.lineno))
        number = ladder["hints"][label] = ladder["hints"].get(label, 0) + 1
        box = nodes.container(classes=["quatbook-hint"] + self.options.get("class", []))
        box["quatbook_hint"] = (label, number)
        summary = hint_summary(number, self.env.config)
        box += nodes.raw("", f'<details class="quatbook-hint" style="{_HINT_STYLE}" data-exercise="{label}">'
                         f"<summary>{summary}</summary>\n", format="html")
        body = nodes.container(classes=["quatbook-hint-body"])
        # the notebook download drops raw HTML: there this bold title names the rung (the HTML hides it by CSS)
        body += nodes.paragraph("", "", nodes.strong("", summary), classes=["quatbook-hint-title"])
        self.state.nested_parse(self.content, self.content_offset, body)
        box += body
        box += nodes.raw("", "</details>\n", format="html")
        return [box]


class HidingSolutionStartDirective(SolutionStartDirective):
    """``solution-start`` that leaves a marker when the solution is hidden."""

    def run(self):
        _ladder(self.env)["solved"].add(self.arguments[0].strip())
        result = super().run()
        if self.env.app.config.hide_solutions or "hidden" in self.options:
            return [hidden_solution_start()]
        return result


class RemoveHiddenGatedSolutions(SphinxTransform):
    """Remove each hidden gated solution: marker, content and ``solution-end``.

    Runs before sphinx-exercise's ``MergeGatedSolutions`` (priority 10).
    """

    default_priority = 9

    def apply(self, **kwargs):
        for marker in list(self.document.findall(hidden_solution_start)):
            parent = marker.parent
            start = parent.index(marker)
            end = start
            for index in range(start + 1, len(parent.children)):
                if isinstance(parent.children[index], solution_end_node):
                    end = index
                    break
            for child in list(parent.children[start : end + 1]):
                parent.remove(child)


#: ``quatbook_solutions``: the lecturer's edition shows the solutions, the student's leaves them out.
SOLUTIONS = ("show", "hide")


def solutions_hidden(config) -> bool:
    """Whether this build is a student edition (``quatbook_solutions = "hide"`` or ``hide_solutions``)."""
    return bool(config.hide_solutions) or config.quatbook_solutions == "hide"


def check_solutions_setting(app, config) -> None:
    if config.quatbook_solutions not in SOLUTIONS:
        raise ValueError(f"Expected quatbook_solutions to be one of {SOLUTIONS}, got {config.quatbook_solutions!r}.")


class RemoveSolutions(SphinxPostTransform):
    """The student edition: every solution (sphinx-exercise's merged ``solution_node``) left out as it is written.

    Runs before sphinx-exercise's post-transforms resolve references and titles.
    """

    default_priority = 4

    def run(self, **kwargs) -> None:
        if self.app.config.quatbook_solutions != "hide":
            return
        for node in list(self.document.findall(solution_node)):
            node.parent.remove(node)


def _strip_copied_sources(app, exception):
    if exception is not None or not solutions_hidden(app.config):
        return
    sources = Path(app.outdir) / "_sources"
    if not sources.is_dir():
        return
    for path in sources.rglob("*"):
        if path.suffix == ".ipynb":
            notebook = json.loads(path.read_text(encoding="utf-8"))
            path.write_text(json.dumps(strip_solutions_notebook(notebook), indent=1), encoding="utf-8")
        elif path.suffix in (".md", ".txt"):
            path.write_text(strip_solutions_markdown(path.read_text(encoding="utf-8")), encoding="utf-8")


#: The hints' stylesheet: the summary "Hint n" names each rung in the HTML; the bold title inside the body is
#: for the notebook download (which drops raw HTML, so has no <details>), and the HTML hides it.
HINT_CSS = """.quatbook-hint-title { display: none; }
details.quatbook-hint > summary { cursor: pointer; font-weight: 600; }
details.quatbook-hint[open] > summary { margin-bottom: 0.3em; }
"""


def _add_static(app):
    """Write :data:`HINT_CSS` beside the doctrees and serve it as ``_static/quatbook-exercises.css`` (nothing fetched)."""
    if app.builder.format != "html":
        return
    static = Path(app.doctreedir).parent / "quatbook-exercises-static"
    static.mkdir(parents=True, exist_ok=True)
    (static / "quatbook-exercises.css").write_text(HINT_CSS, encoding="utf-8")
    if str(static) not in app.config.html_static_path:
        app.config.html_static_path.append(str(static))
    app.add_css_file("quatbook-exercises.css")


def setup(app):
    """Register the hint directive, the directive override, the transform and the source scrubber."""
    app.setup_extension("sphinx_exercise")
    app.add_node(hidden_solution_start)
    app.add_directive("solution-start", HidingSolutionStartDirective, override=True)
    app.add_directive("exercise-hint", HintDirective)
    app.connect("builder-inited", _add_static)
    app.add_transform(RemoveHiddenGatedSolutions)
    # "html", not "env": the student edition is written from the lecturer's environment (nothing is read
    # again), and a site written in the other edition is outdated, so every page is written again
    app.add_config_value("quatbook_solutions", "show", "html")
    app.connect("config-inited", check_solutions_setting)
    app.add_post_transform(RemoveSolutions)
    # Late (default is 500), so that notebooks other extensions write into _sources/ are stripped too.
    app.connect("build-finished", _strip_copied_sources, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
