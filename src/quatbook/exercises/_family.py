"""Checking "find all" answers: a one-parameter family of unit quaternions.

A family is a Python function ``q(t)`` of one real parameter, or a sympy
expression (a Matrix, a list of four expressions or a ``sympy.Quaternion``) in
one symbol; by default ``t`` runs over ``[0, 2π]``, and a pair
``(family, (t_min, t_max))`` chooses another interval. Quaternions are
scalar-first ``(w, x, y, z)``.

The solution sets checked here are great circles ``cos ψ u + sin ψ w`` of S^3.
A family is *correct* if every value is a solution (symbolically for sympy
families, and at densely sampled parameters for every family) and *complete*
if its values leave no gap on that circle.
"""

from __future__ import annotations

import numpy as np

from ..i18n import N_, translator
from ._feedback import (
    Malformed,
    StudentError,
    Unanswered,
    as_array,
    as_function,
    as_returned,
    as_sympy,
    call_many,
    numeric,
    prove,
)
from ._plain import Plain, describe

_ = translator("exercises")

__all__ = ["Family", "as_family", "circle_gaps"]

#: A family is complete when no arc of the solution circle longer than this
#: (radians) is missed by the sampled values.
MAX_GAP = 0.05
_START_SAMPLES = 361
#: Most values of a family the checker asks for (a family that jumps is not refined forever).
MAX_SAMPLES = 4000
_ROUNDS = 8


class Family:
    """A coerced family: ``evaluate(ts)`` gives the values at an array of parameters, shape (n, 4)."""

    def __init__(self, evaluate, domain, symbolic=None, symbol=None):
        self.evaluate = evaluate
        self.domain = domain
        self.symbolic = symbolic
        self.symbol = symbol

    def sample(self):
        """Values at parameters refined until neighbouring values are close (at most :data:`MAX_SAMPLES`).

        Returns
        -------
        ts : numpy.ndarray, shape (n,)
        qs : numpy.ndarray, shape (n, 4)
        """
        ts = np.linspace(*self.domain, _START_SAMPLES)
        qs = self.evaluate(ts)
        for _round in range(_ROUNDS):
            steps = np.linalg.norm(np.diff(qs, axis=0), axis=1)
            coarse = np.nonzero(steps > MAX_GAP / 2)[0]
            if coarse.size == 0:
                break
            coarse = coarse[: max(0, MAX_SAMPLES - ts.size)]
            if coarse.size == 0:
                break
            mids = (ts[coarse] + ts[coarse + 1]) / 2
            new = self.evaluate(mids)
            order = np.argsort(np.concatenate([ts, mids]), kind="stable")
            ts = np.concatenate([ts, mids])[order]
            qs = np.concatenate([qs, new])[order]
        return ts, qs


def _parse_domain(domain):
    try:
        bounds = as_array(domain, (2,), what=_("an interval (t_min, t_max)"))
    except Malformed as error:
        raise Malformed(_("{error} Write the answer as (family, (t_min, t_max)).").format(error=error)) from None
    if not bounds[0] < bounds[1]:
        raise Malformed(_("The interval must have t_min < t_max, got {interval}.").format(interval=tuple(bounds)))
    if bounds[1] - bounds[0] > 1e6:
        raise Malformed(_("The interval {interval} is too long to sample; use one of length at most 10^6.").format(
                            interval=tuple(bounds)))
    return tuple(float(b) for b in bounds)


def function_family(student, domain, prefix=()):
    """A family from a student's function ``q(*prefix, t)``, evaluated in its child process."""

    def evaluate(ts):
        results = call_many(student, [(*prefix, float(t)) for t in ts])
        out = np.empty((len(ts), 4))
        for k, (t, value) in enumerate(zip(ts, results)):
            if value.tree[0] == "Ellipsis":
                raise Unanswered
            out[k] = as_returned(value, (4,), _("a quaternion (w, x, y, z)"), _("For t = {t:.4g}").format(t=t))
        return out

    return Family(evaluate, domain)


