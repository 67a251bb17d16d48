"""Fixtures for the browser tests: the built site served on 127.0.0.1 and Chromium pages that may talk
to nothing else, each loaded once and read by every test that needs it.

The tests need the built site in ``_build/html`` (``make book``; ``make test`` builds it first), or in the
directory named by the environment variable ``QUATBOOK_SITE`` (a build made with
``tools/build_book.py --output DIR`` is in ``DIR/html``), and Debian's ``chromium`` (``make test``
installs it when run as root).

Loading a page (and waiting for MathJax) is the expensive part of a browser test, so a page is loaded
once and every read-only check of it runs on that load:

- ``site_page``: every page of the build, one at a time (a parametrized session fixture, so pytest runs all
  the tests that take it page by page), loaded at 1280x900; ``phone_site_page``: the same at 390x844.
- ``loaded_page(rel, viewport="desktop")``: one page by its path (``"book/rotation.html"``), shared with
  every other test that asks for the same page and viewport (a few stay open).
- ``fresh_page(rel, viewport="desktop")``: a load of its own for a test that clicks, types or changes
  the page; closed after the test.
- ``module_page(rel, viewport="desktop")``: a load shared by the tests of one module only, for tests that
  interact with a page one after another (the most recent page stays open).

Each returns a :class:`LoadedPage`: ``.page`` (playwright), ``.recorder`` (errors, console errors,
external and failed requests of the whole visit), ``.has_mathjax``, ``.response_sizes``. A load reads
the page as a reader does: it waits until no request is in flight and for MathJax, scrolls to the
bottom and every image into view, waits for its requests and images again and scrolls back to the
top. A test that fails gets a full-page
screenshot of every page it used in the screenshots directory.
"""

from __future__ import annotations

import functools
import os
import re
import threading
from collections import OrderedDict
from dataclasses import dataclass
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
SCREENSHOTS = (SITE.parent if os.environ.get("QUATBOOK_SITE") else ROOT / "_build") / "screenshots"


def site_pages() -> list[str]:
    """Every HTML page of the built site, as paths relative to its root (the viewer assets excluded)."""
    if not SITE.is_dir():
        return []
    pages = []
    for path in sorted(SITE.rglob("*.html")):
        rel = path.relative_to(SITE).as_posix()
        if set(Path(rel).parts[:2]) & {"_static", "_sources", "_images"}:
            continue  # (also the Czech edition's, under cs/)
        if path.stat().st_size < 600 and "http-equiv" in path.read_text(errors="replace"):
            continue  # a redirect stub (index.html written by sphinx-external-toc)
        pages.append(rel)
    return pages


def require_site():
    if not (SITE / "index.html").is_file():
        pytest.fail(f"No built site at {SITE}: run `make book` first (make test does it).", pytrace=False)


def pytest_generate_tests(metafunc):
    """Parametrize every test that takes ``page_path`` over the pages found in the build."""
    if "page_path" in metafunc.fixturenames:
        metafunc.parametrize("page_path", site_pages())


@pytest.fixture()
def site_dir():
    """The built site's directory, failing the test clearly when there is no build."""
    require_site()
    return SITE


@pytest.fixture()
def screenshot_dir():
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS


class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


@pytest.fixture(scope="session")
def site_url():
    """Base URL (ending in '/') of the built site, served on 127.0.0.1 for the session."""
    require_site()
    handler = functools.partial(_QuietHandler, directory=str(SITE))
    server = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


class PageRecorder:
    """A playwright page with what it did: errors, console errors, requests to other hosts, failed
    requests, and the requests still in flight.

    Nothing here blocks a request: Chromium itself resolves no host but 127.0.0.1 (``CHROMIUM_ARGS`` in
    tests/conftest.py), so a request to another host fails in the browser and is recorded here. (Routing
    every request through a Python handler made each one wait for the test process, and a page with
    40 requests under two busy test workers could miss the network going idle for minutes.)
    """

    def __init__(self, page):
        self.page = page
        self.page_errors: list[str] = []
        self.console_errors: list[str] = []
        self.external_requests: list[str] = []
        self.failed_requests: list[str] = []
        #: every URL of this site that the page asked for (to weigh the visit from the served files)
        self.local_urls: list[str] = []
        self.in_flight: set = set()
        page.on("pageerror", lambda exc: self.page_errors.append(str(exc)))
        page.on("console", self._on_console)
        page.on("request", self._on_request)
        page.on("requestfinished", self.in_flight.discard)
        page.on("requestfailed", self._on_failed)

    def _on_console(self, message):
        if message.type == "error":
            self.console_errors.append(f"{message.text} ({message.location.get('url', '')})")

    def _on_request(self, request):
        url = request.url
        if urlsplit(url).scheme in ("data", "blob", "about"):
            return
        self.in_flight.add(request)
        if urlsplit(url).hostname == "127.0.0.1":
            self.local_urls.append(url)
        else:
            self.external_requests.append(url)

    def _on_failed(self, request):
        self.in_flight.discard(request)
        if urlsplit(request.url).hostname == "127.0.0.1":
            self.failed_requests.append(f"{request.url}: {request.failure}")

    def wait_until_settled(self, timeout_ms, quiet_ms=500):
        """Wait until no request of the page has been in flight for ``quiet_ms``; on a timeout, name the
        requests still in flight."""
        import time

        deadline = time.monotonic() + timeout_ms / 1000
        quiet_since = None
        while True:
            now = time.monotonic()
            if self.in_flight:
                quiet_since = None
            elif quiet_since is None:
                quiet_since = now
            elif now - quiet_since >= quiet_ms / 1000:
                return
            if now > deadline:
                pending = sorted(r.url for r in self.in_flight)
                raise TimeoutError(f"{self.page.url}: requests still in flight after {timeout_ms} ms: {pending}")
            self.page.wait_for_timeout(100)


