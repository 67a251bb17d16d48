"""Exercises for the chapter on Euler angles and the lecture's matrix E(α, β, γ).

``E(α, β, γ)`` (the slides write R(α, β, γ); the book keeps R for the rotation R(q) of a
quaternion) is the lecture's product of three factors (a passive, frame
convention; see :mod:`quatbook.euler`), available numerically as
``as_matrix(from_euler("lecture", (α, β, γ)))`` and symbolically as
:func:`quatbook.proofs.lecture.euler_matrix`. Angles are in radians;
quaternions, where they appear, are scalar-first ``(w, x, y, z)``.

The exercises, by id, with their checkers:

ex-euler-matrix
    :func:`check_matrix`: compute E(π/2, π/2, 0) by hand.
ex-euler-gimbal-lock
    :func:`check_gimbal_lock`: at β = π/2, E(α, π/2, γ) = E(φ, π/2, 0); find φ(α, γ) (sympy).
ex-euler-angles-from-matrix
    :func:`check_angles_from_matrix`: a program that recovers (α, β, γ) from E, gimbal lock included.
ex-euler-matrix-fresh
    :func:`matrix_numbers`, :func:`check_matrix_fresh` (fresh numbers): E(α, β, γ) for the seed's quarter turns.
ex-euler-quaternion-to-angles
    :func:`angles_numbers`, :func:`check_angles_of_quaternion` (fresh numbers): Euler angles of the seed's q.
ex-euler-locked-entry
    :func:`check_locked_entry` (proof, trig substitution): at β = π/2 the entry E_12 is sin(α + γ).
ex-euler-not-unique
    :func:`check_not_unique` (refutation): two different angle triples with the same matrix.
ex-euler-axes-commute
    :func:`check_axes_commute` (refutation): turns about x and about y do not commute.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._feedback import (
    Feedback,
    Malformed,
    StudentError,
    as_array,
    as_function,
    as_returned,
    as_sympy,
    call_many,
    checker,
    compare,
    near_miss,
    numeric,
    prove,
)
from ._proof import Derivation, check_derivation, prepare
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng

_ = translator("exercises")

__all__ = ["check_matrix", "check_gimbal_lock", "check_angles_from_matrix", "lecture_matrix", "matrix_numbers",
           "check_matrix_fresh", "angles_numbers", "check_angles_of_quaternion", "check_locked_entry",
           "check_not_unique", "check_axes_commute"]

#: Tolerance for hand-computed matrices.
HAND_TOL = 1e-3
#: Tolerance for the matrices of a program's angles.
PROGRAM_TOL = 1e-6  # arcsin near ±1 loses half the digits
MATRIX_ANGLES = (np.pi / 2, np.pi / 2, 0.0)
_RNG_SEED = 20261214


def lecture_matrix(alpha, beta, gamma):
    """The lecture's ``E(α, β, γ)`` as a numpy array, from the numeric core.

    Examples
    --------
    >>> lecture_matrix(np.pi / 2, 0, 0).round(12) + 0.0
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return qb.as_matrix(qb.from_euler("lecture", np.array([alpha, beta, gamma], dtype=float)))


@checker("ex-euler-matrix")
def check_matrix(answer):
    """Check the matrix E(π/2, π/2, 0), computed by hand.

    Parameters
    ----------
    answer : array_like, shape (3, 3)

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_matrix([[0, 1, 0], [0, 0, 1], [1, 0, 0]]).correct
    True
    >>> check_matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]]).mistake
    'transpose'
    >>> check_matrix([[0, 0, -1], [-1, 0, 0], [0, 1, 0]]).mistake
    'wrong-order'
    """
    exercise = "ex-euler-matrix"
    m = as_array(answer, (3, 3), what=_("a 3×3 matrix"))
    a, b, g = MATRIX_ANGLES
    expected = lecture_matrix(a, b, g)
    if np.allclose(m, expected, atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("This is E(π/2, π/2, 0)."))
    close = near_miss(m, expected, HAND_TOL, [_("entry ({i}, {j})").format(i=i, j=j) for i in (1, 2, 3) for j in (1, 2, 3)])
    if close:
        return Feedback.wrong(exercise, close, mistake="rounded")
    first, second, third = lecture_matrix(a, 0, 0), lecture_matrix(0, b, 0), lecture_matrix(0, 0, g)
    variants = [
        ("transpose", expected.T, _("This is the transpose (the inverse) of E.")),
        ("wrong-order", third @ second @ first, _("You multiplied the three factors in the reverse order.")),
        ("degrees", lecture_matrix(*np.degrees(MATRIX_ANGLES)), _("The angles went in as 90, not π/2.")),
        ("sign", first.T @ second.T @ third.T,
         _("These are the usual active rotations Rz(α) Ry(β) Rx(γ); the lecture's factors are their transposes.")),
    ]
    for code, variant, message in variants:
        if np.allclose(m, variant, atol=HAND_TOL):
            return Feedback.wrong(exercise, message, mistake=code)
    if not np.allclose(m @ m.T, np.eye(3), atol=10 * HAND_TOL):
        return Feedback.wrong(
            exercise,
            _("Your matrix is not orthogonal (M Mᵀ ≠ I), so it is no rotation at all."),
            _("Multiply the three factors of E one pair at a time; each has entries 0 and ±1 here."),
        )
    return Feedback.wrong(
        exercise,
        _("This is a rotation matrix, but not E(π/2, π/2, 0)."),
        _("Write out the three factors at α = β = π/2, γ = 0, then multiply left to right."),
    )


