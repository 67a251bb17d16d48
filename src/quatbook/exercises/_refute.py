"""Refutation exercises: the student is shown a wrong claim and gives a counterexample.

Each wrong claim is a negative twin of the ledger (a claim the book's checker
rejects): ``r ↦ q̄ r q`` as the rotation of q, composition in the wrong order,
SLERP without the sign test, unique Euler angles, ... A :class:`WrongClaim` says
what data a counterexample consists of (its *parts*: unit quaternions, vectors,
numbers) and computes the two sides that the claim says are equal. The checker
reads the student's data as numbers (never evaluated), checks each part (a unit
quaternion is normalized, a zero one is refused), computes both sides and accepts
the data iff they differ by more than :data:`MARGIN` (relative): a counterexample
must refute the claim clearly, not by rounding.
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np

from ..i18n import N_, translator
from ._feedback import Feedback, Malformed, as_array
from ._plain import Plain, describe, in_words

_ = translator("exercises")

__all__ = ["WrongClaim", "check_counterexample", "MARGIN", "PARTS"]

#: Relative difference of the two sides above which the data refute the claim.
MARGIN = 1e-6

#: The kinds of part: shape, and how to name it.
PARTS = {
    "unit quaternion": ((4,), N_("a nonzero quaternion (w, x, y, z); it is normalized")),
    "quaternion": ((4,), N_("a quaternion (w, x, y, z)")),
    "vector": ((3,), N_("a vector (x, y, z)")),
    "angles": ((3,), N_("three angles (α, β, γ) in radians")),
    "number": ((), N_("a number")),
    "parameter": ((), N_("a parameter t with 0 ≤ t ≤ 1")),
}


@dataclasses.dataclass(frozen=True)
class WrongClaim:
    """A wrong claim and what refutes it.

    Parameters
    ----------
    exercise : str
        The exercise id.
    parts : tuple of (name, kind)
        The data of a counterexample, in order; kinds are keys of :data:`PARTS`.
    sides : callable
        ``sides(*values)``: the two sides the claim says are equal (arrays or numbers).
    holds_when : str
        Where the claim happens to hold (the hint for data that do not refute it).
    check : callable, optional
        ``check(*values)``: None, or a message why these data are outside the claim's
        premises (e.g. the formula is undefined there).
    """

    exercise: str
    parts: tuple
    sides: Callable
    holds_when: str
    check: Callable = lambda *values: None

    def example(self):
        """How an answer is written, for the messages."""
        names = [name for name, _ in self.parts]
        return names[0] if len(names) == 1 else "(" + ", ".join(names) + ")"


def _values(claim, answer):
    tree = describe(answer)
    n = len(claim.parts)
    if n == 1:
        items = [tree]
    elif tree[0] in ("Tuple", "List", "Array") and len(tree) == n + 1 and tree[0] != "Array":
        items = tree[1:]
    else:
        raise Malformed(_("Expected a counterexample {example}: {n} parts, got {got}.").format(
                            example=claim.example(), n=n, got=in_words(tree)))
    values = []
    for (name, kind), item in zip(claim.parts, items):
        shape, what = PARTS[kind]
        value = as_array(Plain(item), shape, what=f"{name}: {_(what)}")
        if kind == "unit quaternion":
            norm = np.linalg.norm(value)
            if not np.isfinite(norm) or norm < 1e-9 or norm > 1e12:
                raise Malformed(_("{name} must be a nonzero quaternion of moderate size (it is normalized); got norm "
                                  "{norm:.3g}.").format(name=name, norm=norm))
            value = value / norm
        elif kind == "parameter":
            if not 0 <= float(value) <= 1:
                raise Malformed(_("{name} must lie in [0, 1], got {value:.6g}.").format(name=name, value=float(value)))
            value = float(value)
        elif kind == "number":
            value = float(value)
        if np.max(np.abs(value), initial=0.0) > 1e6:
            raise Malformed(_("{name} is too large ({largest:.3g}); use numbers below 10^6.").format(
                                name=name, largest=np.max(np.abs(value))))
        values.append(value)
    return values


def check_counterexample(claim: WrongClaim, answer) -> Feedback:
    """Accept the data iff the two sides of the wrong claim differ there (call from a checker).

    Examples
    --------
    >>> commute = WrongClaim("ex-demo", (("p", "quaternion"), ("q", "quaternion")),
    ...     lambda p, q: (p[0] * q, q[0] * p), "p and q are real multiples of each other")
    >>> check_counterexample(commute, ([1, 0, 0, 0], [2, 0, 0, 0])).correct
    False
    >>> check_counterexample(commute, ([0, 1, 0, 0], [1, 0, 0, 0])).correct
    True
    """
    values = _values(claim, answer)
    outside = claim.check(*values)
    if outside:
        return Feedback.wrong(claim.exercise, _("These data are outside the claim: {outside}").format(outside=outside),
                              _("Choose data that satisfy the claim's premises."))
    left, right = (np.asarray(side, dtype=float) for side in claim.sides(*values))
    if not (np.all(np.isfinite(left)) and np.all(np.isfinite(right))):
        return Feedback.wrong(claim.exercise, _("One side of the claim is undefined for these data."),
                              _("Choose data where both sides have a value."))
    gap = float(np.max(np.abs(left - right)))
    scale = 1.0 + float(max(np.max(np.abs(left)), np.max(np.abs(right))))
    shown = [np.array2string(np.atleast_1d(x), precision=4, separator=", ", suppress_small=True) for x in (left, right)]
    if gap <= MARGIN * scale:
        return Feedback.wrong(claim.exercise, _("For your data both sides are {left}: the claim holds there, so it "
                                                "is not a counterexample.").format(left=shown[0]),
                              _("The claim happens to hold when {holds_when}; choose data away from that.").format(
                                  holds_when=_(claim.holds_when)))
    return Feedback.correct_answer(claim.exercise, _("A counterexample: the claim's two sides are {left} and {right} "
                                                     "for your data.").format(left=shown[0], right=shown[1]))
