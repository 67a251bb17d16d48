"""myst-nb turns the ledger's ``show`` output into display math that Sphinx hands to MathJax.

A two-page Sphinx project with myst-nb executes ``show`` and ``show_twin`` in a kernel and
builds HTML with warnings as errors; the test reads the math blocks back from the HTML.
"""

from __future__ import annotations

import html
import re
import subprocess
import sys
import textwrap

PAGE = textwrap.dedent('''\
    ---
    jupytext:
      text_representation:
        extension: .md
        format_name: myst
    kernelspec:
      display_name: Python 3
      language: python
      name: python3
    ---
    # Ledger

    ```{code-cell} ipython3
    from quatbook.proofs import show, show_twin
    show("prop-noncommutative")
    ```

    ```{code-cell} ipython3
    show_twin("prop-nonunit-rotation")
    ```
    ''')

CONF = textwrap.dedent('''\
    extensions = ["myst_nb"]
    nb_execution_mode = "force"
    nb_execution_raise_on_error = True
    master_doc = "index"
    exclude_patterns = ["_build"]
    ''')


def test_show_output_becomes_a_mathjax_display_block(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    (src / "conf.py").write_text(CONF)
    (src / "index.md").write_text(PAGE)
    out = tmp_path / "html"
    proc = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-W", "-q", str(src),
                           str(out)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    page = (out / "index.html").read_text()
    blocks = [html.unescape(b) for b in
              re.findall(r'<div class="[^"]*\bmath\b[^"]*">(.*?)</div>', page, flags=re.S)]
    assert len(blocks) == 2, blocks
    shown, twin = blocks
    assert r"\begin{aligned}" in shown and shown.count(r"\checkmark") == 2
    assert r"\text{✗}" in twin and "residual" in twin
    assert "Traceback" not in page
