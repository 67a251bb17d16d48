"""Build the book strictly: every notebook executed, any warning or failing cell fails the build.

Usage (the Makefile calls this):
    python tools/build_book.py [--solutions show|hide] [--output DIR]
    python tools/build_book.py --page rotation --output /tmp/page-rotation

A whole-book build passes ``warningiserror`` and ``keep_going`` to Sphinx, so every problem of a run is
reported and the exit status is non-zero if there was any. ``--page`` builds a mini-site with a single
chapter for writing it; there cross-references to other pages cannot resolve, so warnings are listed but
do not fail the run.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def package_digest(root: Path) -> str:
    """A digest of the package's source: the executed pages depend on it as much as on their own text."""
    digest = hashlib.sha256()
    for path in sorted((root / "src" / "quatbook").rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def drop_stale_cache(root: Path, out: Path) -> None:
    """Forget executed notebooks when the package changed since they ran.

    myst-nb's cache is keyed on each notebook's own cells, so after a change in ``quatbook`` a cached
    page would still show the outputs (and the verified proofs) of the old code.
    """
    stamp = out / ".quatbook-digest"
    current = package_digest(root)
    if stamp.is_file() and stamp.read_text() == current:
        return
    if (out / ".jupyter_cache").exists():
        print("quatbook changed since the last build: executing every page again.")
        shutil.rmtree(out / ".jupyter_cache")
    out.mkdir(parents=True, exist_ok=True)
    stamp.write_text(current)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solutions", choices=["show", "hide"], default="show",
                        help="'hide' builds the student edition: no solution in the HTML")
    parser.add_argument("--page", help="build only book/<PAGE>.md (a chapter being written)")
    parser.add_argument("--output", type=Path, help="build directory (default: <root>/_build)")
    parser.add_argument("--root", type=Path, default=ROOT,
                        help="book root holding _config.yml and _toc.yml (default: this repository)")
    args = parser.parse_args(argv)

    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")

    from jupyter_book.sphinx import build_sphinx

    overrides: dict[str, object] = {}
    if args.solutions == "hide":
        overrides["hide_solutions"] = True
    root = args.root.resolve()
    toc = root / "_toc.yml"
    strict = True
    if args.page:
        page = root / "book" / f"{args.page}.md"
        if not page.is_file():
            parser.error(f"Expected --page to name a chapter file book/<PAGE>.md, got {args.page!r}.")
        tmp = Path(tempfile.mkdtemp(prefix=f"toc-{args.page}-"))
        toc = tmp / "_toc.yml"
        toc.write_text(f"format: jb-book\nroot: book/{args.page}\n")
        strict = False
    overrides["external_toc_path"] = toc.as_posix()
    overrides["latex_individualpages"] = False

    out = (args.output or root / "_build").resolve()
    if (root / "src" / "quatbook").is_dir():
        drop_stale_cache(root, out)
    result = build_sphinx(
        root,
        out / "html",
        use_external_toc=True,
        noconfig=True,
        path_config=str(root / "_config.yml"),
        confoverrides=overrides,
        builder="html",
        warningiserror=strict,
        keep_going=True,
    )
    if isinstance(result, Exception):
        print(f"The book build failed: {result!r}", file=sys.stderr)
        return 1
    if result:
        print("The book build failed: see the warnings and errors above.", file=sys.stderr)
        return int(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
