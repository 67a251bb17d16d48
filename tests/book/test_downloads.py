"""The chapters' ``.ipynb`` downloads, taken from the built site as a student gets them.

Both editions: the site in ``_build/html`` (``make book``, which ``make test`` runs first; the same path as
the browser tests, or ``QUATBOOK_SITE``) and the student edition, built here once into
``_build/student`` (``--solutions hide``, written from the main build's environment: nothing is read or
executed again) unless it is up to date.

- Every download is clean Markdown for plain Jupyter: no MyST directive or role left, theorems and
  exercises numbered as on the website, links pointing at the site's pages.
- The first cell installs the wheel the site ships, with extras that cover every import of the chapter.
- Each exercise's ladder opens on request: every hint and the solution is a heading saved collapsed, with
  its cells under it (solution code collapsed itself too); solutions are absent from the student edition.
- As a student: a fresh virtual environment gets only the documented install (the install cell's own
  requirement, pointed at the site served on 127.0.0.1), and every notebook of both editions runs there
  headless without a cell error; "Run All" leaves every exercise unanswered (no ✔ for the student).
"""

from __future__ import annotations

import functools
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urlsplit

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = Path(os.environ.get("QUATBOOK_SITE") or ROOT / "_build" / "html").resolve()
STUDENT_OUT = Path(os.environ.get("QUATBOOK_STUDENT_BUILD", SITE.parent / "student"))
STUDENT_SITE = STUDENT_OUT / "html"
CELL_TIMEOUT = 900
WORKERS = 2  # notebooks executed at a time (one kernel each)

pytestmark = pytest.mark.book


