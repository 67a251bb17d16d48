"""The lecture's formulas that fail as printed, computed from the ledger's twins."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import _BUILDERS, Step, Word, check_step, run
from quatbook.proofs._text import N_, Message


def _notation_check():
    """Line 43: the pair is printed as (a, v) but the sentence declares s ∈ R.

    The quaternion built from the printed pair has scalar part ``a``; the checker compares
    it with the declared scalar ``s`` (a computed comparison, residual ``a - s``).
    """
    printed = sp.Matrix(L.DEFINITION_PAIR_SYMBOLS)  # q = a + b i + c j + d k = (a, (b, c, d))
    scalar_part = printed[0]
    return check_step(Step(scalar_part, L.DEFINITION_DECLARED_SCALAR, "expand",
                           "the declared scalar is the scalar part of the printed pair"))


def _unit_element_check():
    """Line 65: the vector part of 1 is printed as a triple of (bold) zero vectors.

    The quaternion assembled from the printed parts, (1, (0, 0, 0)) with bold zeros, is
    compared with the unit quaternion of :mod:`quatbook.proofs.symbolic`.
    """
    printed = sp.Matrix.vstack(sp.Matrix([1]), *L.UNIT_ELEMENT_PRINTED_VECTOR_PART)
    return check_step(Step(printed, Q.unit_vector(Word(1, "")), "expand",
                           "the printed unit element is the quaternion 1"))


def errata():
    """The lecture's formulas that fail verification as printed.

    Each entry is computed by running the checker on the printed formula (the claim's
    negative twin, for twins taken from the lecture), not typed in.

    Returns
    -------
    list of dict
        Keys ``label``, ``where``, ``printed`` (LaTeX), ``check`` (the failed step),
        ``residual`` (LaTeX), ``corrected`` (LaTeX).

    Examples
    --------
    >>> labels = [e["label"] for e in errata()]
    >>> "thm-real-matrix-form" in labels
    True
    """
    entries = []
    note = _notation_check()
    if not note.ok:
        entries.append({
            "label": "def-quaternion",
            "where": N_(r"slide 'Kvaterniony - definice' (line 43), the notation $q = (a, \mathbf v)$"),
            "printed": r"q = a + b\mathbf i + c\mathbf j + d\mathbf k = (a, \mathbf v),"
                       r"\ \text{kde } s \in \mathbb R",
            "check": N_(r"the scalar declared ($s$) appears in the printed pair $(a, \mathbf v)$"),
            "residual": note.residual_latex(),
            "corrected": r"q = s + x\mathbf i + y\mathbf j + z\mathbf k = (s, \mathbf v),"
                         r"\ s\in\mathbb R,\ \mathbf v = (x, y, z)",
        })
    unit = _unit_element_check()
    if not unit.ok:
        entries.append({
            "label": "def-special-quaternions",
            "where": N_("slide 'Kvaterniony - definice' (line 65), the unit element (typography)"),
            "printed": r"\mathbf 1 = (1, (\mathbf 0, \mathbf 0, \mathbf 0))",
            "check": N_(r"the vector part of $\mathbf 1$ is one vector of $\mathbb R^3$ (three numbers)"),
            "residual": unit.residual_latex(),
            "corrected": r"\mathbf 1 = (1, \mathbf 0) = (1, (0, 0, 0))",
        })
    for label, (_, _) in _BUILDERS.items():
        result = run(label)
        twin = result.claim.twin
        if twin.source != "lecture":
            continue
        bad = result.twin_failure()
        if bad is None:
            continue
        entries.append({
            "label": label,
            "where": twin.where,
            "printed": twin.printed,
            # the English text, translated whole where it is shown (quatbook.proofs._text.tr)
            "check": Message(N_("{reason} [{method}]"), reason=Message(bad.step.reason or ""),
                             method=Message(bad.step.method)),
            "residual": bad.residual_latex() if len(bad.residual_latex()) < 800
            else r"\neq 0\ \text{(long)}",
            "corrected": twin.corrected,
        })
    return entries
