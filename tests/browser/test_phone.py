"""The site on a phone (390 px wide) and on paper, as a reader uses it.

- The navigation menu opens when its button is tapped, and a link in it leads to that chapter; on a
  desktop the same button collapses the sidebar and brings it back. (With pydata-sphinx-theme 0.17.1 the
  theme's script bound to a hidden copy of the button and neither worked: issue #2451 upstream; the book
  renders no top navbar, so the visible button is the only one.)
- On every page at 390 px: the page does not scroll sideways, no word is broken inside a table cell, and
  every code cell and output either fits (wraps) or scrolls inside its own box.
- Every explorable, opened at 390 px, has all its controls whole inside the page.
- Printed, the solutions that the site folds away ("Click to show") are open, without the button; the
  student edition has no solution to print.

Each check is a function run in the page; each is also run where it must fail (its negative twin): a
button whose listeners are gone, a synthetic page with a wide element, a split word, a code line that
pushes the page, the screen (not print) rendering of a folded solution.
"""

from __future__ import annotations

import functools
import os
import re
import shutil
import subprocess
import sys
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from quatbook.scenes import SCENES

from .conftest import WAIT_TIMEOUT_MS, PageRecorder

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.browser

CHAPTER = "book/rotation.html"
#: a chapter linked from the menu
MENU_TARGET = "book/algebra.html"
PHONE = {"width": 390, "height": 844}
SETTLE_MS = 2_000

MENU_IS_OPEN = """() => {
  const dialog = document.getElementById('pst-primary-sidebar-modal');
  if (!dialog || !dialog.open) return false;
  const box = dialog.getBoundingClientRect();
  const link = dialog.querySelector('nav.bd-docs-nav a.reference');
  return box.width > 100 && box.height > 100 && !!link && link.getBoundingClientRect().width > 0;
}"""

SIDEBAR_IS_SHOWN = """() => {
  const sidebar = document.getElementById('pst-primary-sidebar');
  const style = getComputedStyle(sidebar);
  return style.visibility !== 'hidden' && sidebar.getBoundingClientRect().right > 10;
}"""

#: how far the page scrolls sideways (0 when it fits the viewport)
SIDEWAYS = "() => document.documentElement.scrollWidth - window.innerWidth"

#: words broken across two lines inside a table cell; a word may break after a hyphen or a slash
SPLIT_WORDS_IN_TABLES = r"""() => {
  const split = [];
  for (const cell of document.querySelectorAll('article td, article th')) {
    const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT, {acceptNode: node =>
      node.parentElement.closest('mjx-container, script, style') ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT});
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const pieces = /[^\s\-\/\u2010-\u2014]{2,}[\-\/\u2010-\u2014]?/g;
      for (let m = pieces.exec(node.data); m; m = pieces.exec(node.data)) {
        const range = document.createRange();
        range.setStart(node, m.index);
        range.setEnd(node, m.index + m[0].length);
        const tops = new Set(Array.from(range.getClientRects()).filter(r => r.width > 0).map(r => Math.round(r.top)));
        if (tops.size > 1) split.push(m[0]);
      }
    }
  }
  return split;
}"""

#: code cells and outputs that neither fit nor scroll in their own box, or that reach past the viewport
CODE_THAT_PUSHES = """() => Array.from(document.querySelectorAll(
    'article div.highlight pre, article div.cell_output pre, article .output pre'))
  .filter(pre => pre.getClientRects().length > 0)
  .map(pre => {
    const style = getComputedStyle(pre);
    const fits = pre.scrollWidth <= pre.clientWidth + 1;
    const scrolls = ['auto', 'scroll'].includes(style.overflowX);
    const right = pre.getBoundingClientRect().right;
    return {code: pre.textContent.trim().slice(0, 60), fits, scrolls, right: Math.round(right)};
  })
  .filter(c => !(c.fits || c.scrolls) || c.right > window.innerWidth + 1)"""

