r"""Proof exercises: a derivation written as a list of formulas, checked step by step by the ledger.

The student writes a derivation as a list of strings in the book's TeX notation,
one line each (a line may also hold a chain ``a = b = c``)::

    answer = [r"\mathbf n\,\mathbf r\,\mathbf n",
              r"(-\mathbf n\cdot\mathbf r + \mathbf n\times\mathbf r)\,\mathbf n",
              r"\mathbf r - 2(\mathbf n\cdot\mathbf r)\,\mathbf n"]

Each line is read by the ledger's own parser, :func:`quatbook.proofs.notation.parse`
(a recursive-descent reader of the notation: nothing is evaluated), in the
exercise's environment of names. The first line must be the exercise's start and
the last its goal; every ``=`` between two neighbouring lines is decided by the
ledger's procedure :func:`quatbook.proofs._core.reduce_residual`, exactly as the
book's own chains: ``"expand"`` (the difference expands to 0), ``"Groebner"``
(it lies in the ideal of the exercise's stated hypotheses, such as
``‖n‖² = 1``) or ``"trig substitution"`` (sines and cosines become variables
with ``S² + C² = 1``). The checker reports the first line that does not follow
from the one before, with its residual.

The parser multiplies out what it reads, so the procedure could decide the whole
identity from its two ends alone: a single step from the start to the goal is
always "correct" and proves nothing step by step (it restates the claim, which
the book already states). A derivation must therefore show its work: at least
:attr:`Derivation.min_lines` lines, and as many real steps, a *step* being two
neighbouring lines that differ as formulas (a line that only re-spaces or
re-braces the one before, such as ``q\,\bar q`` after ``q\bar q``, is no step).
A derivation whose only real step jumps from the start to the goal is told so,
with the line numbers; one whose steps all follow but are too few is asked for
more. How big one real step may be is not decided by the checker (the lecturer
reads the steps): every step it accepts follows by the exercise's procedure.

The parsing and the procedure run in a time-limited child process
(:func:`~quatbook.exercises._sandbox.run_limited`).
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any, Callable

from ..i18n import N_, translator
from ._feedback import Feedback, Malformed, Unanswered
from ._plain import describe, in_words
from ._sandbox import TimeLimit, run_limited

_ = translator("exercises")

__all__ = ["Derivation", "check_derivation", "prepare", "step_residuals", "MAX_LINES", "MAX_LINE_CHARS"]

#: Most lines a derivation may have, and most characters per line.
MAX_LINES = 40
MAX_LINE_CHARS = 1500
_METHODS = (N_("expand"), N_("Groebner"), N_("trig substitution"))
_SHOWN = 400  # characters of a residual shown


@dataclasses.dataclass(frozen=True)
class Derivation:
    """What a proof exercise asks: from ``start`` to ``goal`` in the names of ``env()``.

    Parameters
    ----------
    exercise : str
        The exercise id.
    env : callable
        Returns the names the lines may use (see :mod:`quatbook.proofs.notation`).
    start, goal : str
        TeX of the first and the last line.
    method : str
        ``"expand"``, ``"Groebner"`` or ``"trig substitution"``.
    hypotheses : callable, optional
        Returns the polynomials assumed to vanish (for ``"Groebner"``), in the names of ``env()``.
    hypotheses_text : str
        The hypotheses in words, for the messages.
    min_lines : int
        Lines a derivation must have (the two ends included).
    """

    exercise: str
    env: Callable[[], dict]
    start: str
    goal: str
    method: str = "expand"
    hypotheses: Callable[[], tuple] = tuple
    hypotheses_text: str = ""
    min_lines: int = 3

    def __post_init__(self):
        if self.method not in _METHODS:
            raise ValueError(f"Expected method one of {', '.join(_METHODS)}, got {self.method!r}.")


def _residual(a, b, method, hypotheses):
    """The ledger's residual of ``a = b`` (entrywise for matrices); a scalar beside a quaternion is (s, 0, 0, 0)."""
    import sympy as sp

    from quatbook.proofs._core import reduce_residual

    a_matrix, b_matrix = isinstance(a, sp.MatrixBase), isinstance(b, sp.MatrixBase)
    if a_matrix and b_matrix and {a.shape, b.shape} == {(3, 1), (4, 1)}:  # a vector is the pure quaternion (0, v)
        a, b = (sp.Matrix([0, *a]) if a.shape == (3, 1) else a), (sp.Matrix([0, *b]) if b.shape == (3, 1) else b)
    if a_matrix != b_matrix:
        m, other = (a, b) if a_matrix else (b, a)
        if m.shape != (4, 1):
            return None, _("a {rows}x{cols} matrix beside a number").format(rows=m.shape[0], cols=m.shape[1])
        other = sp.Matrix([other, 0, 0, 0])
        a, b = (m, other) if a_matrix else (other, m)
    trig = method != "expand"
    if isinstance(a, sp.MatrixBase):
        if a.shape != b.shape:
            return None, _("shapes {first} and {second} differ").format(first=a.shape, second=b.shape)
        return [reduce_residual(sp.expand(x - y), hypotheses, trig=trig) for x, y in zip(a, b)], None
    return [reduce_residual(sp.expand(a - b), hypotheses, trig=trig)], None


