"""A one-page build with every address set (the repository, a JupyterHub, a BinderHub): what ``make book
REPO_URL=... JUPYTERHUB_URL=... BINDERHUB_URL=...`` passes, on one chapter with code (launch buttons are for
notebook pages). Shared by the repository-button tests (tests/book/test_site_pages.py) and the launch-button
tests (tests/book/test_launch_buttons.py): built once, in the worker of their ``xdist_group``."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[2]
REPO = "https://github.com/quatbook/rotations-in-3d-and-quaternions"
HUB, BINDER = "https://hub.example.edu", "https://mybinder.org"
#: the chapter of the one-page build
PAGE = "conventions"


@pytest.fixture(scope="session")
def addressed_build(tmp_path_factory):
    """The one-page build of :data:`PAGE` with :data:`REPO`, :data:`HUB` and :data:`BINDER`: ``.html`` (its site
    directory), ``.page``, ``.repo``, ``.hub``, ``.binder``."""
    out = tmp_path_factory.mktemp("addressed-build")
    run = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--page", PAGE,
                          "--output", str(out), "--repo-url", REPO, "--jupyterhub-url", HUB, "--binderhub-url", BINDER],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return SimpleNamespace(html=out / "html", page=PAGE, repo=REPO, hub=HUB, binder=BINDER)
