r"""The book's LaTeX build: the PDF editions (a local Sphinx extension, loaded by ``_config.yml``).

``tools/build_book.py --builder latex`` writes the LaTeX with Sphinx's LaTeX builder, from the same build
directory as the HTML (so from myst-nb's execution cache: no chapter is executed again), and compiles it
with latexmk and XeLaTeX. What this extension changes in Sphinx's and sphinx-jupyterbook-latex's output:

- The engine is XeLaTeX (``_config.yml``'s ``latex`` section; sphinx-jupyterbook-latex also sets it).
  pdfLaTeX would need every character outside its font encodings declared by hand, and the book's pages
  and outputs hold many: the checkers' ✔ and ✗, arrows, Greek letters in code output, sympy's pretty
  printing, the Czech edition's letters (which pdfLaTeX can set with T1 fonts, but not mixed with the
  rest). XeLaTeX reads UTF-8 and takes the glyphs from OpenType fonts: Latin Modern for the text (TeX's own
  look, as MathJax's on the website, and every Czech letter), DejaVu Sans Mono for code (box drawing,
  arrows, Greek), and DejaVu Sans for the few symbols Latin Modern lacks (``book/_latex/quatbook.sty``).
  Czech hyphenation and captions come from polyglossia, which Sphinx loads for XeLaTeX.
- Sphinx's own ``manual`` class, not sphinx-jupyterbook-latex's ``jupyterBook`` class: that one needs
  ``bbm.sty`` (texlive-fonts-extra, half a gigabyte), loads TikZ and pgfplots which no page uses, and
  sets a 17.5 cm text width on letter paper. Its preamble (``ucharclasses``, ``unicode-math``) is left
  out too; its transforms (the two parts "Chapters" and "Appendices", the introduction as the opening
  pages, the bibliography at the end) are kept. The code-cell environments it expects are defined in
  ``quatbook.sty``.
- Theorems, definitions and exercises are numbered per chapter, as on the website ("Theorem 1.2"), not per
  section ("Theorem 1.4.2", sphinx-jupyterbook-latex's ``numfig_secnum_depth = 2``); equations too.
- The student's PDF (``build_book.py --builder latex --solutions hide``) leaves every solution out when the
  LaTeX is written, from the same environment as the lecturer's (``quatbook_solutions = "hide"``, the student
  edition's setting for every builder: :mod:`quatbook.exercises.sphinxext`).
- Proofs are set as in a printed book (the first word in italics, a square at the end), not as a box; a
  cell's picture (a 3D scene's PNG, the static image of an explorable) is printed at 72 % of the line.
- One bibliography, at the end (Sphinx gathers the references there, and left the bibliography page's
  chapter behind, empty).
- The appendices are unnumbered chapters, as on the website (their propositions are "Proposition 1" there).
- sphinx-proof's LaTeX boxes: the label is the one the references point at (sphinx-proof finds the page by
  comparing its title with the section's names, which fails for a title with an apostrophe, "Hamilton's
  quaternions", and writes ``\label{None:...}``: every reference to that chapter's theorems was undefined),
  and the title is in the edition's language ("Věta 1.2"; sphinx-proof writes it in English).
- The theorem ledger's machine checks (``quatbook.proofs``' ``_repr_latex_``: one ``aligned`` block, which
  cannot break across pages nor lines) become a two-column ``longtable``: the formula, and the mark with the
  method and the reason; it breaks across pages, and its math breaks at relations and operators.

The website links the PDFs (``quatbook_pdfs``, which ``tools/build_book.py`` sets to the PDFs built in
``<output>/pdf``): each is copied into the site's ``pdf/`` folder and listed under the table of contents
(``book/_templates/quatbook-pdf-links.html``) with its size; an HTML build with no PDF built shows
no link.

Examples
--------
>>> ledger_rows(r"&\text{Check} && \\ &a = b && \checkmark\ \text{[expand]}")
[('\\text{Check}', ''), ('a = b', '\\checkmark\\ \\text{[expand]}')]
"""

