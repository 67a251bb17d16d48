"""Compile the LaTeX that Sphinx wrote into the book's PDF, and refuse a PDF with holes.

``tools/build_book.py --builder latex`` writes ``<output>/latex/quatbook.tex`` (``latex-student`` for the
student edition, ``cs/latex`` for the Czech one) and calls :func:`compile_pdf`, which runs Sphinx's own
Makefile there (latexmk with XeLaTeX, as many runs as the cross-references need, xindy for the index) and
reads the last run's log: an undefined reference or citation, a character no font has, or a LaTeX error
fails the build, naming each. The PDF is then copied to ``<output>/pdf/`` under the name
:func:`pdf_name` gives.

Examples
--------
>>> pdf_name("en", "show"), pdf_name("cs", "hide")
('quatbook-en.pdf', 'quatbook-cs-student.pdf')
>>> problems("LaTeX Warning: Reference `book/euler:eq-x' on page 3 undefined on input line 7.\\n")
['undefined reference: book/euler:eq-x (page 3)']
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

#: the document Sphinx writes (``latex_documents``' targetname in ``_config.yml``)
TEX_NAME = "quatbook"

_UNDEFINED = re.compile(r"LaTeX Warning: (?:Hyper )?[Rr]eference `(?P<label>[^']+)' on page (?P<page>\d+) undefined")
_CITATION = re.compile(r"(?:LaTeX|Package natbib) Warning: Citation `(?P<key>[^']+)' on page (?P<page>\d+) undefined")
_MISSING = re.compile(r"Missing character: There is no (?P<char>.) \(U\+(?P<code>[0-9A-F]+)\) in font (?P<font>[^/!\n]+)")


def pdf_name(language: str, solutions: str) -> str:
    """The file name of an edition's PDF: ``quatbook-<language>.pdf``, ``-student`` without solutions."""
    if solutions not in ("show", "hide"):
        raise ValueError(f"Expected solutions to be 'show' or 'hide', got {solutions!r}.")
    return f"quatbook-{language}{'-student' if solutions == 'hide' else ''}.pdf"


def problems(log: str) -> list[str]:
    """What the last LaTeX run's log says is missing from the PDF, one line per distinct problem."""
    found: dict[str, None] = {}
    for match in _UNDEFINED.finditer(log):
        found[f"undefined reference: {match['label']} (page {match['page']})"] = None
    for match in _CITATION.finditer(log):
        found[f"undefined citation: {match['key']} (page {match['page']})"] = None
    for match in _MISSING.finditer(log):
        found[f"no glyph for {match['char']} (U+{match['code']}) in {match['font'].strip()}"] = None
    for line in log.splitlines():
        if line.startswith("! "):
            found[f"LaTeX error: {line[2:].strip()}"] = None
    return list(found)


@dataclass(frozen=True)
class Compiled:
    """A compiled PDF: where it is, its pages, and how long latexmk took in how many XeLaTeX runs."""

    path: Path
    pages: int
    seconds: float
    runs: int


def compile_pdf(latex_dir: Path, *, name: str = TEX_NAME, timeout: int = 1800) -> Compiled:
    """Run latexmk (Sphinx's Makefile) on ``latex_dir/<name>.tex``.

    Raises
    ------
    RuntimeError
        If latexmk fails or the log reports a problem (see :func:`problems`), with the log's lines.
    """
    tex = latex_dir / f"{name}.tex"
    if not tex.is_file():
        raise RuntimeError(f"Expected the LaTeX builder's {tex}, got no file.")
    for tool in ("latexmk", "xelatex", "xindy"):
        if shutil.which(tool) is None:
            raise RuntimeError(f"Expected {tool} on PATH (TeX Live: make pdfdeps), got none.")
    # an index sorted by an earlier run with other settings (makeindex's hyperref mark-up) can stop the
    # first XeLaTeX run: xindy writes it afresh after that run anyway
    (latex_dir / f"{name}.ind").unlink(missing_ok=True)
    env = dict(os.environ, LATEXOPTS="-interaction=nonstopmode -halt-on-error")
    start = time.perf_counter()
    run = subprocess.run(["make", "-C", str(latex_dir), f"{name}.pdf", "LATEXMKOPTS=-silent"],
                         env=env, capture_output=True, text=True, timeout=timeout)
    seconds = time.perf_counter() - start
    log_path = latex_dir / f"{name}.log"
    log = log_path.read_text(encoding="utf-8", errors="replace") if log_path.is_file() else ""
    found = problems(log)
    if run.returncode != 0 or found:
        tail = "\n".join((run.stdout + run.stderr).splitlines()[-30:])
        listed = "\n  ".join(found) if found else "(none in the log)"
        raise RuntimeError(f"The PDF {latex_dir / name}.pdf did not build cleanly (latexmk exit {run.returncode}); "
                           f"problems:\n  {listed}\nlatexmk's last lines:\n{tail}\nThe log: {log_path}")
    pages = re.search(r"Output written on .*?\((\d+) pages?", log)
    runs = len(re.findall(r"Run number \d+ of rule '(?:pdf|xe)?latex'", run.stdout + run.stderr))
    return Compiled(latex_dir / f"{name}.pdf", int(pages[1]) if pages else 0, seconds, runs)
