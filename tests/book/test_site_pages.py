"""What a reader expects of the site beyond the chapters, checked on the built site's HTML.

- Every page links the index (genindex, built by Sphinx but in no toctree), and the index lists entries.
- Every page's footer names the book's version (pyproject.toml), the commit it was built from (a commit
  of this repository) and the build date.
- The changelog is in the table of contents, and its newest section is the package's version.
- The repository buttons: without a repository address (the default build) no page has an
  edit-this-page or open-an-issue button, nor any link to a repository; with one (``make book
  REPO_URL=...``; the site's ``quatbook-build.json`` says which) every page has both, the edit button
  opening the page's source in that repository. A one-page build with ``--repo-url`` checks the second
  case whatever the site was built with.
  A malformed address, or a launch button without a repository, stops the build with a message naming
  the argument.

Each checker returns the problems it finds and is also run on an altered page it must reject.
"""

from __future__ import annotations

import datetime
import doctest
import importlib.util
import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]
REPO = "https://github.com/quatbook/rotations-in-3d-and-quaternions"

pytestmark = pytest.mark.book

BUILD_LINE = re.compile(r'<p class="quatbook-build">(.*?)</p>', re.S)
EDIT = re.compile(r'href="([^"]*/edit/[^"]*)"')
ISSUE = re.compile(r'href="([^"]*/issues/new[^"]*)"')
REPOSITORY_BUTTON = re.compile(r'<a href="([^"]*)"[^>]*class="[^"]*btn-source-repository-button', re.S)


def pages(site: Path) -> list[Path]:
    """Every page of both editions (the Czech one in cs/), without the root page that chooses between them."""
    return [p for p in sorted(site.rglob("*.html"))
            if not set(p.relative_to(site).parts[:2]) & {"_static", "_sources", "_images"}
            and not (p.stat().st_size < 600 and "http-equiv" in p.read_text(errors="replace"))
            and p != site / "index.html"]


def to_edition_root(site: Path, page: Path) -> str:
    """The page's relative path to the root of its edition (the site's, or cs/ for the Czech one)."""
    parts = page.relative_to(site).parts
    return "../" * (len(parts) - 1 - (parts[0] == "cs"))


@pytest.fixture(scope="module")
def site():
    if not (SITE / "index.html").is_file():
        pytest.fail(f"No built site at {SITE}: run `make book` first (make test does it).", pytrace=False)
    return SITE


def index_link_problems(html: str, to_root: str) -> list[str]:
    """The page must link the index from its sidebar and from its footer."""
    problems = []
    sidebar = re.search(r'<nav class="quatbook-sidebar-links".*?</nav>', html, re.S)
    if not sidebar or f'href="{to_root}genindex.html"' not in sidebar.group(0):
        problems.append("no link to the index in the sidebar")
    footer = BUILD_LINE.search(html)
    if not footer or f'href="{to_root}genindex.html"' not in footer.group(1):
        problems.append("no link to the index in the footer")
    return problems


def is_commit(sha: str) -> bool:
    run = subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{sha}^{{commit}}"], capture_output=True)
    return bool(re.fullmatch(r"[0-9a-f]{40}", sha)) and run.returncode == 0


def build_line_problems(html: str, version: str, date: str) -> list[str]:
    """The footer's build line must give this version, a commit of this repository and the build date."""
    match = BUILD_LINE.search(html)
    if not match:
        return ["no build line in the footer"]
    line, problems = match.group(1), []
    word = "Verze" if '<html lang="cs"' in html else "Version"
    if f"{word} {version} " not in line + " ":
        problems.append(f"expected version {version}, got {line!r}")
    commit = re.search(r'data-commit="([^"]*)"', line)
    if not commit or not is_commit(commit.group(1)):
        problems.append(f"expected a commit of this repository, got {commit and commit.group(1)!r}")
    if f'<time datetime="{date}">' not in line:
        problems.append(f"expected the build date {date}, got {line!r}")
    return problems


