"""Every page of the built site, opened in Chromium as a reader would.

The pages are found in the build, so a new chapter is covered without a new test. For each page: no
page or console error, no request to another host, MathJax typesets without errors, every image loads
and has alt text, axe-core finds no serious or critical accessibility violation (WCAG 2.1 AA), and what
it loads stays within its weight budget. Each page is loaded once (the ``site_page`` fixture of ``conftest.py``) and all
these checks read that load. Internal links and anchors are checked statically over the whole site. A
screenshot of every page (its first screen) is kept in ``_build/screenshots/``; a failing test adds a
full-page one.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

pytestmark = pytest.mark.browser

WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]


def test_site_has_pages(site_dir):
    assert (site_dir / "book" / "intro.html").is_file()


def test_page_loads_cleanly_offline(site_page, screenshot_dir):
    rel, rec = site_page.rel, site_page.recorder
    site_page.page.screenshot(path=str(screenshot_dir / (rel.replace("/", "__") + ".png")))
    assert rec.external_requests == [], f"{rel} asked other hosts: {rec.external_requests}"
    assert rec.page_errors == [], f"{rel}: page errors {rec.page_errors}"
    assert rec.console_errors == [], f"{rel}: console errors {rec.console_errors}"
    assert rec.failed_requests == [], f"{rel}: failed requests {rec.failed_requests}"


def test_page_math_typesets(site_page, site_dir):
    rel, page = site_page.rel, site_page.page
    source = (site_dir / rel).read_text()
    has_math = 'class="math' in source
    if has_math:
        assert site_page.has_mathjax, f"{rel} has math but MathJax is not loaded"
        assert page.locator("mjx-container").count() > 0, f"{rel}: no math was typeset"
    errors = page.locator("mjx-merror").all_inner_texts() if site_page.has_mathjax else []
    assert errors == [], f"{rel}: MathJax errors {errors}"


def test_page_images_load_with_alt_text(site_page):
    """Every image, once the page has been read to the bottom (each image scrolled into view), has
    loaded and has alt text."""
    rel = site_page.rel
    images = site_page.page.evaluate(
        """() => Array.from(document.images).map(img => ({
               src: img.currentSrc || img.src, alt: img.getAttribute('alt'),
               width: img.naturalWidth, complete: img.complete}))"""
    )
    broken = [i["src"] for i in images if i["complete"] and i["width"] == 0]
    missing_alt = [i["src"] for i in images if not (i["alt"] or "").strip()]
    assert broken == [], f"{rel}: images that did not load {broken}"
    assert missing_alt == [], f"{rel}: images without alt text {missing_alt}"


def test_page_accessibility(site_page):
    rel = site_page.rel
    from axe_playwright_python.sync_playwright import Axe

    # resultTypes: axe still runs every rule of the tags, but details only the violations
    results = Axe().run(site_page.page, options={"runOnly": {"type": "tag", "values": WCAG_TAGS},
                                                 "resultTypes": ["violations"]})
    bad = [
        f"{v['id']} ({v['impact']}): {v['help']} at {[n['target'] for n in v['nodes']][:5]}"
        for v in results.response["violations"]
        if v["impact"] in ("serious", "critical")
    ]
    assert bad == [], f"{rel}: accessibility violations\n" + "\n".join(bad)


class _LinkParser(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("id", "name"):
            if attrs.get(key):
                self.ids.add(attrs[key])
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])
        if tag in ("img", "script", "iframe", "source") and attrs.get("src"):
            self.links.append(attrs["src"])
        if tag == "link" and attrs.get("href"):
            self.links.append(attrs["href"])


def _parse(path: Path) -> _LinkParser:
    parser = _LinkParser()
    parser.feed(path.read_text(errors="replace"))
    return parser


def test_internal_links_and_anchors_resolve(site_dir):
    SITE = site_dir
    parsed = {p: _parse(p) for p in SITE.rglob("*.html")
              if not p.relative_to(SITE).as_posix().startswith(("_static/", "cs/_static/"))}  # (the theme's templates)
    problems = []
    for page, parser in parsed.items():
        for link in parser.links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith(("mailto:", "javascript:", "data:")):
                continue
            target = (page.parent / unquote(parts.path)).resolve() if parts.path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                problems.append(f"{page.relative_to(SITE)}: {link} -> missing {target}")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = parsed[target].ids if target in parsed else _parse(target).ids
                if unquote(parts.fragment) not in ids:
                    problems.append(f"{page.relative_to(SITE)}: {link} -> no anchor #{parts.fragment}")
    assert problems == [], "\n".join(problems[:50])


def test_no_page_references_another_host_for_assets(site_dir):
    SITE = site_dir
    pattern = re.compile(r"""(?:src|href)=["'](https?:)?//[^"']+\.(?:js|css|woff2?|ttf|otf|png|svg)""")
    offenders = {}
    for page in SITE.rglob("*.html"):
        hits = pattern.finditer(page.read_text(errors="replace"))
        urls = [m.group(0) for m in hits]
        if urls:
            offenders[page.relative_to(SITE).as_posix()] = urls[:5]
    assert offenders == {}, offenders


PAGE_BUDGET_BYTES = 3_000_000
SHARED_VIEWER = "_static/scenes/viewer.html"


def test_page_weight_within_budget(site_page):
    """Everything a page loads (HTML, theme, MathJax and its fonts, pictures, animations), read to the
    bottom, stays within 3 MB; only the shared 3D viewer, loaded on demand, is not counted."""
    sizes = {url: size for url, size in site_page.response_sizes.items() if SHARED_VIEWER not in url}
    total = sum(sizes.values())
    largest = sorted(sizes.items(), key=lambda item: -item[1])[:5]
    assert total > 0
    assert total <= PAGE_BUDGET_BYTES, f"{site_page.rel}: {total / 1e6:.2f} MB, largest {largest}"
