"""Build the book strictly: every notebook executed, any warning or failing cell fails the build.

Usage (the Makefile calls this):
    python tools/build_book.py [--solutions show|hide] [--output DIR] [--site-url URL] [--jobs N]
                               [--jupyterhub-url URL] [--binderhub-url URL] [--colab-url URL]
                               [--repo-url URL]
    python tools/build_book.py --page rotation --output /tmp/page-rotation
    python tools/build_book.py --builder latex [--solutions hide] [--language cs]    (a PDF edition)

``--site-url`` is the address the site will be served from: each chapter's ``.ipynb`` download installs
the package wheel the site ships from there (default: ``make serve``'s http://127.0.0.1:8000/). The
launch buttons (JupyterHub, Binder, Colab) are off unless their URL is given, and need ``--repo-url``, the
book's repository, which also turns on the edit-this-page and open-an-issue buttons.

A whole-book build passes ``warningiserror`` and ``keep_going`` to Sphinx, so every problem of a run is
reported and the exit status is non-zero if there was any. ``--page`` builds a mini-site with a single
chapter for writing it; there cross-references to other pages cannot resolve, so warnings are listed but
do not fail the run.

``--solutions hide`` builds the student edition: every solution is left out as the pages are written, from
the same environment as the lecturer's edition, so after a build of one edition the other is only written
(no page is read or executed again; into the same ``<output>/html``, or a copy of ``<output>/.doctrees`` in
another ``--output``).

``--builder latex`` writes the book as LaTeX into ``<output>/latex`` (the student edition, ``--solutions hide``,
into ``latex-student``: written from the same environment, its solutions left out as it is written) and
compiles it with latexmk and XeLaTeX (``tools/latexpdf.py``) into ``<output>/pdf/quatbook-<language>.pdf``
or ``quatbook-<language>-student.pdf``. It shares the HTML build's directory, so myst-nb's execution cache
(``<output>/.jupyter_cache``): after ``make book`` no chapter is executed again. An HTML build links the
PDFs it finds in ``<output>/pdf`` from the sidebar and copies them into the site (``book/_ext/quatbook_latex.py``):
the lecturer's site both, the student's site (``--solutions hide``) only the student's.

Sphinx reads (and so myst-nb executes) the chapters in ``--jobs`` processes at once (default: one per CPU
this process may use); the pages are written by one process.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

from latexpdf import compile_pdf, pdf_name

ROOT = Path(__file__).resolve().parents[1]


#: the package's files that executed pages depend on: its code, its compiled catalogues and the 3D player
#: (``scenes/player``: a cell writes it next to its scene's files, so a cached page keeps the old one)
DIGESTED = (".py", ".mo", ".js", ".html")


def package_digest(root: Path) -> str:
    """A digest of the package's source: the executed pages depend on it as much as on their own text.

    >>> import tempfile
    >>> root = Path(tempfile.mkdtemp()); player = root / "src" / "quatbook" / "scenes" / "player"
    >>> player.mkdir(parents=True); _ = (player / "explorable.js").write_text("var a;")
    >>> before = package_digest(root); _ = (player / "explorable.js").write_text("var b;")
    >>> package_digest(root) != before
    True
    >>> before = package_digest(root); _ = (player / "notes.txt").write_text("not digested")
    >>> package_digest(root) == before
    True
    """
    digest = hashlib.sha256()
    for path in sorted(p for p in (root / "src" / "quatbook").rglob("*")
                       if p.suffix in DIGESTED and p.is_file() and "__pycache__" not in p.parts):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def drop_stale_cache(root: Path, out: Path) -> None:
    """Forget executed notebooks when the package changed since they ran.

    myst-nb's cache is keyed on each notebook's own cells, so after a change in ``quatbook`` a cached
    page would still show the outputs (and the verified proofs) of the old code. Sphinx's environment
    (``.doctrees``) goes too: with it, Sphinx would read no unchanged page again, so none would execute.
    """
    stamp = out / ".quatbook-digest"
    current = package_digest(root)
    if stamp.is_file() and stamp.read_text() == current:
        return
    if (out / ".jupyter_cache").exists():
        print("quatbook changed since the last build: executing every page again.")
        shutil.rmtree(out / ".jupyter_cache")
        shutil.rmtree(out / ".doctrees", ignore_errors=True)
    out.mkdir(parents=True, exist_ok=True)
    stamp.write_text(current)


#: extensions that Jupyter Book adds whose ``setup`` declares nothing about parallel reading, so that
#: Sphinx would warn (failing the strict build) and read serially. Both are safe to read in parallel: they
#: keep no per-document data in the environment. sphinx_multitoc_numbering replaces the toctree
#: collector's section numbering, which runs in the main process after the environments are merged;
#: sphinx_jupyterbook_latex only registers nodes and LaTeX-builder transforms.
PARALLEL_SAFE_UNDECLARED = ("sphinx_multitoc_numbering", "sphinx_jupyterbook_latex")


def declare_parallel_safe(modules=PARALLEL_SAFE_UNDECLARED) -> None:
    """Wrap each module's ``setup`` to declare it safe for parallel reading (writing stays undeclared)."""
    import importlib

    for name in modules:
        module = importlib.import_module(name)
        setup = module.setup
        if getattr(setup, "_quatbook_parallel", False):
            continue

        def declared(app, _setup=setup):
            metadata = _setup(app) or {}
            return {"parallel_read_safe": True, **metadata}

        declared._quatbook_parallel = True
        module.setup = declared