def _load_converter():
    spec = importlib.util.spec_from_file_location("quatbook_notebooks", ROOT / "book" / "_ext" / "quatbook_notebooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


converter = _load_converter()


def _load_folding():
    """What JupyterLab folds under collapsed headings (tests/exercises/test_student_edition.py)."""
    path = ROOT / "tests" / "exercises" / "test_student_edition.py"
    spec = importlib.util.spec_from_file_location("_student_edition_folding", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module._folded, module._level


folded, heading_level = _load_folding()


def _notebooks(site: Path) -> dict[str, dict]:
    return {path.relative_to(site / "_sources").with_suffix("").as_posix(): json.loads(path.read_text())
            for path in sorted((site / "_sources").rglob("*.ipynb"))}


def _site_url(notebooks) -> str:
    (url,) = {nb["metadata"]["quatbook"]["site_url"] for nb in notebooks.values()}
    return url


@pytest.fixture(scope="module")
def site():
    if not (SITE / "index.html").is_file():
        pytest.fail(f"No built site at {SITE}: run `make book` first (make test does it).", pytrace=False)
    return SITE


@pytest.fixture(scope="module")
def student_site(site):
    """The student edition, built next to the site: written from a copy of the site's environment (its doctrees
    and execution cache), so no page is read again."""
    index = STUDENT_SITE / "index.html"
    if not index.is_file() or index.stat().st_mtime < (site / "index.html").stat().st_mtime:
        main_out = site.parent
        STUDENT_OUT.mkdir(parents=True, exist_ok=True)
        for name in (".doctrees", ".jupyter_cache", ".quatbook-digest"):
            source, target = main_out / name, STUDENT_OUT / name
            if source.is_dir():
                shutil.rmtree(target, ignore_errors=True)
                shutil.copytree(source, target)
            elif source.is_file():
                shutil.copy2(source, target)
        url = _site_url(_notebooks(site))
        started = time.monotonic()
        run = subprocess.run(
            [sys.executable, str(ROOT / "tools" / "build_book.py"), "--solutions", "hide",
             "--output", str(STUDENT_OUT), "--site-url", url],
            capture_output=True, text=True, timeout=1800,
        )
        assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
        log = re.sub(r"\x1b\[[0-9;]*m", "", run.stdout)  # without the colours
        reading = re.search(r"updating environment: (?:\[[^]]*\] )?(\d+) added, (\d+) changed", log)
        assert reading, log[-3000:]
        assert reading.groups() == ("0", "0"), f"the student edition read pages again: {reading.group(0)}"
        print(f"student edition written in {time.monotonic() - started:.0f} s")
    return STUDENT_SITE


@pytest.fixture(scope="module", params=["full", "student"])
def edition(request, site, student_site):
    return request.param, (site if request.param == "full" else student_site)


# -- what a download contains ---------------------------------------------------------------------------
MYST_LEFTOVERS = re.compile(r"^\s*(`{3,}|~{3,}|:{3,})\{[\w:-]+\}|(?<![\w^_}])\{[a-z][a-z:-]*\}`|^\(\S+\)=\s*$"
                            r"|^\+\+\+", re.MULTILINE)
LINK = re.compile(r"\]\(([^)\s]+)\)")


def test_every_notebook_page_has_a_download(edition):
    name, site = edition
    notebooks = _notebooks(site)
    pages = {path.with_suffix("").as_posix() for path in (ROOT / "book").glob("*.md")
             if converter.is_notebook(path)}
    assert {f"book/{page.split('/')[-1]}" for page in pages} <= set(notebooks), name
    for notebook in notebooks.values():
        nbformat.validate(nbformat.from_dict(notebook))
        assert notebook["metadata"]["quatbook"]["edition"] == name


def test_downloads_are_plain_markdown(edition):
    _, site = edition
    for page, notebook in _notebooks(site).items():
        for cell in notebook["cells"]:
            if cell["cell_type"] == "markdown":
                source = "".join(cell["source"])
                assert not MYST_LEFTOVERS.search(source), (page, MYST_LEFTOVERS.search(source).group(0), source[:300])


def test_myst_leftovers_are_recognised():
    for text in ["```{prf:theorem}\n", "see {prf:ref}`thm-x`", "{cite}`sir`", "(ch-rotation)=\n", ":::{note}"]:
        assert MYST_LEFTOVERS.search(text), text
    assert not MYST_LEFTOVERS.search("**Theorem 4.1** (Rodrigues) and $\\{x\\}$, `code`, `q_{n-1}`")


def _numbered(text, kinds=("Theorem", "Lemma", "Proposition", "Corollary", "Definition", "Exercise")):
    return set(re.findall(rf"\b((?:{'|'.join(kinds)}) \d+(?:\.\d+)*)\b", text))


def test_downloads_number_theorems_and_exercises_as_the_website(site):
    found = 0
    for page, notebook in _notebooks(site).items():
        html = re.sub(r"<[^>]+>", "", (site / f"{page}.html").read_text(encoding="utf-8")).replace("\xa0", " ")
        markdown = "\n".join("".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "markdown")
        headers = set(re.findall(r"^\*\*([A-Z][a-z]+ \d+\.\d+)\*\*", markdown, re.MULTILINE))
        headers |= set(re.findall(r"^###### (Exercise \d+\.\d+)\b", markdown, re.MULTILINE))
        assert headers <= _numbered(html), (page, headers - _numbered(html))
        found += len(headers)
    assert found > 50


def test_downloads_link_to_the_site(edition):
    _, site = edition
    notebooks = _notebooks(site)
    base = _site_url(notebooks)
    for page, notebook in notebooks.items():
        for cell in notebook["cells"]:
            if cell["cell_type"] != "markdown":
                continue
            for target in LINK.findall("".join(cell["source"])):
                if urlsplit(target).scheme in ("http", "https") and not target.startswith(base):
                    continue  # a link to another site (the lecture, a library's documentation)
                assert target.startswith(base), (page, target)
                path = urlsplit(target).path[len(urlsplit(base).path):]
                assert (site / path).is_file(), (page, target)


def test_references_and_citations_read_as_text(site):
    text = "\n".join("".join(c["source"]) for nb in _notebooks(site).values() for c in nb["cells"])
    assert re.search(r"\[Theorem \d+\.\d+\]\(http", text)  # {prf:ref}
    assert re.search(r"\[\(\d+\.\d+\)\]\(http[^)]*#equation-", text)  # {eq}
    assert re.search(r"\[[^\]]*\d{4}[^\]]*\]\(http[^)]*bibliography\.html#", text)  # {cite}


def _install(notebook):
    cell = notebook["cells"][0]
    assert cell["cell_type"] == "code" and "install" in cell["metadata"].get("tags", [])
    match = re.search(r'%pip install --quiet "quatbook\[([\w,]+)\] @ (\S+\.whl)"', "".join(cell["source"]))
    assert match, cell["source"]
    return match.group(1).split(","), match.group(2)


def test_first_cell_installs_the_wheel_the_site_ships(edition):
    _, site = edition
    notebooks = _notebooks(site)
    base = _site_url(notebooks)
    for page, notebook in notebooks.items():
        extras, url = _install(notebook)
        assert url.startswith(base + converter.WHEELS + "/"), (page, url)
        assert (site / url[len(base):]).is_file(), url
        assert sum(1 for cell in notebook["cells"] if "%pip" in "".join(cell["source"])) == 1


def test_the_extras_cover_every_import(site):
    extras = converter.extra_requirements(ROOT / "pyproject.toml")
    for page, notebook in _notebooks(site).items():
        named, _ = _install(notebook)
        modules = converter.imported_modules(
            ["".join(c["source"]) for c in notebook["cells"][1:] if c["cell_type"] == "code"])
        needed = converter.chapter_extras(modules, extras)
        assert set(needed) <= set(named), (page, needed, named)
    assert "pyquaternion" in extras["practice"] and "pyquaternion" not in extras["notebooks"]
    assert {"sympy", "pyvista", "scipy"} <= extras["notebooks"]


def test_the_extras_cover_every_import_of_the_sources():
    """Every chapter's imports (read from book/*.md, no build needed) are provided by quatbook's extras.

    Cells tagged ``remove-cell`` are left out: they are not on the page, so not in the download either
    (the preface's ``myst_nb.glue`` cell, which only the build needs)."""
    import jupytext

    extras = converter.extra_requirements(ROOT / "pyproject.toml")
    for path in sorted((ROOT / "book").glob("*.md")):
        if converter.is_notebook(path):
            code = [cell.source for cell in jupytext.read(path).cells if cell.cell_type == "code"
                    and "remove-cell" not in cell.metadata.get("tags", [])]
            assert set(converter.chapter_extras(converter.imported_modules(code), extras)) <= set(converter.EXTRAS_ORDER)


def test_the_converter_doctests():
    import doctest

    result = doctest.testmod(converter)
    assert result.failed == 0 and result.attempted >= 4


def test_an_import_no_extra_provides_is_named():
    extras = converter.extra_requirements(ROOT / "pyproject.toml")
    with pytest.raises(ValueError, match="'tensorflow'.*no extra of quatbook provides"):
        converter.chapter_extras({"numpy", "tensorflow"}, extras, {"tensorflow": ["tensorflow"]})
    assert converter.chapter_extras({"quaternion", "sympy"}, extras,
                                    {"quaternion": ["numpy-quaternion"], "sympy": ["sympy"]}) == ["notebooks", "practice"]


def test_every_rung_opens_on_request_and_solutions_are_absent_for_students(edition):
    """Hint 1, hint 2, ..., then the solution, each a heading saved collapsed (JupyterLab / Notebook 7;
    classic Notebook's collapsible headings) with its own cells folded under it and nothing else."""
    name, site = edition
    hints = 0
    for page, notebook in _notebooks(site).items():
        cells = notebook["cells"]
        solutions = [c for c in cells if converter.SOLUTION_TAG in c["metadata"].get("tags", [])]
        exercises = [k for k, c in enumerate(cells) if c["cell_type"] == "markdown"
                     and re.match(r"###### Exercise \d", "".join(c["source"]))]
        rungs = [(k, "".join(c["source"])) for k, c in enumerate(cells)
                 if c["metadata"].get("jp-MarkdownHeadingCollapsed")]
        for k, heading in rungs:
            assert heading_level(cells[k]) == 6 and cells[k]["metadata"]["heading_collapsed"] is True, (page, heading)
        for start, end in zip(exercises, exercises[1:] + [len(cells)]):
            ladder = [h for k, h in rungs if start < k < end]
            numbers = [int(m.group(1)) for h in ladder for m in [re.fullmatch(r"###### Hint (\d+)", h)] if m]
            assert numbers == list(range(1, len(numbers) + 1)), (page, ladder)  # hint 1, hint 2, ...
            hints += len(numbers)
            expected = ["###### Solution to"] if name == "full" else []
            assert [h[:18] for h in ladder[len(numbers):]] == expected, (page, ladder)  # then the solution
        for cell, by in zip(cells, folded(cells)):
            rung = {converter.HINT_TAG, converter.SOLUTION_TAG} & set(cell["metadata"].get("tags", []))
            if by is not None:
                assert rung, (page, "folded under", by, "".join(cell["source"])[:80])
            elif rung:
                assert cell["metadata"].get("jp-MarkdownHeadingCollapsed"), (page, "".join(cell["source"])[:80])
        if name == "student":
            assert solutions == [], page
            assert not any("solution" in "".join(c["source"]) and "require()" in "".join(c["source"])
                           for c in cells), page
            continue
        for cell in solutions:
            if cell["cell_type"] == "code":
                assert cell["metadata"]["jupyter"] == {"source_hidden": True, "outputs_hidden": True}
                assert not re.search(r"\banswer\s*=", "".join(cell["source"])), (page, cell["source"])
    assert hints > 0


# -- as a student: a fresh venv with only the documented install, every notebook run headless -------
class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


@pytest.fixture(scope="module")
def served(site, student_site):
    """Both editions served on 127.0.0.1: {edition: base URL}."""
    servers, urls = [], {}
    for name, directory in (("full", site), ("student", student_site)):
        server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_QuietHandler, directory=str(directory)))
        threading.Thread(target=server.serve_forever, daemon=True).start()
        servers.append(server)
        urls[name] = f"http://127.0.0.1:{server.server_address[1]}/"
    yield urls
    for server in servers:
        server.shutdown()
        server.server_close()