from __future__ import annotations

import re
from pathlib import Path

from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: the preamble file, copied next to the .tex (``latex_additional_files``)
STYLE = Path(__file__).resolve().parents[1] / "_latex" / "quatbook.sty"

#: sphinx-jupyterbook-latex's preamble block (ucharclasses, unicode-math), removed
_JB_PREAMBLE = re.compile(r"\s*% Start of preamble defined in sphinx-jupyterbook-latex %.*?"
                          r"% End of preamble defined in sphinx-jupyterbook-latex %\s*", re.S)

#: the fonts (fontspec): every one of them is in Debian's texlive-base / fonts-dejavu-core
FONTPKG = r"""
\setmainfont{Latin Modern Roman}
\setsansfont{Latin Modern Sans}
\setmonofont{DejaVu Sans Mono}[Scale=MatchLowercase]
"""


#: the table of contents' title, per language
CONTENTS = {"en": "Contents", "cs": "Obsah"}


def configure_latex(app, config) -> None:
    """``config-inited``, after sphinx-jupyterbook-latex's: the class, the preamble, the fonts."""
    config.latex_theme = "manual"
    config.latex_engine = "xelatex"
    elements = dict(config.latex_elements)
    preamble = _JB_PREAMBLE.sub("\n", elements.get("preamble", ""))
    # the table of contents is "Contents" (Sphinx names it after the first toctree's caption, "Chapters",
    # above the parts "Chapters" and "Appendices")
    language = {"cs": "czech"}.get(config.language or "en", "english")
    contents = CONTENTS.get(config.language or "en", CONTENTS["en"])
    elements["preamble"] = (preamble + "\n\\usepackage{quatbook}\n"
                            + f"\\addto\\captions{language}{{\\renewcommand{{\\contentsname}}{{{contents}}}}}\n")
    # after the contents, the introduction's pages have no chapter to name in their footers
    elements.setdefault("tableofcontents", "\\sphinxtableofcontents\n\\markboth{}{}")
    elements.setdefault("papersize", "a4paper")
    elements.setdefault("pointsize", "11pt")
    elements.setdefault("fontpkg", FONTPKG)
    # the chapter heads of Sphinx's default (fncychap's Bjarne) take half a page each
    elements.setdefault("fncychap", r"\usepackage[Sonny]{fncychap}")
    elements.setdefault("sphinxsetup", "hmargin={2.2cm,2.2cm}, vmargin={2.4cm,2.6cm}, "
                                       "verbatimwithframe=false, VerbatimColor={rgb}{0.96,0.96,0.96}")
    config.latex_elements = elements
    files = list(config.latex_additional_files)
    if str(STYLE) not in files:
        files.append(str(STYLE))
    config.latex_additional_files = files
    # the index (the glossary's English and Czech terms, the API) is sorted by xindy, Sphinx's default for
    # XeLaTeX: makeindex sorts bytes, and splits a UTF-8 letter (a term starting with "ú") in its headings
    # the Python module index of the API appendix: the general index lists the same modules
    config.latex_domain_indices = False
    # sphinx.ext.imgconverter (ImageMagick) is not needed: every picture is a PNG
    config.jblatex_load_imgconverter = False


def number_per_chapter(app) -> None:
    """``builder-inited``, after sphinx-jupyterbook-latex's: number as the website does."""
    if app.builder.format == "latex":
        app.config.numfig_secnum_depth = 1


# ------------------------------------------------------------------ the ledger's displays

_ALIGNED = re.compile(r"^\s*\\begin\{aligned\}(?P<body>.*)\\end\{aligned\}\s*$", re.S)


