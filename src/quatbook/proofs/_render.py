"""Rendering of verified chains, rejected twins and the errata, as HTML and as LaTeX.

The objects returned here have two forms:

``_repr_html_``
    What myst-nb puts in the website (it prefers ``text/html``). A claim is a one-line
    *badge*, a ``<details>`` element whose ``<summary>`` names the theorem in words, the
    kind of check (linked to the book's "How to read a machine check"), the number of
    steps and the mark; opened (by click, Enter or Space, no script), it shows the
    statement and a table with one row per step: the step's mathematics split at each
    top-level ``=`` into short pieces of inline math (``\\(\\displaystyle ...\\)`` in
    ``<span class="math">``, the class Sphinx's MathJax configuration processes), the mark
    with a text for screen readers, the method, and the reason with its inline TeX
    typeset. What sympy does not establish, and formal proofs elsewhere, are said next to
    the badge, visible while it is closed. A rejected twin and the errata are shown open.
    A piece too wide for its cell scrolls inside its own ``overflow-x: auto`` box, never
    the page. The layout (and the narrow-screen layout) is in the book's stylesheet, by
    class; what must hold without it (screen-reader-only text, the marks' colours, the
    scroll boxes) is inline. No ids, no scripts, every text piece escaped. Run times are
    not shown (``python -m quatbook verify`` prints them).
``_repr_latex_``
    One ``aligned`` display-math block (MathJax 3, ams only) for other front ends; prose
    sits in ``\\text{...}``.

Reasons (``Step.reason``), limits and descriptions are prose with inline TeX between
``$...$`` (``\\$`` is a dollar sign): see :func:`reason_parts`.
"""

from __future__ import annotations

import html
import re

import sympy as sp

from quatbook.proofs._core import ClaimResult, StepResult, Word
from quatbook.proofs._text import N_, _, kind_name, method_name, ngettext, tr

MAX_RESIDUAL_CHARS = 600
MAX_LISTED_HYPOTHESES = 3
#: Where every badge's kind links: the section of the book's introduction that explains the checks.
HOWTO_HREF = "intro.html#how-to-read-a-machine-check"
#: The kinds of truth a claim can have, as the badges name them.
KINDS = ("polynomial identity", "identity under stated hypotheses", "trig identity",
         "decided inequality", "argued in prose")
ARGUED_STATUSES = ("argued", "prose", "argued in prose")


# ------------------------------------------------------------------ prose with inline TeX


def reason_parts(text: str) -> list:
    r"""Split prose with inline TeX into ``("text", ...)`` and ``("math", ...)`` parts.

    Parameters
    ----------
    text : str
        Prose in which each ``$...$`` is inline TeX; ``\$`` is a literal dollar sign.

    Returns
    -------
    list of (str, str)

    Raises
    ------
    ValueError
        If a ``$`` has no partner.

    Examples
    --------
    >>> reason_parts(r"so $\mathbf v = \mathbf n\times\mathbf r$ holds")
    [('text', 'so '), ('math', '\\mathbf v = \\mathbf n\\times\\mathbf r'), ('text', ' holds')]
    >>> reason_parts(r"costs \$5")
    [('text', 'costs $5')]
    >>> reason_parts("half $x")
    Traceback (most recent call last):
    ...
    ValueError: Expected the `$` of 'half $x' to pair up (inline TeX between them), got 1 `$`.
    """
    pieces = re.split(r"(?<!\\)\$", text or "")
    if len(pieces) % 2 == 0:
        raise ValueError(f"Expected the `$` of {text!r} to pair up (inline TeX between them), "
                         f"got {len(pieces) - 1} `$`.")
    parts = []
    for k, piece in enumerate(pieces):
        if k % 2:
            parts.append(("math", piece.strip()))
        elif piece:
            parts.append(("text", piece.replace(r"\$", "$")))
    return parts


def reason_plain(text: str) -> str:
    r"""The prose of ``text`` with its TeX left as written (for ``repr`` and the command line).

    Examples
    --------
    >>> reason_plain(r"with $\theta = 2\alpha$")
    'with \\theta = 2\\alpha'
    """
    return "".join(p for _, p in reason_parts(text))


def _text(s: str) -> str:
    s = s.replace("\\", "").replace("{", "").replace("}", "")
    for ch in "#$%&_":
        s = s.replace(ch, "\\" + ch)
    return r"\text{" + s + "}"


def _prose_tex(text: str) -> str:
    """Prose with inline TeX as one piece of TeX: the prose in ``\\text``, the math as it is."""
    return "".join(_text(p) if kind == "text" else "{" + p + "}" for kind, p in reason_parts(text))


