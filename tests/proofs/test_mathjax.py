"""Every block the ledger renders typesets in MathJax 3 with the base and ams packages only.

The LaTeX blocks are wrapped as Sphinx wraps a display-math node (``\\begin{split}`` around
a part that contains ``\\\\``); the pieces of the HTML form are typeset as the inline math
they are in the page. The book's own MathJax (node_modules/mathjax) typesets them under
node; an undefined macro or a malformed environment is an error.
"""

from __future__ import annotations

import html
import json
import pathlib
import re
import shutil
import subprocess

import pytest

from quatbook import proofs

ROOT = pathlib.Path(__file__).resolve().parents[2]
MATHJAX = ROOT / "node_modules" / "mathjax"

SCRIPT = """
const fs = require('fs');
const items = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
require(process.argv[3]).init({
  loader: {load: ['input/tex-base', '[tex]/ams', 'output/svg', 'adaptors/liteDOM']},
  tex: {packages: ['base', 'ams'], formatError: (jax, err) => { throw err; }},
}).then((MathJax) => {
  const out = [];
  for (const [name, tex, display] of items) {
    try { MathJax.tex2svg(tex, {display: display !== false}); out.push([name, null]); }
    catch (e) { out.push([name, String(e.message || e)]); }
  }
  process.stdout.write(JSON.stringify(out));
}).catch((e) => { console.error(e); process.exit(2); });
"""


def _as_sphinx_wraps_it(latex_block: str) -> str:
    body = latex_block.strip()
    assert body.startswith("$$") and body.endswith("$$")
    body = body[2:-2].strip()
    return r"\begin{split}" + body + r"\end{split}" if r"\\" in body else body


def _typeset(items, tmp_path):
    if shutil.which("node") is None or not MATHJAX.exists():
        pytest.skip("needs node and node_modules/mathjax (make assets)")
    data = tmp_path / "items.json"
    data.write_text(json.dumps(items))
    script = tmp_path / "typeset.js"
    script.write_text(SCRIPT)
    out = subprocess.run(["node", str(script), str(data), str(MATHJAX)], capture_output=True,
                         text=True, timeout=300, check=True)
    return {name: err for name, err in json.loads(out.stdout)}


def test_every_show_and_twin_block_typesets_with_ams_only(tmp_path):
    items = []
    for label in proofs.labels():
        items.append([label, _as_sphinx_wraps_it(proofs.show(label)._repr_latex_())])
        items.append([label + " (twin)", _as_sphinx_wraps_it(proofs.show_twin(label)._repr_latex_())])
    items.append(["errata", _as_sphinx_wraps_it(proofs.show_errata()._repr_latex_())])
    errors = {k: v for k, v in _typeset(items, tmp_path).items() if v is not None}
    assert errors == {}


def test_typesetting_check_can_fail(tmp_path):
    result = _typeset([["bad", r"\begin{aligned} a \boldsymbol{x} \end{aligned}"]], tmp_path)
    assert "boldsymbol" in result["bad"]


def _html_math(html_text: str) -> list:
    """The TeX of every ``span.math`` of an HTML display, as MathJax reads it from the page."""
    pieces = []
    for raw in re.findall(r'<span class="math\b[^"]*"[^>]*>(.*?)</span>', html_text, flags=re.S):
        tex = html.unescape(raw)
        assert tex.startswith(r"\(") and tex.endswith(r"\)"), tex
        pieces.append(tex[2:-2])
    return pieces


def test_every_math_piece_of_the_html_displays_typesets_with_ams_only(tmp_path):
    items = []
    displays = [(label, proofs.show(label)) for label in proofs.labels()]
    displays += [(label + " (twin)", proofs.show_twin(label)) for label in proofs.labels()]
    displays.append(("errata", proofs.show_errata()))
    for name, display in displays:
        pieces = _html_math(display._repr_html_())
        assert pieces, name
        items += [[f"{name} #{k}", tex, False] for k, tex in enumerate(pieces)]
    errors = {k: v for k, v in _typeset(items, tmp_path).items() if v is not None}
    assert errors == {}
    assert len(items) > 3 * len(displays)  # a chain is many short pieces, not one block


def test_typesetting_check_catches_a_piece_cut_inside_a_group(tmp_path):
    # what splitting a chain inside braces would give: the check must reject it
    result = _typeset([["cut", r"\displaystyle q|_{w", False]], tmp_path)
    assert result["cut"] is not None