@pytest.fixture()
def browser_page(browser):
    """A fresh page (1280x900) whose requests to any host but 127.0.0.1 are aborted and recorded."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    recorder = PageRecorder(page)
    page.recorder = recorder
    yield page
    context.close()


# ---------------------------------------------------------------------------------- loaded pages
VIEWPORTS = {"desktop": {"width": 1280, "height": 900}, "phone": {"width": 390, "height": 844}}
MATHJAX_TIMEOUT_MS = 60_000
#: how long a load may wait for the network to go idle or an element to appear: generous, since waiting
#: longer checks nothing less (two test workers, Chromium and the book's kernels share two cores)
WAIT_TIMEOUT_MS = 120_000
#: how many shared pages ``loaded_page`` keeps open per worker (the least recently used is closed)
OPEN_PAGES = 3

READ_TO_THE_BOTTOM = """async () => {
  window.scrollTo(0, document.body.scrollHeight);
  for (const img of Array.from(document.images)) img.scrollIntoView();
  await new Promise(resolve => requestAnimationFrame(() => requestAnimationFrame(resolve)));
}"""


IMAGES_COMPLETE = "() => Array.from(document.images).every(img => img.complete)"


def _served_sizes(page_url, urls):
    """The size in bytes of each URL's file under the site (what the server sent: it compresses
    nothing); URLs that name no file (a directory, a fragment of a failed request) are left out."""
    from urllib.parse import unquote

    origin = "{0.scheme}://{0.netloc}/".format(urlsplit(page_url))
    sizes = {}
    for url in urls:
        if not url.startswith(origin):
            continue
        path = SITE / unquote(urlsplit(url).path.lstrip("/"))
        if path.is_dir():
            path = path / "index.html"
        if path.is_file():
            sizes[url] = path.stat().st_size
    return sizes


@dataclass
class LoadedPage:
    """A page of the site opened in Chromium and read to the bottom, with what it did meanwhile."""

    rel: str
    url: str
    viewport: str
    page: object
    recorder: PageRecorder
    has_mathjax: bool = False
    #: a load that failed (HTTP error, MathJax timeout): re-raised to every test that asks for the page
    error: BaseException | None = None

    @property
    def response_sizes(self) -> dict[str, int]:
        """The size in bytes of every file of the site the visit asked for so far (HTML, scripts, fonts,
        pictures, data fetched later), by URL."""
        return _served_sizes(self.url, self.recorder.local_urls)

    def close(self):
        self.page.context.close()


def _check_viewport(viewport):
    if viewport not in VIEWPORTS:
        raise ValueError(f"Expected viewport to be one of {sorted(VIEWPORTS)}, got {viewport!r}.")


def load_page(browser, site_url, rel, viewport="desktop") -> LoadedPage:
    """Open ``rel`` (a path under the site's root) in a new context and read it as a reader does."""
    _check_viewport(viewport)
    from urllib.parse import urljoin

    context = browser.new_context(viewport=VIEWPORTS[viewport])
    context.set_default_timeout(WAIT_TIMEOUT_MS)
    page = context.new_page()
    recorder = PageRecorder(page)
    page.recorder = recorder
    loaded = LoadedPage(rel=rel, url=urljoin(site_url, rel), viewport=viewport, page=page, recorder=recorder)

    try:
        response = page.goto(loaded.url, wait_until="load")
        assert response is not None and response.ok, f"{rel}: HTTP {response and response.status}"
        recorder.wait_until_settled(WAIT_TIMEOUT_MS)
        loaded.has_mathjax = page.evaluate("() => typeof window.MathJax !== 'undefined'")
        if loaded.has_mathjax:
            page.wait_for_function("() => window.MathJax.startup && window.MathJax.startup.promise",
                                   timeout=MATHJAX_TIMEOUT_MS)
            page.evaluate("() => window.MathJax.startup.promise")
        page.evaluate(READ_TO_THE_BOTTOM)
        recorder.wait_until_settled(WAIT_TIMEOUT_MS)
        page.wait_for_function(IMAGES_COMPLETE, timeout=WAIT_TIMEOUT_MS)
        page.evaluate("() => window.scrollTo(0, 0)")
    except BaseException as exc:  # noqa: BLE001 - kept and re-raised to each test that uses the page
        loaded.error = exc
    return loaded


_USED: list[LoadedPage] = []  # the pages the running test asked for (screenshotted if it fails)


def _hand_out(loaded: LoadedPage) -> LoadedPage:
    _USED.append(loaded)
    if loaded.error is not None:
        raise loaded.error
    return loaded


class PageCache:
    """Shared loaded pages by (path, viewport); the least recently used beyond ``size`` are closed."""

    def __init__(self, browser, site_url, size=OPEN_PAGES):
        self.browser, self.site_url, self.size = browser, site_url, size
        self.pages: OrderedDict[tuple[str, str], LoadedPage] = OrderedDict()

    def get(self, rel, viewport="desktop") -> LoadedPage:
        key = (rel, viewport)
        if key in self.pages:
            self.pages.move_to_end(key)
        else:
            self.pages[key] = load_page(self.browser, self.site_url, rel, viewport)
            while len(self.pages) > self.size:
                self.pages.popitem(last=False)[1].close()
        return _hand_out(self.pages[key])

    def drop(self, rel, viewport="desktop"):
        loaded = self.pages.pop((rel, viewport), None)
        if loaded is not None:
            loaded.close()

    def close(self):
        while self.pages:
            self.pages.popitem()[1].close()


@pytest.fixture(scope="session")
def page_cache(browser, site_url):
    cache = PageCache(browser, site_url)
    yield cache
    cache.close()


@pytest.fixture(scope="session")
def loaded_page(page_cache):
    """``loaded_page(rel, viewport="desktop")``: the shared, loaded page ``rel``. Read it, do not change it
    (no click, no typing, no DOM edit: the next test reads the same page); use ``fresh_page`` for that."""
    return page_cache.get


@pytest.fixture()
def fresh_page(browser, site_url):
    """``fresh_page(rel, viewport="desktop")``: ``rel`` loaded for this test alone, closed after it."""
    opened = []

    def open_fresh(rel, viewport="desktop"):
        opened.append(load_page(browser, site_url, rel, viewport))
        return _hand_out(opened[-1])

    yield open_fresh
    for loaded in opened:
        loaded.close()


@pytest.fixture(scope="module")
def module_page(browser, site_url):
    """``module_page(rel, viewport="desktop")``: a load of its own for the tests of one module, which may
    click and type in it one after another (in their order); the most recent page is kept open."""
    cache = PageCache(browser, site_url, size=1)
    yield cache.get
    cache.close()


def _page_id(rel):
    return rel.removesuffix(".html")


@pytest.fixture(scope="session", params=site_pages(), ids=_page_id)
def site_page(request, page_cache):
    """Each page of the build at 1280x900, loaded once for all the tests that take this fixture."""
    return page_cache.get(request.param)


@pytest.fixture(scope="session", params=site_pages(), ids=_page_id)
def phone_site_page(request, page_cache):
    """Each page of the build at a phone's 390x844, loaded once for all the tests that take it."""
    return page_cache.get(request.param, "phone")


def pytest_collection_modifyitems(config, items):
    """Every test of this directory is a ``browser`` test (``make test-fast`` leaves them out); under
    pytest-xdist (``--dist loadgroup``) all the tests of one page run in one worker, on its load."""
    here = Path(__file__).resolve().parent
    for item in items:
        if here in Path(item.path).resolve().parents:
            item.add_marker(pytest.mark.browser)
        callspec = getattr(item, "callspec", None)
        if callspec is None:
            continue
        for name in ("site_page", "phone_site_page", "page_path"):
            if name in callspec.params:
                viewport = "phone" if name == "phone_site_page" else "desktop"
                item.add_marker(pytest.mark.xdist_group(f"page-{viewport}-{callspec.params[name]}"))
                break
    _page_after_page(items, "explore-")


def _group(item):
    marker = item.get_closest_marker("xdist_group")
    return (marker.args[0] if marker.args else marker.kwargs.get("name", "")) if marker else ""


def _page_after_page(items, prefix):
    """Run the tests whose xdist group starts with ``prefix`` (one group per page) one page after another, each
    page's in their order: a ``module_page`` then loads each page once, not once per test function."""
    slots = [k for k, item in enumerate(items) if _group(item).startswith(prefix)]
    ordered = sorted((items[k] for k in slots), key=_group)  # (stable: the order within a page is kept)
    for k, item in zip(slots, ordered):
        items[k] = item


def pytest_runtest_setup(item):
    _USED.clear()


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    if report.failed and call.when == "call" and _USED:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        for loaded in {id(p): p for p in _USED}.values():
            name = re.sub(r"[^\w.-]+", "_", f"FAILED-{item.name}-{loaded.viewport}-{loaded.rel}") + ".png"
            try:
                loaded.page.screenshot(path=str(SCREENSHOTS / name), full_page=True)
            except Exception:  # noqa: BLE001 - a closed or crashed page: the failure is reported anyway
                pass
    return report