def _uv():
    uv = Path(sys.executable).with_name("uv")
    return str(uv) if uv.is_file() else shutil.which("uv")


@pytest.fixture(scope="module")
def student_venv(tmp_path_factory, site, served):
    """A fresh venv: ipykernel (the student's Jupyter) and the install cell's own requirement."""
    venv = tmp_path_factory.mktemp("student") / "venv"
    started = time.monotonic()
    base = sys._base_executable if hasattr(sys, "_base_executable") else sys.executable
    subprocess.run([_uv(), "venv", "--quiet", "--seed", "--python", base, str(venv)], check=True)
    python = venv / "bin" / "python"
    requirements = set()
    for notebook in _notebooks(site).values():
        extras, url = _install(notebook)
        relative = url[len(notebook["metadata"]["quatbook"]["site_url"]):]
        requirements.add(f"quatbook[{','.join(extras)}] @ {served['full']}{relative}")
    subprocess.run([_uv(), "pip", "install", "--quiet", "--python", str(python), "ipykernel",
                    *sorted(requirements)], check=True, timeout=1800)
    print(f"student venv created in {time.monotonic() - started:.0f} s")
    kernels = venv.parent / "kernels" / "quatbook-student"
    kernels.mkdir(parents=True)
    (kernels / "kernel.json").write_text(json.dumps({
        "argv": [str(python), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "quatbook student", "language": "python"}))
    return venv


def _point_at(notebook, base):
    """The notebook with its install cell pointed at the site served on 127.0.0.1."""
    notebook = nbformat.from_dict(json.loads(json.dumps(notebook)))
    built = notebook.metadata["quatbook"]["site_url"]
    notebook.cells[0].source = notebook.cells[0].source.replace(built, base)
    return notebook


def _text(cell):
    return "".join(o.get("text", "") + o.get("data", {}).get("text/plain", "") for o in cell.get("outputs", []))


def _run(notebook, specs, env, workdir):
    """Execute one notebook in the student kernel (its own process, shut down afterwards); seconds."""
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient

    workdir.mkdir(parents=True)
    manager = KernelManager(kernel_name="quatbook-student", kernel_spec_manager=specs)
    client = NotebookClient(notebook, km=manager, timeout=CELL_TIMEOUT, allow_errors=False,
                            resources={"metadata": {"path": str(workdir)}})
    started = time.monotonic()
    try:
        client.execute(env=env, cwd=str(workdir))
    finally:
        if manager.has_kernel:
            manager.shutdown_kernel(now=True)
    return time.monotonic() - started


def test_every_download_runs_in_a_fresh_student_venv(site, student_site, served, student_venv, tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    from jupyter_client.kernelspec import KernelSpecManager

    specs = KernelSpecManager(kernel_dirs=[str(student_venv.parent / "kernels")])
    env = {key: value for key, value in os.environ.items() if not key.startswith(("VIRTUAL_ENV", "PYTHONPATH"))}
    env["PATH"] = f"{student_venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba")
    # the ledger's claims checked by the build (the same package source): the notebooks run, not re-prove
    env["QUATBOOK_LEDGER_CACHE"] = str(site.parent / ".ledger-cache")
    jobs = {}
    for name, directory, base in (("full", site, served["full"]), ("student", student_site, served["student"]),
                                  ("czech", site / "cs", served["full"] + "cs/")):
        for page, raw in _notebooks(directory).items():
            jobs[(name, page)] = _point_at(raw, base)
    started = time.monotonic()
    with ThreadPoolExecutor(max_workers=WORKERS) as pool:
        futures = {key: pool.submit(_run, notebook, specs, env, tmp_path / key[0] / key[1].replace("/", "-"))
                   for key, notebook in jobs.items()}
        times = {key: future.result() for key, future in futures.items()}
    from quatbook.i18n import translator

    unanswered = {"full": "Not answered yet", "student": "Not answered yet",
                  "czech": translator("exercises", "cs")("Not answered yet")}  # the Czech notebooks speak Czech
    assert unanswered["czech"] != unanswered["full"]
    for (name, page), notebook in jobs.items():
        for index, cell in enumerate(notebook.cells):
            if cell.cell_type == "code" and re.search(r"ex\.check_\w+\(answer\)", cell.source):
                assert unanswered[name] in _text(cell), (name, page, index, _text(cell))
                assert "✔" not in _text(cell), (name, page, index)
    print(f"executed {len(times)} notebooks in {time.monotonic() - started:.0f} s ({WORKERS} at a time): "
          + ", ".join(f"{name}:{page.split('/')[-1]} {seconds:.0f}s" for (name, page), seconds in sorted(times.items())))