def _prose_html(text: str) -> str:
    """Prose with inline TeX as HTML: escaped text, each math part a ``span.math`` (inline)."""
    out = []
    for kind, p in reason_parts(text):
        if kind == "text":
            out.append(_esc(p))
        else:
            out.append('<span class="math notranslate nohighlight quatbook-inline">'
                       + r"\(" + _esc(p) + r"\)</span>")
    return "".join(out)


# ----------------------------------------------------------------------- kinds and marks


def claim_kind(claim) -> str:
    """The kind of truth of a claim, as its badge names it (one of :data:`KINDS`, or several).

    The claim's own ``kind`` when it states one; otherwise read off its steps' procedures.

    Examples
    --------
    >>> from quatbook.proofs import get_claim
    >>> claim_kind(get_claim("lem-triple-product")) in KINDS
    True
    """
    kind = getattr(claim, "kind", None)
    if kind:
        return kind if isinstance(kind, str) else " + ".join(kind)
    methods = {s.method for s in claim.steps}
    if methods & {"trig substitution", "trigsimp"}:
        return "trig identity"
    if any(s.hypotheses for s in claim.steps):
        return "identity under stated hypotheses"
    return "polynomial identity"


def step_status(result: StepResult) -> str:
    """``"verified"``, ``"argued"`` (argued in prose: shown with its own mark) or ``"failed"``."""
    status = getattr(result, "status", None)
    if status in ARGUED_STATUSES or getattr(result.step, "method", "") in ARGUED_STATUSES:
        return "argued"
    return "verified" if result.ok else "failed"


def _formal_links(claim) -> list:
    """``(html, url)`` pairs of the formal proofs elsewhere that the claim names.

    Examples
    --------
    >>> from quatbook.proofs._core import Claim, Twin
    >>> c = Claim("thm-x", "algebra", "t", "x", [], Twin("w", []))
    >>> c.formal = [("coq-robot: rodriguesP", "https://example.org")]
    >>> _formal_links(c)
    [('coq-robot: rodriguesP', 'https://example.org')]
    """
    links = []
    for item in getattr(claim, "formal", None) or ():
        if hasattr(item, "url"):
            system, name = getattr(item, "system", None), getattr(item, "name", None)
            if system and name:  # the theorem's own name, without its module path (it fits a phone)
                text = f"{_esc(system)}: <code>{_esc(str(name).rsplit('.', 1)[-1])}</code>"
            else:
                text = _esc(getattr(item, "text", None) or name or item)
            url = item.url
        elif isinstance(item, dict):
            text, url = _esc(item.get("text") or item.get("name")), item.get("url")
        else:
            text, url = _esc(item[0]), item[1]
        links.append((text, url))
    return links


def _residual_tex(result: StepResult) -> str:
    # a residual in words (a Message of the checker) is shown in the language in use
    tex = r"\text{" + tr(result.residual) + "}" if isinstance(result.residual, str) else result.residual_latex()
    if len(tex) > MAX_RESIDUAL_CHARS:
        tex = _text(_("({count} characters of LaTeX; first nonzero entry)").format(count=len(tex))) + r"\ "
        res = result.residual
        if isinstance(res, sp.MatrixBase):
            first = next(e for e in res if e != 0)
            tex += sp.latex(first) if len(sp.latex(first)) < MAX_RESIDUAL_CHARS else r"\ldots"
        else:
            tex += r"\ldots"
    return tex


def _tex(obj) -> str:
    if isinstance(obj, Word):
        return obj.latex()
    if isinstance(obj, str):
        return obj
    return sp.latex(obj)


#: the prose inside the statements' TeX (``\text{...}``, which the parse-back skips as a clause's comment),
#: each marked for the catalogue so that it is shown in the edition's language
STATEMENT_PROSE = (N_("(rank below 3)"), N_("(rank 2)"),
                   N_("(every rotation matrix is of this form for some angles)"))
_TEXT = re.compile(r"\\text\{([^{}]*)\}")


def _statement_tex(claim) -> str:
    r"""The statement's TeX as shown: its ``\text{...}`` prose translated, its formulas as checked.

    >>> from types import SimpleNamespace
    >>> _statement_tex(SimpleNamespace(statement=r"\det J = 0\ \text{(rank below 3)}"))
    '\\det J = 0\\ \\text{(rank below 3)}'
    """
    st = claim.statement
    tex = st if isinstance(st, str) else sp.latex(st)
    return _TEXT.sub(lambda m: r"\text{" + tr(m.group(1)) + "}", tex)


def _relation(step) -> str:
    if step.method == "nonzero":
        return r"\neq"
    return "="


INEQUALITY_TEX = {">0": "> 0", ">=0": r"\ge 0", "<0": "< 0", "<=0": r"\le 0"}


