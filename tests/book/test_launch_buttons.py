"""Launch buttons (JupyterHub, Binder) are off by default and appear when a make variable sets them.

The built site (``_build/html``, as the browser tests use it) has none; a one-page build with
``--jupyterhub-url`` and ``--binderhub-url`` (what ``make book JUPYTERHUB_URL=... BINDERHUB_URL=...``
passes), with the ``--repo-url`` they open, links each to the chapter.
"""

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
LAUNCH = re.compile(r'href="(https://[^"]*(?:git-pull|/v2/gh/)[^"]*)"')

pytestmark = pytest.mark.book


def test_no_launch_button_by_default():
    page = SITE / "book" / "rotation.html"
    if not page.is_file():
        pytest.fail(f"No built site at {SITE}: run `make book` first (make test does it).", pytrace=False)
    assert LAUNCH.findall(page.read_text(encoding="utf-8")) == []


@pytest.mark.xdist_group("addressed-build")
def test_launch_buttons_when_set(addressed_build):
    build = addressed_build  # tests/book/conftest.py
    links = LAUNCH.findall((build.html / "book" / f"{build.page}.html").read_text(encoding="utf-8"))
    assert any(link.startswith(f"{build.hub}/hub/user-redirect/git-pull?") and f"book/{build.page}.md" in link
               for link in links), links
    assert any(link.startswith(f"{build.binder}/v2/gh/") for link in links), links