def _shown(entries):
    import sympy as sp

    names = "wxyz" if len(entries) == 4 else "xyz" if len(entries) == 3 else None
    parts = []
    for k, e in enumerate(entries):
        if e != 0:
            text = sp.sstr(e)
            parts.append(text if len(entries) == 1 else f"{names[k] if names else k}: {text}")
    text = "; ".join(parts)
    return text if len(text) <= _SHOWN else text[:_SHOWN] + " …"


def _top_level_pieces(tex):
    """The parts of ``a = b = c`` split at the ``=`` outside braces and parentheses."""
    pieces, depth, start = [], 0, 0
    for k, c in enumerate(tex):
        depth += c in "{([" and 1 or (c in "})]" and -1 or 0)
        if c == "=" and depth == 0:
            pieces.append(tex[start:k])
            start = k + 1
    return pieces + [tex[start:]]


def same_formula(a, b):
    r"""Whether two TeX lines are the same formula written differently (spacing, sizing, braces, ``\tfrac``).

    Only the writing is compared, not the value: ``q\bar q`` and ``\|q\|^2`` are different formulas.

    >>> same_formula(r"q\,\bar q", r"q \bar{q}"), same_formula(r"\left(a + b\right)^{2}", "(a+b)^2")
    (True, True)
    >>> same_formula(r"q\bar q", r"\|q\|^2")
    False
    """
    from quatbook.proofs.notation import SIZING, SPACING

    def normal(tex):
        tokens = [t for t in re.findall(r"\\[A-Za-z]+|\\.|\S", tex) if t not in SPACING and t not in SIZING]
        text = " ".join({r"\tfrac": r"\frac", r"\dfrac": r"\frac"}.get(t, t) for t in tokens)
        while True:
            shorter = re.sub(r"\{ (\\[A-Za-z]+|[^{}\s]) \}", r"\1", text)
            if shorter == text:
                return text
            text = shorter

    return normal(a) == normal(b)


def step_residuals(derivation, lines):
    """Check the lines of a derivation; a JSON-able verdict (run in the child).

    Returns
    -------
    dict
        ``{"status": "correct"}``, or ``{"status": "wrong"|"malformed", "message": ..., "hint": ...}``.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> d = Derivation("ex-demo", lambda: {"x": x}, "(x + 1)^2", "x^2 + 2x + 1")
    >>> step_residuals(d, ["(x + 1)^2", "(x + 1)(x + 1)", "x^2 + 2x + 1"])["status"]
    'correct'
    >>> print(step_residuals(d, ["(x + 1)^2", "x^2 + 1", "x^2 + 2x + 1"])["message"])
    Line 2 does not follow from line 1: their difference (line 1) - (line 2) reduces to 2*x, not 0.
    """
    from quatbook.proofs.notation import NotationError, parse_relations

    env = derivation.env()
    values, texts = [], []
    for number, tex in enumerate(lines, 1):
        body = tex.strip()
        if body.startswith("="):
            body = body[1:]
        try:
            parsed, ops, ideal = parse_relations(body, env)
        except NotationError as error:
            return {"status": "malformed",
                    "message": _("Line {number} cannot be read: {error}.").format(number=number, error=error)}
        if ideal is not None or any(op != "=" for op in ops) or any(isinstance(v, tuple) for v in parsed):
            return {"status": "malformed",
                    "message": _("Line {number} has a relation other than '=' (or a ±); write equal expressions "
                                 "only.").format(number=number)}
        values.extend(parsed)
        pieces = _top_level_pieces(body)
        texts.extend(pieces if len(pieces) == len(parsed) else [f"{body} [{k}]" for k in range(len(parsed))])
    hyps = tuple(derivation.hypotheses())
    under = _(" (modulo {hypotheses})").format(hypotheses=derivation.hypotheses_text) \
        if derivation.hypotheses_text else ""
    ends = parse_relations(derivation.start, env)[0][0], parse_relations(derivation.goal, env)[0][0]
    for where, value, end, tex in (("first", values[0], ends[0], derivation.start),
                                   ("last", values[-1], ends[1], derivation.goal)):
        residual, problem = _residual(value, end, "expand", ())
        if problem or any(e != 0 for e in residual):
            message = _("Your first line is not {tex} (as TeX: {tex!r}).") if where == "first" else \
                _("Your last line is not {tex} (as TeX: {tex!r}).")
            return {"status": "wrong", "message": message.format(tex=tex),
                    "hint": _("A derivation starts at {start} and ends at {goal}.").format(
                        start=derivation.start, goal=derivation.goal)}
    for k in range(len(values) - 1):
        residual, problem = _residual(values[k], values[k + 1], derivation.method, hyps)
        if problem:
            return {"status": "wrong", "message": _("Line {line} cannot equal line {previous}: {problem}.").format(
                line=k + 2, previous=k + 1, problem=problem)}
        if any(e != 0 for e in residual):
            return {"status": "wrong",
                    "message": _("Line {line} does not follow from line {previous}: their difference (line "
                                 "{previous}) - (line {line}) reduces to {residual}, not 0{modulo}.").format(
                        line=k + 2, previous=k + 1, residual=_shown(residual), modulo=under),
                    "hint": _("Redo the step from line {previous} to line {line}; every step before it "
                              "follows.").format(line=k + 2, previous=k + 1)}
    steps = [k for k in range(len(texts) - 1) if not same_formula(texts[k], texts[k + 1])]
    needed = derivation.min_lines - 1
    if len(steps) < needed:
        idle = len(texts) - 1 - len(steps)
        rewritten = "" if not idle else \
            _(" (one line only rewrites the line before it: new spacing or braces are not a step)") if idle == 1 else \
            _(" ({idle} lines only rewrite the line before it: new spacing or braces are not a step)").format(idle=idle)
        if len(steps) <= 1:
            where = _(", line {first} to line {second}").format(first=steps[0] + 1, second=steps[0] + 2) \
                if steps and len(texts) > 2 else ""
            message = _("Your derivation goes from the start to the goal in a single step{where}{rewritten}. The "
                        "ledger confirms that the two ends are equal, but that is the claim itself: one step proves "
                        "nothing step by step, so show your work: write at least {min_lines} lines, {needed} steps, "
                        "each changing one thing.").format(where=where, rewritten=rewritten,
                                                           min_lines=derivation.min_lines, needed=needed)
        else:
            message = _("Every step follows, but show your work: write at least {min_lines} lines, {needed} real "
                        "steps between the start and the goal (you have {steps}){rewritten}.").format(
                min_lines=derivation.min_lines, needed=needed, steps=len(steps), rewritten=rewritten)
        return {"status": "wrong", "message": message,
                "hint": _("Each line should change one thing: expand one product, or use one identity.")}
    return {"status": "correct", "message": _("Each of the {count} steps follows{modulo}, checked by the ledger's "
                                              "procedure ({method}).").format(count=len(values) - 1, modulo=under,
                                                                               method=_(derivation.method))}