def _special_pieces(s, result=None):
    """The lines of an inequality or sum-of-squares step, printed from its objects (or None)."""
    if s.method == "inequality":
        lhs = _side_tex(s, "lhs")
        rel = s.rhs_latex if s.rhs_latex is not None else INEQUALITY_TEX.get(s.rhs, str(s.rhs))
        pieces = [f"{lhs} {rel}"]
        if getattr(s, "domain", None) is not None and getattr(s.lhs, "free_symbols", None):
            (var, *_) = sorted(s.lhs.free_symbols, key=str)
            pieces.append(rf"\text{{for }} {sp.latex(var)} \in {sp.latex(s.domain)}")
        return pieces
    if s.method == "sum of squares":
        lhs = _side_tex(s, "lhs")
        coeffs = _square_coefficients(result, len(s.rhs))
        if coeffs is not None:
            terms = " + ".join(("" if c == 1 else sp.latex(c) + r"\,") + _square_tex(p)
                               for c, p in zip(coeffs, s.rhs))
        else:
            terms = " + ".join(rf"c_{{{k}}}\," + _square_tex(p)
                               for k, p in enumerate(s.rhs, 1)) + r",\ c_i > 0"
        return [lhs] if terms == lhs else [lhs, "= " + terms]  # already written as the squares
    return None


def _square_tex(p) -> str:
    return sp.latex(sp.Pow(sp.sympify(p), 2, evaluate=False))


def _square_coefficients(result, n):
    """The positive rationals a sum-of-squares step found, read from its note (no eval), or None.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> _square_coefficients(SimpleNamespace(note="1*(x - y)**2 + 3/2*(z)**2"), 2)
    [1, 3/2]
    """
    note = getattr(result, "note", "") or ""
    found = re.findall(r"(?:^| \+ )(\d+(?:/\d+)?)\*\(", note)
    if len(found) != n:
        return None
    return [sp.Rational(c) for c in found]


def _hypothesis_tex(h) -> str:
    if isinstance(h, sp.core.relational.Relational):
        return sp.latex(h)
    return f"{sp.latex(h)} = 0"


def _has_formula(s) -> bool:
    return s.latex is not None or s.lhs is not None or s.lhs_latex is not None


def _note_tex(note: str) -> str:
    r"""What a procedure used, as prose with TeX: a relation of words becomes bold units.

    Examples
    --------
    >>> _note_tex("ji = -k")
    'by $\\mathbf{j}\\mathbf{i} = -\\mathbf{k}$'
    """
    words = re.fullmatch(r"(-?)([ijk]+|1) = (-?)([ijk]+|1)", note.strip())
    if words:
        a, b = (Word(-1 if sg else 1, "" if w == "1" else w)
                for sg, w in (words.group(1, 2), words.group(3, 4)))
        return _("by {relation}").format(relation=f"${a.latex()} = {b.latex()}$")
    return _("by {relation}").format(relation=note.replace("$", r"\$"))


def _reason_with_note(r) -> str:
    reason = tr(r.step.reason)
    if r.note and r.step.method not in ("prose", "inequality", "sum of squares"):
        reason = (reason + ", " if reason else "") + _note_tex(r.note)
    return reason


def _step_rows(results, mark_ok=r"\checkmark", mark_bad=r"\text{✗}", mark_argued=None):
    if mark_argued is None:
        mark_argued = _text("(" + _("argued in prose") + ")")
    rows = []
    previous_rhs = object()
    for r in results:
        s = r.step
        status = step_status(r)
        reason = _reason_with_note(r)
        method = _("argued in prose") if status == "argued" else method_name(s.method)
        why_tex = (_prose_tex(reason) + r"\ " if reason else "") + _text(f"[{method}]")
        if len(s.hypotheses) > MAX_LISTED_HYPOTHESES:
            why_tex += r"\ " + _text(_modulo(len(s.hypotheses)))
        elif s.hypotheses:
            why_tex += r"\ " + _text(_("given")) + r"\ " + ",\\ ".join(_hypothesis_tex(h) for h in s.hypotheses)
        mark = {"verified": mark_ok, "argued": mark_argued}.get(status, mark_bad)
        special = None if s.latex is not None else _special_pieces(s, r)
        if special is not None:
            rows.append("&" + r"\ ".join(special) + f" && {mark}\\ {why_tex}")
        elif s.latex is not None:
            rows.append(f"&{s.latex} && {mark}\\ {why_tex}")
        elif not _has_formula(s):
            rows.append(f"& && {mark}\\ {why_tex}")
        elif s.lhs is previous_rhs or (isinstance(s.lhs, Word) and s.lhs == previous_rhs):
            rows.append(f"&{_relation(s)} {_side_tex(s, 'rhs')} && {mark}\\ {why_tex}")
        else:
            rows.append(f"&{_side_tex(s, 'lhs')} \\\\ &{_relation(s)} {_side_tex(s, 'rhs')} "
                        f"&& {mark}\\ {why_tex}")
        if status == "failed":
            rows.append(r"&\quad " + _text(_("residual: ")) + " " + _residual_tex(r) + " &&")
        previous_rhs = s.rhs
    return rows


