"""Rendering of verified chains, rejected twins and the errata, as HTML and as LaTeX.

The objects returned here have two forms:

``_repr_html_``
    What myst-nb puts in the website (it prefers ``text/html``): a table with one row per
    step, the step's mathematics split at each top-level ``=`` into short pieces of inline
    math (``\\(\\displaystyle ...\\)`` in ``<span class="math">``, the class Sphinx's
    MathJax configuration processes), the check mark with a text for screen readers, the
    method and the reason as wrapping text. A piece too wide for its cell scrolls inside
    its own ``overflow-x: auto`` box, never the page. Styles are inline (theme colours with
    fallbacks, contrast at least 4.5:1), no ids, no scripts, every text piece escaped.
``_repr_latex_``
    One ``aligned`` display-math block (MathJax 3, ams only) for other front ends; prose
    sits in ``\\text{...}``.
"""

from __future__ import annotations

import html
import re

import sympy as sp

from quatbook.proofs._core import ClaimResult, StepResult, Word

MAX_RESIDUAL_CHARS = 600
MAX_LISTED_HYPOTHESES = 3


def _tex(obj) -> str:
    if isinstance(obj, Word):
        return obj.latex()
    if isinstance(obj, str):
        return obj
    return sp.latex(obj)


def _text(s: str) -> str:
    s = s.replace("\\", "").replace("{", "").replace("}", "")
    for ch in "#$%&_":
        s = s.replace(ch, "\\" + ch)
    return r"\text{" + s + "}"


def _residual_tex(result: StepResult) -> str:
    tex = result.residual_latex()
    if len(tex) > MAX_RESIDUAL_CHARS:
        tex = r"\text{(" + str(len(tex)) + r" characters of LaTeX; first nonzero entry)}\ "
        res = result.residual
        if isinstance(res, sp.MatrixBase):
            first = next(e for e in res if e != 0)
            tex += sp.latex(first) if len(sp.latex(first)) < MAX_RESIDUAL_CHARS else r"\ldots"
        else:
            tex += r"\ldots"
    return tex


def _relation(step) -> str:
    if step.method == "nonzero":
        return r"\neq"
    return "="


def _step_rows(results, mark_ok=r"\checkmark", mark_bad=r"\text{✗}"):
    rows = []
    previous_rhs = object()
    for r in results:
        s = r.step
        lhs = s.lhs_latex if s.lhs_latex is not None else _tex(s.lhs)
        rhs = s.rhs_latex if s.rhs_latex is not None else _tex(s.rhs)
        reason = s.reason
        if r.note:
            reason = (reason + ", " if reason else "") + "by " + r.note
        why_tex = _text(reason + (" " if reason else "") + f"[{s.method}]")
        if len(s.hypotheses) > MAX_LISTED_HYPOTHESES:
            why_tex += r"\ " + _text(f"(modulo the {len(s.hypotheses)} generators of the ideal)")
        elif s.hypotheses:
            why_tex += r"\ \text{given}\ " + ",\\ ".join(f"{sp.latex(h)} = 0" for h in s.hypotheses)
        mark = mark_ok if r.ok else mark_bad
        if s.latex is not None:
            body = s.latex
            rows.append(f"&{body} && {mark}\\ {why_tex}")
        elif s.lhs is previous_rhs or (isinstance(s.lhs, Word) and s.lhs == previous_rhs):
            rows.append(f"&{_relation(s)} {rhs} && {mark}\\ {why_tex}")
        else:
            rows.append(f"&{lhs} \\\\ &{_relation(s)} {rhs} && {mark}\\ {why_tex}")
        if not r.ok:
            rows.append(r"&\quad \text{residual: } " + _residual_tex(r) + " &&")
        previous_rhs = s.rhs
    return rows


# ----------------------------------------------------------------------------- HTML

