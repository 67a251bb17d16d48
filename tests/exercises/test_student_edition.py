"""The student edition: with the solutions hidden no solution text is in the built site.

The fixture uses the book's own notebook converter (book/_ext/quatbook_notebooks.py) for the download.

Builds the fixture book tests/fixtures/exercises_book (strict, ``-W``): with the solutions shown every
solution marker is in the page; with them hidden none is anywhere in the output (HTML, search index, the
copied sources and the download notebook), while the exercises and the text around them remain. Hidden
either by sphinx-exercise's ``hide_solutions`` (as the pages are read) or by the book's
``quatbook_solutions = "hide"`` (as they are written: the student edition written from the lecturer's
environment, reading no page again, and the lecturer's written back from it).
"""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from quatbook.exercises.sphinxext import strip_solutions_markdown

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests" / "fixtures" / "exercises_book"
JUPYTER_BOOK = Path(sys.executable).with_name("jupyter-book")
SOLUTION_MARKERS = ["SOLUTION-PROSE-GATED", "SOLUTION-CODE-GATED", "SOLUTION-OUTPUT-GATED", "SOLUTION-PROSE-PLAIN"]
HINT_MARKERS = ["HINT-ONE-GATED", "HINT-TWO-GATED"]
KEPT_MARKERS = ["EXERCISE-TEXT-GATED", "EXERCISE-TEXT-PLAIN", "AFTER-SOLUTION-TEXT", "CLOSING-TEXT"] + HINT_MARKERS


#: the two ways to hide the solutions: the config line each sets
HIDING = {"hide_solutions": ("hide_solutions: false", "hide_solutions: true"),
          "quatbook_solutions": ("quatbook_solutions: show", "quatbook_solutions: hide")}


def _build(tmp_path, hide, append="", expect_ok=True, setting="hide_solutions", log=None):
    book = tmp_path / "book"
    if not book.exists():
        shutil.copytree(FIXTURE, book)
    if append:
        chapter = book / "chapter.md"
        chapter.write_text(chapter.read_text() + append)
    (book / "_ext").mkdir(exist_ok=True)
    shutil.copy(ROOT / "book" / "_ext" / "quatbook_notebooks.py", book / "_ext")  # the download notebooks
    config = book / "_config.yml"
    text = (FIXTURE / "_config.yml").read_text()
    shown, hidden = HIDING[setting]
    assert shown in text
    config.write_text(text.replace(shown, hidden) if hide else text)
    result = subprocess.run(
        [str(JUPYTER_BOOK), "build", str(book), "--path-output", str(tmp_path / "out"), "-W", "-n", "--keep-going"],
        capture_output=True, text=True, timeout=600,
    )
    if log is not None:
        log.append(re.sub(r"\x1b\[[0-9;]*m", "", result.stdout + result.stderr))  # without the colours
    if not expect_ok:
        return result
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return tmp_path / "out" / "_build" / "html"


def _site_text(html):
    return {path: path.read_text(encoding="utf-8", errors="replace") for path in html.rglob("*")
            if path.is_file() and path.suffix in {".html", ".js", ".md", ".ipynb", ".txt"}}


def _assert_lecturer_edition(html):
    """Every solution in the page and in the download notebook, the exercises and the hints too."""
    page = (html / "chapter.html").read_text()
    for marker in SOLUTION_MARKERS + KEPT_MARKERS:
        assert marker in page, marker
    notebook = json.loads((html / "_sources" / "chapter.ipynb").read_text())
    solutions = ["".join(cell["source"]) for cell in notebook["cells"] if "solution" in cell["metadata"].get("tags", [])]
    assert any("SOLUTION-CODE-GATED" in source for source in solutions)  # tagged (and collapsed)
    assert any("SOLUTION-PROSE-PLAIN" in source for source in solutions)
    assert not any("EXERCISE-TEXT-GATED" in source for source in solutions)
    assert "✔ Correct" in page
    _assert_ladder(page)
    assert page.index("HINT-TWO-GATED") < page.index("SOLUTION-PROSE-GATED")
    _assert_notebook_ladder(notebook, solutions=True)