def _symbols():
    import sympy as sp

    return sp.Symbol("alpha", real=True), sp.Symbol("gamma", real=True)


#: Random points (α, γ) at which the numeric checks of φ(α, γ) are made.
_GIMBAL_POINTS = np.random.default_rng(_RNG_SEED).uniform(-np.pi, np.pi, size=(2, 25))


def _gimbal_matrices(phi_values):
    """E(φ, π/2, 0) for an array of φ, shape (n, 3, 3)."""
    return np.array([lecture_matrix(p, np.pi / 2, 0.0) for p in phi_values])


def _gimbal_vanishes(expr):
    import sympy as sp

    from quatbook.proofs.lecture import euler_matrix

    alpha, gamma = _symbols()
    difference = euler_matrix(alpha, sp.pi / 2, gamma) - euler_matrix(expr, sp.pi / 2, 0)
    return all(sp.simplify(sp.expand_trig(e)) == 0 for e in difference)


@checker("ex-euler-gimbal-lock")
def check_gimbal_lock(answer):
    """Check φ(α, γ) with E(α, π/2, γ) = E(φ, π/2, 0) for all α, γ.

    The check is numeric at 25 random (α, γ) first, then symbolic (sympy,
    within the time limit) for an exact answer; an answer with decimal numbers,
    such as ``alpha + gamma + 2*np.pi``, is right if it agrees numerically.

    Parameters
    ----------
    answer : sympy expression
        In the symbols named ``alpha`` and ``gamma`` (any assumptions). Every
        expression with that property is right (for example φ + 2π).

    Returns
    -------
    Feedback

    Examples
    --------
    >>> import sympy as sp
    >>> alpha, gamma = sp.symbols("alpha gamma")
    >>> check_gimbal_lock(alpha + gamma).correct
    True
    >>> check_gimbal_lock(alpha - gamma).mistake
    'sign'
    """
    import sympy as sp

    exercise = "ex-euler-gimbal-lock"
    alpha, gamma = _symbols()
    expr = as_sympy(answer, {"alpha": alpha, "gamma": gamma}, what=_("a sympy expression in alpha and gamma"))
    if isinstance(expr, sp.MatrixBase):
        raise Malformed(_("Expected one expression φ in alpha and gamma, got a matrix."))
    a, g = _GIMBAL_POINTS
    target = np.array([lecture_matrix(x, np.pi / 2, y) for x, y in zip(a, g)])

    def agreement(alpha_values, gamma_values, sign=1):
        phi = np.broadcast_to(numeric(expr, {"alpha": alpha_values, "gamma": gamma_values}), a.shape)
        if np.any(np.abs(phi.imag) > 1e-9) or not np.all(np.isfinite(phi)):
            return "different"
        return compare(_gimbal_matrices(sign * phi.real), target)

    verdict = agreement(a, g)
    if verdict == "same":
        if expr.atoms(sp.Float):
            how = _("numerically at 25 random (α, γ): your φ has decimal numbers, which sympy cannot match exactly")
        elif prove(_gimbal_vanishes, expr):
            how = _("by sympy, identically")
        else:
            how = _("numerically at 25 random (α, γ); sympy did not finish the proof in the time limit")
        shown = sp.sstr(expr)
        shown = shown if len(shown) <= 80 else shown[:80] + "…"
        return Feedback.correct_answer(
            exercise,
            _("E(α, π/2, γ) = E({shown}, π/2, 0) holds (checked {how}): at gimbal lock only this "
              "combination of α and γ matters.").format(shown=shown, how=how),
        )
    if verdict == "close":
        return Feedback.wrong(exercise, _("With this φ the two matrices nearly agree, but not exactly."),
                              mistake="rounded")
    if "same" in (agreement(a, g, -1), agreement(a, -g), agreement(-a, g)):
        return Feedback.wrong(exercise, _("A sign is off: compare the entries with those of E(φ, π/2, 0)."),
                              mistake="sign")
    if not expr.free_symbols:
        return Feedback.wrong(
            exercise, _("φ must depend on α and γ: a constant cannot be right for every α and γ."),
            _("Set β = π/2 in the lecture's E(α, β, γ) and use the addition formulas for sin and cos."),
        )
    return Feedback.wrong(
        exercise,
        _("With this φ the two matrices differ."),
        _("Set β = π/2 in E(α, β, γ), simplify each entry with the addition formulas, and read φ off."),
    )


