"""LaTeX rendering of verified chains, rejected twins and the errata (MathJax 3, ams only).

The objects returned here have ``_repr_latex_``: myst-nb turns ``text/latex`` output into
a display-math block, which Sphinx hands to MathJax. One ``aligned`` environment per
object; prose sits in ``\\text{...}``.
"""

from __future__ import annotations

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


class LatexBlock:
    """A display-math block for notebooks (``_repr_latex_``) with a plain-text fallback."""

    def __init__(self, rows, plain):
        self.rows = rows
        self.plain = plain

    def latex(self) -> str:
        return "\\begin{aligned}\n" + " \\\\\n".join(self.rows) + "\n\\end{aligned}"

    def _repr_latex_(self) -> str:
        return "$$\n" + self.latex() + "\n$$"

    def __repr__(self) -> str:
        return self.plain


def render_claim(result: ClaimResult) -> LatexBlock:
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
    return LatexBlock(rows, plain)


def render_twin(result: ClaimResult) -> LatexBlock:
    c, t = result.claim, result.claim.twin
    rows = [r"&" + _text(f"{c.label} (negative twin): {t.description}") + r" &&"]
    rows += _step_rows(result.twin_steps)
    bad = result.twin_failure()
    rows.append("&" + _text("rejected: the first line that does not follow is marked")
                + r" && \text{✗}" if bad else "&" + _text("ACCEPTED (defect)") + " &&")
    plain = f"{c.label} twin: {t.description} -> {'rejected' if bad else 'ACCEPTED'}"
    return LatexBlock(rows, plain)


def render_errata(entries) -> LatexBlock:
    rows = []
    for k, e in enumerate(entries, 1):
        rows.append("&" + _text(f"{k}. {e['label']}: {e['where']}") + " &&")
        rows.append(r"&\quad\text{printed: } " + e["printed"] + " &&")
        rows.append(r"&\quad\text{check: } " + _text(e["check"]) + " &&")
        rows.append(r"&\quad\text{residual: } " + e["residual"] + " &&")
        rows.append(r"&\quad\text{corrected: } " + e["corrected"] + " &&")
    plain = "\n".join(f"{e['label']}: {e['where']}" for e in entries)
    return LatexBlock(rows, plain)