OK_COLOUR = "var(--pst-color-success, #1a7f37)"  # 4.8:1 on the theme's white, 7.1:1 on its dark
BAD_COLOUR = "var(--pst-color-danger, #b3261e)"  # 4.8:1 and 7.1:1; fallbacks 5.1:1, 6.5:1 on white
RULE = "1px solid var(--pst-color-border, #d1d5da)"
SCROLL = "overflow-x:auto;overflow-y:hidden;white-space:nowrap;max-width:100%;padding:0.1em 0"
SCREEN_READER_ONLY = ("position:absolute;width:1px;height:1px;padding:0;margin:-1px;"
                      "overflow:hidden;clip:rect(0,0,0,0);white-space:nowrap;border:0")
CELL = f"padding:0.35em 0.5em;vertical-align:top;text-align:left;border-top:{RULE}"
LONG_CLAUSE_CHARS = 80


def _esc(text) -> str:
    return html.escape(str(text), quote=True)


def _scan(tex: str):
    r"""Yield ``(start, token, end)`` for the tokens of ``tex`` outside every group.

    Outside every group means outside braces, ``\left ... \right``, ``\begin ... \end``,
    parentheses, brackets and ``\{ ... \}``, so that splitting there leaves each piece
    balanced (and a set's ``=`` inside the set).
    """
    braces = nesting = 0
    i = 0
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            j = i + 1
            while j < len(tex) and tex[j].isalpha():
                j += 1
            name = tex[i + 1:j] if j > i + 1 else tex[i + 1:i + 2]
            end = j if j > i + 1 else i + 2
            if name in ("left", "begin", "{", "lbrace", "langle"):
                nesting += 1
            elif name in ("right", "end", "}", "rbrace", "rangle"):
                nesting -= 1
            elif braces == nesting == 0:
                yield i, "\\" + name, end
            i = end
            continue
        if c == "{":
            braces += 1
        elif c == "}":
            braces -= 1
        elif c in "([":
            nesting += 1
        elif c in ")]":
            nesting -= 1
        elif braces == nesting == 0:
            yield i, c, i + 1
        i += 1


def split_relations(tex: str) -> list:
    r"""Split ``tex`` before each ``=`` that is outside every group.

    Parameters
    ----------
    tex : str
        LaTeX of one formula.

    Returns
    -------
    list of str
        The pieces; every piece after the first begins with ``=``. After a top-level
        comma a new clause begins: it stays in the last piece, whole.

    Examples
    --------
    >>> split_relations(r"a = b + c = \frac{d}{e}")
    ['a', '= b + c', '= \\frac{d}{e}']
    >>> split_relations(r"q|_{w = z} = (x = y)")
    ['q|_{w = z}', '= (x = y)']
    >>> split_relations(r"q = (s, \mathbf v),\ \mathbf v = (x, y, z)")
    ['q', '= (s, \\mathbf v),\\ \\mathbf v = (x, y, z)']
    """
    cuts = []
    for i, tok, _ in _scan(tex):
        if tok == ",":
            break  # what follows a top-level comma is a new clause (", s in R, v = ...")
        if tok == "=" and tex[:i].strip() and tex[i - 1] not in "<>:!":
            cuts.append(i)
    bounds = [0] + cuts + [len(tex)]
    pieces = [tex[a:b].strip() for a, b in zip(bounds, bounds[1:])]
    return [p for p in pieces if p]


def split_clauses(tex: str, width: int = LONG_CLAUSE_CHARS) -> list:
    r"""Break a statement into lines at its clauses; a line still too long also per ``=``.

    The clauses are separated by ``\quad`` / ``\qquad`` (dropped at a break), by a comma
    (kept at the end of its line) or begin with ``\iff`` / ``\implies``, all outside every
    group. Clauses are packed into lines of at most ``width`` characters of LaTeX.

    Examples
    --------
    >>> split_clauses(r"R^{\mathsf T} R = I,\quad \det R = 1", width=20)
    ['R^{\\mathsf T} R = I,', '\\det R = 1']
    >>> split_clauses(r"\|q\|=1,\ q\mathbf i\bar q = \mathbf j \iff q = \pm 1", width=40)
    ['\\|q\\|=1,\\ q\\mathbf i\\bar q = \\mathbf j', '\\iff q = \\pm 1']
    """
    breaks = []  # (end of this line, start of the next)
    for i, tok, end in _scan(tex):
        if tok in ("\\quad", "\\qquad"):
            breaks.append((i, end))
        elif tok == ",":
            spacing = re.match(r"(\s|\\[ ,;]|\\q?quad\b)*", tex[end:]).end()
            breaks.append((end, end + spacing))
        elif tok in ("\\iff", "\\implies"):
            breaks.append((i, i))
    lines, start, last = [], 0, None
    for stop, resume in breaks + [(len(tex), len(tex))]:
        if last is not None and stop - start > width:
            lines.append(tex[start:last[0]])
            start = last[1]
        last = (stop, resume)
    lines.append(tex[start:])
    out = []
    for line in (ln.strip() for ln in lines):
        if line:
            out += split_relations(line) if len(line) > width else [line]
    return out