def _test_matrices():
    rng = np.random.default_rng(_RNG_SEED)
    regular = [(a, b, g) for a, b, g in zip(rng.uniform(-np.pi, np.pi, 12),
                                              rng.uniform(-np.pi / 2 + 0.05, np.pi / 2 - 0.05, 12),
                                              rng.uniform(-np.pi, np.pi, 12))]
    regular += [(0.0, 0.0, 0.0), (np.pi / 2, 0.0, 0.0), (0.0, 0.0, -np.pi / 2)]
    locked = [(0.7, np.pi / 2, -0.3), (-1.1, -np.pi / 2, 0.4), (0.0, np.pi / 2, 0.0)]
    return [lecture_matrix(*angles) for angles in regular], [lecture_matrix(*angles) for angles in locked]


@checker("ex-euler-angles-from-matrix")
def check_angles_from_matrix(answer):
    """Check a function ``angles(M) -> (α, β, γ)`` with E(α, β, γ) = M for every rotation matrix M.

    The function is called on seeded random rotation matrices and on three
    matrices at gimbal lock (β = ±π/2, where any α, γ with the right
    combination are accepted). Any angles that give back M are right.

    Parameters
    ----------
    answer : callable
        Takes a numpy array of shape (3, 3), returns three angles in radians.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> def angles(m):
    ...     beta = np.arcsin(np.clip(m[2, 0], -1, 1))
    ...     if np.isclose(abs(m[2, 0]), 1):
    ...         return np.arctan2(m[0, 1], m[1, 1]), np.copysign(np.pi / 2, m[2, 0]), 0.0
    ...     return np.arctan2(-m[1, 0], m[0, 0]), beta, np.arctan2(-m[2, 1], m[2, 2])
    >>> check_angles_from_matrix(angles).correct
    True
    >>> check_angles_from_matrix(lambda m: np.degrees(angles(m))).mistake
    'degrees'
    """
    exercise = "ex-euler-angles-from-matrix"
    function = as_function(answer, what=_("a function angles(M) returning (α, β, γ)"))
    regular, locked = _test_matrices()

    def failures(matrices):
        for m, value in zip(matrices, call_many(function, [(m,) for m in matrices])):
            context = _("For M = {matrix}").format(
                          matrix=np.array2string(m, precision=3, suppress_small=True, separator=', '))
            angles = as_returned(value, (3,), _("three angles (α, β, γ)"), context)
            if not np.all(np.abs(angles) < 1e6):
                return m, angles, np.full((3, 3), np.nan)
            got = lecture_matrix(*angles)
            if not np.allclose(got, m, atol=PROGRAM_TOL):
                return m, angles, got
        return None

    failed = failures(regular)
    if failed:
        m, angles, got = failed
        shown = np.array2string(angles, precision=4, separator=", ")
        if np.allclose(lecture_matrix(*np.radians(angles)), m, atol=PROGRAM_TOL):
            return Feedback.wrong(exercise, _("Your angles {shown} are in degrees.").format(shown=shown), mistake="degrees")
        if np.allclose(got, m.T, atol=PROGRAM_TOL):
            return Feedback.wrong(exercise, _("Your angles {shown} give the transpose of M.").format(shown=shown), mistake="transpose")
        return Feedback.wrong(
            exercise,
            _("For one of the test matrices your angles {shown} give a different matrix.").format(shown=shown),
            _("Read β from the entry M[2, 0] = sin β, then α and γ from the entries of the first "
              "column and of the last row (use np.arctan2, not np.arctan)."),
        )
    try:
        failed = failures(locked)
    except StudentError as error:  # the student's function fails only at gimbal lock
        return Feedback.wrong(exercise, str(error), mistake="gimbal-lock")
    if failed:
        return Feedback.wrong(exercise, _("Your function is right away from gimbal lock only."), mistake="gimbal-lock")
    return Feedback.correct_answer(
        exercise,
        _("Your angles give back M for all {count} test matrices, gimbal lock included.").format(
            count=len(regular) + len(locked)),
    )