#: typeset formulas of the page that a box with overflow hidden or clip cuts off at the side (the theme
#: gives span.math overflow: hidden; a formula wider than a phone's column must scroll instead)
FORMULAS_CUT_OFF = """() => {
  const out = [];
  for (const math of document.querySelectorAll('article mjx-container')) {
    let r = math.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    if (math.closest('caption')) continue;  // a ledger table's caption is for screen readers only
    for (let box = math.parentElement; box && box.tagName !== 'ARTICLE'; box = box.parentElement) {
      const b = box.getBoundingClientRect(), overflow = getComputedStyle(box).overflowX;
      if (['hidden', 'clip'].includes(overflow) && (r.left < b.left - 1 || r.right > b.right + 1)) {
        out.push({tex: (math.parentElement.textContent || '').slice(0, 60),
                  formula: [Math.round(r.left), Math.round(r.right)], box: [Math.round(b.left), Math.round(b.right)]});
        break;
      }
      if (['auto', 'scroll'].includes(overflow)) r = b;  // scrolled into view in its box: the box must show
    }
  }
  return out;
}"""

#: the folded solutions of the page and whether each one's content can be read
SOLUTIONS = """() => Array.from(document.querySelectorAll('.solution.admonition')).map(solution => {
  const body = solution.querySelector('.admonition-title ~ *');
  const style = getComputedStyle(body);
  const button = solution.querySelector('button.toggle-button');
  return {id: solution.id,
          readable: style.visibility === 'visible' && parseFloat(style.opacity) > 0.99
                    && body.getBoundingClientRect().height > 10,
          button: !!button && getComputedStyle(button).display !== 'none'};
})"""


def menu_opens(page) -> bool:
    """Tap the visible menu button; True when the navigation dialog opens with its links."""
    page.locator(".primary-toggle:visible").first.click()
    try:
        page.wait_for_function(MENU_IS_OPEN, timeout=SETTLE_MS)
    except Exception:  # playwright's TimeoutError: the menu did not open
        return False
    return True


def sidebar_toggles(page) -> bool:
    """Click the visible sidebar button twice; True when the sidebar hides, then shows again."""
    assert page.evaluate(SIDEBAR_IS_SHOWN), "the sidebar is not shown before the click"
    button = page.locator(".primary-toggle:visible").first
    button.click()
    try:
        page.wait_for_function(f"() => !({SIDEBAR_IS_SHOWN})()", timeout=SETTLE_MS)
    except Exception:
        return False
    button.click()
    page.wait_for_function(SIDEBAR_IS_SHOWN, timeout=SETTLE_MS)
    return True


KILL_BUTTON_LISTENERS = """() => document.querySelectorAll('.primary-toggle').forEach(
  button => button.replaceWith(button.cloneNode(true)))"""


@pytest.fixture()
def synthetic(browser):
    """A blank phone-sized page for the checks' negative twins (``page.set_content``)."""
    context = browser.new_context(viewport=PHONE)
    page = context.new_page()
    yield page
    context.close()


# -- the menu -------------------------------------------------------------------------------------
def test_menu_opens_on_a_phone_and_leads_to_a_chapter(fresh_page):
    page = fresh_page(CHAPTER, "phone").page
    assert menu_opens(page), "the menu did not open when its button was tapped"
    link = page.locator(f'#pst-primary-sidebar-modal a[href$="{MENU_TARGET.split("/")[-1]}"]').first
    title = link.inner_text().strip()
    link.click()
    page.wait_for_url(f"**/{MENU_TARGET}")
    heading = page.locator("article h1").first.inner_text().strip()
    assert heading.rstrip("#").strip() == title, f"the menu's {title!r} led to {page.url}, whose title is {heading!r}"
    assert not page.evaluate(MENU_IS_OPEN), "the menu is still open on the new page"


def test_page_contents_open_on_a_phone(fresh_page):
    """The other button of the same bug: "On this page" opens the page's table of contents."""
    page = fresh_page(CHAPTER, "phone").page
    page.locator(".secondary-toggle:visible").first.click()
    page.wait_for_function("""() => { const d = document.getElementById('pst-secondary-sidebar-modal');
        return !!d && d.open && !!d.querySelector('nav.page-toc a') }""", timeout=SETTLE_MS)