def _math(tex: str) -> str:
    """One piece of inline math in display style, in an element MathJax processes.

    The theme clips ``span.math`` at its container's width (``overflow: hidden``); the
    inline style lets the piece overflow into the scrolling box around it instead.
    """
    return ('<span class="math notranslate nohighlight" style="max-width:none;overflow:visible">'
            + r"\(\displaystyle " + _esc(tex) + r"\)</span>")


def _math_lines(pieces) -> str:
    """Each piece on its own line, scrolling sideways inside its own box when too wide."""
    return "".join(f'<div style="{SCROLL}">{_math(p)}</div>' for p in pieces)


def _residual_html(tex: str) -> str:
    r"""A residual: math, or wrapping text when the checker explained it in words.

    Examples
    --------
    >>> _residual_html(r"\text{shapes (3, 1) and (4, 1) differ}")
    '<div style="white-space:normal">shapes (3, 1) and (4, 1) differ</div>'
    """
    words = re.fullmatch(r"\\text\{([^{}]*)\}", tex.strip())
    if words:
        return f'<div style="white-space:normal">{_esc(words.group(1))}</div>'
    return _math_lines([tex])


def _sr(text: str) -> str:
    return f'<span style="{SCREEN_READER_ONLY}">{_esc(text)}</span>'


def _mark_html(ok: bool, bad_word: str) -> str:
    if ok:
        return (f'<span aria-hidden="true" style="color:{OK_COLOUR};font-weight:700;'
                f'font-size:1.15em">✓</span>{_sr("verified")}')
    return (f'<span aria-hidden="true" style="color:{BAD_COLOUR};font-weight:700;'
            f'font-size:1.15em">✗</span> <strong style="color:{BAD_COLOUR}">'
            f"{_esc(bad_word)}</strong>")


def _step_pieces(s, continues: bool) -> list:
    if s.latex is not None:
        return split_relations(s.latex)
    lhs = s.lhs_latex if s.lhs_latex is not None else _tex(s.lhs)
    rhs = s.rhs_latex if s.rhs_latex is not None else _tex(s.rhs)
    right = split_relations(rhs) or [rhs]
    right[0] = _relation(s) + " " + right[0]
    return right if continues else split_relations(lhs) + right


def _step_rows_html(results, bad_word="failed") -> list:
    rows = []
    previous_rhs = object()
    for k, r in enumerate(results, 1):
        s = r.step
        continues = s.latex is None and (
            s.lhs is previous_rhs or (isinstance(s.lhs, Word) and s.lhs == previous_rhs))
        formula = _math_lines(_step_pieces(s, continues))
        if not r.ok:
            formula += (f'<div style="margin-top:0.3em;white-space:normal"><strong>residual'
                        f"</strong> (left side minus right side, reduced):</div>"
                        + _residual_html(_residual_tex(r)))
        reason = _esc(s.reason)
        if r.note:
            reason += (", " if reason else "") + "by " + _esc(r.note)
        if len(s.hypotheses) > MAX_LISTED_HYPOTHESES:
            reason += _esc(f" (modulo the {len(s.hypotheses)} generators of the ideal)")
        elif s.hypotheses:
            reason += (' given<div style="font-size:0.9em">'
                       + _math_lines(f"{sp.latex(h)} = 0" for h in s.hypotheses) + "</div>")
        check = (f'<div>{_mark_html(r.ok, bad_word)}{_sr(" by ")}'
                 f'<span style="font-size:0.9em;margin-left:0.4em">{_esc(s.method)}</span></div>')
        row_style = "" if r.ok else f' style="box-shadow:inset 4px 0 0 {BAD_COLOUR}"'
        rows.append(
            f"<tr{row_style}>"
            f'<th scope="row" style="{CELL};font-weight:400">{k}</th>'
            f'<td style="{CELL}">{formula}</td>'
            f'<td style="{CELL};overflow-wrap:anywhere">{check}'
            f'<div style="font-size:0.95em">{reason}</div></td>'
            "</tr>"
        )
        previous_rhs = s.rhs
    return rows