def _side_tex(s, side: str) -> str:
    given = getattr(s, side + "_latex")
    return given if given is not None else _tex(getattr(s, side))


# ----------------------------------------------------------------------------- HTML

OK_COLOUR = "var(--pst-color-success, #1a7f37)"  # 4.8:1 on the theme's white, 7.1:1 on its dark
BAD_COLOUR = "var(--pst-color-danger, #b3261e)"  # 4.8:1 and 7.1:1; fallbacks 5.1:1, 6.5:1 on white
SCROLL = "overflow-x:auto;overflow-y:hidden;white-space:nowrap;max-width:100%;padding:0.1em 0"
SCREEN_READER_ONLY = ("position:absolute;width:1px;height:1px;padding:0;margin:-1px;"
                      "overflow:hidden;clip:rect(0,0,0,0);white-space:nowrap;border:0")
#: Inline, so that a front end without the book's stylesheet (JupyterLab) still aligns the cells.
CELL = "text-align:left;vertical-align:top"


def _esc(text) -> str:
    return html.escape(str(text), quote=True)


def _scan(tex: str, parens: bool = True):
    r"""Yield ``(start, token, end)`` for the tokens of ``tex`` outside every group.

    Outside every group means outside braces, ``\left ... \right``, ``\begin ... \end``,
    parentheses, brackets and ``\{ ... \}``, so that splitting there leaves each piece
    balanced (and a set's ``=`` inside the set). With ``parens=False`` parentheses and
    brackets do not nest (a cut inside them still leaves each piece valid TeX).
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
            if name in ("left", "begin", "{", "lbrace") or (name == "langle" and parens):
                nesting += 1
            elif name in ("right", "end", "}", "rbrace") or (name == "rangle" and parens):
                nesting -= 1
            elif braces == nesting == 0:
                yield i, "\\" + name, end
            i = end
            continue
        if c == "{":
            braces += 1
        elif c == "}":
            braces -= 1
        elif c in "([" and parens:
            nesting += 1
        elif c in ")]" and parens:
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


def split_clauses(tex: str, width: int | None = None) -> list:
    r"""Break a statement into lines at its clauses; a line still too long also per ``=``.

    The clauses are separated by ``\quad`` / ``\qquad`` (dropped at a break), by a comma
    (kept at the end of its line) or begin with ``\iff`` / ``\implies``, all outside every
    group. Clauses are packed into lines of at most ``width`` typeset characters
    (:func:`visible_chars`; default :data:`LINE_CHARS`).

    Examples
    --------
    >>> split_clauses(r"R^{\mathsf T} R = I,\quad \det R = 1", width=10)
    ['R^{\\mathsf T} R = I,', '\\det R = 1']
    >>> split_clauses(r"\|q\|=1,\ q\mathbf i\bar q = \mathbf j \iff q = \pm 1", width=12)
    ['\\|q\\|=1,\\ q\\mathbf i\\bar q = \\mathbf j', '\\iff q = \\pm 1']
    """
    width = LINE_CHARS if width is None else width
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
        if last is not None and visible_chars(tex[start:stop]) > width:
            lines.append(tex[start:last[0]])
            start = last[1]
        last = (stop, resume)
    lines.append(tex[start:])
    out = []
    for line in (ln.strip() for ln in lines):
        if line:
            out += split_relations(line) if visible_chars(line) > width else [line]
    return out


#: About as many characters of typeset mathematics as fit on one line of a phone (390 px) in display
#: style; a longer piece is broken before a top-level ``+`` or ``-`` (see :func:`split_terms`).
LINE_CHARS = 28
_INVISIBLE = re.compile(r"\\(?:mathbf|mathrm|mathsf|mathbb|mathcal|operatorname|boldsymbol|bar|overline|"
                        r"hat|tilde|vec|left|right|[bB]igg?[lr]?|displaystyle|textstyle|tfrac|dfrac|frac|"
                        r"sqrt|begin|end|[,;! ])(?![a-zA-Z])")
_NAMED = re.compile(r"\\(cos|sin|tan|det|arccos|arcsin|arctan|exp|log|ln|min|max)(?![a-zA-Z])")
_NOT_AFTER = ("=", "(", "[", ",", "+", "-", "{", "&")
_NOT_AFTER_COMMANDS = ("\\le", "\\ge", "\\leq", "\\geq", "\\neq", "\\iff", "\\implies", "\\times",
                       "\\cdot", "\\pm", "\\mp", "\\in", "\\mapsto", "\\to", "\\quad", "\\qquad", "\\left",
                       "\\ne", "\\langle", "\\lVert", "\\|", "\\{")


def visible_chars(tex: str) -> int:
    r"""A rough count of the characters ``tex`` shows on its widest line when typeset.

    A matrix counts as its widest row (its cells side by side).

    Examples
    --------
    >>> visible_chars(r"(\mathbf n\times\mathbf r)\sin\theta")
    9
    >>> visible_chars(r"R = \begin{pmatrix} \cos t & -\sin t \\ \sin t & \cos t \end{pmatrix}")
    13
    """
    def flat(t):
        t = _INVISIBLE.sub("", t)
        t = _NAMED.sub(lambda m: m.group(1), t)
        t = re.sub(r"\\[a-zA-Z]+|\\.", "x", t)
        return len(re.sub(r"[{}\s^_&]", "", t))

    total, depth, start, rows = 0, 0, 0, []
    for m in re.finditer(r"\\(begin|end)\{[a-zA-Z]*matrix\*?\}", tex):
        if m.group(1) == "begin":
            if depth == 0:
                total += flat(tex[start:m.start()])
                start = m.end()
            depth += 1
        else:
            depth -= 1
            if depth == 0:
                body = tex[start:m.start()]
                rows = body.split(r"\\")
                total += max(sum(flat(c) + 1 for c in row.split("&")) for row in rows)
                start = m.end()
    return total + flat(tex[start:])


def split_terms(tex: str, width: int = LINE_CHARS) -> list:
    r"""Break a piece wider than ``width`` before its top-level ``+`` / ``-`` into short lines.

    A continuation line begins with ``\quad {}`` (the empty group keeps its sign binary).
    Braces, ``\left ... \right`` and matrices are never cut, parentheses only when a line cut
    outside them is still too wide; a single term wider than ``width`` stays whole (it
    scrolls in its box).

    Examples
    --------
    >>> for line in split_terms(r"= (1-\cos\theta)(\mathbf r\cdot\mathbf n)\mathbf n"
    ...                         r" + \mathbf r\cos\theta + (\mathbf n\times\mathbf r)\sin\theta"):
    ...     print(line)
    = (1-\cos\theta)(\mathbf r\cdot\mathbf n)\mathbf n + \mathbf r\cos\theta
    \quad {}+ (\mathbf n\times\mathbf r)\sin\theta
    >>> split_terms("a + b")
    ['a + b']
    """
    if visible_chars(tex) <= width:
        return [tex]
    cuts, previous = [], None  # (position, depth in parentheses)
    for i, tok, end in _scan(tex, parens=False):
        before = tex[:i].rstrip()
        if (tok in ("+", "-") and before and before[-1] not in _NOT_AFTER
                and previous not in _NOT_AFTER_COMMANDS):
            depth = sum(before.count(c) for c in "([") - sum(before.count(c) for c in ")]")
            cuts.append((i, depth))
        if not tok.isspace():
            previous = tok

    def pack(a, b, allowed):
        """Greedy lines of tex[a:b], cut only at ``allowed`` positions."""
        lines, start, last = [], a, None
        for i in [c for c in allowed if a < c < b] + [b]:
            if last is not None and visible_chars(tex[start:i]) > width:
                lines.append((start, last))
                start = last
            last = i
        lines.append((start, b))
        return lines

    shallow = min((d for _, d in cuts), default=0)
    lines = []
    for a, b in pack(0, len(tex), [i for i, d in cuts if d == shallow]):
        if visible_chars(tex[a:b]) > width:
            lines += pack(a, b, [i for i, _ in cuts])
        else:
            lines.append((a, b))
    texts = [tex[a:b].strip() for a, b in lines]
    return [texts[0]] + [r"\quad {}" + t for t in texts[1:]]  # {} keeps the + binary


def _wrap(pieces) -> list:
    return [line for piece in pieces for line in split_terms(piece)]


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
    long = re.fullmatch(r"\\text\{\(([^{}]*)\)\}\\ (.*)", tex.strip(), flags=re.S)
    if long:
        return (f'<div style="white-space:normal">({_esc(long.group(1))})</div>'
                + _math_lines(_wrap([long.group(2)])))
    return _math_lines(_wrap([tex]))


def _sr(text: str) -> str:
    return f'<span style="{SCREEN_READER_ONLY}">{_esc(text)}</span>'


def _mark_html(status, bad_word: str | None = None) -> str:
    """The mark of a step: ✓ (and "verified" for screen readers), ✎ argued in prose, ✗ and a word."""
    if status is True or status == "verified":
        return (f'<span aria-hidden="true" class="quatbook-mark" style="color:{OK_COLOUR};'
                'font-weight:700">✓</span>' + _sr(_("verified")))
    if status == "argued":
        return ('<span aria-hidden="true" class="quatbook-mark">✎</span> '
                '<em class="quatbook-argued">' + _esc(_("argued in prose")) + "</em>")
    bad_word = _("failed") if bad_word is None else bad_word
    return (f'<span aria-hidden="true" class="quatbook-mark" style="color:{BAD_COLOUR};'
            f'font-weight:700">✗</span> <strong style="color:{BAD_COLOUR}">{_esc(bad_word)}</strong>')


def _step_pieces(s, continues: bool, result=None) -> list:
    special = None if s.latex is not None else _special_pieces(s, result)
    if special is not None:
        return special
    if s.latex is not None:
        return split_relations(s.latex)
    if not _has_formula(s):
        return []
    lhs, rhs = _side_tex(s, "lhs"), _side_tex(s, "rhs")
    right = split_relations(rhs) or [rhs]
    right[0] = _relation(s) + " " + right[0]
    return right if continues else split_relations(lhs) + right


def _modulo(n: int) -> str:
    return ngettext("(modulo the {n} generator of the ideal)", "(modulo the {n} generators of the ideal)",
                    n).format(n=n)


def _hypotheses_html(s) -> str:
    if len(s.hypotheses) > MAX_LISTED_HYPOTHESES:
        return _esc(" " + _modulo(len(s.hypotheses)))
    if s.hypotheses:
        return (" " + _esc(_("given")) + '<div class="quatbook-hypotheses">'
                + _math_lines(_wrap(_hypothesis_tex(h) for h in s.hypotheses)) + "</div>")
    return ""


def _step_rows_html(results, bad_word=None) -> list:
    rows = []
    previous_rhs = object()
    for k, r in enumerate(results, 1):
        s = r.step
        status = step_status(r)
        continues = s.latex is None and (
            s.lhs is previous_rhs or (isinstance(s.lhs, Word) and s.lhs == previous_rhs))
        formula = _math_lines(_wrap(_step_pieces(s, continues, r)))
        if status == "failed":
            formula += ('<div class="quatbook-residual-head"><strong>' + _esc(_("residual")) + "</strong> "
                        + _esc(_("(left side minus right side, reduced):")) + "</div>"
                        + _residual_html(_residual_tex(r)))
        method = "" if status == "argued" else (
            _sr(" " + _("by") + " ") + f'<span class="quatbook-method">{_esc(method_name(s.method))}</span>')
        check = f'<div class="quatbook-check">{_mark_html(status, bad_word)}{method}</div>'
        reason = _prose_html(_reason_with_note(r)) + _hypotheses_html(s)
        row_class = {"failed": "quatbook-row-failed", "argued": "quatbook-row-argued"}.get(status)
        row_style = f' style="box-shadow:inset 4px 0 0 {BAD_COLOUR}"' if status == "failed" else ""
        rows.append(
            f"<tr{' class=' + chr(34) + row_class + chr(34) if row_class else ''}{row_style}>"
            f'<th scope="row" class="quatbook-step-number" style="{CELL};font-weight:400">{k}</th>'
            f'<td class="quatbook-formula" style="{CELL}">{formula}</td>'
            f'<td class="quatbook-why" style="{CELL}">{check}'
            f'<div class="quatbook-reason">{reason}</div></td>'
            "</tr>"
        )
        previous_rhs = s.rhs
    return rows


def _steps_table(rows, caption: str) -> str:
    """The table of steps; ``caption`` is HTML (its math typeset, for screen readers too)."""
    head = "".join(f'<th scope="col" style="{CELL}">{_esc(h)}</th>'
                   for h in (_("Step"), _("Formula"), _("Check and reason")))
    return (
        '<table class="quatbook-steps" style="width:100%;table-layout:fixed;border-collapse:collapse">'
        f'<caption style="{SCREEN_READER_ONLY}">{caption}</caption>'
        '<colgroup><col class="quatbook-col-step"><col><col class="quatbook-col-why"></colgroup>'
        f"<thead><tr>{head}</tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
    )


def _box(kind: str, title: str, body: str) -> str:
    """An open display (a rejected twin, the errata): a titled box."""
    return (f'<div class="quatbook-ledger quatbook-{kind}">'
            f'<p class="quatbook-ledger-title">{title}</p>{body}</div>')


def _other_kinds(claim) -> tuple:
    """The kinds of check among the steps other than the badge's main kind."""
    main = claim_kind(claim)
    return tuple(k for k in (getattr(claim, "kinds", ()) or ()) if k != main)