def _split_top(tex: str, sep: str) -> list[str]:
    r"""Split ``tex`` at ``sep`` (``\\`` or ``&``) outside braces and environments.

    >>> _split_top(r"a & \begin{matrix}1 & 2\end{matrix} & {x & y}", "&")
    ['a ', ' \\begin{matrix}1 & 2\\end{matrix} ', ' {x & y}']
    >>> _split_top(r"a \\ \left[\begin{matrix}1\\2\end{matrix}\right] \\ c", r"\\")
    ['a ', ' \\left[\\begin{matrix}1\\\\2\\end{matrix}\\right] ', ' c']
    """
    parts, depth, start, i = [], 0, 0, 0
    while i < len(tex):
        if tex.startswith(r"\begin{", i):
            depth += 1
            i += 6  # the brace of the name is counted below
            continue
        if tex.startswith(r"\end{", i):
            depth -= 1
            i += 4
            continue
        if tex.startswith(sep, i) and depth == 0:
            parts.append(tex[start:i])
            i += len(sep)
            start = i
            continue
        char = tex[i]
        if char == "\\":
            i += 2  # an escaped character (\{, \\ inside braces, \&) or the start of a command
            continue
        if char == "{":
            depth += 1
        elif char == "}":
            depth -= 1
        i += 1
    parts.append(tex[start:])
    return parts


def ledger_rows(body: str) -> list[tuple[str, str]]:
    r"""The rows of a ledger display's ``aligned`` body: (formula, mark and reason) per line.

    Each line of the display is ``&formula && mark\ reason`` or ``&formula &&`` or ``&formula`` (a step's
    left side, whose relation and right side follow on the next line).

    >>> ledger_rows(r"&\mathbf v \\ &= \mathbf w && \checkmark\ \text{componentwise}")
    [('\\mathbf v', ''), ('= \\mathbf w', '\\checkmark\\ \\text{componentwise}')]
    >>> ledger_rows(r"& && \checkmark")
    [('', '\\checkmark')]
    >>> ledger_rows(r"a = b")
    Traceback (most recent call last):
    ...
    ValueError: Expected each line of a ledger display to start with '&', got 'a = b'.
    """
    rows = []
    for line in _split_top(body, r"\\"):
        if not line.strip():
            continue
        cells = _split_top(line, "&")
        if cells[0].strip():
            raise ValueError(f"Expected each line of a ledger display to start with '&', got {line.strip()!r}.")
        formula = cells[1].strip() if len(cells) > 1 else ""
        note = "&".join(cells[3:]).strip() if len(cells) > 3 else ""
        rows.append((formula, note))
    return rows


def _group_end(tex: str, start: int) -> int:
    """The index of the brace closing the group that opens at ``tex[start] == "{"``."""
    depth, i = 0, start
    while i < len(tex):
        if tex[i] == "\\":
            i += 2
            continue
        if tex[i] == "{":
            depth += 1
        elif tex[i] == "}":
            depth -= 1
            if depth == 0:
                return i
        i += 1
    raise ValueError(f"Expected a closing brace in {tex[start:]!r}, got none.")


_SPACE = re.compile(r"\\(?: |quad(?![a-zA-Z])|qquad(?![a-zA-Z])|;)")
_ENVIRONMENT = re.compile(r"\\begin\{(?P<name>[a-zA-Z*]+)\}")