def test_a_dead_menu_button_is_reported(fresh_page):
    """The twin: the same button without the theme's listener (what 0.17.1's bug amounts to)."""
    page = fresh_page(CHAPTER, "phone").page
    page.evaluate(KILL_BUTTON_LISTENERS)
    assert not menu_opens(page)


def test_sidebar_collapses_and_returns_on_a_desktop(fresh_page):
    page = fresh_page(CHAPTER).page
    assert sidebar_toggles(page), "the sidebar did not collapse when its button was clicked"


def test_a_dead_collapse_button_is_reported(fresh_page):
    page = fresh_page(CHAPTER).page
    page.evaluate(KILL_BUTTON_LISTENERS)
    assert not sidebar_toggles(page)


# -- every page at 390 px ---------------------------------------------------------------------------
def test_page_does_not_scroll_sideways(phone_site_page):
    overflow = phone_site_page.page.evaluate(SIDEWAYS)
    assert overflow <= 1, f"{phone_site_page.rel} scrolls {overflow} px sideways at 390 px"


def test_no_word_is_split_in_a_table_cell(phone_site_page):
    split = phone_site_page.page.evaluate(SPLIT_WORDS_IN_TABLES)
    assert split == [], f"{phone_site_page.rel}: words broken inside table cells at 390 px: {split[:10]}"


def test_code_cells_wrap_or_scroll_inside_themselves(phone_site_page):
    pushing = phone_site_page.page.evaluate(CODE_THAT_PUSHES)
    assert pushing == [], f"{phone_site_page.rel}: code wider than its box and not scrolling: {pushing[:5]}"


#: the chapters with explorables (quatbook.scenes.SCENES), each opened on a phone
EXPLORABLE_PAGES = sorted({f"book/{scene.chapter}.html" for scene in SCENES.values() if scene.kind == "explorable"})

#: every control of the open explorables (sliders, their values, Play, Reset view) not whole inside the page
CONTROLS_CUT_OFF = """() => Array.from(document.querySelectorAll(
    '.quatbook-explorable-controls input, .quatbook-explorable-controls output, .quatbook-explorable-controls button'))
  .filter(e => e.offsetParent !== null)
  .filter(e => { const r = e.getBoundingClientRect();
                 return r.left < -0.5 || r.right > document.documentElement.clientWidth + 0.5; })
  .map(e => (e.closest('.quatbook-explorable').dataset.scene + ': ' + (e.textContent.trim() || e.dataset.param || e.type)))"""


@pytest.mark.parametrize("rel", EXPLORABLE_PAGES)
def test_explorable_controls_fit_a_phone(fresh_page, rel):
    """Each explorable opened at 390 px: every control lies whole inside the page (the Rodrigues figure's Play
    button sat beside its slider, 43 px past the edge, where the page does not scroll to)."""
    page = fresh_page(rel, "phone").page
    names = page.eval_on_selector_all(".quatbook-scene button.quatbook-explore",
                                      "bs => bs.map(b => b.closest('.quatbook-scene').dataset.scene)")
    assert names, f"{rel}: no explorable"
    for name in names:
        page.locator(f'.quatbook-scene[data-scene="{name}"] button.quatbook-explore').click()
        page.wait_for_selector(f'.quatbook-explorable[data-scene="{name}"][data-ready="true"]', timeout=60_000)
    cut = page.evaluate(CONTROLS_CUT_OFF)
    assert cut == [], f"{rel}: controls cut off at 390 px: {cut}"


def test_no_formula_is_cut_off(phone_site_page):
    cut = phone_site_page.page.evaluate(FORMULAS_CUT_OFF)
    assert cut == [], f"{phone_site_page.rel}: formulas cut off at 390 px: {cut[:5]}"