def _argued_line(claim) -> str:
    """The statement's formulas that no checked chain establishes (argued in prose, never ✔)."""
    argued = tuple(getattr(claim, "argued", ()) or ())
    if not argued:
        return ""
    items = "".join(
        '<li><span aria-hidden="true" class="quatbook-mark">✎</span>' + _sr(_("argued in prose"))
        + f" {_prose_html('$' + f + '$')}: {_prose_html(tr(why))}</li>" for f, why in argued)
    return ('<p class="quatbook-ledger-foot">' + _esc(_("Argued in prose, not checked:")) + "</p>"
            f'<ul class="quatbook-argued">{items}</ul>')


def _kinds_line(claim) -> str:
    """Every kind of check among the steps, when there are several (the badge names the main
    kind, the one most checked steps have, and lists the others)."""
    kinds = tuple(getattr(claim, "kinds", ()) or ())
    if len(kinds) < 2:
        return ""
    return ('<p class="quatbook-ledger-foot">'
            + _esc(_("Kinds of check among the steps: {kinds}.").format(kinds=", ".join(map(kind_name, kinds))))
            + "</p>")


def _command(text: str) -> str:
    """A command as code that wraps only between its words (a label is never cut at a hyphen).

    Examples
    --------
    >>> html = _command("verify thm-x")
    >>> html.count('<span style="white-space:nowrap">'), html.startswith("<code>")
    (2, True)
    """
    return "<code>" + " ".join(f'<span style="white-space:nowrap">{_esc(w)}</span>'
                               for w in text.split()) + "</code>"