def ledger_cell(tex: str) -> str:
    r"""A cell of a ledger display, from display math with ``\text{...}`` prose to text with inline math.

    The display's prose (``\text{...}``) becomes text, which breaks between words; a space (``\ ``,
    ``\quad``, ``\;``) between formulas becomes a space where the line may break; each formula becomes
    inline math, which may also break after a relation, an operator, or a comma outside brackets.

    >>> print(ledger_cell(r"\checkmark\ \text{componentwise}\ \text{[expand]}"))
    \(\displaystyle \checkmark\) componentwise [expand]
    >>> print(ledger_cell(r"M = E(\alpha,\beta),\ q = 1"))
    \(\displaystyle M = E(\alpha,\beta),\allowbreak\) \(\displaystyle q = 1\)
    >>> print(ledger_cell(r"\begin{pmatrix} a \\ b \end{pmatrix}, x"))
    \(\displaystyle \begin{pmatrix} a \\ b \end{pmatrix},\allowbreak x\)
    """
    out: list[str] = []
    math: list[str] = []
    brackets = 0

    def flush() -> None:
        formula = "".join(math).strip()
        if formula:
            out.append(rf"\(\displaystyle {formula}\)")
        math.clear()

    i = 0
    while i < len(tex):
        if tex.startswith(r"\text{", i):
            end = _group_end(tex, i + 5)
            flush()
            out.append(tex[i + 6:end])
            i = end + 1
            continue
        space = _SPACE.match(tex, i)
        if space and brackets == 0:
            flush()
            out.append(" ")
            i = space.end()
            continue
        environment = _ENVIRONMENT.match(tex, i)
        if environment:
            close = tex.find(rf"\end{{{environment['name']}}}", i)
            if close < 0:
                raise ValueError(f"Expected \\end{{{environment['name']}}} in {tex!r}, got none.")
            close += len(rf"\end{{{environment['name']}}}")
            math.append(tex[i:close])
            i = close
            continue
        if tex.startswith(r"\left", i) and not tex[i + 5:i + 6].isalpha():
            brackets += 1
        elif tex.startswith(r"\right", i) and not tex[i + 6:i + 7].isalpha():
            brackets -= 1
        char = tex[i]
        if char == "\\":
            command = re.match(r"\\(?:[a-zA-Z]+|.)", tex[i:])
            math.append(command[0])
            i += len(command[0])
            continue
        if char == "{":
            end = _group_end(tex, i)
            math.append(tex[i:end + 1])
            i = end + 1
            continue
        if char in "([":
            brackets += 1
        elif char in ")]":
            brackets -= 1
        math.append(char)
        if char in ",;" and brackets == 0:
            math.append(r"\allowbreak ")
        i += 1
    flush()
    return "".join(out).strip().replace(r"\allowbreak \)", r"\allowbreak\)")


def ledger_longtable(body: str, environment: str = "quatbookledger") -> str:
    r"""A ledger display as a ``longtable`` (environment ``quatbookledger`` of ``quatbook.sty``; inside a
    box, where a longtable cannot be, ``quatbookledgerbox``, a tabular).

    A row with a mark has the formula and the mark with the reason side by side; a row without one (a
    title, the statement, a left side, a residual) spans the table.

    >>> print(ledger_longtable(r"&\text{Check} && \\ &a = b && \checkmark"))
    \begin{quatbookledger}
    \quatbookledgerwide{Check}\\
    \quatbookledgerformula{\(\displaystyle a = b\)} & \quatbookledgernote{\(\displaystyle \checkmark\)}\\
    \end{quatbookledger}
    """
    lines = [rf"\begin{{{environment}}}"]
    for formula, note in ledger_rows(body):
        shown = ledger_cell(formula)
        if note:
            lines.append(rf"\quatbookledgerformula{{{shown}}} & \quatbookledgernote{{{ledger_cell(note)}}}\\")
        else:
            lines.append(rf"\quatbookledgerwide{{{shown}}}\\")
    lines.append(rf"\end{{{environment}}}")
    return "\n".join(lines)


def _in_box(node) -> bool:
    """Whether ``node`` is inside anything but sections and containers (a solution, a theorem, a note)."""
    from sphinx import addnodes

    plain = (nodes.document, nodes.section, nodes.container, nodes.compound, addnodes.start_of_file)
    parent = node.parent
    while parent is not None:
        if not isinstance(parent, plain):
            return True
        parent = parent.parent
    return False


class LedgerTables(SphinxPostTransform):
    """The ledger's displays (cell outputs in ``text/latex``, one ``aligned`` block) as long tables."""

    default_priority = 800
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        for node in list(self.document.findall(nodes.math_block)):
            if "text_latex" not in node.get("classes", []):
                continue
            match = _ALIGNED.match(node.astext())
            if not match or "&&" not in match["body"]:
                continue
            environment = "quatbookledgerbox" if _in_box(node) else "quatbookledger"
            node.replace_self(nodes.raw("", ledger_longtable(match["body"], environment) + "\n",
                                        format="latex"))


