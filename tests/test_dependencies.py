"""The dependencies by audience: pyproject.toml's extras and dependency groups, their locks, the README.

- every direct dependency is used: imported somewhere in the repository (the package, the tests, the
  benchmarks, the tools, the book's extensions and code cells, or a Sphinx extension named in
  _config.yml), or, for the few that are not imported, used where ``NOT_IMPORTED`` says;
- each lock (``requirements-<group>.lock``, ``make lock``) pins every direct dependency of its group and
  extras, and the locks agree on every version they share;
- the README's table of dependencies names every direct dependency, and nothing else.

Each check is a function that returns the problems it finds; each is also run on an altered input that it
must reject (its negative twin).
"""

from __future__ import annotations

import ast
import functools
import re
import tomllib
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))

#: The lock of each audience: the extras and the dependency group it is compiled from (Makefile, lock).
LOCKS = {
    "book": (["notebooks", "practice"], "book"),
    "lab": (["notebooks", "practice"], "lab"),
    "bench": (["practice"], "bench"),
    "test": (["notebooks", "practice"], "test"),
}

#: Direct dependencies that no file imports, and the place (file, regular expression) that uses them.
NOT_IMPORTED = {
    "setuptools": ("book/_ext/quatbook_notebooks.py", r'"wheel", "--no-deps", "--no-build-isolation"'),
    "matplotlib": ("src/quatbook/scenes/_render.py", r'find_spec\("matplotlib"\)'),
    "jupyterlab": ("Makefile", r"\$\(BIN\)/jupyter lab "),
    "jupyterlab-myst": ("tests/test_lab.py", r"jupyterlab-myst"),
    "pytest-xdist": ("tests/browser/conftest.py", r"pytest\.mark\.xdist_group\("),  # its marker (-n, --dist)
    "sphinx-intl": ("tools/catalogues.py", r'"-m", "sphinx_intl", "update"'),
}

#: Distribution names whose import name differs (the rest: lower case, '-' as '_').
IMPORT_NAMES = {
    "numpy-quaternion": {"quaternion"},
    "pillow": {"PIL"},
    "vtk": {"vtkmodules", "vtk"},
    "jupyter-book": {"jupyter_book"},
    "sphinxcontrib-bibtex": {"sphinxcontrib.bibtex"},
}


def normalize(name: str) -> str:
    """PEP 503 name: ``Sphinx_Proof`` -> ``sphinx-proof``."""
    return re.sub(r"[-_.]+", "-", name).lower()


def requirement_name(requirement: str) -> str:
    """``quaternionic>=1.0`` -> ``quaternionic``; ``jupyter-book>=1.0.4,<2`` -> ``jupyter-book``."""
    match = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", requirement)
    if not match:
        raise ValueError(f"Expected a requirement such as 'numpy>=1.26', got {requirement!r}.")
    return normalize(match.group(1))


def extra_names(pyproject: dict, extra: str) -> set[str]:
    """The distributions of an extra, self-references (``quatbook[proofs]``) expanded."""
    project = pyproject["project"]
    names = set()
    for requirement in project["optional-dependencies"][extra]:
        name = requirement_name(requirement)
        if name == normalize(project["name"]):
            inner = re.search(r"\[([^\]]*)\]", requirement).group(1)
            for sub in inner.split(","):
                names |= extra_names(pyproject, sub.strip())
        else:
            names.add(name)
    return names


def group_names(pyproject: dict, group: str) -> set[str]:
    """The distributions of a dependency group, ``include-group`` entries expanded (PEP 735)."""
    names = set()
    for entry in pyproject["dependency-groups"][group]:
        if isinstance(entry, dict):
            names |= group_names(pyproject, entry["include-group"])
        else:
            names.add(requirement_name(entry))
    return names


def direct_dependencies(pyproject: dict) -> set[str]:
    names = {requirement_name(r) for r in pyproject["project"]["dependencies"]}
    for extra in pyproject["project"]["optional-dependencies"]:
        names |= extra_names(pyproject, extra)
    for group in pyproject["dependency-groups"]:
        names |= group_names(pyproject, group)
    return names


