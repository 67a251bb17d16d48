"""The Czech edition beside the English one: the catalogues, the build's guard, the site's two editions.

- The catalogues (``locale/cs``, one per page) are complete: no entry untranslated or fuzzy, and each
  translation keeps its English's formulas, cross-references, citations and links (``tools/catalogues.py
  check``); the same check rejects each kind of fault in a catalogue made to have it.
- A changed English sentence cannot slip into the Czech edition as English: a fixture book, translated
  completely and then given a new English sentence, fails its strict Czech build, which names the page and
  the sentence and nothing else.
- The built site: the root page offers both editions; every page of each edition links the same page of the
  other; the Czech pages are Czech (``lang="cs"``, sphinx-proof's "Věta", nothing marked untranslated); each
  edition has its own search index; the Czech notebook downloads set the package's language.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import urljoin

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
CZECH = SITE / "cs"

pytestmark = pytest.mark.book


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


catalogues = _load("quatbook_catalogues", ROOT / "tools" / "catalogues.py")


# -- the catalogues ---------------------------------------------------------------------------------------
def test_every_catalogue_entry_is_translated_and_none_is_fuzzy():
    files = catalogues.catalogues("cs")
    pages = {p.stem for p in (ROOT / "book").glob("*.md")}
    assert {p.stem for p in files} >= pages, f"pages without a catalogue: {sorted(pages - {p.stem for p in files})}"
    found = [problem for po in files for problem in catalogues.problems(po)]
    assert found == [], f"{len(found)} problems, the first: " + "\n".join(found[:20])


def _write_po(path, entries, fuzzy=()):
    from babel.messages.catalog import Catalog
    from babel.messages.pofile import write_po

    catalog = Catalog(locale="cs")
    for english, czech in entries.items():
        catalog.add(english, czech, flags=("fuzzy",) if english in fuzzy else ())
    with path.open("wb") as handle:
        write_po(handle, catalog)
    return path


GOOD = {
    r"The norm of $pq$ is $\|p\|\,\|q\|$ ({prf:ref}`prop-norm-product`).":
        r"Norma součinu $pq$ je $\|p\|\,\|q\|$ ({prf:ref}`prop-norm-product`).",
    "See {ref}`the chapter on rotations <ch-rotation>` and [the API](api.md).":
        "Viz {ref}`kapitolu o rotacích <ch-rotation>` a [API](api.md).",
}
FAULTS = {
    "untranslated": ({**GOOD, "Overview": ""}, (), "untranslated"),
    "fuzzy": ({**GOOD, "Overview": "Přehled"}, ("Overview",), "fuzzy"),
    "formula": ({r"The norm of $pq$ is $\|p\|\,\|q\|$.": r"Norma součinu $pq$ je $\|p\|\|q\|$."}, (),
                "changes the formulas"),
    "reference": ({"As in {prf:ref}`thm-rodrigues`.": "Jako ve {prf:ref}`thm-euler-rotation`."}, (),
                  "changes the formulas, references or links"),
    "link": ({"Read [the API](api.md).": "Čtěte [API](glossary.md)."}, (), "changes the formulas, references"),
    "list": ({"16 October 1843": "16. října 1843"}, (), "starts a list"),
    "split formula": ({r"s_2\mathbf v_1)$ ({prf:ref}`prop-product-components`).":
                       r"s_2\mathbf v_1)$ ({prf:ref}`prop-product-components`)."}, (), "unpaired $"),
}


def test_the_catalogue_check_accepts_a_complete_catalogue(tmp_path):
    assert catalogues.problems(_write_po(tmp_path / "good.po", GOOD)) == []


@pytest.mark.parametrize("fault", FAULTS)
def test_the_catalogue_check_rejects_each_fault(fault, tmp_path):
    entries, fuzzy, words = FAULTS[fault]
    found = catalogues.problems(_write_po(tmp_path / f"{fault}.po", entries, fuzzy))
    assert len(found) == 1 and words in found[0], found


# -- the build's guard --------------------------------------------------------------------------------------
def _run(args, **kwargs):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, timeout=900, **kwargs)


@pytest.mark.xdist_group("czech-build")
def test_a_changed_english_sentence_fails_the_czech_build(tmp_path):
    from babel.messages.pofile import read_po, write_po

    strict = _load("quatbook_test_strict_build", ROOT / "tests" / "book" / "test_strict_build.py")
    book = strict.make_book(tmp_path)
    out = tmp_path / "out"
    extract = _run([ROOT / "tools" / "build_book.py", "--root", book, "--builder", "gettext", "--output", out])
    assert extract.returncode == 0, extract.stdout[-3000:] + extract.stderr[-3000:]
    update = _run(["-m", "sphinx_intl", "update", "-p", out / "gettext", "-l", "cs", "-d", book / "locale"])
    assert update.returncode == 0, update.stderr
    translated = 0
    for po in (book / "locale" / "cs" / "LC_MESSAGES").rglob("*.po"):
        with po.open("rb") as handle:
            catalog = read_po(handle)
        for message in catalog:
            if message.id:
                message.string = "Česky: " + message.id  # a mechanical translation: every entry done
                translated += 1
        with po.open("wb") as handle:
            write_po(handle, catalog)
    assert translated > 3
    new = "A sentence written after the catalogues were made."
    chapter = book / "book" / "chapter.md"
    chapter.write_text(chapter.read_text(encoding="utf-8") + f"\n{new}\n", encoding="utf-8")

    run = _run([ROOT / "tools" / "build_book.py", "--root", book, "--language", "cs", "--output", out])
    output = run.stdout + run.stderr
    # (Sphinx repeats each warning in its summary at the end)
    reported = sorted({line for line in output.splitlines() if "not translated into 'cs'" in line})
    assert run.returncode != 0, output[-3000:]
    assert len(reported) == 1 and "chapter.md" in reported[0] and new[:40] in reported[0], reported or output[-3000:]
    assert "Česky: " in (out / "cs" / "html" / "book" / "chapter.html").read_text(encoding="utf-8")


# -- the built site ------------------------------------------------------------------------------------------
def _pages(site: Path, skip=("cs",)):
    for page in sorted(site.rglob("*.html")):
        parts = page.relative_to(site).parts
        if parts[0] in ("_static", "_sources", "_images", *skip):
            continue
        text = page.read_text(encoding="utf-8", errors="replace")
        if len(text) < 600 and "http-equiv" in text:
            continue  # a redirect stub
        yield page, text


@pytest.fixture(scope="module")
def site():
    if not (CZECH / "book" / "intro.html").is_file():
        pytest.fail(f"No Czech edition at {CZECH}: run `make book` first (make test does it).", pytrace=False)
    return SITE


SWITCH = re.compile(r'<a class="btn quatbook-language" href="([^"]+)" hreflang="(\w+)"')


def switch_problems(page: Path, text: str, site: Path, other: str) -> list[str]:
    """The page must link the same page of the edition ``other``, and that page must exist."""
    links = SWITCH.findall(text)
    if [lang for _, lang in links] != [other]:
        return [f"{page.relative_to(site)}: language switch to {[lang for _, lang in links]}, expected [{other!r}]"]
    target = (page.parent / links[0][0]).resolve()
    edition = site / "cs" if other == "cs" else site
    here = site / "cs" if other == "en" else site
    if not target.is_file():
        return [f"{page.relative_to(site)}: the language switch leads to {links[0][0]}, which does not exist"]
    if target.relative_to(edition) != page.relative_to(here):
        return [f"{page.relative_to(site)}: the language switch leads to another page, {target.relative_to(site)}"]
    return []


def test_the_root_page_offers_both_editions(site):
    root = (site / "index.html").read_text(encoding="utf-8")
    links = re.findall(r'<a class="edition" href="([^"]+)"', root)
    assert links == ["book/intro.html", "cs/book/intro.html"], links
    assert all((site / link).is_file() for link in links)


def test_every_page_links_the_same_page_in_the_other_edition(site):
    found = [p for page, text in _pages(site) if page.name != "index.html" or "quatbook-language" in text
             for p in switch_problems(page, text, site, "cs")]
    found += [p for page, text in _pages(site / "cs", skip=()) for p in switch_problems(page, text, site, "en")]
    assert found == [], "\n".join(found[:20])


def test_the_switch_check_rejects_a_wrong_link(site):
    page = site / "book" / "euler.html"
    text = page.read_text(encoding="utf-8").replace("../cs/book/euler.html", "../cs/book/algebra.html")
    assert "another page" in switch_problems(page, text, site, "cs")[0]
    text = text.replace("../cs/book/algebra.html", "../cs/book/no-such-page.html")
    assert "does not exist" in switch_problems(page, text, site, "cs")[0]


def test_the_czech_pages_are_czech(site):
    czech = list(_pages(site / "cs", skip=()))
    assert len(czech) == len(list(_pages(site))) - 1, "the Czech edition lacks pages of the English one"  # (-1: root)
    not_czech = [page.name for page, text in czech if '<html lang="cs"' not in text]
    assert not_czech == [], not_czech
    # (a text left in English fails the Czech build itself: test_a_changed_english_sentence_fails_the_czech_build)
    rotation = (site / "cs" / "book" / "rotation.html").read_text(encoding="utf-8")
    assert "Věta" in rotation and "Cvičení" in rotation


def test_each_edition_has_its_own_search(site):
    english = (site / "searchindex.js").read_text(encoding="utf-8")
    czech = (site / "cs" / "searchindex.js").read_text(encoding="utf-8")
    assert '"kvaternion' in czech and '"quaternion' in english  # each indexes its own words
    assert "Rotace ve 3D a kvaterniony" in czech  # the Czech edition's own title
    language_data = (site / "cs" / "_static" / "language_data.js").read_text(encoding="utf-8")
    assert "unstemmed" in language_data, "the Czech search stems with another language's stemmer"


def test_the_czech_notebooks_set_the_language_and_speak_czech(site):
    notebook = json.loads((site / "cs" / "_sources" / "book" / "rotation.ipynb").read_text(encoding="utf-8"))
    first = "".join(notebook["cells"][0]["source"])
    assert 'set_language("cs")' in first and "/cs/wheels/" in first, first
    assert notebook["metadata"]["quatbook"]["language"] == "cs"
    markdown = " ".join("".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "markdown")
    assert "**Věta" in markdown and "kvaternion" in markdown
    english = json.loads((site / "_sources" / "book" / "rotation.ipynb").read_text(encoding="utf-8"))
    assert "set_language" not in "".join(english["cells"][0]["source"])


CAPTION = re.compile(r'<span class="caption-text">(.*?)</span>', re.S)


def untranslated_captions(english: str, czech: str) -> list[str]:
    """The captions of a Czech page that are its English page's, word for word."""
    return [c for c in CAPTION.findall(czech) if c.strip() and c in CAPTION.findall(english)]


def test_every_figure_caption_is_czech(site):
    found = {}
    for page, text in _pages(site / "cs", skip=()):
        english = site / page.relative_to(site / "cs")
        if english.is_file():
            same = untranslated_captions(english.read_text(encoding="utf-8"), text)
            if same:
                found[page.name] = same[:2]
    assert found == {}, found
    rotation = (site / "book" / "rotation.html").read_text(encoding="utf-8")
    assert untranslated_captions(rotation, rotation)  # the twin: an English caption on a "Czech" page