# ------------------------------------------------------------------ proofs and pictures


class PlainProofs(SphinxPostTransform):
    """sphinx-proof's proofs as a printed book has them: the text, its first word ("Proof." or the edition's
    own) in italics, closed by a square; not the box of a generic admonition, which in LaTeX takes the proof's
    first paragraph for its title (an empty title bar above the proof, whose first paragraph loses its
    paragraph start)."""

    default_priority = 750  # before LedgerTables: a check in a proof is then in no box, and may break pages
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        for node in list(self.document.findall(nodes.admonition)):
            if "proof" not in node["classes"] or any(isinstance(c, nodes.title) for c in node.children):
                continue
            first = next(iter(node.findall(nodes.paragraph)), None)
            if first is not None and first.children and isinstance(first[0], nodes.Text):
                match = re.match(r"(\w+\.)\s*", first[0].astext())
                if match:
                    rest = first[0].astext()[match.end():]
                    first.replace(first[0], nodes.emphasis("", match[1]))
                    first.insert(1, nodes.Text(" " + rest))
            proof = nodes.container(classes=["quatbook-proof"])
            proof.extend(node.children)
            node.replace_self(proof)


#: how wide a picture of a cell's output is printed, of the text's width (a scene is rendered 4:3)
PICTURE_WIDTH = "72%"


class PictureWidth(SphinxPostTransform):
    """A cell's picture (a scene's PNG, a plot) at :data:`PICTURE_WIDTH` of the line, not at its pixel size
    (a 960-pixel scene fills the text's width, a figure alone on a page)."""

    default_priority = 760
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        for image in self.document.findall(nodes.image):
            if not any(k in image for k in ("width", "height", "scale")):
                image["width"] = PICTURE_WIDTH


# ------------------------------------------------------------------ the parts' titles


class PartTitles(SphinxPostTransform):
    """The parts' titles ("Chapters", "Appendices") in the edition's language.

    sphinx-jupyterbook-latex names each part after the caption it copied from the root page's toctree when
    the page was read, before ``quatbook_site`` translated the captions (``doctree-read``); here the copies
    are set to the root page's (translated) captions, in order, before it makes the parts (priority 700).
    """

    default_priority = 690
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        from sphinx import addnodes

        root = self.app.config.root_doc
        if self.app.project.path2doc(self.document.get("source", "")) != root:
            return
        captions = [t.get("caption") for t in self.env.get_doctree(root).findall(addnodes.toctree)]
        wrappers = [n for n in self.document.findall(nodes.compound)
                    if "toctree-wrapper" in n.get("classes", []) and n.get("docname") == root]
        for wrapper, caption in zip(wrappers, captions):
            if caption:
                wrapper["caption"] = caption


class OneBibliography(SphinxPostTransform):
    """One bibliography, at the end: Sphinx's LaTeX builder gathers the references there (its
    BibliographyTransform, priority 750), and the bibliography page's chapter was left behind with its heading
    only. That chapter is dropped; its labels (``{ref}`bibliography``` from the pages) move to the references."""

    default_priority = 760
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        from sphinx import addnodes
        from sphinx.builders.latex.nodes import thebibliography

        bibliographies = list(self.document.findall(thebibliography))
        if not bibliographies:
            return
        for start in list(self.document.findall(addnodes.start_of_file)):
            docname = start.get("docname", "")
            if docname not in self.env.all_docs:
                continue
            sections = [c for c in start.children if isinstance(c, nodes.section)]
            if len(sections) != 1 or any(not isinstance(c, nodes.title) and c.astext().strip()
                                         for c in sections[0].children):
                continue  # a page with more than a heading
            original = self.env.get_doctree(docname)
            if not any(type(n).__name__ == "bibliography" for n in original.findall(nodes.Element)):
                continue
            labels = [f"{docname}::doc"] + [f"{docname}:{i}" for i in sections[0]["ids"]]
            raw = "".join(rf"\phantomsection\label{{\detokenize{{{label}}}}}" for label in labels)
            bibliographies[0].insert(0, nodes.raw("", raw + "\n", format="latex"))
            start.parent.remove(start)