def matrix_numbers(seed=0):
    """The angles of ex-euler-matrix-fresh for `seed`: multiples of π/2, as (k_α, k_β, k_γ) and in radians.

    At least two are nonzero, and E is not a half turn (so E ≠ Eᵀ).

    Examples
    --------
    >>> d = matrix_numbers(0)
    >>> np.allclose(d["angles"], np.array(d["quarter_turns"]) * np.pi / 2)
    True
    """
    gen = rng("ex-euler-matrix-fresh", seed)
    while True:
        k = gen.integers(-1, 3, 3)
        m = lecture_matrix(*(k * np.pi / 2))
        if np.count_nonzero(k) >= 2 and not np.allclose(m, m.T):  # a half turn's E = E^T hides the transpose slip
            return {"quarter_turns": tuple(int(x) for x in k), "angles": k * np.pi / 2}


def _factors(alpha, beta, gamma):
    """The lecture's three factors of E(α, β, γ) (from the numeric core: E with two angles set to 0)."""
    return lecture_matrix(alpha, 0, 0), lecture_matrix(0, beta, 0), lecture_matrix(0, 0, gamma)


@checker("ex-euler-matrix-fresh")
def check_matrix_fresh(answer, seed=0):
    """Check E(α, β, γ) for the seed's angles (see :func:`matrix_numbers`), computed by hand.

    Examples
    --------
    >>> check_matrix_fresh(lecture_matrix(*matrix_numbers(4)["angles"]).round(), 4).correct
    True
    >>> check_matrix_fresh(lecture_matrix(*matrix_numbers(4)["angles"]).T.round(), 4).mistake
    'transpose'
    """
    exercise = "ex-euler-matrix-fresh"
    angles = matrix_numbers(seed)["angles"]
    got = as_array(answer, (3, 3), what=_("a 3x3 matrix"))
    expected = lecture_matrix(*angles)
    if np.allclose(got, expected, atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("This is E(α, β, γ) for your angles."))
    a, b, c = _factors(*angles)
    if np.allclose(got, expected.T, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("This is the transpose of E (the inverse rotation)."), mistake="transpose")
    if np.allclose(got, c @ b @ a, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("This is the product of the three factors in the reversed order."),
                              _("Multiply the factors in the printed order: the one of α first on the left."))
    wrong = [(i + 1, j + 1) for i in range(3) for j in range(3) if abs(got[i, j] - expected[i, j]) > HAND_TOL]
    i, j = wrong[0]
    return Feedback.wrong(exercise, _("{count} of the 9 entries are wrong; the first is in row {i}, column {j}.").format(
                                        count=len(wrong), i=i, j=j),
                          _("Write each factor at its angle (cos and sin of a multiple of π/2 are 0 or "
                            "±1) and multiply them in the printed order."))


def angles_numbers(seed=0):
    """The quaternion of ex-euler-quaternion-to-angles for `seed`: q of E(α, β, γ) with angles multiples of π/6.

    β is kept away from ±π/2 (no gimbal lock).

    Examples
    --------
    >>> q = angles_numbers(2)["q"]
    >>> bool(np.isclose(np.linalg.norm(q), 1))
    True
    """
    gen = rng("ex-euler-quaternion-to-angles", seed)
    alpha, gamma = gen.integers(-5, 7, 2) * np.pi / 6
    beta = gen.integers(-2, 3) * np.pi / 6
    return {"q": qb.from_euler("lecture", np.array([alpha, beta, gamma]))}