def _assert_ladder(page):
    """Hint 1, then hint 2, each in its own closed <details> (opened on request), in that order."""
    ladder = re.findall(r'<details class="quatbook-hint"[^>]*data-exercise="ex-fixture-gated"[^>]*>'
                        r'<summary>(Hint \d)</summary>(.*?)</details>', page, re.S)
    assert [summary for summary, _ in ladder] == ["Hint 1", "Hint 2"]
    assert "HINT-ONE-GATED" in ladder[0][1] and "HINT-TWO-GATED" in ladder[1][1]
    assert not re.search(r'<details class="quatbook-hint"[^>]*\bopen\b', page)


def _level(cell):
    """The level of a Markdown cell's highest heading, as JupyterLab reads it (code blocks skipped)."""
    if cell["cell_type"] != "markdown":
        return None
    text = re.sub(r"^(`{3,}|~{3,}).*?^\1", "", "".join(cell["source"]), flags=re.M | re.S)
    levels = [len(m.group(1)) for m in re.finditer(r"^(#{1,6})\s", text, re.M)]
    return min(levels) if levels else None


def _folded(cells):
    """What JupyterLab shows of the saved notebook: for each cell, the collapsed heading that hides it
    (a heading saved with jp-MarkdownHeadingCollapsed hides the cells below it up to the next heading of
    its level or higher), or None if the cell is shown."""
    hidden_by, out = None, []
    for cell in cells:
        level = _level(cell)
        if hidden_by is not None and level is not None and level <= hidden_by[1]:
            hidden_by = None
        out.append(hidden_by and hidden_by[0])
        if hidden_by is None and level is not None and cell["metadata"].get("jp-MarkdownHeadingCollapsed"):
            hidden_by = ("".join(cell["source"]).strip(), level)
    return out


def _assert_notebook_ladder(notebook, solutions):
    """In the download notebook each rung opens on request, as on the website.

    Each hint and the solution is a heading saved collapsed ("###### Hint 1", "###### Hint 2",
    "###### Solution to Exercise 1"), for JupyterLab / Notebook 7 and classic Notebook's extension; the
    rung's text (math kept as TeX) is hidden under its heading and nothing else is; the solution's code
    cells are collapsed themselves too (for renderers without collapsible headings). In the student
    edition the hints stay and no solution is there.
    """
    cells = notebook["cells"]
    folded = _folded(cells)
    headings = ["".join(c["source"]) for c in cells if c["metadata"].get("jp-MarkdownHeadingCollapsed")]
    for c in cells:
        if c["metadata"].get("jp-MarkdownHeadingCollapsed"):
            assert c["metadata"]["heading_collapsed"] is True and _level(c) == 6
    expected = ["###### Hint 1", "###### Hint 2"] + (
        ["###### Solution to Exercise 1", "###### Solution to Exercise 2"] if solutions else [])
    assert headings == expected
    for cell, by in zip(cells, folded):
        text = "".join(cell["source"])
        rung = {"hint", "solution"} & set(cell["metadata"].get("tags", []))
        for marker in HINT_MARKERS + SOLUTION_MARKERS:
            if marker in text:
                assert by is not None, (marker, "shown: not under a collapsed heading")
        if by is not None:
            assert rung, ("a cell that is not a rung is folded under", by, text[:80])
            assert by == {"hint": "###### Hint 1" if "HINT-ONE" in text else "###### Hint 2"}.get(
                "hint" if "HINT-" in text else None, by)
        elif rung:
            assert cell["metadata"].get("jp-MarkdownHeadingCollapsed"), ("a rung's cell shown", text[:80])
    shown = "".join("".join(c["source"]) for c, by in zip(cells, folded) if by is None)
    for marker in KEPT_MARKERS:
        if marker not in HINT_MARKERS:
            assert marker in shown, marker
    assert r"q = (\cos\alpha, \mathbf n\sin\alpha)" in "".join(
        "".join(c["source"]) for c, by in zip(cells, folded) if by == "###### Hint 1")  # TeX for MathJax
    code = [c for c in cells if c["cell_type"] == "code" and "solution" in c["metadata"].get("tags", [])]
    if not solutions:
        assert code == [] and not any("solution" in c["metadata"].get("tags", []) for c in cells)
        return
    assert code and all(c["metadata"]["jupyter"] == {"source_hidden": True, "outputs_hidden": True} for c in code)
    assert any("SOLUTION-CODE-GATED" in "".join(c["source"]) for c in code)
    gated = [by for c, by in zip(cells, folded) if "SOLUTION-PROSE-GATED" in "".join(c["source"])]
    assert gated == ["###### Solution to Exercise 1"]