# ------------------------------------------------------------------ unnumbered appendices


def _unnumbered_first_docs(app) -> set[str]:
    """The first document of each part of the table of contents that is not numbered (the appendices)."""
    sitemap = getattr(app.config, "external_site_map", None)
    if sitemap is None:
        return set()
    first = set()
    for subtree in sitemap.root.subtrees:
        if not subtree.numbered and subtree.items:
            item = subtree.items[0]
            first.add(item if isinstance(item, str) else getattr(item, "docname", str(item)))
    return first


class UnnumberedAppendices(SphinxPostTransform):
    """Before the first chapter of an unnumbered part: LaTeX numbers no chapter or section from there."""

    default_priority = 710  # after sphinx-jupyterbook-latex's arrangement of the parts (700)
    formats = ("latex",)

    def run(self, **kwargs) -> None:
        from sphinx import addnodes

        firsts = _unnumbered_first_docs(self.app)
        for node in list(self.document.findall(addnodes.start_of_file)):
            if node.get("docname") in firsts:
                node.parent.insert(node.parent.index(node),
                                   nodes.raw("", "\\quatbookunnumbered\n", format="latex"))


# ------------------------------------------------------------------ sphinx-proof's LaTeX boxes


def _proof_docname(translator, node) -> str | None:
    """The page of a sphinx-proof node, as its domain recorded it (the references' target)."""
    from sphinx_proof.nodes import find_parent

    entry = getattr(translator.builder.env, "proof_list", {}).get(node.get("label"), {})
    return entry.get("docname") or find_parent(translator.builder.env, node, "section")


def visit_proof_box(self, node) -> None:
    from sphinx_proof.nodes import visit_latex_admonition

    self.body.append("\\label{" + f"{_proof_docname(self, node)}:{node.attributes['label']}" + "}")
    visit_latex_admonition(self)


def _title_index(self) -> int:
    from sphinx_proof.nodes import latex_admonition_start, list_rindex

    return list_rindex(self.body, latex_admonition_start) + 2


def depart_enumerable_box(self, node) -> None:
    from sphinx_proof.nodes import _, depart_latex_admonition

    countertype = node.attributes.get("countertype", "")
    realtype = node.attributes.get("realtype", "")
    ids = node.attributes.get("ids", [""])
    numbers = self.builder.env.toc_fignumbers.get(_proof_docname(self, node), {})
    number = ".".join(map(str, numbers.get(countertype, {}).get(ids[0] if ids else "", ())))
    # a trailing space (TeX keeps one of two): a translated title may lose the space before its "("
    self.body.insert(_title_index(self), f"{_(realtype.title())} {number} ")
    depart_latex_admonition(self)


def depart_unenumerable_box(self, node) -> None:
    from sphinx_proof.nodes import _, depart_latex_admonition

    self.body.insert(_title_index(self), _(node.attributes.get("realtype", "").title()))
    depart_latex_admonition(self)


def override_proof_boxes(app) -> None:
    """Register :func:`visit_proof_box` and the departures for sphinx-proof's nodes (LaTeX only)."""
    from sphinx_proof.nodes import NODE_TYPES, unenumerable_node

    for node_class in NODE_TYPES.values():
        app.add_node(node_class, override=True, latex=(visit_proof_box, depart_enumerable_box))
    app.add_node(unenumerable_node, override=True, latex=(visit_proof_box, depart_unenumerable_box))


# ------------------------------------------------------------------ the title, and the website's links


