"""The HTML form of the ledger's displays: valid, escaped, one row per step, readable marks.

myst-nb puts ``text/html`` into the website, so this is what readers see: a table with one
row per step (``<tbody><tr>``), a list with one item per erratum, math in ``span.math``
(the class Sphinx's MathJax configuration processes), no ids (several displays share a
page), no scripts, and marks that do not rely on colour alone.
"""

from __future__ import annotations

import pathlib
import re
from html.parser import HTMLParser

import pytest
import sympy as sp

from quatbook import proofs
from quatbook.proofs import Claim, ClaimFailed, Step, Twin
from quatbook.proofs import _core, _render
from quatbook.proofs._render import split_clauses, split_relations

VOID = {"br", "col", "hr", "img", "input", "meta", "link", "wbr"}
WCAG_AA_TEXT = 4.5
x = sp.Symbol("x")


class Outline(HTMLParser):
    """Checks nesting while parsing and collects what the tests look at."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack = []
        self.errors = []
        self.ids = []
        self.tags = []
        self.body_rows = 0
        self.list_items = 0
        self.math = []  # the text of every span.math
        self.hidden_text = []  # text of elements styled for screen readers only
        self.text = []
        self._math_depth = None
        self._hidden_depth = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.append(tag)
        if "id" in attrs:
            self.ids.append(attrs["id"])
        if tag == "tr" and "tbody" in self.stack:
            self.body_rows += 1
        if tag == "li" and self.stack and self.stack[-1] == "ol":
            self.list_items += 1
        if tag in VOID:
            return
        self.stack.append(tag)
        if tag == "span" and "math" in (attrs.get("class") or "").split():
            self._math_depth = len(self.stack)
            self.math.append("")
        if "clip:rect(0,0,0,0)" in (attrs.get("style") or "") and self._hidden_depth is None:
            self._hidden_depth = len(self.stack)
            self.hidden_text.append("")

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else None}>")
            return
        if self._math_depth == len(self.stack):
            self._math_depth = None
        if self._hidden_depth == len(self.stack):
            self._hidden_depth = None
        self.stack.pop()

    def handle_data(self, data):
        if self._math_depth is not None:
            self.math[-1] += data
        else:
            self.text.append(data)
        if self._hidden_depth is not None:
            self.hidden_text[-1] += data

    def close(self):
        super().close()
        if self.stack:
            self.errors.append(f"unclosed {self.stack}")


def outline(html_text: str) -> Outline:
    parser = Outline()
    parser.feed(html_text)
    parser.close()
    return parser


def math_pieces(html_text: str) -> list:
    """The TeX of every math piece, without its ``\\(...\\)`` delimiters."""
    pieces = []
    for m in outline(html_text).math:
        assert m.startswith(r"\(") and m.endswith(r"\)"), m
        pieces.append(m[2:-2])
    return pieces


def assert_wellformed(html_text: str, where: str):
    parsed = outline(html_text)
    assert parsed.errors == [], where
    assert parsed.ids == [], f"{where}: ids collide when a page shows several displays"
    assert "script" not in parsed.tags and "link" not in parsed.tags, where
    assert not re.search(r"https?://|url\(", html_text), f"{where}: no external asset"
    return parsed


@pytest.mark.parametrize("label", proofs.labels())
def test_claim_html_has_one_verified_row_per_step(label):
    result = proofs.verify(label)
    parsed = assert_wellformed(proofs.show(label)._repr_html_(), label)
    n = len(result.steps)
    assert parsed.body_rows == n
    text = "".join(parsed.text)
    assert text.count("✓") == n
    assert parsed.hidden_text.count("verified") == n  # what a screen reader says for ✓
    assert "✗" not in text
    for method in {r.step.method for r in result.steps}:
        assert method in text
    assert f"{n} step{'s' if n != 1 else ''} verified" in text


@pytest.mark.parametrize("label", proofs.labels())
def test_twin_html_marks_the_rejected_steps_in_words_and_shows_their_residuals(label):
    result = proofs.verify(label)
    parsed = assert_wellformed(proofs.show_twin(label)._repr_html_(), label)
    assert parsed.body_rows == len(result.twin_steps)
    bad = sum(not r.ok for r in result.twin_steps)
    good = len(result.twin_steps) - bad
    text = "".join(parsed.text)
    # colour is not the only cue: a symbol and a word on each rejected step
    assert text.count("✗") == bad + 1 and text.count("rejected") == bad
    assert text.count("residual (left side minus right side, reduced)") == bad
    assert f"Rejected: {bad} line" in text
    assert parsed.hidden_text.count("verified") == good
    assert result.claim.twin.description in text


def test_twin_html_keeps_the_residual_with_its_denominator():
    pieces = math_pieces(proofs.show_twin("prop-nonunit-rotation")._repr_html_())
    assert any(r"\nu^{2}" in p for p in pieces)  # the residual keeps its denominator ‖p‖²


def test_errata_html_has_one_item_per_formula_with_check_residual_and_correction():
    entries = proofs.errata()
    parsed = assert_wellformed(proofs.show_errata()._repr_html_(), "errata")
    assert parsed.list_items == len(entries)
    text = "".join(parsed.text)
    for word in ("printed", "check", "residual", "corrected"):
        assert text.count(word) >= len(entries), word
    assert text.count("✗") == len(entries)
    for e in entries:
        assert e["label"] in text


def test_html_escapes_every_text_piece(monkeypatch):
    title = 'a <script>alert("x")</script> & b'
    statement = r"x < 2 \land x > 1"

    def builder():
        return Claim("thm-test-escape", "algebra", title, statement, [Step(x**2, x * x, reason="<b>")],
                     Twin("<i>twin</i> & more", [Step(x, x + 1, reason="1 < 2")]))

    monkeypatch.setitem(_core._BUILDERS, "thm-test-escape", ("algebra", builder))
    shown = proofs.show("thm-test-escape")._repr_html_()
    twin = proofs.show_twin("thm-test-escape")._repr_html_()
    for html_text in (shown, twin):
        assert_wellformed(html_text, "escape")
        assert "<script" not in html_text and "<b>" not in html_text and "<i>" not in html_text
    assert "&lt;script&gt;" in shown and "&amp; b" in shown and "&lt;b&gt;" in shown
    assert r"x &lt; 2 \land x &gt; 1" in shown
    assert statement in math_pieces(shown)[0]  # the parser gives back the TeX unchanged
    assert "&lt;i&gt;twin&lt;/i&gt; &amp; more" in twin


def test_show_still_raises_for_a_failing_step_before_anything_is_displayed(monkeypatch):
    def builder():
        return Claim("thm-test-broken-html", "algebra", "t", "x", [Step(x + 1, x)],
                     Twin("t", [Step(x, x + 1)]))

    monkeypatch.setitem(_core._BUILDERS, "thm-test-broken-html", ("algebra", builder))
    with pytest.raises(ClaimFailed, match=r"failed at step 1 \(expand\): residual 1"):
        proofs.show("thm-test-broken-html")
    # rendered directly (no show), a failing step is marked in words, not with a check mark
    html_text = _render.render_claim(proofs.verify("thm-test-broken-html"))._repr_html_()
    text = "".join(outline(html_text).text)
    assert "failed" in text and "✓" not in text and "residual" in text


def test_every_wide_math_piece_scrolls_in_its_own_box_not_the_page():
    html_text = proofs.show("thm-rodrigues")._repr_html_()
    # every span.math sits directly in a box with overflow-x:auto, or in a reason's text
    boxes = re.findall(r'<div style="([^"]*)"><span class="math', html_text)
    assert len(boxes) == len(math_pieces(html_text))
    assert all("overflow-x:auto" in style for style in boxes)
    # the theme clips span.math at its container (overflow: hidden); the pieces opt out
    assert html_text.count('class="math notranslate nohighlight" style="max-width:none;'
                           'overflow:visible"') == len(boxes)
    assert "table-layout:fixed" in html_text


def test_chains_are_split_one_relation_per_line():
    html_text = proofs.show("thm-rodrigues")._repr_html_()
    pieces = math_pieces(html_text)
    lhs = r"\mathbf r' = (\mathbf r')_1 + (\mathbf r')_2 = \mathbf r_1 + \mathbf r_2\cos\theta + \mathbf v\sin\theta"
    assert r"\displaystyle \mathbf r'" in pieces
    assert r"\displaystyle = (\mathbf r')_1 + (\mathbf r')_2" in pieces
    assert not any(lhs in p for p in pieces)


def _balanced(tex):
    return tex.count("{") == tex.count("}") and tex.count(r"\left") == tex.count(r"\right") and (
        tex.count(r"\begin") == tex.count(r"\end"))


def test_split_relations_cuts_only_outside_groups():
    assert split_relations("a = b = c") == ["a", "= b", "= c"]
    assert split_relations(r"x_{i = 1} = \left(a = b\right)") == ["x_{i = 1}", r"= \left(a = b\right)"]
    assert split_relations(r"\begin{pmatrix} a = b \end{pmatrix} = 1") == [
        r"\begin{pmatrix} a = b \end{pmatrix}", "= 1"]
    assert split_relations("a < b") == ["a < b"]
    assert split_relations("= b") == ["= b"]
    assert split_relations(r"q = (s, \mathbf v),\ \mathbf v = (x, y, z)") == [
        "q", r"= (s, \mathbf v),\ \mathbf v = (x, y, z)"]


def test_split_pieces_of_every_display_are_balanced_and_lose_nothing():
    for label in proofs.labels():
        c = proofs.get_claim(label)
        pieces = split_clauses(c.statement)
        assert all(_balanced(p) for p in pieces), label
        squeeze = lambda t: re.sub(r"\s+|\\q?quad|\\[ ,;]", "", t)  # noqa: E731
        assert squeeze("".join(pieces)) == squeeze(c.statement), label
        for s in c.steps + c.twin.steps:
            for tex in (s.latex, s.lhs_latex, s.rhs_latex):
                if tex:
                    pieces = split_relations(tex)
                    assert all(_balanced(p) for p in pieces), (label, tex)
                    assert re.sub(r"\s+", "", "".join(pieces)) == re.sub(r"\s+", "", tex)


def _luminance(hex_colour):
    channels = [int(hex_colour[i:i + 2], 16) / 255 for i in (1, 3, 5)]
    lin = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def _contrast(a, b):
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def _theme_colours():
    """The colours of the site's themes per mode; a later rule wins, as in the page."""
    import pydata_sphinx_theme
    import sphinx_book_theme

    sheets = [next(pathlib.Path(module.__file__).parent.rglob(name)) for module, name in (
        (pydata_sphinx_theme, "pydata-sphinx-theme.css"), (sphinx_book_theme, "sphinx-book-theme.css"))]
    found = {"light": {}, "dark": {}}
    for sheet in sheets:
        text = sheet.read_text()
        for mode in found:
            for block in re.findall(r"html\[data-theme=" + mode + r"\]\{([^}]*)\}", text):
                found[mode].update(re.findall(r"--pst-color-([a-z-]+):(#[0-9a-f]{6}|#[0-9a-f]{3})\b", block))
    for colours in found.values():
        for name, value in colours.items():
            if len(value) == 4:
                colours[name] = "#" + "".join(2 * ch for ch in value[1:])
    return found


def test_marks_have_aa_contrast_in_both_theme_modes_and_without_the_theme():
    theme = _theme_colours()
    for name, var in (("success", _render.OK_COLOUR), ("danger", _render.BAD_COLOUR)):
        assert f"--pst-color-{name}" in var
        fallback = re.search(r"#[0-9a-f]{6}", var).group(0)
        assert _contrast(fallback, "#ffffff") >= WCAG_AA_TEXT, name
        for mode, colours in theme.items():
            assert _contrast(colours[name], colours["background"]) >= WCAG_AA_TEXT, (name, mode)


def test_contrast_check_can_fail():
    assert _contrast("#777777", "#ffffff") < WCAG_AA_TEXT  # a mid grey on white: 4.48:1


def test_outline_parser_reports_misnested_html():
    assert outline("<div><span></div></span>").errors
    assert outline("<table><tbody><tr><td>a</td></tr></tbody></table>").body_rows == 1