def lock_pins(text: str) -> dict[str, str]:
    """``{name: version}`` of a compiled requirements file."""
    return {normalize(m.group(1)): m.group(2)
            for m in re.finditer(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s\\;]+)", text, re.M)}


def _imports_of(source: str) -> set[str]:
    modules = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                modules |= {".".join(parts[:i]) for i in range(1, len(parts) + 1)}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            parts = node.module.split(".")
            modules |= {".".join(parts[:i]) for i in range(1, len(parts) + 1)}
    return modules


@functools.cache
def repository_imports(root: Path) -> frozenset[str]:
    """Every module imported by the repository's Python files and the book's code cells, and the Sphinx
    extensions that _config.yml names."""
    modules: set[str] = set()
    for folder in ("src", "tests", "benchmarks", "tools", "book/_ext"):
        for path in (root / folder).rglob("*.py"):
            modules |= _imports_of(path.read_text(encoding="utf-8"))
    for path in (root / "book").glob("*.md"):
        for cell in re.findall(r"^```\{code-cell\}[^\n]*\n(.*?)^```", path.read_text(encoding="utf-8"), re.M | re.S):
            cell = re.sub(r"\A---\n.*?\n---\n", "", cell, flags=re.S)
            code = "\n".join(line for line in cell.splitlines() if not line.lstrip().startswith(("%", "!")))
            modules |= _imports_of(code)
    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    modules |= set(config["sphinx"]["config"]["extensions"])
    return frozenset(modules)


def unused_dependencies(names: set[str], modules: set[str], root: Path,
                        not_imported: dict[str, tuple[str, str]]) -> list[str]:
    """The direct dependencies that nothing imports and nothing uses where ``not_imported`` says."""
    problems = []
    for name in sorted(names):
        imports = IMPORT_NAMES.get(name, {name.replace("-", "_")})
        if imports & modules:
            continue
        if name in not_imported:
            path, pattern = not_imported[name]
            if re.search(pattern, (root / path).read_text(encoding="utf-8")):
                continue
            problems.append(f"{name}: expected {pattern!r} in {path}, got none")
        else:
            problems.append(f"{name}: imported nowhere, and not listed in NOT_IMPORTED")
    return problems


def lock_problems(pyproject: dict, locks: dict[str, str]) -> list[str]:
    """Direct dependencies missing from their lock, and versions on which two locks disagree."""
    problems = []
    pins = {group: lock_pins(text) for group, text in locks.items()}
    for group, (extras, dependency_group) in LOCKS.items():
        wanted = {requirement_name(r) for r in pyproject["project"]["dependencies"]}
        for extra in extras:
            wanted |= extra_names(pyproject, extra)
        wanted |= group_names(pyproject, dependency_group)
        missing = sorted(wanted - set(pins[group]))
        if missing:
            problems.append(f"requirements-{group}.lock lacks {missing}: run make lock")
    for group, group_pins in pins.items():
        for name, version in group_pins.items():
            if name in pins["test"] and pins["test"][name] != version:
                problems.append(f"{name}: {version} in requirements-{group}.lock, "
                                f"{pins['test'][name]} in requirements-test.lock")
            elif name not in pins["test"]:
                problems.append(f"{name} is in requirements-{group}.lock but not in the union, requirements-test.lock")
    return problems


def readme_table_names(readme: str) -> set[str]:
    """The Python distributions named in the first column of the README's table of dependencies."""
    section = readme.split("## Dependencies, and why each is there", 1)[1].split("\n## ", 1)[0]
    names = set()
    for line in section.splitlines():
        if not line.startswith("| ") or line.startswith(("| dependency", "|---")):
            continue
        cell = re.sub(r"\s*\(.*?\)|\s+\d+(\.x)?\b", "", line.split("|")[1])  # versions, remarks
        if "npm" in line.split("|")[1]:
            continue
        names |= {normalize(part.strip()) for part in cell.split(",")}
    return names


def table_problems(names: set[str], table: set[str]) -> list[str]:
    return ([f"{n}: a direct dependency the README's table does not name" for n in sorted(names - table)]
            + [f"{n}: in the README's table but no direct dependency" for n in sorted(table - names)])


@pytest.fixture(scope="module")
def locks():
    return {group: (ROOT / f"requirements-{group}.lock").read_text(encoding="utf-8") for group in LOCKS}