def merge_proof_domain() -> None:
    """sphinx-proof declares itself safe for parallel reading, but its domain has no ``merge_domaindata``,
    so merging a reading process's environment fails. Its domain data holds nothing to merge (the proofs
    are kept in ``env.proof_list``, which its own env-merge-info handler merges): merging is a no-op."""
    from sphinx_proof.domain import ProofDomain

    if "merge_domaindata" in ProofDomain.__dict__:
        return

    def merge_domaindata(self, docnames, otherdata):
        unknown = set(otherdata) - {"version"}
        if unknown:
            raise NotImplementedError(f"sphinx-proof's domain now keeps {sorted(unknown)}: merge them")

    ProofDomain.merge_domaindata = merge_domaindata


def write_serially() -> None:
    """Keep ``--jobs`` to the reading: Sphinx would check the extensions for parallel writing, warn that
    quatbook_notebooks and quatbook_site are not safe for it (failing the strict build) and write serially
    anyway. The pages are written by one process, without that warning."""
    from sphinx.application import Sphinx

    if getattr(Sphinx.is_parallel_allowed, "_quatbook_serial_write", False):
        return
    allowed = Sphinx.is_parallel_allowed

    def is_parallel_allowed(self, typ):
        return False if typ == "write" else allowed(self, typ)

    is_parallel_allowed._quatbook_serial_write = True
    Sphinx.is_parallel_allowed = is_parallel_allowed


def reap_readers() -> None:
    """Kill the reading processes that a failed parallel read leaves behind.

    When one chunk fails, Sphinx sends the others SIGTERM, which a forked reader ignores (it inherits a
    handler from the kernel machinery); blocked writing its result into a pipe nobody reads any more, it
    would keep multiprocessing's exit handler (which joins every child) waiting for ever: the build would
    hang instead of failing.
    """
    import multiprocessing

    for child in multiprocessing.active_children():
        child.kill()
        child.join(5)


#: what _config.yml says in English and an edition says in its own language
EDITION_TEXT = {
    "cs": {
        "project": "Rotace ve 3D a kvaterniony",
        "html_title": "Rotace ve 3D a kvaterniony",
        "author": "Autoři knihy quatbook podle přednášky Zbyňka Šíra (MÚ UK)",
        "html_theme_options.extra_footer": "Text CC BY-SA 4.0, kód MIT. Každou větu této knihy ověřuje sympy "
                                           "při každém sestavení.",
    },
}


def latex_dir(site: Path, language: str, solutions: str) -> Path:
    """Where ``--builder latex`` writes an edition's LaTeX: ``<site>[/<language>]/latex[-student]``.

    >>> latex_dir(Path("/b"), "en", "show").as_posix(), latex_dir(Path("/b"), "cs", "hide").as_posix()
    ('/b/latex', '/b/cs/latex-student')
    """
    out = site if language == "en" else site / language
    return out / ("latex-student" if solutions == "hide" else "latex")