def test_the_site_extension_doctests():
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        spec = importlib.util.spec_from_file_location("quatbook_site", ROOT / "book" / "_ext" / "quatbook_site.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(ROOT / "book" / "_ext"))
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 3 and result.failed == 0, result


def test_every_page_links_the_index(site):
    problems = {}
    for page in pages(site):
        if page.name == "genindex.html":
            continue  # the index itself (the theme gives it no sidebar); its footer links it all the same
        to_root = to_edition_root(site, page)
        found = index_link_problems(page.read_text(encoding="utf-8"), to_root)
        if found:
            problems[page.relative_to(site).as_posix()] = found
    assert problems == {}


def test_the_index_lists_entries(site):
    html = (site / "genindex.html").read_text(encoding="utf-8")
    entries = re.findall(r'<li><a href="book/api\.html#quatbook\.', html)
    assert len(entries) >= 20, f"the index has {len(entries)} entries of the API"


def test_a_page_without_the_index_link_is_reported(site):
    html = (site / "book" / "rotation.html").read_text(encoding="utf-8")
    assert index_link_problems(html, "../") == []
    assert index_link_problems(html.replace('href="../genindex.html"', 'href="../search.html"'), "../") == [
        "no link to the index in the sidebar", "no link to the index in the footer"]


def test_every_footer_names_version_commit_and_date(site):
    # the line is written when the build finishes, so its date is that of the pages' last write (or
    # SOURCE_DATE_EPOCH's, for a reproducible build)
    epoch = os.environ.get("SOURCE_DATE_EPOCH") or (site / "index.html").stat().st_mtime
    date = datetime.datetime.fromtimestamp(int(float(epoch)), datetime.timezone.utc)
    problems = {}
    for page in pages(site):
        found = build_line_problems(page.read_text(encoding="utf-8"), VERSION, date.strftime("%Y-%m-%d"))
        if found:
            problems[page.relative_to(site).as_posix()] = found
    assert problems == {}


def test_a_wrong_version_commit_or_date_is_reported(site):
    html = (site / "book" / "rotation.html").read_text(encoding="utf-8")
    line = BUILD_LINE.search(html).group(1)
    date = re.search(r'<time datetime="([^"]+)">', line).group(1)
    commit = re.search(r'data-commit="([^"]*)"', line).group(1)
    assert build_line_problems(html, VERSION, date) == []
    assert build_line_problems(html, "9.9.9", date) == [f"expected version 9.9.9, got {line!r}"]
    fake = html.replace(commit, "0" * 40)
    assert build_line_problems(fake, VERSION, date) == [f"expected a commit of this repository, got {'0' * 40!r}"]
    assert build_line_problems(html, VERSION, "1999-01-01") == [f"expected the build date 1999-01-01, got {line!r}"]


def changelog_problems(text: str, version: str) -> list[str]:
    """The changelog's newest section must be the package's version."""
    first = re.search(r"^## (\S+)", text, re.M)
    if not first or first.group(1) != version:
        return [f"expected the newest section to be {version}, got {first and first.group(1)!r}"]
    return []


def test_the_changelog_is_in_the_toc_and_starts_at_this_version(site):
    assert "book/changelog" in (ROOT / "_toc.yml").read_text(encoding="utf-8")
    assert 'href="changelog.html"' in (site / "book" / "rotation.html").read_text(encoding="utf-8")
    text = (ROOT / "book" / "changelog.md").read_text(encoding="utf-8")
    assert changelog_problems(text, VERSION) == []
    assert changelog_problems(text, "0.2.0") == [f"expected the newest section to be 0.2.0, got {VERSION!r}"]


# -- the repository buttons --------------------------------------------------------------------------
def repository_button_problems(html: str, source: str | None, repo_url: str) -> list[str]:
    """With a repository: an edit button opening the page's source there, an open-an-issue button and the
    repository button. Without: none of them (the text's own links to other repositories are no buttons)."""
    edits, issues = EDIT.findall(html), ISSUE.findall(html)
    buttons = REPOSITORY_BUTTON.findall(html)
    if not repo_url:
        links = edits + issues + buttons
        return [f"a link to a repository in a build without one: {links}"] if links else []
    problems = []
    if buttons != [repo_url]:
        problems.append(f"expected the repository button to open {repo_url}, got {buttons}")
    if source is not None and edits != [f"{repo_url}/edit/main/{source}"]:
        problems.append(f"expected the edit button to open {repo_url}/edit/main/{source}, got {edits}")
    if len(issues) != 1 or not issues[0].startswith(f"{repo_url}/issues/new?title="):
        problems.append(f"expected an open-an-issue button of {repo_url}, got {issues}")
    return problems


def page_source(site: Path, page: Path) -> str | None:
    """The repository path of a page's source (book/rotation.md), or None for a generated page."""
    rel = page.relative_to(site).with_suffix(".md")
    if rel.parts[0] == "cs":  # the Czech edition's page is made from the same source
        rel = Path(*rel.parts[1:])
    return rel.as_posix() if (ROOT / rel).is_file() else None


def test_repository_buttons_follow_the_build(site):
    """The site was built with or without a repository address (make book REPO_URL=...); it says which."""
    repo_url = json.loads((site / "quatbook-build.json").read_text(encoding="utf-8"))["repo_url"]
    problems = {}
    for page in pages(site):
        found = repository_button_problems(page.read_text(encoding="utf-8"), page_source(site, page), repo_url)
        if found:
            problems[page.relative_to(site).as_posix()] = found
    assert problems == {}


#: the chapter of the one-page build with the repository's address (tests/book/conftest.py)
PAGE = "conventions"


@pytest.fixture()
def repo_build(addressed_build):
    """The site of a one-page build (tests/book/conftest.py) with the repository's address."""
    assert (addressed_build.page, addressed_build.repo) == (PAGE, REPO)
    return addressed_build.html


@pytest.mark.xdist_group("addressed-build")
def test_repository_buttons_point_at_the_page_source(repo_build):
    page = repo_build / "book" / f"{PAGE}.html"
    html = page.read_text(encoding="utf-8")
    assert json.loads((repo_build / "quatbook-build.json").read_text())["repo_url"] == REPO
    assert repository_button_problems(html, f"book/{PAGE}.md", REPO) == []
    assert (ROOT / "book" / f"{PAGE}.md").is_file()
    (issue,) = ISSUE.findall(html)
    assert PAGE in issue, f"the issue is not about the page: {issue}"


@pytest.mark.xdist_group("addressed-build")
def test_wrong_or_missing_repository_buttons_are_reported(repo_build):
    with_repo = (repo_build / "book" / f"{PAGE}.html").read_text(encoding="utf-8")
    assert repository_button_problems(with_repo, f"book/{PAGE}.md", "")[0].startswith(
        "a link to a repository in a build without one")
    assert repository_button_problems(with_repo, "book/algebra.md", REPO) == [
        f"expected the edit button to open {REPO}/edit/main/book/algebra.md, got {[f'{REPO}/edit/main/book/{PAGE}.md']}"]
    without = ISSUE.sub('href="#"', EDIT.sub('href="#"', with_repo))
    assert [p.split(",")[0] for p in repository_button_problems(without, f"book/{PAGE}.md", REPO)] == [
        f"expected the edit button to open {REPO}/edit/main/book/{PAGE}.md", f"expected an open-an-issue button of {REPO}"]


@pytest.mark.parametrize("args, message", [
    (["--repo-url", "github.com/quatbook/book"], "Expected --repo-url to be a repository's address"),
    (["--repo-url", "https://example.org/a/b"], "Expected --repo-url to be a repository's address"),
    (["--binderhub-url", "https://mybinder.org"], "Expected --repo-url with --binderhub-url"),
])
def test_a_bad_repository_address_stops_the_build(args, message, tmp_path):
    run = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--page", "glossary",
                          "--output", str(tmp_path), *args], capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and message in run.stderr, run.stderr[-1000:]
