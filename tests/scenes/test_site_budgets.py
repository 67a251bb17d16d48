"""Budgets of the scenes on the BUILT site (``_build/html``), and that their files are there.

Skipped when the site has not been built. Per file: PNG <= 250 KB, interactive scene (.vtksz)
<= 600 KB, animation (GIF) <= 3 MB. Per page: the page's own weight, i.e. the HTML, its images
and the scenes its buttons open, <= 3 MB. Assets that every page shares and the browser caches
once (the theme's stylesheets and scripts, MathJax, the shared scene viewer) are not counted: they
are the same on every page and are not the page's content.
"""

from __future__ import annotations

import os
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: The built site; QUATBOOK_SITE points elsewhere (e.g. a trial build).
SITE = Path(os.environ.get("QUATBOOK_SITE", ROOT / "_build" / "html"))
KB = 1024
BUDGETS = {".png": 250 * KB, ".vtksz": 600 * KB, ".gif": 3 * 1024 * KB}
PAGE_BUDGET = 3 * 1024 * KB
VIEWER = "viewer.html"

pytestmark = pytest.mark.skipif(not (SITE / "index.html").is_file(),
                                reason=f"no built site at {SITE} (run jupyter-book build . first)")


class _Refs(HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag in ("img", "video", "source") and a.get("src"):
            self.refs.append(a["src"])
        elif tag == "iframe" and a.get("data-src"):
            self.refs.append(a["data-src"])


def _local_files(page, ref):
    """Files behind a reference of `page`; for a viewer URL, the scene file it opens."""
    parts = urlsplit(ref)
    if parts.scheme or parts.netloc:
        return []
    target = (page.parent / unquote(parts.path)).resolve()
    if target.name == VIEWER:
        m = re.search(r"fileURL=([^&]+)", parts.query)
        return [target.parent / unquote(m.group(1))] if m else []
    return [target]


def _pages():
    return sorted(p for p in (SITE / "book").glob("*.html")) if (SITE / "book").is_dir() else []


def test_site_shows_every_registered_scene_on_its_chapter_page():
    from quatbook.scenes import SCENES

    missing = []
    for name, scene in SCENES.items():
        page = SITE / "book" / f"{scene.chapter}.html"
        if not page.is_file() or f'data-scene="{name}"' not in page.read_text(encoding="utf-8"):
            missing.append(f"{name} (book/{scene.chapter}.html)")
    assert not missing, f"scenes not shown in the built book: {', '.join(missing)}"


def test_site_scene_files_within_budget():
    scenes = SITE / "_static" / "scenes"
    files = [f for f in scenes.glob("*") if f.suffix in BUDGETS] if scenes.is_dir() else []
    for f in files:
        assert f.stat().st_size <= BUDGETS[f.suffix], f"{f.name}: {f.stat().st_size / KB:.0f} KB"


def test_site_pages_within_weight_budget_and_scene_files_exist():
    pages = _pages()
    assert pages, f"no pages in {SITE / 'book'}"
    for page in pages:
        parser = _Refs()
        parser.feed(page.read_text(encoding="utf-8"))
        files = {page.resolve()}
        for ref in parser.refs:
            for f in _local_files(page, ref):
                assert f.is_file(), f"{page.name} refers to a missing file {f}"
                files.add(f)
        weight = sum(f.stat().st_size for f in files)
        assert weight <= PAGE_BUDGET, f"{page.name}: {weight / KB:.0f} KB"