@pytest.mark.book
def test_student_edition_hidden_as_read_has_no_solution_anywhere(tmp_path):
    """sphinx-exercise's hide_solutions, which acts as the pages are read."""
    _assert_student_edition(_build(tmp_path, hide=True, setting="hide_solutions"))


@pytest.mark.book
def test_each_edition_is_written_whole_from_the_others_environment(tmp_path):
    """The lecturer's edition, then quatbook_solutions = "hide" in the same build directory, then back: each
    time the edition is whole (every solution shown, or none anywhere), and the switches read no page (nor
    execute one) but write every page again."""
    logs = []
    _assert_lecturer_edition(_build(tmp_path, hide=False, setting="quatbook_solutions", log=logs))
    _assert_student_edition(_build(tmp_path, hide=True, setting="quatbook_solutions", log=logs))
    html = _build(tmp_path, hide=False, setting="quatbook_solutions", log=logs)
    _assert_lecturer_edition(html)
    assert "SOLUTION-PROSE-GATED" in (html / "_sources" / "chapter.md").read_text()
    reading = [re.search(r"updating environment: (?:\[[^]]*\] )?(\d+) added, (\d+) changed", log) for log in logs]
    assert all(reading), [log[-2000:] for log in logs]
    assert int(reading[0].group(1)) > 0  # the first build reads the pages
    assert [m.groups() for m in reading[1:]] == [("0", "0"), ("0", "0")]  # the others only write them
    assert all(re.search(r"writing output\.\.\. .*chapter", log, re.S) for log in logs)


def _assert_student_edition(html):
    site = _site_text(html)
    leaks = {str(path.relative_to(html)): marker for path, text in site.items()
             for marker in SOLUTION_MARKERS if marker in text}
    assert leaks == {}
    notebook = json.loads(site[html / "_sources" / "chapter.ipynb"])  # the download notebook: stripped, valid
    sources = "".join("".join(cell["source"]) for cell in notebook["cells"])
    assert "EXERCISE-TEXT-GATED" in sources and "ex.check_quaternion_of_turn(answer)" in sources
    page = site[html / "chapter.html"]
    for marker in KEPT_MARKERS:
        assert marker in page, marker
    assert not re.search(r'class="[^"]*\bsolution\b', page)
    assert "Not answered yet" in page  # the starter and checker cells stay in the student edition
    _assert_ladder(page)  # the hints stay, the solution goes
    assert "HINT-TWO-GATED" in sources  # and in the download notebook
    _assert_notebook_ladder(notebook, solutions=False)


@pytest.mark.book
def test_a_hint_after_its_solution_or_for_no_exercise_fails_the_strict_build(tmp_path):
    late = "\n````{exercise-hint} ex-fixture-gated\nToo late.\n````\n"
    stray = "\n````{exercise-hint} ex-no-such-exercise\nFor nothing.\n````\n"
    result = _build(tmp_path, hide=False, append=late + stray, expect_ok=False)
    log = result.stdout + result.stderr
    assert result.returncode != 0
    assert "a hint for 'ex-fixture-gated' after its solution" in log
    assert "expected the label of an exercise above, got 'ex-no-such-exercise'" in log


def test_strip_solutions_markdown_keeps_the_exercises():
    text = (FIXTURE / "chapter.md").read_text()
    stripped = strip_solutions_markdown(text)
    for marker in SOLUTION_MARKERS:
        assert marker not in stripped
    for marker in KEPT_MARKERS:
        assert marker in stripped
    assert "check_quaternion_of_turn(answer)\n" in stripped
