"""The two editions in the browser: the switch between them, and each edition's own search.

(Every per-page test of this directory, errors, requests, MathJax, images, axe, weight and the phone
checks, runs on the pages of both editions: ``site_pages`` lists the Czech ones under ``cs/`` too.)
"""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.xdist_group("editions")


@pytest.mark.parametrize("viewport", ["desktop", "phone"])
def test_the_switch_leads_to_the_same_page_in_czech_and_back(fresh_page, viewport):
    page = fresh_page("book/rotation.html", viewport).page
    english_title = page.locator("article h1").first.inner_text()
    page.locator("a.quatbook-language:visible").click()
    page.wait_for_url("**/cs/book/rotation.html")
    assert page.evaluate("document.documentElement.lang") == "cs"
    czech_title = page.locator("article h1").first.inner_text()
    assert czech_title.split()[0] == english_title.split()[0] == "4.", (english_title, czech_title)
    assert "kvaternion" in czech_title.lower(), czech_title
    page.locator("a.quatbook-language:visible").click()
    page.wait_for_url("**/book/rotation.html")
    assert "/cs/" not in page.url and page.locator("article h1").first.inner_text() == english_title


def test_the_root_page_leads_to_each_edition(fresh_page):
    page = fresh_page("index.html").page
    page.get_by_role("link", name="Česky").click()
    page.wait_for_url("**/cs/book/intro.html")
    assert page.evaluate("document.documentElement.lang") == "cs"


def _results(page, query):
    """The titles of the search page's results for ``query``, once Sphinx has listed them all (it adds them
    one by one, then writes its summary; the list is taken when it has stopped growing)."""
    page.goto(page.url.split("search.html")[0] + f"search.html?q={query}")
    page.wait_for_selector("#search-results p.search-summary", state="attached", timeout=30_000)
    count, stable_since = -1, 0
    for tick in range(600):
        now = page.locator("#search-results li").count()
        if now != count:
            count, stable_since = now, tick
        elif tick - stable_since >= 25:  # 2.5 s without a new result
            break
        page.wait_for_timeout(100)
    return page.locator("#search-results li a").all_inner_texts()


@pytest.mark.parametrize(("edition", "query", "expected"), [
    ("", "quaternion", "Rotations by quaternions"),
    ("cs/", "kvaternion", "Rotace pomocí kvaternionů"),
    ("cs/", "Rodriguesova", "Rotace pomocí kvaternionů"),
])
def test_each_edition_searches_its_own_text(fresh_page, edition, query, expected):
    page = fresh_page(f"{edition}search.html").page
    titles = _results(page, query)
    assert any(expected in title for title in titles), (query, titles[:10])


def test_the_czech_search_finds_no_english_only_word(fresh_page):
    """The twin: a word only the English text has is not found in the Czech edition."""
    page = fresh_page("cs/search.html").page
    assert _results(page, "sandwiched") == []


# -- the Czech explorables ----------------------------------------------------------------------------------
def _explorables_module():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).with_name("test_explorables.py")
    spec = importlib.util.spec_from_file_location("quatbook_test_explorables", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


EXPLORE = _explorables_module()


@pytest.mark.parametrize("name", EXPLORE.EXPLORABLES)
def test_a_czech_explorable_speaks_czech_turns_and_keeps_its_labels_whole(module_page, name):
    """The Czech edition's 3D figures: their own (Czech) states and picture, Czech words, and they work (the
    explorables of one chapter, next to each other in EXPLORABLES, on one load of its page)."""
    import numpy as np

    from quatbook.i18n import translator

    scenes = translator("scenes", "cs")
    loaded = module_page("cs/" + EXPLORE._rel(name))
    page = loaded.page
    figure = EXPLORE._open(page, name)
    assert ".cs.states.json.gz" in figure.get_attribute("data-states")
    alt = figure.locator("img").get_attribute("alt")
    assert alt == scenes(EXPLORE.SCENES[name].alt) != EXPLORE.SCENES[name].alt, alt
    stage = figure.locator(".quatbook-explorable-stage").get_attribute("aria-label")
    assert not stage.startswith("Interactive 3D view"), stage
    ex = EXPLORE._explorable(name)
    first = ex.parameters[0]
    start = (first.default_index + 1) % (len(first.values) - 1)
    EXPLORE._set_by_keyboard(page, figure, first.name, start)
    page.wait_for_timeout(300)
    before = EXPLORE._main_view(figure)
    page.keyboard.press("ArrowRight")
    page.wait_for_timeout(500)
    changed = int((np.abs(EXPLORE._main_view(figure) - before).sum(axis=2) > 30).sum())
    assert changed >= EXPLORE.MIN_CHANGED_PIXELS, f"{name}: moving {first.name} changed {changed} pixels"
    assert EXPLORE._labels_cut_off(figure) == [], f"{name}: Czech labels cut off by the edge of the view"
    rec = loaded.recorder
    assert rec.external_requests == [] and rec.page_errors == [], (rec.external_requests, rec.page_errors)