def _steps_count(results) -> str:
    """``"11 steps"``, or ``"9 of 10 steps checked, 1 argued in prose"``."""
    n = len(results)
    argued = sum(step_status(r) == "argued" for r in results)
    if not argued:
        return ngettext("{n} step", "{n} steps", n).format(n=n)
    return ngettext("{checked} of {n} steps checked, {argued} argued in prose",
                    "{checked} of {n} steps checked, {argued} argued in prose", n).format(
        checked=n - argued, n=n, argued=argued)


def _badge_mark(results, argued=False) -> str:
    statuses = [step_status(r) for r in results]
    if "failed" in statuses:
        return _mark_html("failed")
    if "argued" in statuses or argued:
        return ('<span aria-hidden="true" class="quatbook-mark">✎</span>'
                + _sr(_("checked in part, argued in part in prose")))
    return _mark_html("verified")


def claim_html(result: ClaimResult) -> str:
    """The HTML form of :func:`render_claim`: a badge that opens the table of the steps."""
    c = result.claim
    kind = claim_kind(c)
    title = _prose_html(tr(c.title))
    others = _other_kinds(c)
    summary = (
        f'<summary class="quatbook-badge">{_badge_mark(result.steps, bool(c.argued))} '
        '<span class="quatbook-badge-name">' + _esc(_("Machine check: {title}")).format(title=title) + "</span>"
        f'<span class="quatbook-badge-facts"> · <span class="quatbook-kind">{_esc(kind_name(kind))}</span>'
        + ('<span class="quatbook-kind-others"> '
           + _esc(_("(also {kinds})").format(kinds=", ".join(map(kind_name, others)))) + "</span>"
           if others else "")
        + f" · {_esc(_steps_count(result.steps))}</span></summary>"
    )
    # a link may not sit inside the <summary> (a control inside a control): it follows the
    # <details>, and the stylesheet places it at the end of the badge's line
    howto_text = _("How to read a machine check")
    howto = (f'<a class="quatbook-howto" href="{HOWTO_HREF}" title="{_esc(howto_text)}">'
             '<span aria-hidden="true">?</span>' + _sr(howto_text) + "</a>")
    twin = c.twin
    body = (
        '<div class="quatbook-ledger-body">'
        '<p class="quatbook-claim-head">' + _esc(_("Claim:")) + "</p>"
        f'<div class="quatbook-statement">{_math_lines(_wrap(split_clauses(_statement_tex(c))))}</div>'
        + _steps_table(_step_rows_html(result.steps),
                       _esc(_("The steps of the machine check: {title}")).format(title=title))
        + _argued_line(c)
        + _kinds_line(c)
        + '<p class="quatbook-ledger-foot">'
        + (_esc(_("Negative twin, rejected by the same check: {description}.")).format(
            description=_prose_html(tr(twin.description))) + " "
           if result.twin_rejected else "")
        + _esc(_("Run it yourself: {command}")).format(command=_command(f"python -m quatbook verify {c.label}"))
        + ' <span aria-hidden="true">∎</span></p></div>'
    )
    notes = ""
    formal = _formal_links(c)
    if formal:
        links = "; ".join(f'<a href="{_esc(url)}">{text}</a>' if url else text
                          for text, url in formal)
        notes += ('<p class="quatbook-ledger-note">'
                  + _esc(_("Proved formally elsewhere: {links}.")).format(links=links) + "</p>")
    limits = getattr(c, "limits", None)
    if limits:
        notes += ('<p class="quatbook-ledger-note"><strong>' + _esc(_("Not established by sympy:"))
                  + "</strong> " + _prose_html(tr(limits)) + "</p>")
    return (f'<div class="quatbook-ledger quatbook-claim"><details>{summary}{body}</details>'
            f"{howto}{notes}</div>")


