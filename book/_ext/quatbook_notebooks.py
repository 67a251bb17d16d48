"""The chapters' ``.ipynb`` downloads: clean Jupyter notebooks that run from the course site alone.

Each notebook page of the HTML build is written to ``_sources/<page>.ipynb`` (the theme's download
button) from its *resolved* doctree, by QuantEcon's sphinx-tojupyter translator with a few additions:

- theorems and proofs become Markdown headed by their number as on the website ("**Theorem 4.1**
  (Rodrigues)"), exercises a heading with their number (below), references and citations become Markdown links to the website's pages
  (``{prf:ref}``, ``{ref}``, ``{eq}``, ``{numref}`` and ``{cite}`` keep the HTML's text), and labelled
  equations keep their number as a ``\\tag``;
- code cells are taken verbatim from the MyST source (also those whose input the HTML hides), with their
  tags;
- each rung of an exercise's ladder opens on request, as on the website: the exercise, each hint and the
  solution are level-6 headings ("###### Exercise 2.1", "###### Hint 1", "###### Solution to Exercise 2.1"),
  and every rung's heading is saved collapsed (``jp-MarkdownHeadingCollapsed``, and ``heading_collapsed``
  for classic Notebook's collapsible-headings extension), so that its cells show only when the reader opens
  it; a solution's code cells are also collapsed themselves (``jupyter.source_hidden``, ``outputs_hidden``).
  The rungs' cells carry the tag ``hint`` or ``solution``. In the student edition
  (``quatbook_solutions = "hide"``) the solutions are left out of the doctree as it is written, so they are
  not in the notebook either, and the hints stay;
- the first cell installs the ``quatbook`` wheel that the site ships (``wheels/``), with the extras the
  chapter's imports need, from the site's address ``quatbook_site_url`` (set at build time).

Why collapsed headings and not an HTML ``<details>`` around a hint: measured in JupyterLab 4.6 (headless
Chromium), a ``<details>`` cell opens and closes, but the math inside it is left as raw TeX (and VS Code
does not typeset math inside HTML either: microsoft/vscode-jupyter#13694); a collapsed Markdown cell
(``source_hidden``) shows only an unlabelled bar. A collapsed heading keeps its label ("Hint 2") visible
with JupyterLab's and Notebook 7's toggle, and its cells are ordinary Markdown, math included. A collapsed
section ends at the next heading of level 6 or less, so a ladder that prose follows is closed by a heading
(:func:`close_ladders`). Renderers without collapsible headings (VS Code, GitHub) show the rungs open,
labelled.

Why sphinx-tojupyter rather than jupytext's or myst-nb's own conversion: those copy the MyST source
into Markdown cells, and plain Jupyter shows directives and roles as text; sphinx-tojupyter translates
the doctree after Sphinx has numbered and resolved everything, so the notebook says what the page says.
"""

from __future__ import annotations

import ast
import json
import posixpath
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from urllib.parse import urljoin

import nbformat
from docutils import nodes
from sphinx.locale import get_translation
from sphinx.util import logging
from sphinx_proof import nodes as proof_nodes
from sphinx_tojupyter.writers.translate_all import JupyterTranslator

# hint_summary: "Hint 2" in the edition's language, as on the page
from quatbook.exercises.sphinxext import hint_summary, solutions_hidden

logger = logging.getLogger(__name__)
#: the names of theorems, proofs and solutions as sphinx-proof and sphinx-exercise translate them on the page
_proof = get_translation("proof")
_exercise = get_translation("exercise")

#: The site's address when none is given: ``make serve``'s.
DEFAULT_SITE_URL = "http://127.0.0.1:8000/"
#: The folder of the site that holds the package wheel.
WHEELS = "wheels"
#: Extras of quatbook, in the order they are tried for a chapter's imports (pyproject.toml).
EXTRAS_ORDER = ("notebooks", "practice")
SOLUTION_TAG = "solution"
HINT_TAG = "hint"
#: The launch buttons of sphinx-book-theme that a build can turn on.
LAUNCH_SERVICES = ("jupyterhub", "binderhub", "colab")
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}