def _steps_table(rows, caption: str) -> str:
    head = "".join(
        f'<th scope="col" style="{CELL};border-top:0;border-bottom:2px solid '
        f'var(--pst-color-border, #d1d5da);font-weight:600">{_esc(h)}</th>'
        for h in ("Step", "Formula", "Check and reason"))
    return (
        '<table style="width:100%;table-layout:fixed;border-collapse:collapse;'
        'margin:0.4em 0;font-size:inherit;line-height:1.45">'
        f'<caption style="{SCREEN_READER_ONLY}">{_esc(caption)}</caption>'
        '<colgroup><col style="width:3.4em"><col><col style="width:31%"></colgroup>'
        f"<thead><tr>{head}</tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
    )


def _box(title: str, body: str) -> str:
    return (
        '<div class="quatbook-ledger" style="max-width:100%;margin:0.5em 0 1em;'
        f'padding:0.5em 0 0;border-top:2px solid var(--pst-color-border, #d1d5da)">'
        f'<p style="margin:0 0 0.3em;font-weight:600">{title}</p>{body}</div>'
    )


def _footer(text: str) -> str:
    return f'<p style="margin:0.3em 0 0">{text}</p>'


def claim_html(result: ClaimResult) -> str:
    """The HTML form of :func:`render_claim` (one table row per step)."""
    c = result.claim
    n = len(result.steps)
    title = f"Machine check of {_esc(c.label)}: {_esc(c.title)}"
    body = (f'<div style="margin:0 0 0.2em">Claim:</div>'
            f'<div style="padding-left:1em">{_math_lines(split_clauses(c.statement))}</div>'
            + _steps_table(_step_rows_html(result.steps), f"The steps of {c.label}")
            + _footer(_esc(f"{n} step{'s' if n != 1 else ''} verified by {c.method} in "
                           f"{result.seconds:.2f} s") + ' <span aria-hidden="true">∎</span>'))
    return _box(title, body)


def twin_html(result: ClaimResult) -> str:
    """The HTML form of :func:`render_twin`: the wrong variant, its rejected step, the residual."""
    c, t = result.claim, result.claim.twin
    bad = result.twin_failure()
    title = f"Negative twin of {_esc(c.label)}: {_esc(t.description)}"
    if bad:
        k = sum(not r.ok for r in result.twin_steps)
        foot = _mark_html(False, "Rejected") + _esc(
            f": {k} line{'s' if k != 1 else ''} that do{'' if k != 1 else 'es'} not follow, "
            f"marked with {'their' if k != 1 else 'its'} residual.")
    else:
        foot = f'<strong style="color:{BAD_COLOUR}">ACCEPTED (defect)</strong>'
    body = (_steps_table(_step_rows_html(result.twin_steps, "rejected"),
                         f"The steps of the negative twin of {c.label}") + _footer(foot))
    return _box(title, body)


