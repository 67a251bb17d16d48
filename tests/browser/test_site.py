"""Every page of the built site, opened in Chromium as a reader would.

The pages are found in the build, so a new chapter is covered without a new test. For each page: no
page or console error, no request to another host, MathJax typesets without errors, every image loads
and has alt text, and axe-core finds no serious or critical accessibility violation (WCAG 2.1 AA).
Internal links and anchors are checked statically over the whole site. A screenshot of every page is
kept in ``_build/screenshots/``.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest

pytestmark = pytest.mark.browser

MATHJAX_TIMEOUT_MS = 60_000
WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]


def test_site_has_pages(site_dir):
    assert (site_dir / "book" / "intro.html").is_file()


def open_page(browser_page, site_url, rel):
    response = browser_page.goto(urljoin(site_url, rel), wait_until="load")
    assert response is not None and response.ok, f"{rel}: HTTP {response and response.status}"
    browser_page.wait_for_load_state("networkidle")
    has_mathjax = browser_page.evaluate("() => typeof window.MathJax !== 'undefined'")
    if has_mathjax:
        browser_page.wait_for_function(
            "() => window.MathJax.startup && window.MathJax.startup.promise", timeout=MATHJAX_TIMEOUT_MS
        )
        browser_page.evaluate("() => window.MathJax.startup.promise")
    return has_mathjax


def test_page_loads_cleanly_offline(browser_page, site_url, screenshot_dir, page_path):
    rel = page_path
    open_page(browser_page, site_url, rel)
    rec = browser_page.recorder
    browser_page.screenshot(path=str(screenshot_dir / (rel.replace("/", "__") + ".png")), full_page=True)
    assert rec.external_requests == [], f"{rel} asked other hosts: {rec.external_requests}"
    assert rec.page_errors == [], f"{rel}: page errors {rec.page_errors}"
    assert rec.console_errors == [], f"{rel}: console errors {rec.console_errors}"
    assert rec.failed_requests == [], f"{rel}: failed requests {rec.failed_requests}"


def test_page_math_typesets(browser_page, site_url, site_dir, page_path):
    rel = page_path
    has_mathjax = open_page(browser_page, site_url, rel)
    source = (site_dir / rel).read_text()
    has_math = 'class="math' in source
    if has_math:
        assert has_mathjax, f"{rel} has math but MathJax is not loaded"
        assert browser_page.locator("mjx-container").count() > 0, f"{rel}: no math was typeset"
    errors = browser_page.locator("mjx-merror").all_inner_texts() if has_mathjax else []
    assert errors == [], f"{rel}: MathJax errors {errors}"


def test_page_images_load_with_alt_text(browser_page, site_url, page_path):
    rel = page_path
    open_page(browser_page, site_url, rel)
    images = browser_page.evaluate(
        """() => Array.from(document.images).map(img => {
               img.scrollIntoView();
               return {src: img.currentSrc || img.src, alt: img.getAttribute('alt'),
                       width: img.naturalWidth, complete: img.complete};
           })"""
    )
    browser_page.wait_for_load_state("networkidle")
    broken = [i["src"] for i in images if i["complete"] and i["width"] == 0]
    missing_alt = [i["src"] for i in images if not (i["alt"] or "").strip()]
    assert broken == [], f"{rel}: images that did not load {broken}"
    assert missing_alt == [], f"{rel}: images without alt text {missing_alt}"


def test_page_accessibility(browser_page, site_url, page_path):
    rel = page_path
    from axe_playwright_python.sync_playwright import Axe

    open_page(browser_page, site_url, rel)
    results = Axe().run(browser_page, options={"runOnly": {"type": "tag", "values": WCAG_TAGS}})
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
    parsed = {p: _parse(p) for p in SITE.rglob("*.html") if not p.relative_to(SITE).as_posix().startswith("_static/")}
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


def test_page_weight_within_budget(browser_page, site_url, page_path):
    """Everything a page loads (HTML, theme, MathJax and its fonts, pictures, animations), read to the
    bottom, stays within 3 MB; only the shared 3D viewer, loaded on demand, is not counted."""
    sizes = {}

    def record(response):
        if SHARED_VIEWER not in response.url and response.ok:
            try:
                sizes[response.url] = len(response.body())
            except Exception:  # a response without a body (a redirect): nothing to count
                pass

    browser_page.on("response", record)
    open_page(browser_page, site_url, page_path)
    browser_page.evaluate("() => window.scrollTo(0, document.body.scrollHeight)")
    browser_page.wait_for_load_state("networkidle")
    total = sum(sizes.values())
    largest = sorted(sizes.items(), key=lambda item: -item[1])[:5]
    assert total > 0
    assert total <= PAGE_BUDGET_BYTES, f"{page_path}: {total / 1e6:.2f} MB, largest {largest}"