def set_document_title(app, env) -> None:
    """``env-updated``: the PDF's title and author are the edition's (the Czech edition's own), not the
    English ``title`` that Jupyter Book writes into ``latex_documents`` after Sphinx started."""
    if app.builder.format != "latex" or not app.config.latex_documents:
        return
    start, target, _title, _author, theme, *rest = app.config.latex_documents[0]
    title = app.config.html_title or _title
    author = app.config.author or _author
    app.config.latex_documents = [(start, target, title, author, theme, *rest)] + app.config.latex_documents[1:]


#: the links' words, per language: the lecturer's edition (solutions shown) and the student's
PDF_LABELS = {
    "en": {"heading": "The book as PDF", "show": "with solutions", "hide": "for students"},
    "cs": {"heading": "Kniha v PDF", "show": "s řešeními", "hide": "pro studenty"},
}


def pdf_links(pdfs, language: str = "en") -> list[dict[str, str]]:
    """The sidebar's links to the PDFs ``pdfs`` (paths; the student's ends in ``-student.pdf``).

    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> _ = (folder / "quatbook-en-student.pdf").write_bytes(b"%PDF-1.5 " + b"x" * 2_000_000)
    >>> pdf_links([folder / "quatbook-en-student.pdf"])
    [{'file': 'quatbook-en-student.pdf', 'label': 'for students', 'size': '2.0 MB'}]
    """
    words = PDF_LABELS.get(language, PDF_LABELS["en"])
    links = []
    for path in map(Path, pdfs):
        edition = "hide" if path.stem.endswith("-student") else "show"
        links.append({"file": path.name, "label": words[edition],
                      "size": f"{path.stat().st_size / 1e6:.1f} MB"})
    return links


def stamp_pdfs(app, config) -> None:
    """``config-inited``: the linked PDFs' sizes as a setting of the HTML build, so that a PDF rebuilt with
    another size (same path) has every page written again with its new size."""
    config.quatbook_pdf_stamp = ";".join(f"{Path(p).name}:{Path(p).stat().st_size}"
                                         for p in config.quatbook_pdfs if Path(p).is_file())


def add_pdf_links(app, pagename, templatename, context, doctree) -> None:
    language = app.config.language or "en"
    context["quatbook_pdf_heading"] = PDF_LABELS.get(language, PDF_LABELS["en"])["heading"]
    context["quatbook_pdfs"] = pdf_links(app.config.quatbook_pdfs, language)


def copy_pdfs(app, exception) -> None:
    """``build-finished``: the linked PDFs into the site's ``pdf/`` folder (and no other PDF there)."""
    if exception is not None or app.builder.format != "html":
        return
    import shutil

    folder = Path(app.outdir) / "pdf"
    names = {Path(p).name for p in app.config.quatbook_pdfs}
    if folder.is_dir():
        for stale in folder.glob("*.pdf"):
            if stale.name not in names:
                stale.unlink()
    for path in map(Path, app.config.quatbook_pdfs):
        if not path.is_file():
            raise FileNotFoundError(f"Expected the PDF {path} (quatbook_pdfs), got no file.")
        folder.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, folder / path.name)


def setup(app):
    app.add_config_value("quatbook_pdfs", [], "html")
    app.add_config_value("quatbook_pdf_stamp", "", "html")
    app.connect("config-inited", stamp_pdfs)
    app.add_post_transform(PlainProofs)
    app.add_post_transform(PartTitles)
    app.add_post_transform(OneBibliography)
    app.add_post_transform(PictureWidth)
    app.connect("html-page-context", add_pdf_links)
    app.connect("build-finished", copy_pdfs)
    app.connect("env-updated", set_document_title)
    app.setup_extension("sphinx_proof")
    override_proof_boxes(app)
    app.connect("config-inited", configure_latex, priority=800)
    app.connect("builder-inited", number_per_chapter, priority=900)
    app.add_post_transform(LedgerTables)
    app.add_post_transform(UnnumberedAppendices)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
