"""Shared special values for the tests of the numeric core (and of anyone who wants them).

Quaternions are scalar-first ``(w, x, y, z)``, as everywhere in quatbook. Every
random value comes from a seeded ``np.random.default_rng``.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

# Hypothesis profiles. "ci" (chosen when CI is set, as on CI and by `make test`'s CI run) draws the same
# examples on every run (derandomize: a failure reproduces, a green run stays green), keeps no example
# database in the fresh clone, and has no deadline and no too-slow health check: a check whose outcome
# depends on how loaded the machine is, is a timed test. Every test draws as many examples as it does
# anywhere else. HYPOTHESIS_PROFILE names another profile ("dev", hypothesis's defaults, elsewhere).
# "fast" (`make test-fast`, the edit-test loop) is "ci" with 10 examples per test instead of 100 (a test that
# asks for its own number asks for it in multiples of the profile's, e.g. 3 * settings.default.max_examples).
settings.register_profile("ci", derandomize=True, database=None, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("fast", parent=settings.get_profile("ci"), max_examples=10)
settings.register_profile("dev")
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") else "dev"))

SEED = 20261214

# Numba's on-disk cache (quaternionic compiles its ufuncs with cache=True) is not safe when two processes
# fill it at once: a gufunc and its kernel cached by different processes can disagree, and the next call
# crashes the process (numba/numba#10128; seen here as a pytest-xdist worker that died in
# test_slerp_matches_quaternionic on a fresh clone). Each test process keeps a cache of its own (set, not
# defaulted: the workers inherit the controller's environment).
os.environ["NUMBA_CACHE_DIR"] = str(Path(__file__).resolve().parents[1] / "_build" / "numba-cache"
                                    / os.environ.get("PYTEST_XDIST_WORKER", "main"))

# The theorem ledger's checked claims (quatbook.proofs._core.run): the build's cache, shared by the workers, so
# that each claim is checked once per source (by the build, or by the first process that needs it). A
# claim a test builds otherwise is keyed by its own digest, so it is checked; `python -m quatbook verify`
# never reads the cache.
os.environ.setdefault("QUATBOOK_LEDGER_CACHE", str(Path(__file__).resolve().parents[1] / "_build" / ".ledger-cache"))

#: tests that read the built site (``_build/html`` or ``QUATBOOK_SITE``) without being marked ``book`` or
#: ``browser``: marked ``site`` here, so that ``make test-fast`` (``-m "not book and not browser and not site"``)
#: leaves them to ``make test``, which builds the site first. Better: mark such a test ``book`` itself.
SITE_TESTS = (
    "tests/scenes/test_site_budgets.py::",
    "tests/exercises/test_fragments.py::test_built_chapters_show_each_solution_checked",
)


def _module_scoped_fixture_of_its_own(item) -> bool:
    """Whether ``item`` uses a module- or session-scoped fixture defined in its own test module (a build, a
    served site, a virtual environment: made once per module and process)."""
    info = getattr(item, "_fixtureinfo", None)
    module = item.nodeid.split("::")[0]
    for defs in (info.name2fixturedefs.values() if info else ()):
        for fixturedef in defs:
            if fixturedef.scope in ("module", "package", "session") and fixturedef.baseid == module:
                return True
    return False


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.nodeid.startswith(SITE_TESTS):
            item.add_marker(pytest.mark.site)
        # pytest-xdist (--dist loadgroup): the tests of a module that makes something once for the module
        # (tests/book/test_downloads.py builds the student edition and a student venv) run in one worker,
        # so it is made once, and never by two workers into the same directory
        if not any(True for _ in item.iter_markers("xdist_group")) and _module_scoped_fixture_of_its_own(item):
            item.add_marker(pytest.mark.xdist_group(f"module-{item.nodeid.split('::')[0]}"))

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
#: The basis units 1, i, j, k.
BASIS_UNITS = np.eye(4)
ZERO_QUATERNION = np.zeros(4)

#: Axes (not normalised) of rotations by exactly π; the last is the axis on
#: which sympy 1.14's ``Quaternion.from_rotation_matrix`` returns 0.
PI_AXES = np.array(
    [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
        [1.0, -1.0, 0.0],
        [0.0, 1.0, 1.0],
        [1.0, 0.0, -1.0],
        [1.0, -1.0, 1.0],
        [-2.0, 3.0, 5.0],
        [1.0, 1e-9, 0.0],
    ]
)


def random_unit_quaternions(rng: np.random.Generator, n: int) -> np.ndarray:
    """n unit quaternions, uniform on S^3 (normalised Gaussians)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(SEED)


@pytest.fixture
def identity() -> np.ndarray:
    return IDENTITY.copy()


@pytest.fixture
def basis_units() -> np.ndarray:
    return BASIS_UNITS.copy()


@pytest.fixture
def zero_quaternion() -> np.ndarray:
    return ZERO_QUATERNION.copy()


@pytest.fixture(params=[np.nan, np.inf, -np.inf], ids=["nan", "inf", "-inf"])
def nonfinite_quaternion(request) -> np.ndarray:
    """A quaternion with one non-finite component."""
    return np.array([1.0, 0.0, request.param, 0.0])


@pytest.fixture
def unit_quaternions(rng) -> np.ndarray:
    """200 seeded random unit quaternions, shape (200, 4)."""
    return random_unit_quaternions(rng, 200)


@pytest.fixture
def antipodal_pairs(rng) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (q, -q): the basis units and 20 random unit quaternions."""
    q = np.concatenate([BASIS_UNITS, random_unit_quaternions(rng, 20)])
    return q, -q


@pytest.fixture
def pi_rotations() -> tuple[np.ndarray, np.ndarray]:
    """Rotations by exactly π: unit axes (n, 3) and their quaternions (0, axis), shape (n, 4)."""
    axes = PI_AXES / np.linalg.norm(PI_AXES, axis=-1, keepdims=True)
    q = np.concatenate([np.zeros((len(axes), 1)), axes], axis=-1)
    return axes, q


# Browser: one Playwright driving Debian's Chromium for the whole session (a second sync Playwright in
# the same process fails), shared by the browser tests and the ledger's rendering test.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # no host but the test server's resolves: a page can fetch nothing from the network, and the
    # browser fails such a request itself (PageRecorder records it) without a Python route handler
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
]


@pytest.fixture(scope="session")
def browser():
    """Debian's Chromium driven by playwright (playwright cannot download browsers here)."""
    executable = shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(executable).exists():
        pytest.fail("Debian's chromium is missing: run `apt-get install -y chromium` (make test does it).",
                    pytrace=False)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield browser
        browser.close()