def test_the_package_needs_numpy_only():
    assert [requirement_name(r) for r in PYPROJECT["project"]["dependencies"]] == ["numpy"]


def test_every_direct_dependency_is_used():
    assert unused_dependencies(direct_dependencies(PYPROJECT), repository_imports(ROOT), ROOT, NOT_IMPORTED) == []


def test_an_unused_dependency_is_reported():
    modules = repository_imports(ROOT)
    assert unused_dependencies({"trame-pyvista"}, modules, ROOT, NOT_IMPORTED) == [
        "trame-pyvista: imported nowhere, and not listed in NOT_IMPORTED"]
    moved = {"jupyterlab": ("Makefile", r"\$\(BIN\)/jupyter notebook ")}
    assert unused_dependencies({"jupyterlab"}, modules, ROOT, moved) == [
        f"jupyterlab: expected {moved['jupyterlab'][1]!r} in Makefile, got none"]


def test_removed_packages_stay_out_of_every_lock(locks):
    """trame-pyvista (with trame, trame-vuetify, trame-vtklocal, wslink, aiohttp) and imageio-ffmpeg were
    locked but never imported; trame-vtk went when the scenes got their own vtk.js player."""
    for group, text in locks.items():
        present = {"trame-pyvista", "trame", "trame-vuetify", "trame-vtklocal", "wslink", "aiohttp",
                   "imageio-ffmpeg", "trame-vtk", "trame-client"} & set(lock_pins(text))
        assert present == set(), f"requirements-{group}.lock: {sorted(present)}"


def via(text: str, name: str) -> set[str]:
    """The packages that a compiled lock says pull `name` in (its ``# via`` comment)."""
    match = re.search(rf"^{re.escape(name)}==[^\n]*\n(?:    --hash[^\n]*\n)*((?:    #[^\n]*\n)+)", text, re.M)
    if not match:
        return set()
    return {normalize(w) for w in re.findall(r"#\s+(?:via\s+)?([A-Za-z0-9][A-Za-z0-9._-]*)", match.group(1))
            if w != "via"}


def test_numba_comes_only_through_quaternionic(locks):
    """numba (and llvmlite) is no direct dependency: it comes with quaternionic, a peer library."""
    assert "numba" not in direct_dependencies(PYPROJECT)
    for group, text in locks.items():
        if "numba" in lock_pins(text):
            assert via(text, "numba") == {"quaternionic"}, group
    assert "numba" in lock_pins(locks["bench"])
    direct = "numba==0.68.1 \\\n    --hash=sha256:00\n    # via\n    #   quatbook (pyproject.toml:bench)\n    #   quaternionic\n"
    assert via(direct, "numba") == {"quatbook", "quaternionic"}


def test_each_lock_holds_its_group_and_the_locks_agree(locks):
    assert lock_problems(PYPROJECT, locks) == []


def test_a_stale_or_disagreeing_lock_is_reported(locks):
    stale = dict(locks, book=re.sub(r"^sphinx-proof==.*$", "", locks["book"], flags=re.M))
    assert lock_problems(PYPROJECT, stale) == ["requirements-book.lock lacks ['sphinx-proof']: run make lock"]
    version = lock_pins(locks["test"])["numpy"]
    drifted = dict(locks, bench=locks["bench"].replace(f"numpy=={version}", "numpy==0.0.1"))
    assert lock_problems(PYPROJECT, drifted) == [
        f"numpy: 0.0.1 in requirements-bench.lock, {version} in requirements-test.lock"]


def test_the_readme_table_names_every_direct_dependency():
    table = readme_table_names((ROOT / "README.md").read_text(encoding="utf-8"))
    assert table_problems(direct_dependencies(PYPROJECT), table) == []


def test_a_readme_table_out_of_date_is_reported():
    readme = (ROOT / "README.md").read_text(encoding="utf-8").replace("| sphinx-tojupyter |", "| trame-pyvista |")
    assert table_problems(direct_dependencies(PYPROJECT), readme_table_names(readme)) == [
        "sphinx-tojupyter: a direct dependency the README's table does not name",
        "trame-pyvista: in the README's table but no direct dependency"]