_PROOF_TYPES = [name for name in dir(proof_nodes) if name.endswith("_node")
                and name not in ("proof_node", "unenumerable_node")]


class _BuilderView:
    """The HTML builder, with the few attributes the sphinx-tojupyter translator reads from its own."""

    def __init__(self, builder, docname):
        self._builder = builder
        self.docname = docname
        self.urlpath = None
        self.tojupyter_image_urlpath = None

    def __getattr__(self, name):
        return getattr(self._builder, name)


class NotebookTranslator(JupyterTranslator):
    """sphinx-tojupyter's translator, for a myst-nb page of the HTML build.

    Parameters
    ----------
    builder : _BuilderView
        The HTML builder seen as a tojupyter builder.
    document : docutils.nodes.document
        The page's resolved doctree.
    source : nbformat.NotebookNode
        The page read as a notebook by myst-nb (the code cells are taken from it).
    page_url : str
        The page's absolute address on the site (links are made absolute against it).
    """

    def __init__(self, builder, document, source, page_url):
        super().__init__(builder, document)
        self.source_notebook = source
        self.page_url = page_url
        self.solution_starts: list[int] = []
        self.hint_starts: list[int] = []

    # -- code cells: verbatim from the source, with their tags ---------------------------------------
    def visit_container(self, node):
        if node.get("nb_element") == "cell_code":
            self.add_markdown_cell()
            cell = self.source_notebook.cells[node["cell_index"]]
            metadata = {}
            tags = list(cell.metadata.get("tags", []))
            if tags:
                metadata["tags"] = tags
            if {"hide-input", "remove-input"} & set(tags):
                metadata["jupyter"] = {"source_hidden": True}
            self.output.cells.append(nbformat.v4.new_code_cell(cell.source, metadata=metadata))
            raise nodes.SkipNode
        if node.get("quatbook_hint"):
            self.add_markdown_cell()
            self.output.cells.append(rung_heading(hint_summary(node["quatbook_hint"][1], self.builder.config),
                                                  HINT_TAG))
            self.hint_starts.append(len(self.output.cells))
        super().visit_container(node)

    def depart_container(self, node):
        if node.get("quatbook_hint"):
            self.add_markdown_cell()
            for cell in self.output.cells[self.hint_starts.pop():]:
                _tag(cell, HINT_TAG)

    def visit_paragraph(self, node):
        if "quatbook-hint-title" in node.get("classes", ()):
            raise nodes.SkipNode  # the rung's name is its heading
        super().visit_paragraph(node)

    def visit_literal_block(self, node):
        """A code block of the prose (not a cell) stays a Markdown code block."""
        language = node.get("language", "")
        language = "" if language in ("default", "none") else language
        self.markdown_lines.append(f"```{language}\n{node.astext()}\n```\n\n")
        raise nodes.SkipNode

    # -- inline markup: also inside tables (whose text the translator collects per row) --------------
    def _out(self, text):
        if self.table_builder:
            self.table_builder["line_pending"] += text
        else:
            self.markdown_lines.append(text)

    def visit_emphasis(self, node):
        self._out("*")

    depart_emphasis = visit_emphasis

    def visit_strong(self, node):
        self._out("**")

    depart_strong = visit_strong

    def visit_literal(self, node):
        self._out("`")

    depart_literal = visit_literal

    # -- references, links and images: absolute addresses on the site -------------------------------
    def _target(self, node):
        if "refuri" in node:
            target = node["refuri"]
        elif "refid" in node:
            target = "#" + node["refid"]
        else:
            return ""
        if not re.match(r"^[a-z][a-z0-9+.-]*:", target):
            target = urljoin(self.page_url, target)
        return target.replace("(", "%28").replace(")", "%29").replace(" ", "%20")

    def visit_reference(self, node):
        if self.table_builder:
            self.in_reference = True
            self.table_reference_start = len(self.table_builder["line_pending"])
            return
        super().visit_reference(node)

    def depart_reference(self, node):
        if self.table_builder:
            line = self.table_builder["line_pending"]
            start = self.table_reference_start
            target = self._target(node)
            text = line[start:].strip()
            self.table_builder["line_pending"] = line[:start] + (f"[{text}]({target})" if target else text)
            self.in_reference = False
            return
        start = self.reference_text_start
        text = "".join(self.markdown_lines[start:])
        del self.markdown_lines[start:]
        lead = text[: len(text) - len(text.lstrip())]
        if lead and start > 0 and self.markdown_lines[start - 1] == "[":
            self.markdown_lines[start - 1] = lead + "["
        target = self._target(node)
        self.markdown_lines.append(f"{text.strip()}]({target})" if target else f"{text}]")
        self.in_reference = False

    def visit_target(self, node):
        pass  # anchors are the website's: links point there

    def visit_image(self, node):
        uri = node["uri"]
        if not re.match(r"^[a-z][a-z0-9+.-]*:", uri):
            uri = urljoin(self.page_url, posixpath.join("..", "_images", posixpath.basename(uri))
                          if "/_images/" not in uri else uri)
        alt = node.get("alt", "").replace("]", " ")
        self.markdown_lines.append(f"![{alt}]({uri})")

    # -- theorems, proofs, exercises, solutions ------------------------------------------------------
    def _title_markdown(self, node):
        """The node's title translated to Markdown (stripped); the title node is removed."""
        for child in list(node.children):
            if isinstance(child, nodes.title):
                saved, self.markdown_lines = self.markdown_lines, []
                for grandchild in child.children:
                    grandchild.walkabout(self)
                text, self.markdown_lines = "".join(self.markdown_lines).strip(), saved
                node.remove(child)
                return text
        return ""

    def _number(self, node, countertype):
        ids = node.get("ids") or [""]
        numbers = self.builder.env.toc_fignumbers.get(self.builder.docname, {})
        number = numbers.get(countertype, {}).get(ids[0], ())
        return ".".join(map(str, number))

    def _header(self, name, title=""):
        self.add_markdown_cell()
        title = title.strip()
        if title.startswith("(") and title.endswith(")"):
            title = title[1:-1].strip()
        self.markdown_lines.append(f"**{name}**" + (f" ({title})" if title else "") + "\n\n")

    def _visit_proof_type(self, node):
        realtype = node.get("realtype", "") or node.tagname.replace("_node", "")
        number = self._number(node, node.get("countertype", realtype))
        self._header(f"{_proof(realtype.title())} {number}".strip(), self._title_markdown(node))

    def _depart_block(self, node):
        self.add_markdown_cell()

    def visit_unenumerable_node(self, node):
        realtype = _proof((node.get("realtype", "") or node.get("type", "")).title())
        title = self._title_markdown(node)
        self._header(realtype, "" if title == realtype else title)

    depart_unenumerable_node = _depart_block

    def visit_proof_node(self, node):
        """A proof: its text starts with "Proof." (sphinx-proof puts it there); it ends with a box."""
        self.add_markdown_cell()
        self._title_markdown(node)

    def depart_proof_node(self, node):
        self.markdown_lines.append("$\\square$\n\n")
        self.add_markdown_cell()

    def _visit_exercise(self, node):
        title = next((c for c in node.children if isinstance(c, nodes.title)), None)
        subtitle = ""
        if title is not None and len(title.children) > 1:
            saved, self.markdown_lines = self.markdown_lines, []
            for grandchild in title.children[1].children:
                grandchild.walkabout(self)
            subtitle, self.markdown_lines = "".join(self.markdown_lines), saved
        if title is not None:
            node.remove(title)
        number = self._number(node, "exercise")
        name = self.builder.config.numfig_format.get("exercise", "Exercise %s")
        name = name % number if number else name.replace("%s", "").strip()
        subtitle = subtitle.strip()
        if subtitle.startswith("(") and subtitle.endswith(")"):
            subtitle = subtitle[1:-1].strip()
        self.add_markdown_cell()  # a heading: it ends the ladder of the exercise before (see close_ladders)
        self.markdown_lines.append(f"{RUNG_LEVEL} {name}" + (f" ({subtitle})" if subtitle else "") + "\n\n")

    visit_exercise_enumerable_node = _visit_exercise
    visit_exercise_node = _visit_exercise
    depart_exercise_enumerable_node = _depart_block
    depart_exercise_node = _depart_block

    def visit_solution_node(self, node):
        self.add_markdown_cell()
        self.output.cells.append(rung_heading(_plain_title(self._title_markdown(node)) or _exercise("Solution"),
                                              SOLUTION_TAG))
        self.solution_starts.append(len(self.output.cells))

    def depart_solution_node(self, node):
        self.add_markdown_cell()
        for cell in self.output.cells[self.solution_starts.pop():]:
            mark_solution(cell)

    # -- other blocks ---------------------------------------------------------------------------------
    def visit_admonition(self, node):
        if isinstance(node.parent, proof_nodes.proof_node):
            return  # sphinx-proof's inner box
        self.add_markdown_cell()
        title = self._title_markdown(node)
        if title:
            self.markdown_lines.append(f"**{title}**\n\n")

    def depart_admonition(self, node):
        if not isinstance(node.parent, proof_nodes.proof_node):
            self.add_markdown_cell()

    def visit_math_block(self, node):
        if node.get("nowrap") or node.get("label") is None:
            node["label"] = None
        super().visit_math_block(node)
        if node.get("label") and node.get("number") is not None:
            self.math_block_label = f" \\tag{{{self._equation_number(node)}}}\n"

    def _equation_number(self, node):
        secnumbers = self.builder.env.toc_secnumbers.get(self.builder.docname, {})
        chapter = secnumbers.get("", ())
        if self.builder.config.math_numfig and self.builder.config.numfig and chapter:
            return ".".join(map(str, chapter[:1])) + f".{node['number']}"
        return str(node["number"])


