"""The PDF editions (``make pdf``): built, complete, numbered as the website, solutions only in the lecturer's.

What each PDF must hold is read from the built website, not written here: every numbered box (theorem,
proposition, lemma, definition, exercise ...) with its number and title, every figure's and every
equation's number, every machine check of the theorem ledger by its title, every picture; the lecturer's
PDF every solution (its title and its prose), the student's none of them. And no "??" (an undefined
reference) or "[?]" (an undefined citation), a page count and size within the budget below.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from html import unescape
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

from .conftest import languages, pdf_path, pdf_text, site_root, squeeze

pytestmark = pytest.mark.pdf

#: the budget of each PDF (the English lecturer's edition had 241 pages and 2.2 MB when it was set); the
#: Czech edition's text is longer, the student's shorter
MAX_PAGES = 330
MAX_MEGABYTES = 6.0

EDITIONS = [(language, solutions) for language in languages() for solutions in ("show", "hide")]
EDITION_IDS = [f"{language}-{'lecturer' if solutions == 'show' else 'student'}" for language, solutions in EDITIONS]


def chapter_pages(language: str) -> list[Path]:
    pages = sorted((site_root(language) / "book").glob("*.html"))
    if not pages:
        pytest.fail(f"Expected the website's pages in {site_root(language) / 'book'}, got none: run make book.")
    return pages


def soup(path: Path) -> BeautifulSoup:
    return BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")


def text_pieces(element) -> list[str]:
    """The text of an element of the website between its formulas (whose TeX the PDF shows typeset)."""
    for math in element.select("span.math"):
        math.replace_with("\x00")
    text = re.sub(r"\\\(.*?\\\)", "\x00", element.get_text(" "))
    return [" ".join(piece.split()) for piece in text.split("\x00") if piece.strip()]


def shown(elements, solutions_shown: str) -> list:
    """The elements an edition prints: the student's leaves out what is inside a solution."""
    return [e for e in elements if solutions_shown == "show" or e.find_parent("div", class_="solution") is None]


def numbered_titles(language: str, solutions_shown: str = "show") -> list[list[str]]:
    """Every numbered box of the website: "Theorem 1.2 (Gimbal lock)", "Exercise 3.1 (Warm-up)", ... as the
    pieces of its title between formulas (whose TeX the PDF shows typeset)."""
    titles = []
    for page in chapter_pages(language):
        for title in shown(soup(page).select("p.admonition-title"), solutions_shown):
            if title.find("span", class_="caption-number") is None:
                continue
            titles.append(text_pieces(title))
    return titles


def solutions(language: str) -> list[tuple[str, str]]:
    """Every solution of the lecturer's website: (its title, the longest stretch of its prose)."""
    found = []
    for page in chapter_pages(language):
        for box in soup(page).select("div.solution"):
            title = " ".join(box.select_one("p.admonition-title").get_text(" ").split())
            for math in box.select("span.math, div.math, div.cell, pre, code"):
                math.replace_with("\n")
            prose = max((piece for p in box.select("p:not(.admonition-title)")
                         for piece in re.split(r"\n+", p.get_text())), key=lambda s: len(squeeze(s)), default="")
            found.append((title, prose))
    return found


@pytest.mark.parametrize(("language", "solutions_shown"), EDITIONS, ids=EDITION_IDS)
def test_the_pdf_is_built_within_its_budget(language, solutions_shown):
    path = pdf_path(language, solutions_shown)
    text = pdf_text(path)
    pages = text.count("\f")
    megabytes = path.stat().st_size / 1e6
    assert 20 < pages <= MAX_PAGES, f"{path.name}: {pages} pages, expected more than 20 and at most {MAX_PAGES}"
    assert megabytes <= MAX_MEGABYTES, f"{path.name}: {megabytes:.1f} MB, expected at most {MAX_MEGABYTES} MB"


@pytest.mark.parametrize(("language", "solutions_shown"), EDITIONS, ids=EDITION_IDS)
def test_no_undefined_reference_or_citation(language, solutions_shown):
    text = pdf_text(pdf_path(language, solutions_shown))
    for hole in ("??", "[?]"):
        where = [m.start() for m in re.finditer(re.escape(hole), text)]
        assert not where, (f"{hole!r} in {pdf_path(language, solutions_shown).name}: "
                           + "; ".join(repr(text[max(0, i - 60):i + 20]) for i in where[:5]))


@pytest.mark.parametrize(("language", "solutions_shown"), EDITIONS, ids=EDITION_IDS)
def test_every_numbered_box_of_the_website_is_in_the_pdf_with_its_number(language, solutions_shown):
    titles = numbered_titles(language, solutions_shown)
    assert len(titles) > 30, f"expected the website's theorems and exercises, got {titles}"
    text = squeeze(pdf_text(pdf_path(language, solutions_shown)))
    missing = [" … ".join(pieces) for pieces in titles if not all(squeeze(p) in text for p in pieces)]
    assert not missing, f"not in {pdf_path(language, solutions_shown).name}: {missing}"