@checker("ex-euler-quaternion-to-angles")
def check_angles_of_quaternion(answer, seed=0):
    """Check angles (α, β, γ) whose E(α, β, γ) is the rotation of the seed's quaternion.

    Every triple naming the rotation is right (the angles are not unique: see ex-euler-not-unique).

    Examples
    --------
    >>> q = angles_numbers(5)["q"]
    >>> check_angles_of_quaternion(qb.as_euler(q, "lecture"), 5).correct
    True
    >>> check_angles_of_quaternion(np.degrees(qb.as_euler(q, "lecture")), 5).mistake
    'degrees'
    """
    exercise = "ex-euler-quaternion-to-angles"
    target = qb.as_matrix(angles_numbers(seed)["q"])
    got = as_array(answer, (3,), what=_("three angles (α, β, γ) in radians"))
    if np.max(np.abs(got)) > 1e4:
        return Feedback.wrong(exercise, _("These angles are far too large to name a rotation precisely."),
                              _("Give angles in radians, between -π and π."), mistake="degrees")
    if np.allclose(lecture_matrix(*got), target, atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("E(α, β, γ) of your angles is the rotation of q."))
    if np.allclose(lecture_matrix(*np.radians(got)), target, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("These look like degrees."), mistake="degrees")
    if np.allclose(lecture_matrix(*got[::-1]), target, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("These are the right angles in the wrong order."),
                              _("α belongs to the first factor of E (read it off E_21/E_11), γ to the "
                                "last (E_32/E_33)."))
    if np.allclose(lecture_matrix(*got).T, target, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("These are the angles of the inverse rotation."), mistake="inverse")
    return Feedback.wrong(exercise, _("E(α, β, γ) of these angles is not the rotation of q."),
                          _("Compute the matrix of q first; then sin β = E_31 (1-based), tan α = "
                            "-E_21/E_11 and tan γ = -E_32/E_33 (use atan2)."))


def _angle_env():
    import sympy as sp

    return {r"\alpha": sp.Symbol("alpha", real=True), r"\gamma": sp.Symbol("gamma", real=True)}


LOCKED_ENTRY = Derivation(
    "ex-euler-locked-entry", _angle_env, r"\sin\alpha\cos\gamma + \sin\frac{\pi}{2}\sin\gamma\cos\alpha",
    r"\sin(\alpha + \gamma)", method="trig substitution")


@checker("ex-euler-locked-entry", prepare=prepare)
def check_locked_entry(answer):
    r"""Check a derivation of E_12(α, π/2, γ) = sin(α + γ) (a list of TeX lines; trig substitution).

    Examples
    --------
    >>> check_locked_entry([r"\sin\alpha\cos\gamma + \sin\frac{\pi}{2}\sin\gamma\cos\alpha",
    ...     r"\sin\alpha\cos\gamma + \cos\alpha\sin\gamma", r"\sin(\alpha + \gamma)"]).correct
    True
    """
    return check_derivation(LOCKED_ENTRY, answer)


def _wrapped(d):
    return (np.asarray(d) + np.pi) % (2 * np.pi) - np.pi


def _not_unique_sides(a, b):
    # the claim says the triples are equal modulo 2π: compare their wrapped differences with 0
    gap = np.abs(_wrapped(a - b))
    return np.minimum(gap, 2 * np.pi - gap), np.zeros(3)


NOT_UNIQUE = WrongClaim(
    "ex-euler-not-unique", (("angles1", "angles"), ("angles2", "angles")), _not_unique_sides,
    N_("the two triples are the same modulo 2π"),
    check=lambda a, b: None if np.allclose(lecture_matrix(*a), lecture_matrix(*b), atol=1e-9) else
    _("E(angles1) and E(angles2) are different rotations; the claim is about two triples with the same matrix."))


@checker("ex-euler-not-unique")
def check_not_unique(answer):
    """Check two angle triples, different modulo 2π, with the same matrix E (refuting uniqueness).

    Examples
    --------
    >>> check_not_unique(((0, 0, 0), (np.pi, np.pi, np.pi))).correct
    True
    >>> check_not_unique(((0, 0, 0), (2 * np.pi, 0, 0))).correct
    False
    """
    return check_counterexample(NOT_UNIQUE, answer)


def _axes_sides(a, b):
    rx, ry = lecture_matrix(0, 0, a), lecture_matrix(0, b, 0)
    return rx @ ry, ry @ rx


AXES_COMMUTE = WrongClaim(
    "ex-euler-axes-commute", (("a", "number"), ("b", "number")), _axes_sides,
    N_("one of the angles is a multiple of 2π, or both are odd multiples of π (two half turns about "
      "perpendicular axes commute)"))


@checker("ex-euler-axes-commute")
def check_axes_commute(answer):
    """Check angles (a, b) for which the lecture's factors about x (by a) and about y (by b) do not commute.

    The factors are those of E's third and second angles: ``E(0, 0, a)`` and ``E(0, b, 0)``.

    Examples
    --------
    >>> check_axes_commute((np.pi / 2, np.pi / 2)).correct
    True
    >>> check_axes_commute((np.pi, np.pi)).correct
    False
    """
    return check_counterexample(AXES_COMMUTE, answer)