for _name in _PROOF_TYPES:
    setattr(NotebookTranslator, f"visit_{_name}", NotebookTranslator._visit_proof_type)
    setattr(NotebookTranslator, f"depart_{_name}", NotebookTranslator._depart_block)


def _plain_title(markdown):
    """A title's Markdown as plain text for a heading (bold marks and link targets dropped).

    >>> _plain_title("**Solution to [Exercise 2.1 (Warm-up)](https://x.org/a.html#ex)**")
    'Solution to Exercise 2.1 (Warm-up)'
    """
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", markdown)
    return re.sub(r"\*\*|__", "", text).strip()


#: The heading level of an exercise and of each rung of its ladder (below every section of a chapter).
RUNG_LEVEL = "######"
#: Cell metadata that saves a heading collapsed: JupyterLab / Notebook 7, and classic Notebook's
#: collapsible-headings extension.
COLLAPSED = {"jp-MarkdownHeadingCollapsed": True, "heading_collapsed": True}


def _tag(cell, tag):
    tags = cell.metadata.setdefault("tags", [])
    if tag not in tags:
        tags.append(tag)
    return cell


def rung_heading(title, tag):
    """The heading of a rung of the ladder ("Hint 1", "Solution to Exercise 2.1"), saved collapsed.

    >>> cell = rung_heading("Hint 1", "hint")
    >>> cell.source, cell.metadata["tags"], cell.metadata["jp-MarkdownHeadingCollapsed"]
    ('###### Hint 1', ['hint'], True)
    """
    return nbformat.v4.new_markdown_cell(f"{RUNG_LEVEL} {title}", metadata={"tags": [tag], **COLLAPSED})


