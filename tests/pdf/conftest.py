"""Fixtures for the PDF editions' tests (marker ``pdf``; ``make test-pdf`` builds the PDFs first).

The PDFs are read from ``_build/pdf`` (``make pdf``), or from ``DIR/pdf`` when ``QUATBOOK_SITE`` names a site
``DIR/html`` built with ``tools/build_book.py --output DIR``. The website next to them (``_build/html``) is
what the PDFs are compared with: its theorem and exercise titles, its numbers, its solutions.

The English PDFs are always expected; the Czech ones when the site has the Czech edition (``cs/``). After the
tests, the terminal summary lists every PDF's pages, size and build time (written by ``tools/build_book.py``
beside each PDF as ``<name>.json``).
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
PDFS = SITE.parent / "pdf"


def languages() -> list[str]:
    """The editions whose PDFs are expected: English, and Czech when the site has its Czech edition."""
    return ["en"] + (["cs"] if (SITE / "cs" / "book").is_dir() else [])


def pdf_path(language: str, solutions: str) -> Path:
    return PDFS / f"quatbook-{language}{'-student' if solutions == 'hide' else ''}.pdf"


def site_root(language: str) -> Path:
    return SITE if language == "en" else SITE / language


@functools.lru_cache(maxsize=None)
def pdf_text(path: Path) -> str:
    """The PDF's text as ``pdftotext -raw`` reads it: in the order it was typeset (the default reading
    order moves a line beside a tall matrix), pages separated by form feeds."""
    if shutil.which("pdftotext") is None:
        pytest.fail("Expected pdftotext (poppler-utils; make pdfdeps installs it), got none on PATH.")
    if not path.is_file():
        pytest.fail(f"Expected the PDF {path}, got no file: run make pdf.")
    run = subprocess.run(["pdftotext", "-raw", "-enc", "UTF-8", str(path), "-"], capture_output=True, text=True,
                         check=True)
    return run.stdout


def squeeze(text: str) -> str:
    """Letters and digits only, lower case: what survives line breaks, hyphenation and ligatures.

    >>> squeeze("Theorem 1.2 (The Jacobian of the Euler-\\nangle map)")
    'theorem12thejacobianoftheeuleranglemap'
    """
    return "".join(ch for ch in text.casefold() if ch.isalnum())


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    reports = sorted(PDFS.glob("quatbook-*.json")) if PDFS.is_dir() else []
    if not reports:
        return
    terminalreporter.section("PDF editions")
    for report in reports:
        data = json.loads(report.read_text(encoding="utf-8"))
        terminalreporter.write_line(
            f"{data['file']}: {data['pages']} pages, {data['bytes'] / 1e6:.1f} MB; built in "
            f"{data['sphinx_seconds']:.0f} s (Sphinx's LaTeX) + {data['latexmk_seconds']:.0f} s "
            f"(latexmk, {data['runs']} XeLaTeX runs)")