def _lines_of(answer):
    """The lines of a derivation: a str, or a list or tuple of str (exact types only, so no method of the
    answer runs; describe() is used only to name what else it is)."""
    if answer is Ellipsis:
        raise Unanswered
    if type(answer) is str:
        items = [answer]
    elif type(answer) in (list, tuple):
        items = list(answer)
    else:
        raise Malformed(_("Expected a derivation: a list of strings, one formula per line, such as "
                          "[r'(x + 1)^2', r'x^2 + 2x + 1']; got {got}.").format(got=in_words(describe(answer))))
    if not items:
        raise Malformed(_("Expected a derivation: a list of strings, one formula per line; got an empty list."))
    if len(items) > MAX_LINES:
        raise Malformed(_("Expected at most {max_lines} lines, got {count}.").format(max_lines=MAX_LINES,
                                                                                  count=len(items)))
    for number, item in enumerate(items, 1):
        if item is Ellipsis:
            raise Unanswered
        if type(item) is not str:
            raise Malformed(_("Line {number} is {got}, not a string: write each line as TeX text, such as "
                              "r'\\|q\\|^2' (it is read, not evaluated).").format(number=number,
                                                                                 got=in_words(describe(item))))
        if len(item) > MAX_LINE_CHARS:
            raise Malformed(_("Line {number} has {count} characters; at most {max_chars} are read.").format(
                number=number, count=len(item), max_chars=MAX_LINE_CHARS))
        if not item.strip():
            raise Malformed(_("Line {number} is empty.").format(number=number))
    return [str(item) for item in items]


def prepare():
    """Import the ledger's parser and procedures in this process (pass as ``checker(..., prepare=prepare)``),
    so that the time-limited child inherits them instead of spending its time on the import."""
    import quatbook.proofs._core  # noqa: F401
    import quatbook.proofs.notation  # noqa: F401


def check_derivation(derivation: Derivation, answer: Any) -> Feedback:
    """Check a derivation (call it from a checker decorated with ``checker(exercise, prepare=prepare)``).

    Raises
    ------
    Malformed, Unanswered
        For an answer that is not a list of strings (turned into a Feedback by the decorator).
    """
    lines = _lines_of(answer)
    try:
        verdict = run_limited(step_residuals, derivation, lines)
    except TimeLimit:
        return Feedback.wrong(derivation.exercise, _("The checker ran out of time on this derivation."),
                              _("Write shorter lines: expand one product at a time."))
    if verdict["status"] == "malformed":
        raise Malformed(verdict["message"])
    if verdict["status"] == "correct":
        return Feedback.correct_answer(derivation.exercise, verdict["message"])
    return Feedback.wrong(derivation.exercise, verdict["message"], verdict.get("hint", ""))