def twin_html(result: ClaimResult) -> str:
    """The HTML form of :func:`render_twin`: the wrong variant, its rejected step, the residual."""
    c, t = result.claim, result.claim.twin
    bad = result.twin_failure()
    claim_title = _prose_html(tr(c.title))
    title = _esc(_("Negative twin of “{title}”: {description}")).format(
        title=claim_title, description=_prose_html(tr(t.description)))
    if bad:
        k = sum(not r.ok for r in result.twin_steps)
        foot = _mark_html("failed", _("Rejected")) + _esc(": " + ngettext(
            "{k} line that does not follow, marked with its residual.",
            "{k} lines that do not follow, marked with their residual.", k).format(k=k))
    else:
        foot = f'<strong style="color:{BAD_COLOUR}">' + _esc(_("ACCEPTED (defect)")) + "</strong>"
    body = (_steps_table(_step_rows_html(result.twin_steps, _("rejected")),
                         _esc(_("The steps of the negative twin of {title}")).format(title=claim_title))
            + f'<p class="quatbook-ledger-foot">{foot}</p>')
    return _box("twin", title, body)


def errata_html(entries) -> str:
    """The HTML form of :func:`render_errata`: one list item per printed formula, all open."""
    items = []
    printed, check, residual, corrected = _("printed"), _("check"), _("residual"), _("corrected")
    fails = _("fails")
    for e in entries:
        items.append(
            '<li class="quatbook-erratum">'
            f'<p class="quatbook-erratum-where"><strong>{_esc(e["label"])}</strong>: '
            f'{_prose_html(tr(e["where"]))}</p><dl>'
            f'<dt>{_esc(printed)}</dt><dd>{_math_lines(_wrap(split_relations(e["printed"])))}</dd>'
            f'<dt>{_esc(check)}</dt><dd>{_mark_html("failed", fails)}: {_prose_html(tr(e["check"]))}</dd>'
            f'<dt>{_esc(residual)}</dt><dd>{_residual_html(e["residual"])}</dd>'
            f'<dt>{_esc(corrected)}</dt><dd>{_math_lines(_wrap(split_relations(e["corrected"])))}</dd>'
            "</dl></li>"
        )
    n = len(entries)
    title = _esc(ngettext("{n} formula of the lecture that fails as printed",
                          "{n} formulas of the lecture that fail as printed", n).format(n=n))
    return _box("errata", title, "<ol>" + "".join(items) + "</ol>")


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
    kind = claim_kind(c)
    head = [
        # a title may hold inline TeX ($\mathbf e_x$): _prose_tex typesets it, _text would print it raw
        r"&" + _prose_tex(_("Machine check: {title} ({kind})").format(title=tr(c.title), kind=kind_name(kind)))
        + r" &&",
        r"&" + _statement_tex(c) + r" &&",
    ]
    rows = head + _step_rows(result.steps)
    rows.append("&" + _text(_("{steps}; negative twin rejected").format(steps=_steps_count(result.steps)))
                + r" && \blacksquare")
    limits = getattr(c, "limits", None)
    if limits:
        rows.append("&" + _text(_("Not established by sympy:") + " ") + _prose_tex(tr(limits)) + " &&")
    plain = f"{tr(c.title)} [{kind_name(kind)}] {_steps_count(result.steps)}"
    return LedgerDisplay(rows, plain, claim_html(result))


