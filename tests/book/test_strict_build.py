"""The book build is strict: a failing cell, a broken reference or a missing citation fails it.

Each test builds a tiny book from ``tests/fixtures/strict_book`` with the project's own ``_config.yml``
(so the test checks the configuration the real book uses), injects one fault, and asserts that the build
fails and names the cause. The same fixture without a fault must build.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests" / "fixtures" / "strict_book"

pytestmark = pytest.mark.book


def make_book(tmp_path):
    """Copy the fixture book and the project's build configuration into ``tmp_path``."""
    book = tmp_path / "book_root"
    shutil.copytree(FIXTURE, book)
    shutil.copy(ROOT / "_config.yml", book / "_config.yml")
    shutil.copy(ROOT / "book" / "references.bib", book / "book" / "references.bib")
    shutil.copytree(ROOT / "book" / "_ext", book / "book" / "_ext")
    (book / "book" / "_static").mkdir()
    shutil.copy(ROOT / "book" / "_static" / "quatbook.css", book / "book" / "_static")
    return book


def build(book):
    """Build ``book`` with the project's build script; return (exit status, combined output)."""
    run = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "build_book.py"), "--root", str(book)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    return run.returncode, run.stdout + run.stderr


def append(path, text):
    path.write_text(path.read_text() + text)


def test_build_fixture_without_fault_succeeds(tmp_path):
    book = make_book(tmp_path)
    status, output = build(book)
    assert status == 0, output
    html = (book / "_build" / "html" / "book" / "intro.html").read_text()
    assert "42" in html
    assert "Theorem" in (book / "_build" / "html" / "book" / "chapter.html").read_text()


def test_build_fails_on_failing_cell(tmp_path):
    book = make_book(tmp_path)
    append(
        book / "book" / "chapter.md",
        '\n```{code-cell} ipython3\nraise RuntimeError("deliberate fixture failure")\n```\n',
    )
    status, output = build(book)
    assert status != 0
    assert "deliberate fixture failure" in output
    assert "chapter.md" in output


def test_build_fails_on_failed_assertion(tmp_path):
    book = make_book(tmp_path)
    append(book / "book" / "chapter.md", "\n```{code-cell} ipython3\nassert 1 + 1 == 3, 'arithmetic'\n```\n")
    status, output = build(book)
    assert status != 0
    assert "AssertionError" in output


def test_build_fails_on_broken_reference(tmp_path):
    book = make_book(tmp_path)
    append(book / "book" / "chapter.md", "\nSee {ref}`no-such-label` and {prf:ref}`thm-no-such`.\n")
    status, output = build(book)
    assert status != 0
    assert "no-such-label" in output
    assert "thm-no-such" in output


def test_build_fails_on_missing_citation(tmp_path):
    book = make_book(tmp_path)
    append(book / "book" / "chapter.md", "\nAs shown by {cite}`nosuchauthor2099`.\n")
    status, output = build(book)
    assert status != 0
    assert "nosuchauthor2099" in output


def test_build_fails_on_cell_writing_to_stderr(tmp_path):
    """A warning printed by a cell (e.g. VTK's X-server complaint) must not end up in a page."""
    book = make_book(tmp_path)
    append(
        book / "book" / "chapter.md",
        '\n```{code-cell} ipython3\nimport sys\nprint("stray warning", file=sys.stderr)\n```\n',
    )
    status, output = build(book)
    assert status != 0
    assert "stderr" in output.lower()
