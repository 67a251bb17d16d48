"""Build the PDF editions: each language's lecturer's and student's PDF, in ``<output>/pdf``.

Usage (``make pdf`` calls this, then builds the site, which links the PDFs, from the same execution cache):
    python tools/build_pdfs.py [--languages en cs] [--output DIR]

Sphinx writes the editions' LaTeX one after the other (``tools/build_book.py --builder latex --no-compile``:
the editions of one language share its environment and execution cache, and the first language's build
fills the ledger's cache for the next), and latexmk compiles each (``tools/latexpdf.py``) in the background
while Sphinx writes the next one: on two cores the two kinds of work overlap.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from build_book import ROOT, latex_dir, write_pdf
from latexpdf import pdf_name

EDITIONS = ("show", "hide")  # the lecturer's (with the solutions), the student's


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--languages", nargs="+", default=["en", "cs"], choices=["en", "cs"],
                        help="the editions' languages, in the order they are written (default: en cs)")
    parser.add_argument("--output", type=Path, default=ROOT / "_build", help="build directory (default: _build)")
    args = parser.parse_args(argv)
    site = args.output.resolve()
    started = time.perf_counter()
    compiles = {}
    with ThreadPoolExecutor(max_workers=1) as latexmk:
        for language in args.languages:
            for solutions in EDITIONS:
                sphinx_started = time.perf_counter()
                run = subprocess.run([sys.executable, str(Path(__file__).with_name("build_book.py")),
                                      "--builder", "latex", "--no-compile", "--output", str(site),
                                      "--language", language, "--solutions", solutions])
                if run.returncode:
                    print(f"Sphinx's LaTeX of {pdf_name(language, solutions)} failed.", file=sys.stderr)
                    return run.returncode
                target = site / "pdf" / pdf_name(language, solutions)
                compiles[target.name] = latexmk.submit(write_pdf, latex_dir(site, language, solutions), target,
                                                       time.perf_counter() - sphinx_started)
        failed = [name for name, job in compiles.items() if job.result()]
    if failed:
        print(f"latexmk failed for {', '.join(failed)}: see above.", file=sys.stderr)
        return 1
    print(f"The PDF editions ({len(compiles)}) in {time.perf_counter() - started:.0f} s: {site / 'pdf'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