def render_twin(result: ClaimResult) -> LedgerDisplay:
    c, t = result.claim, result.claim.twin
    rows = [r"&" + _prose_tex(_("Negative twin of: {title}").format(title=tr(c.title))) + r"\ "
            + _prose_tex(tr(t.description)) + r" &&"]
    rows += _step_rows(result.twin_steps)
    bad = result.twin_failure()
    rows.append("&" + _text(_("rejected: the first line that does not follow is marked"))
                + r" && \text{✗}" if bad else "&" + _text(_("ACCEPTED (defect)")) + " &&")
    plain = _("{title} twin: {description} -> {verdict}").format(
        title=tr(c.title), description=reason_plain(tr(t.description)),
        verdict=_("rejected") if bad else _("ACCEPTED"))
    return LedgerDisplay(rows, plain, twin_html(result))


def render_errata(entries) -> LedgerDisplay:
    rows = []
    for k, e in enumerate(entries, 1):
        rows.append("&" + _text(f"{k}. {e['label']}: ") + _prose_tex(tr(e["where"])) + " &&")
        rows.append(r"&\quad" + _text(_("printed: ")) + " " + e["printed"] + " &&")
        rows.append(r"&\quad" + _text(_("check: ")) + " " + _prose_tex(tr(e["check"])) + " &&")
        rows.append(r"&\quad" + _text(_("residual: ")) + " " + e["residual"] + " &&")
        rows.append(r"&\quad" + _text(_("corrected: ")) + " " + e["corrected"] + " &&")
    plain = "\n".join(f"{e['label']}: {reason_plain(tr(e['where']))}" for e in entries)
    return LedgerDisplay(rows, plain, errata_html(entries))