def heading_level(cell):
    """The level of the highest heading of a Markdown cell (as JupyterLab reads it), or None.

    >>> heading_level(nbformat.v4.new_markdown_cell("Text above.\\n\\n###### Exercise 1.1"))
    6
    >>> heading_level(nbformat.v4.new_markdown_cell("**Theorem 1.1**\\n\\n```python\\n# a comment\\n```")) is None
    True
    """
    if cell.cell_type != "markdown":
        return None
    text = re.sub(r"^(`{3,}|~{3,}).*?^\1", "", "".join(cell.source), flags=re.MULTILINE | re.DOTALL)  # code blocks
    levels = [len(m.group(1)) for m in re.finditer(r"^(#{1,6})\s", text, re.MULTILINE)]
    return min(levels) if levels else None


def close_ladders(cells):
    """End every collapsed rung at the last cell of its ladder: a cell of the page that follows a ladder
    without a heading of its own gets one before it, so that it is not folded into the rung above.

    >>> cells = [rung_heading("Hint 1", "hint"), _tag(nbformat.v4.new_markdown_cell("Hint."), "hint"),
    ...          nbformat.v4.new_markdown_cell("Text after the exercise.")]
    >>> [c.source for c in close_ladders(cells)]
    ['###### Hint 1', 'Hint.', '###### …', 'Text after the exercise.']
    """
    out, inside = [], False
    for cell in cells:
        rung = {HINT_TAG, SOLUTION_TAG} & set(cell.metadata.get("tags", []))
        level = heading_level(cell)
        if inside and not rung and (level is None or level > len(RUNG_LEVEL)):
            out.append(nbformat.v4.new_markdown_cell(f"{RUNG_LEVEL} …"))
        if level is not None and level <= len(RUNG_LEVEL):
            inside = bool(cell.metadata.get("jp-MarkdownHeadingCollapsed"))
        out.append(cell)
    return out