@pytest.mark.parametrize(("language", "solutions_shown"), EDITIONS, ids=EDITION_IDS)
def test_every_figure_and_equation_number_and_picture_is_in_the_pdf(language, solutions_shown):
    figures, equations, pictures = [], [], 0
    for page in chapter_pages(language):
        html = soup(page)
        figures += [" ".join(n.get_text().split())
                    for n in shown(html.select("figcaption span.caption-number"), solutions_shown)]
        equations += [n.get_text().strip(" #¶") for n in shown(html.select("span.eqno"), solutions_shown)]
        pictures += len(shown(html.select("figure img, div.cell_output img"), solutions_shown))
    path = pdf_path(language, solutions_shown)
    text = " ".join(pdf_text(path).split())
    assert figures and equations
    missing = [f for f in figures if f not in text] + [e for e in equations if e not in text]
    assert not missing, f"not in {path.name}: {missing}"
    if shutil.which("pdfimages"):
        listed = subprocess.run(["pdfimages", "-list", str(path)], capture_output=True, text=True, check=True)
        images = sum(1 for line in listed.stdout.splitlines()[2:] if line.split()[2:3] == ["image"])
        assert images >= pictures, f"{path.name} holds {images} pictures, the website {pictures}"


@pytest.mark.parametrize(("language", "solutions_shown"), EDITIONS, ids=EDITION_IDS)
def test_every_machine_check_of_the_website_is_in_the_pdf(language, solutions_shown):
    names = []
    for page in chapter_pages(language):
        names += [text_pieces(n) for n in shown(soup(page).select(".quatbook-badge-name"), solutions_shown)]
    assert names, "expected the theorem ledger's badges on the website"
    text = squeeze(pdf_text(pdf_path(language, solutions_shown)))
    missing = [" … ".join(pieces) for pieces in names if not all(squeeze(p) in text for p in pieces)]
    assert not missing, f"machine checks not in {pdf_path(language, solutions_shown).name}: {missing}"


@pytest.mark.parametrize("language", languages())
def test_the_lecturers_pdf_has_every_solution_and_the_students_none(language):
    found = solutions(language)
    assert len(found) > 20, f"expected the website's solutions, got {len(found)}"
    lecturer = squeeze(pdf_text(pdf_path(language, "show")))
    student = squeeze(pdf_text(pdf_path(language, "hide")))
    for title, prose in found:
        assert squeeze(title) in lecturer, f"{title!r} not in the lecturer's PDF"
        assert squeeze(title) not in student, f"{title!r} in the student's PDF"
        if len(squeeze(prose)) >= 30:
            assert squeeze(prose) in lecturer, f"the prose of {title!r} ({prose!r}) not in the lecturer's PDF"
            assert squeeze(prose) not in student, f"the prose of {title!r} ({prose!r}) in the student's PDF"
    # the solution cells: each calls its checker on `solution`; an answer cell has `answer`
    assert "(solution).require()" in pdf_text(pdf_path(language, "show"))
    assert "(solution)" not in pdf_text(pdf_path(language, "hide"))
    assert "answer" in pdf_text(pdf_path(language, "hide"))


@pytest.mark.parametrize("language", languages())
def test_a_page_with_a_scene_renders_with_its_picture(language, tmp_path):
    """Render the page of the first figure with pdftoppm: not blank, and its picture is not white either
    (it was looked at when this test was written: the gimbal of Fig. 1.1, the caption below it)."""
    from PIL import Image

    path = pdf_path(language, "hide")
    pages = pdf_text(path).split("\f")
    first = next(i for i, page in enumerate(pages) if re.search(r"(Fig\.|Obr\.) 1\.1", page)) + 1
    if shutil.which("pdftoppm") is None:
        pytest.fail("Expected pdftoppm (poppler-utils), got none on PATH.")
    subprocess.run(["pdftoppm", "-r", "50", "-png", "-f", str(first), "-l", str(first), str(path),
                    str(tmp_path / "page")], check=True)
    image = Image.open(next(tmp_path.glob("page*.png"))).convert("L")
    dark = sum(image.histogram()[:200]) / (image.width * image.height)  # pixels darker than 200 of 255
    assert dark > 0.05, f"page {first} of {path.name} is nearly blank ({dark:.1%} dark pixels)"


@pytest.mark.parametrize("language", languages())
def test_every_page_of_the_site_links_both_pdfs_which_it_holds(language):
    """The lecturer's site (make book after make pdf) links its edition's two PDFs from every chapter's
    sidebar, and holds them in its pdf/ folder, the same files as _build/pdf."""
    for page in chapter_pages(language):
        links = {a["href"] for a in soup(page).select("nav.quatbook-pdf-links a[href]")}
        expected = {f"../pdf/{pdf_path(language, s).name}" for s in ("show", "hide")}
        assert links == expected, f"{page}: links {sorted(links)}, expected {sorted(expected)}"
    for solutions_shown in ("show", "hide"):
        held = site_root(language) / "pdf" / pdf_path(language, solutions_shown).name
        assert held.is_file(), f"expected the site to hold {held}, got no file"
        assert held.read_bytes() == pdf_path(language, solutions_shown).read_bytes(), f"{held} is not the built PDF"