def default_jobs() -> int:
    """One Sphinx reading process per CPU this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solutions", choices=["show", "hide"], default="show",
                        help="'hide' builds the student edition: no solution in the HTML")
    parser.add_argument("--page", help="build only book/<PAGE>.md (a chapter being written)")
    parser.add_argument("--output", type=Path, help="build directory (default: <root>/_build)")
    parser.add_argument("--root", type=Path, default=ROOT,
                        help="book root holding _config.yml and _toc.yml (default: this repository)")
    parser.add_argument("--site-url", default="",
                        help="the address the site is served from (the notebooks install from there); "
                             "default http://127.0.0.1:8000/")
    parser.add_argument("--repo-url", default="",
                        help="the book's repository (https://github.com/OWNER/REPO, or GitLab, Bitbucket): "
                             "edit-this-page, open-an-issue and repository buttons (none when empty)")
    for service in ("jupyterhub", "binderhub", "colab"):
        parser.add_argument(f"--{service}-url", default="",
                            help=f"show a launch button for this {service} (off when empty)")
    parser.add_argument("--builder", default="html", choices=["html", "gettext", "latex"],
                        help="'gettext' writes the translation templates (.pot) of every page; 'latex' the PDF "
                             "edition <output>/pdf/quatbook-<language>[-student].pdf")
    parser.add_argument("--no-compile", action="store_true",
                        help="with --builder latex: only write the LaTeX (tools/build_pdfs.py compiles it, while "
                             "Sphinx writes the next edition)")
    parser.add_argument("--language", default="en", choices=["en", "cs"],
                        help="'cs' builds the Czech edition from locale/cs into <output>/html/cs (its own "
                             "execution cache in <output>/cs; the notebooks run with QUATBOOK_LANGUAGE=cs)")
    parser.add_argument("--jobs", type=int, default=default_jobs(),
                        help="chapters read and executed at once (default: the number of CPUs, here %(default)s)")
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"Expected --jobs to be a whole number of processes, at least 1, got {args.jobs}.")
    if args.site_url and not re.match(r"^https?://[^/\s]+", args.site_url):
        parser.error(f"Expected --site-url to be an http(s) address such as https://course.example/book/, "
                     f"got {args.site_url!r}.")

    if args.repo_url and not re.match(r"^https://(github\.com|gitlab\.com|bitbucket\.org)/[^/\s]+/[^/\s]+/?$",
                                      args.repo_url):
        parser.error(f"Expected --repo-url to be a repository's address such as "
                     f"https://github.com/OWNER/REPO (GitHub, GitLab or Bitbucket), got {args.repo_url!r}.")
    launch = [f"--{s}-url" for s in ("jupyterhub", "binderhub", "colab") if getattr(args, f"{s}_url")]
    if launch and not args.repo_url:
        parser.error(f"Expected --repo-url with {', '.join(launch)}: a launch button opens the chapter from the "
                     f"book's repository, got no repository address.")

    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")

    from jupyter_book.sphinx import build_sphinx

    start = time.perf_counter()

    declare_parallel_safe()
    merge_proof_domain()
    write_serially()

    overrides: dict[str, object] = {}
    if args.solutions == "hide":
        # the student's edition (site and PDF) is written from the lecturer's environment without the
        # solutions: no page is read or executed again (quatbook.exercises.sphinxext)
        overrides["quatbook_solutions"] = "hide"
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
    site_url = args.site_url or "http://127.0.0.1:8000/"
    site_url = site_url if site_url.endswith("/") else site_url + "/"
    if args.language != "en":
        site_url += f"{args.language}/"  # the edition's pages, notebooks and wheel live in <site>/<language>/
    if args.site_url or args.language != "en":
        overrides["quatbook_site_url"] = site_url
    for service in ("jupyterhub", "binderhub", "colab"):
        url = getattr(args, f"{service}_url")
        if url:
            overrides[f"quatbook_{service}_url"] = url
    if args.repo_url:
        overrides["quatbook_repo_url"] = args.repo_url.rstrip("/")
    overrides["latex_individualpages"] = False
    overrides["gettext_compact"] = False
    overrides["locale_dirs"] = [(root / "locale").as_posix()]

    site = (args.output or root / "_build").resolve()
    out = site
    if args.language != "en":
        # its own build directory: myst-nb keeps its cache and executed notebooks beside the output
        out = site / args.language
        overrides["language"] = args.language
        for name, value in EDITION_TEXT[args.language].items():
            overrides[name] = value
        # each text the catalogues leave in English gets the class "untranslated", and quatbook_site fails the
        # build on it ("translated" would also be styled: Sphinx's basic.css tints such text green)
        overrides["translation_progress_classes"] = "untranslated"
        os.environ["QUATBOOK_LANGUAGE"] = args.language
    # the PDF editions: an HTML build links (and copies into the site) those that are built; the student's site
    # only the student's
    pdfs = site / "pdf"
    editions = ("show", "hide") if args.solutions == "show" else ("hide",)
    overrides["quatbook_pdfs"] = [str(pdfs / pdf_name(args.language, e)) for e in editions
                                  if (pdfs / pdf_name(args.language, e)).is_file()]
    builder_dir = out / args.builder
    doctreedir = out / ".doctrees-gettext" if args.builder == "gettext" else None
    if args.builder == "latex":
        builder_dir = latex_dir(site, args.language, args.solutions)
    # the theorem ledger's checked claims, shared by the kernels of both editions (quatbook.proofs._core.run):
    # each claim is checked once per build directory and package source; CI's clean build checks them all
    os.environ.setdefault("QUATBOOK_LEDGER_CACHE", str(site / ".ledger-cache"))
    # quaternionic's numba cache: one per build directory, so that two builds at once cannot corrupt it
    # (a corrupted cache segfaults the kernel of the "in practice" appendix).
    os.environ.setdefault("NUMBA_CACHE_DIR", str(out / ".numba_cache"))
    if (root / "src" / "quatbook").is_dir() and args.builder != "gettext":  # (outputs are not extracted)
        drop_stale_cache(root, out)
    # the execution cache's database, created here: with --jobs > 1 the reading processes would each create
    # it on a fresh build, and the second fails ("table settings already exists")
    from jupyter_cache import get_cache

    out.mkdir(parents=True, exist_ok=True)
    get_cache(out / ".jupyter_cache").db
    try:
        result = build_sphinx(
            root,
            builder_dir,
            use_external_toc=True,
            noconfig=True,
            path_config=str(root / "_config.yml"),
            confoverrides=overrides,
            builder=args.builder,
            # the catalogues are extracted from every page read afresh (an environment pickled by an earlier
            # run would keep doctrees read before a change of the extensions), with doctrees of their own
            freshenv=args.builder == "gettext",
            doctreedir=str(doctreedir) if doctreedir else None,
            warningiserror=strict,
            keep_going=True,
            jobs=args.jobs,
        )
    finally:
        reap_readers()
    if args.language != "en" and args.builder == "html" and not isinstance(result, Exception) and not result:
        edition = site / "html" / args.language
        shutil.rmtree(edition, ignore_errors=True)
        shutil.copytree(out / "html", edition)
    if not args.page and re.match(r"^https?://(127\.0\.0\.1|localhost)[:/]", site_url):
        print(f"The notebook downloads install the package from {site_url} (a local server such as make serve). "
              "For a published site, build with SITE_URL=<its address> (make) or --site-url.")
    if isinstance(result, Exception):
        print(f"The book build failed: {result!r}", file=sys.stderr)
        return 1
    if result:
        print("The book build failed: see the warnings and errors above.", file=sys.stderr)
        return int(result)
    if args.builder == "latex" and not args.no_compile:
        return write_pdf(builder_dir, pdfs / pdf_name(args.language, args.solutions), time.perf_counter() - start)
    if args.builder == "latex":
        print(f"The LaTeX: {builder_dir} (Sphinx's LaTeX {time.perf_counter() - start:.0f} s)")
    return 0


def write_pdf(latex_dir: Path, target: Path, sphinx_seconds: float) -> int:
    """Compile the LaTeX in ``latex_dir`` (tools/latexpdf.py) and copy the PDF to ``target``."""
    try:
        pdf = compile_pdf(latex_dir)
    except RuntimeError as error:
        print(error, file=sys.stderr)
        return 1
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(pdf.path, target)
    report = {"file": target.name, "pages": pdf.pages, "bytes": target.stat().st_size,
              "sphinx_seconds": round(sphinx_seconds, 1), "latexmk_seconds": round(pdf.seconds, 1), "runs": pdf.runs}
    target.with_suffix(".json").write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    print(f"The PDF: {target} ({pdf.pages} pages, {report['bytes'] / 1e6:.1f} MB; Sphinx's LaTeX "
          f"{sphinx_seconds:.0f} s, latexmk {pdf.seconds:.0f} s in {pdf.runs} XeLaTeX runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