def as_family(answer, what=N_("a family of quaternions q(t)")):
    """Coerce a "find all" answer to a :class:`Family`, or raise Malformed.

    Examples
    --------
    >>> import sympy
    >>> t = sympy.Symbol("t")
    >>> family = as_family(sympy.Matrix([sympy.cos(t), sympy.sin(t), 0, 0]))
    >>> family.domain == (0.0, 2 * np.pi), family.evaluate(np.array([0.0]))
    (True, array([[1., 0., 0., 0.]]))
    >>> as_family((lambda t: [np.cos(t), 0, 0, np.sin(t)], (0, np.pi))).domain
    (0.0, 3.141592653589793)
    """
    what = _(what)
    domain = (0.0, 2 * np.pi)
    tree = describe(answer)
    if tree[0] == "Tuple" and len(tree) == 3 and tree[1][0] not in ("Float", "Integer", "Rational"):
        answer, domain, tree = answer[0], _parse_domain(Plain(tree[2])), tree[1]
    head = tree[0]
    if head == "Ellipsis":
        raise Unanswered
    if head == "String":
        raise Malformed(
            _("Expected {what}, got the string {got!r}. Text is not evaluated: define a Python "
              "function of t, or build sympy expressions from t = sympy.Symbol('t').").format(what=what, got=tree[1])
        )
    if head == "Callable":
        return function_family(as_function(answer), domain)
    if head not in ("List", "Tuple", "Matrix", "Quaternion", "Array"):
        raise Malformed(
            _("Expected {what}: a Python function of one parameter, or four sympy expressions in one "
              "symbol; got {got}.").format(what=what, got=_words(tree))
        )
    matrix = as_sympy(Plain(tree), what=_("four sympy expressions in one symbol"))
    if matrix.shape not in ((4, 1), (1, 4)):
        raise Malformed(_("Expected four components (w, x, y, z), got shape {shape}.").format(shape=matrix.shape))
    matrix = matrix.reshape(4, 1)
    symbols = matrix.free_symbols
    if len(symbols) != 1:
        if not symbols:
            raise Malformed(
                _("Your answer has no parameter: it is a single quaternion. Give a family, a formula "
                  "in one sympy Symbol such as t.")
            )
        names = ", ".join(sorted(map(str, symbols)))
        raise Malformed(_("Use exactly one parameter; your answer contains {names}.").format(names=names))
    (symbol,) = symbols
    name = symbol.name

    def evaluate(ts):
        ts = np.asarray(ts, dtype=float)
        values = np.broadcast_to(numeric(matrix, {name: ts})[:, 0], (4,) + ts.shape).T
        bad = ~np.all(np.isfinite(values), axis=-1)
        if np.any(bad):
            t = ts[np.argmax(bad)]
            raise StudentError(_("Your formula is undefined (NaN or infinite) at {name} = {t:.4g}.").format(
                                   name=name, t=t))
        imaginary = np.any(np.abs(values.imag) > 1e-9, axis=-1)
        if np.any(imaginary):
            raise StudentError(_("Your formula is not real at {name} = {t:.4g}.").format(
                                   name=name, t=ts[np.argmax(imaginary)]))
        return np.ascontiguousarray(values.real)

    return Family(evaluate, domain, symbolic=matrix, symbol=symbol)


def _words(tree):
    from ._plain import in_words

    return in_words(tree)


def circle_gaps(points, u, w):
    """Largest arcs of the circle ``cos ψ u + sin ψ w`` missed by `points`.

    Returns
    -------
    gap : float
        The largest gap between the angles ψ of the points (radians, of 2π).
    gap_mod_pi : float
        The same after identifying ψ with ψ + π (that is, q with -q).
    spread : float
        The length of the shortest arc holding every point, q and -q identified
        (0 for a single rotation).
    missed : float
        The angle ψ in the middle of the largest gap.

    Examples
    --------
    >>> u, w = np.eye(4)[0], np.eye(4)[1]
    >>> psi = np.linspace(0, np.pi, 200)
    >>> gap, gap_mod_pi, spread, missed = circle_gaps(np.outer(np.cos(psi), u) + np.outer(np.sin(psi), w), u, w)
    >>> round(gap, 3), gap_mod_pi < 0.05
    (3.142, True)
    """
    psi = np.sort(np.mod(np.arctan2(points @ w, points @ u), 2 * np.pi))

    def largest(angles, period):
        angles = np.sort(np.mod(angles, period))
        diffs = np.diff(np.concatenate([angles, [angles[0] + period]]))
        k = int(np.argmax(diffs))
        return float(diffs[k]), float(angles[k] + diffs[k] / 2)

    gap, missed = largest(psi, 2 * np.pi)
    gap_mod_pi, _where = largest(psi, np.pi)
    return gap, gap_mod_pi, np.pi - gap_mod_pi, missed