def test_the_phone_checks_reject_what_they_guard_against(synthetic):
    synthetic.set_content("""<article>
      <div style="width: 600px">wide</div>
      <table><tr><td style="width: 3em; word-break: break-all">Quaternionmultiplication</td></tr></table>
      <div class="highlight"><pre style="overflow: visible; white-space: pre">x = """ + "1 + " * 60 + """1</pre></div>
      <div class="highlight"><pre style="overflow-x: auto; max-width: 100%">y = """ + "2 + " * 60 + """2</pre></div>
      <p><span class="math" style="display: inline-flex; max-width: 100px; overflow: hidden"><mjx-container
        style="display: inline-block; width: 600px; flex-shrink: 0">cut</mjx-container></span></p>
      <p><span class="math" style="display: inline-flex; max-width: 100px; overflow-x: auto"><mjx-container
        style="display: inline-block; width: 600px; flex-shrink: 0">scrolls</mjx-container></span></p>
    </article>""")
    assert [c["tex"] for c in synthetic.evaluate(FORMULAS_CUT_OFF)] == ["cut"]
    assert synthetic.evaluate(SIDEWAYS) > 100
    assert synthetic.evaluate(SPLIT_WORDS_IN_TABLES) == ["Quaternionmultiplication"]
    pushing = synthetic.evaluate(CODE_THAT_PUSHES)
    assert [c["code"][:5] for c in pushing] == ["x = 1"], pushing


# -- print ------------------------------------------------------------------------------------------
def test_solutions_print_open_in_the_lecturers_edition(fresh_page):
    page = fresh_page(CHAPTER).page
    on_screen = page.evaluate(SOLUTIONS)
    assert on_screen, f"{CHAPTER} has no solution to print"
    # the twin: on screen the solutions are folded behind their button, which the same check reports
    assert not any(s["readable"] for s in on_screen) and all(s["button"] for s in on_screen), on_screen
    page.emulate_media(media="print")
    printed = page.evaluate(SOLUTIONS)
    assert [s["id"] for s in printed if not s["readable"]] == [], printed
    assert [s["id"] for s in printed if s["button"]] == [], "a 'Click to show' button is printed"


def _student_edition(site: Path, tmp_path_factory) -> Path:
    """The student edition's site: the one test_downloads builds next to the site when it is up to date,
    else a one-page student build of the chapter (reusing the site's execution cache)."""
    built = Path(os.environ.get("QUATBOOK_STUDENT_BUILD") or site.parent / "student") / "html"
    index = built / "index.html"
    if index.is_file() and index.stat().st_mtime >= (site / "index.html").stat().st_mtime:
        return built
    out = tmp_path_factory.mktemp("student-page")
    for name in (".jupyter_cache", ".quatbook-digest"):
        source = site.parent / name
        if source.is_dir():
            shutil.copytree(source, out / name)
        elif source.is_file():
            shutil.copy2(source, out / name)
    chapter = Path(CHAPTER).stem
    run = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--page", chapter,
                          "--solutions", "hide", "--output", str(out)], capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return out / "html"


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


@pytest.fixture(scope="module")
def student_page(browser, tmp_path_factory):
    """The chapter in the student edition (make book SOLUTIONS=hide), served on 127.0.0.1 and loaded."""
    site_dir = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
    if not (site_dir / "index.html").is_file():
        pytest.fail(f"No built site at {site_dir}: run `make book` first (make test does it).", pytrace=False)
    site = _student_edition(site_dir, tmp_path_factory)
    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(site)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    recorder = PageRecorder(page)
    page.errors, page.outside = recorder.page_errors, recorder.external_requests
    page.goto(f"http://127.0.0.1:{server.server_address[1]}/{CHAPTER}", wait_until="load")
    recorder.wait_until_settled(WAIT_TIMEOUT_MS)
    yield page
    context.close()
    server.shutdown()
    server.server_close()


def test_the_student_edition_prints_no_solution(student_page):
    student_page.emulate_media(media="print")
    assert student_page.evaluate(SOLUTIONS) == []
    printed = student_page.evaluate("() => document.querySelector('article').innerText")
    assert re.search(r"Exercise (\d+\.)?\d", printed), "the exercises are not printed"
    assert not re.search(r"Solution to\s*Exercise", printed), "a solution is printed in the student edition"
    assert student_page.errors == [] and student_page.outside == []