def errata_html(entries) -> str:
    """The HTML form of :func:`render_errata`: one list item per printed formula."""
    dt = 'style="font-weight:600;margin:0;padding:0.15em 0"'
    dd = 'style="margin:0;padding:0.15em 0;min-width:0"'
    items = []
    for e in entries:
        items.append(
            '<li style="margin:0 0 0.9em">'
            f'<p style="margin:0"><strong>{_esc(e["label"])}</strong>: {_esc(e["where"])}</p>'
            '<dl style="display:grid;grid-template-columns:minmax(5.5em,auto) minmax(0,1fr);'
            'column-gap:0.75em;margin:0.3em 0 0">'
            f'<dt {dt}>printed</dt><dd {dd}>{_math_lines(split_relations(e["printed"]))}</dd>'
            f'<dt {dt}>check</dt><dd {dd}>{_mark_html(False, "fails")}: {_esc(e["check"])}</dd>'
            f'<dt {dt}>residual</dt><dd {dd}>{_residual_html(e["residual"])}</dd>'
            f'<dt {dt}>corrected</dt><dd {dd}>{_math_lines(split_relations(e["corrected"]))}</dd>'
            "</dl></li>"
        )
    n = len(entries)
    title = _esc(f"{n} formula{'s' if n != 1 else ''} of the lecture that fail as printed")
    return _box(title, '<ol style="margin:0.4em 0 0;padding-left:1.6em">' + "".join(items) + "</ol>")


# ------------------------------------------------------------------------ the display


class LedgerDisplay:
    r"""What :func:`~quatbook.proofs.show` returns: HTML for the website, LaTeX elsewhere.

    Parameters
    ----------
    rows : list of str
        Rows of the LaTeX ``aligned`` block.
    plain : str
        The plain-text form (``repr``).
    html : str
        The HTML form.

    Examples
    --------
    >>> d = LedgerDisplay(["&a = b &&"], "a = b", "<p>a = b</p>")
    >>> d._repr_html_()
    '<p>a = b</p>'
    >>> print(d._repr_latex_())
    $$
    \begin{aligned}
    &a = b &&
    \end{aligned}
    $$
    """

    def __init__(self, rows, plain, html=None):
        self.rows = rows
        self.plain = plain
        self.html = html

    def latex(self) -> str:
        return "\\begin{aligned}\n" + " \\\\\n".join(self.rows) + "\n\\end{aligned}"

    def _repr_latex_(self) -> str:
        return "$$\n" + self.latex() + "\n$$"

    def _repr_html_(self):
        return self.html

    def __repr__(self) -> str:
        return self.plain


LatexBlock = LedgerDisplay
def render_claim(result: ClaimResult) -> LedgerDisplay:
    c = result.claim
    head = [
        r"&" + _text(f"{c.label}: {c.title}") + r" &&",
        r"&" + c.statement + r" &&",
    ]
    rows = head + _step_rows(result.steps)
    n = len(result.steps)
    rows.append(
        "&" + _text(f"{n} step{'s' if n != 1 else ''} verified by {c.method} "
                    f"in {result.seconds:.2f} s") + r" && \blacksquare"
    )
    plain = f"{c.label}: {c.title} [{c.method}] {n} steps verified"
    return LedgerDisplay(rows, plain, claim_html(result))


def render_twin(result: ClaimResult) -> LedgerDisplay:
    c, t = result.claim, result.claim.twin
    rows = [r"&" + _text(f"{c.label} (negative twin): {t.description}") + r" &&"]
    rows += _step_rows(result.twin_steps)
    bad = result.twin_failure()
    rows.append("&" + _text("rejected: the first line that does not follow is marked")
                + r" && \text{✗}" if bad else "&" + _text("ACCEPTED (defect)") + " &&")
    plain = f"{c.label} twin: {t.description} -> {'rejected' if bad else 'ACCEPTED'}"
    return LedgerDisplay(rows, plain, twin_html(result))


def render_errata(entries) -> LedgerDisplay:
    rows = []
    for k, e in enumerate(entries, 1):
        rows.append("&" + _text(f"{k}. {e['label']}: {e['where']}") + " &&")
        rows.append(r"&\quad\text{printed: } " + e["printed"] + " &&")
        rows.append(r"&\quad\text{check: } " + _text(e["check"]) + " &&")
        rows.append(r"&\quad\text{residual: } " + e["residual"] + " &&")
        rows.append(r"&\quad\text{corrected: } " + e["corrected"] + " &&")
    plain = "\n".join(f"{e['label']}: {e['where']}" for e in entries)
    return LedgerDisplay(rows, plain, errata_html(entries))