def verify_family(exercise, answer, u, w, solves, diagnose, residual):
    """Check a "find all" answer whose solutions form the circle ``cos ψ u + sin ψ w``.

    Parameters
    ----------
    exercise : str
        The exercise id.
    answer : object or Family
        The student's family (see :func:`as_family`).
    u, w : numpy.ndarray, shape (4,)
        An orthonormal pair spanning the plane of the solution circle.
    solves : callable
        ``solves(qs)`` for an array of shape (n, 4): a boolean array, which rows are solutions.
    diagnose : callable
        ``diagnose(q)`` for one non-solution: a mistake code or None.
    residual : callable
        ``residual(matrix)`` for a sympy column of four entries: the sympy
        expressions that vanish identically if and only if every value is a solution.

    Returns
    -------
    Feedback
    """
    from ._feedback import Feedback

    family = answer if type(answer) is Family else as_family(answer)
    ts, qs = family.sample()
    good = solves(qs)
    if not np.all(good):
        k = int(np.argmin(good))
        shown = np.array2string(qs[k], precision=4, separator=", ", suppress_small=True)
        code = diagnose(qs[k])
        norm = float(np.linalg.norm(qs[k]))
        if code == "non-unit" and abs(norm - 1) < 1e-2:
            return Feedback.wrong(
                exercise,
                _("For t = {t:.4g} your family gives q = {shown} of norm {norm:.8g}: close to 1, but a "
                  "family is checked to 1e-8, so a rounded constant (such as 0.7071 for 1/√2) is not "
                  "enough.").format(t=ts[k], shown=shown, norm=norm),
                mistake="rounded",
            )
        return Feedback.wrong(
            exercise,
            _("For t = {t:.4g} your family gives q = {shown}, which is not a solution.").format(t=ts[k], shown=shown),
            hint="" if code else _("Check your formula at that parameter by hand."),
            mistake=code,
        )
    proved = False
    if family.symbolic is not None and not _has_float(family.symbolic):
        if prove(_residuals_vanish, residual, family.symbolic):
            proved = True
    gap, gap_mod_pi, spread, missed = circle_gaps(qs, u, w)
    example = np.cos(missed) * u + np.sin(missed) * w
    shown = np.array2string(example, precision=4, separator=", ", suppress_small=True)
    if spread < MAX_GAP:
        return Feedback.wrong(exercise, _("Your family gives a single solution (up to rounding)."), mistake="only-one")
    if gap > MAX_GAP:
        if gap_mod_pi <= MAX_GAP:
            return Feedback.wrong(
                exercise, _("Your family misses, for example, q = {shown}: the negatives of its values.").format(
                              shown=shown),
                mistake="minus-q",
            )
        return Feedback.wrong(
            exercise, _("Your family misses solutions, for example q = {shown}.").format(shown=shown), mistake="incomplete"
        )
    if proved:
        message = _("Every value is a solution (checked symbolically, for every value of the parameter) and the "
                    "family passes through every solution: no arc longer than {max_gap} rad of the solution circle "
                    "is missed ({samples} samples).")
    else:
        message = _("Every value is a solution (checked at every one of the sampled parameters) and the family "
                    "passes through every solution: no arc longer than {max_gap} rad of the solution circle is "
                    "missed ({samples} samples).")
    return Feedback.correct_answer(exercise, message.format(max_gap=MAX_GAP, samples=ts.size))


def _has_float(expr):
    import sympy

    return bool(expr.atoms(sympy.Float))


def _residuals_vanish(residual, matrix):
    import sympy

    return all(sympy.simplify(e) == 0 for e in residual(matrix))