def mark_solution(cell):
    """Tag a cell as a solution; a code cell is also collapsed (JupyterLab, Notebook 7 and VS Code read
    this metadata), so that it stays closed in a renderer without collapsible headings.

    >>> cell = nbformat.v4.new_code_cell("solution = 42")
    >>> mark_solution(cell).metadata["tags"], cell.metadata["jupyter"]
    (['solution'], {'source_hidden': True, 'outputs_hidden': True})
    >>> "jupyter" in mark_solution(nbformat.v4.new_markdown_cell("Multiply out.")).metadata
    False
    """
    _tag(cell, SOLUTION_TAG)
    if cell.cell_type == "code":
        cell.metadata.setdefault("jupyter", {}).update({"source_hidden": True, "outputs_hidden": True})
    return cell


# -- which extras a chapter needs ---------------------------------------------------------------------
def imported_modules(sources):
    """Top-level names of the modules imported by some Python sources (IPython magics skipped).

    >>> sorted(imported_modules(["import numpy as np\\nfrom scipy.spatial import transform", "%pip list"]))
    ['numpy', 'scipy']
    """
    found = set()
    for source in sources:
        text = "\n".join(line for line in source.splitlines() if not line.lstrip().startswith(("%", "!")))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.Import):
                found.update(alias.name.split(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                found.add(node.module.split(".")[0])
    return found


def extra_requirements(pyproject: Path, package="quatbook"):
    """Map each extra of `package` in its `pyproject` to the distributions it brings (own extras followed).

    >>> root = Path(__file__).resolve().parents[2]
    >>> sorted(extra_requirements(root / "pyproject.toml")["notebooks"])[:3]
    ['imageio', 'matplotlib', 'pillow']
    """
    import tomllib

    from packaging.requirements import Requirement

    optional = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"].get("optional-dependencies", {})
    direct: dict[str, set[str]] = {}
    nested: dict[str, set[str]] = {}
    for extra, lines in optional.items():
        for line in lines:
            requirement = Requirement(line)
            if _normalize(requirement.name) == _normalize(package):
                nested.setdefault(extra, set()).update(requirement.extras)
            else:
                direct.setdefault(extra, set()).add(_normalize(requirement.name))

    def closure(extra, seen=()):
        result = set(direct.get(extra, ()))
        for inner in nested.get(extra, ()):
            if inner not in seen:
                result |= closure(inner, (*seen, extra))
        return result

    return {extra: closure(extra) for extra in optional}


def _normalize(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def chapter_extras(modules, extras, distributions=None):
    """The extras that provide `modules` (top-level import names), in :data:`EXTRAS_ORDER`.

    Raises ValueError naming a module that no extra provides (and that is not the standard library,
    numpy, IPython or quatbook itself).
    """
    from importlib.metadata import packages_distributions

    distributions = distributions if distributions is not None else packages_distributions()
    chosen = []
    for module in sorted(modules):
        if module in sys.stdlib_module_names or module in ("quatbook", "numpy", "IPython"):
            continue
        dists = {_normalize(d) for d in distributions.get(module, [])}
        for extra in EXTRAS_ORDER:
            if dists & extras.get(extra, set()):
                if extra not in chosen:
                    chosen.append(extra)
                break
        else:
            raise ValueError(f"The chapter imports {module!r} (from {sorted(dists) or 'nowhere'}), which "
                             f"no extra of quatbook provides: add it to one of {list(EXTRAS_ORDER)} in "
                             "pyproject.toml.")
    return sorted(chosen, key=EXTRAS_ORDER.index) or ["notebooks"]


#: the first cell's comment, per edition
INSTALL_COMMENT = {
    "en": ("# Run this cell first: it installs the book's package (the checkers of the exercises) and the\n"
           "# libraries this chapter uses, from the course site this notebook comes from. In a clone of the\n"
           "# book's repository, `pip install -e \".[notebooks,practice]\"` instead.\n"),
    "cs": ("# Spusťte nejprve tuto buňku: nainstaluje balíček knihy (kontroly cvičení) a knihovny, které\n"
           "# tato kapitola používá, ze stránek kurzu, odkud tento sešit pochází. V klonu repozitáře knihy\n"
           "# místo toho `pip install -e \".[notebooks,practice]\"`. Kontroly odpovídají česky.\n"),
}


def install_cell(site_url, wheel, extras, language="en"):
    """The first cell of every download: install quatbook from the site that served the notebook.

    In an edition other than the English one, the cell also sets the package's language, so that the
    checkers answer in it.

    >>> print(install_cell("https://c.example/cs/", "quatbook-0.1.0-py3-none-any.whl", ["notebooks"], "cs").source)
    ... # doctest: +ELLIPSIS
    # Spusťte nejprve ...
    %pip install --quiet "quatbook[notebooks] @ https://c.example/cs/wheels/quatbook-0.1.0-py3-none-any.whl"
    import quatbook.i18n
    quatbook.i18n.set_language("cs")
    """
    url = urljoin(site_url, f"{WHEELS}/{wheel}")
    spec = f"quatbook[{','.join(extras)}] @ {url}"
    source = INSTALL_COMMENT[language] + f'%pip install --quiet "{spec}"'
    if language != "en":
        source += f'\nimport quatbook.i18n\nquatbook.i18n.set_language("{language}")'
    return nbformat.v4.new_code_cell(source, metadata={"tags": ["install"]})


# -- the wheel ------------------------------------------------------------------------------------------
def build_wheel(project: Path, target: Path) -> Path:
    """Build the quatbook wheel from a copy of `project` (no network, nothing written into the tree)."""
    target.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="quatbook-wheel-") as tmp:
        copy = Path(tmp) / "project"
        copy.mkdir()
        for name in ("pyproject.toml", "README.md", "LICENSE"):
            if (project / name).is_file():
                shutil.copy2(project / name, copy / name)
        shutil.copytree(project / "src", copy / "src",
                        ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "*.pyc"))
        out = Path(tmp) / "dist"
        result = subprocess.run(
            [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
             "--disable-pip-version-check", "--quiet", "--wheel-dir", str(out), str(copy)],
            capture_output=True, text=True,
        )
        if result.returncode != 0:
            raise RuntimeError(f"Building the quatbook wheel failed:\n{result.stdout}\n{result.stderr}")
        (wheel,) = out.glob("quatbook-*.whl")
        for old in target.glob("quatbook-*.whl"):
            old.unlink()
        return Path(shutil.copy2(wheel, target / wheel.name))


# -- the Sphinx side ------------------------------------------------------------------------------------
def is_notebook(path: Path) -> bool:
    """Whether a page is a MyST notebook (a jupytext header with a kernel), not plain Markdown."""
    return path.suffix == ".md" and "kernelspec:" in path.read_text(encoding="utf-8")[:2000]


def _source_notebook(path: Path):
    from myst_nb.core.read import read_myst_markdown_notebook

    return read_myst_markdown_notebook(path.read_text(encoding="utf-8"), path=path)


def page_notebook(app, pagename, source_path, wheel):
    """The download notebook of one page (an ``nbformat`` notebook)."""
    builder = app.builder
    builder.fignumbers = app.env.toc_fignumbers.get(pagename, {})
    builder.current_docname = pagename
    doctree = app.env.get_and_resolve_doctree(pagename, builder)
    site_url = app.config.quatbook_site_url or DEFAULT_SITE_URL
    site_url = site_url if site_url.endswith("/") else site_url + "/"
    page_url = urljoin(site_url, builder.get_target_uri(pagename))
    source = _source_notebook(source_path)
    translator = NotebookTranslator(_BuilderView(builder, pagename), doctree, source, page_url)
    doctree.walkabout(translator)
    notebook = translator.output
    notebook.cells = close_ladders(notebook.cells)
    code = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
    pyproject = Path(app.confdir) / "pyproject.toml"
    extras = chapter_extras(imported_modules(code), extra_requirements(pyproject)) if wheel else []
    if wheel is not None:
        notebook.cells.insert(0, install_cell(site_url, wheel.name, extras, app.config.language or "en"))
    notebook.metadata = {
        "kernelspec": dict(KERNELSPEC),
        "language_info": {"name": "python"},
        "quatbook": {
            "page": pagename,
            "page_url": page_url,
            "site_url": site_url,
            "extras": extras,
            "edition": "student" if solutions_hidden(app.config) else "full",
            "language": app.config.language or "en",
        },
    }
    notebook.nbformat, notebook.nbformat_minor = 4, 5
    for index, cell in enumerate(notebook.cells):
        cell["id"] = f"{pagename.rsplit('/', 1)[-1]}-{index}"
    return notebook


def write_notebooks(app, exception):
    """At the end of the HTML build: the wheel, then every page's notebook."""
    if exception is not None or app.builder.name != "html":
        return
    pages = {docname: app.env.doc2path(docname) for docname in app.env.found_docs
             if is_notebook(Path(app.env.doc2path(docname)))}
    started = time.monotonic()
    project = Path(app.confdir)
    wheel = None
    if (project / "pyproject.toml").is_file() and (project / "src" / "quatbook").is_dir():
        wheel = build_wheel(project, Path(app.outdir) / WHEELS)
    for pagename, source in sorted(pages.items()):
        notebook = page_notebook(app, pagename, Path(source), wheel)
        target = Path(app.outdir) / "_sources" / f"{pagename}.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.validate(notebook)
        target.write_text(json.dumps(notebook, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    logger.info(f"quatbook: the wheel and {len(pages)} notebook downloads written in "
                f"{time.monotonic() - started:.1f} s")


def set_launch_buttons(app, config):
    """Turn on the theme's launch buttons whose service was given (``make book JUPYTERHUB_URL=...``)."""
    theme = config.html_theme_options
    buttons = dict(theme.get("launch_buttons") or {})
    for service in LAUNCH_SERVICES:
        url = getattr(config, f"quatbook_{service}_url")
        if url:
            buttons[f"{service}_url"] = url
    theme["launch_buttons"] = buttons


def setup(app):
    app.setup_extension("sphinx_tojupyter")  # the translator's configuration values
    app.add_config_value("quatbook_site_url", DEFAULT_SITE_URL, "html")
    for service in LAUNCH_SERVICES:
        app.add_config_value(f"quatbook_{service}_url", "", "html")
    app.connect("config-inited", set_launch_buttons)
    app.connect("build-finished", write_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": False}
