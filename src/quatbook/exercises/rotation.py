"""Exercises for the chapter on rotating vectors with unit quaternions.

Quaternions are scalar-first ``(w, x, y, z)``; the rotation of a unit
quaternion q is the active map ``v ↦ q v q̄`` (counterclockwise by ``2α`` about
``n`` for ``q = (cos α, n sin α)``); angles are in radians.

The exercises, by id, with their checkers:

ex-rotation-quaternion-of-turn
    :func:`check_quaternion_of_turn`: the quaternion of the turn by π/3 about the y axis.
ex-rotation-rotate-vector
    :func:`check_rotate_vector`: rotate r = (1, 2, 3) by q = (1, 1, 1, 1)/2 by hand.
ex-rotation-axis-angle
    :func:`check_axis_angle`: axis and angle of q = (0, 1, 1, 0)/√2.
ex-rotation-compose
    :func:`check_compose`: the quaternion of "a quarter turn about x, then a quarter turn about y".
    :func:`check_compose_axis_angle`: the axis and angle of that composite.
ex-rotation-x-to-y
    :func:`check_x_to_y`: all unit quaternions that rotate (1, 0, 0) to (0, 1, 0) (the lecture's exercise).
ex-rotation-reflections
    :func:`check_reflections` (proof): n r n = r - 2 (n·r) n for a unit vector n, the reflection in the
    plane ⊥ n, so q r q̄ is two reflections.
ex-rotation-wrong-sandwich
    :func:`check_wrong_sandwich` (refutation): a counterexample to "r ↦ q̄ r q is the rotation of q".
ex-rotation-swapped-order
    :func:`check_swapped_order` (refutation): a counterexample to "p first, then q, is (pq) r (pq)‾".
ex-rotation-rotate-fresh
    :func:`rotate_numbers`, :func:`check_rotate_fresh` (fresh numbers): rotate the seed's r by the seed's q.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._family import verify_family
from ._proof import Derivation, check_derivation, prepare
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng
from ._feedback import Feedback, Malformed, as_array, as_quaternion, as_vector, checker, exact_words, near_miss
from ._plain import Plain, describe, in_words
from ._quaternion import axis_angle_variants, close_up_to_sign, diagnose_quaternion

_ = translator("exercises")

__all__ = ["check_quaternion_of_turn", "check_rotate_vector", "check_axis_angle", "check_compose",
           "check_compose_axis_angle", "check_x_to_y", "check_reflections", "check_wrong_sandwich",
           "check_swapped_order", "rotate_numbers", "check_rotate_fresh"]

#: Tolerance for hand-computed answers (they may be typed with 4 digits).
HAND_TOL = 1e-3
#: Tolerance for values computed by a program or a formula.
FAMILY_TOL = 1e-8

TURN_AXIS = np.array([0.0, 1.0, 0.0])
TURN_ANGLE = np.pi / 3
ROTOR = np.array([0.5, 0.5, 0.5, 0.5])
VECTOR = np.array([1.0, 2.0, 3.0])
AXIS_ANGLE_Q = np.array([0.0, 1.0, 1.0, 0.0]) / np.sqrt(2)
X = np.array([1.0, 0.0, 0.0])
Y = np.array([0.0, 1.0, 0.0])


@checker("ex-rotation-quaternion-of-turn")
def check_quaternion_of_turn(answer):
    """Check a unit quaternion for the counterclockwise turn by π/3 about the y axis.

    Parameters
    ----------
    answer : array_like, shape (4,)
        ``(w, x, y, z)``; ``q`` and ``-q`` are both right.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_quaternion_of_turn([np.sqrt(3) / 2, 0, 0.5, 0]).correct
    True
    >>> check_quaternion_of_turn([0.5, 0, np.sqrt(3) / 2, 0]).mistake
    'half-angle'
    """
    q = as_quaternion(answer)
    expected = qb.from_axis_angle(TURN_AXIS, TURN_ANGLE)
    return diagnose_quaternion(
        "ex-rotation-quaternion-of-turn", q, expected, axis_angle_variants(TURN_AXIS, TURN_ANGLE), HAND_TOL
    )


@checker("ex-rotation-rotate-vector")
def check_rotate_vector(answer):
    """Check the image of r = (1, 2, 3) under v ↦ q v q̄ for q = (1, 1, 1, 1)/2.

    Parameters
    ----------
    answer : array_like, shape (3,)
        The rotated vector, or the pure quaternion ``(0, x, y, z)``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_rotate_vector([3, 1, 2]).correct
    True
    >>> check_rotate_vector([2, 3, 1]).mistake
    'inverse'
    """
    return _rotate_verdict("ex-rotation-rotate-vector", as_vector(answer), ROTOR, VECTOR)


def _rotate_verdict(exercise, v, rotor, vector):
    """The verdict on v as the image q r q̄ of r = `vector` under the unit quaternion `rotor`."""
    ROTOR, VECTOR = rotor, vector  # noqa: N806 - the names of the exercise's data
    expected = qb.rotate(ROTOR, VECTOR)
    if np.allclose(v, expected, atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("q r q̄ = {rotated}.").format(
                                                     rotated=np.round(expected, 6).tolist()))
    close = near_miss(v, expected, HAND_TOL, "xyz")
    if close:
        return Feedback.wrong(exercise, close, mistake="rounded")
    axis, angle = qb.as_axis_angle(ROTOR)
    sandwich_without_bar = qb.vector(qb.multiply(qb.multiply(ROTOR, np.r_[0.0, VECTOR]), ROTOR))
    variants = [
        ("inverse", qb.rotate(qb.conjugate(ROTOR), VECTOR)),
        ("double-angle", qb.rotate(qb.from_axis_angle(axis, angle / 2), VECTOR)),
        (None, sandwich_without_bar),
    ]
    for code, variant in variants:
        if np.allclose(v, variant, atol=HAND_TOL):
            if code is None:
                return Feedback.wrong(
                    exercise,
                    _("This is the vector part of q r q, without the conjugate."),
                    _("The rotation is r ↦ q r q̄: the last factor is the conjugate q̄ = (w, -x, -y, -z)."),
                )
            return Feedback.wrong(exercise, _("This is not q r q̄."), mistake=code)
    if not np.isclose(np.linalg.norm(v), np.linalg.norm(VECTOR), atol=HAND_TOL):
        return Feedback.wrong(
            exercise,
            _("Your vector has length {norm:.4g}, but a rotation keeps the length {length:.4g} of r.").format(
                norm=np.linalg.norm(v), length=np.linalg.norm(VECTOR)),
            _("Recompute the two products q r and (q r) q̄ component by component."),
        )
    return Feedback.wrong(
        exercise,
        _("This has the right length but is not q r q̄."),
        _("Compute q r first (a quaternion with a scalar part), then multiply by q̄ on the right."),
    )


@checker("ex-rotation-axis-angle")
def check_axis_angle(answer):
    """Check an axis–angle pair for the rotation of q = (0, 1, 1, 0)/√2.

    Parameters
    ----------
    answer : tuple (axis, angle)
        A nonzero axis, shape (3,) (any length), and an angle in radians. Every
        pair naming the same rotation is right: ``(n, θ)``, ``(-n, -θ)``, ``(n, θ + 2π)``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_axis_angle(([1, 1, 0], np.pi)).correct
    True
    >>> check_axis_angle(([-1, -1, 0], -np.pi)).correct
    True
    >>> check_axis_angle(([1, 1, 0], np.pi / 2)).mistake
    'angle-of-q'
    """
    return _axis_angle_verdict("ex-rotation-axis-angle", answer, AXIS_ANGLE_Q)


def _axis_angle_verdict(exercise, answer, target):
    """The verdict on a pair (axis, angle) as a name of the rotation of the unit quaternion `target`."""
    AXIS_ANGLE_Q = target  # noqa: N806
    tree = describe(answer)
    if tree[0] not in ("Tuple", "List") or len(tree) != 3:
        raise Malformed(_("Expected a pair (axis, angle), for example ([1, 0, 0], np.pi / 2); got {got}.").format(
                            got=in_words(tree)))
    axis = as_array(Plain(tree[1]), (3,), what=_("an axis (x, y, z)"))
    angle = float(as_array(Plain(tree[2]), (), what=_("an angle in radians")))
    scale = np.max(np.abs(axis))
    if scale == 0:
        return Feedback.wrong(exercise, _("The zero vector is not an axis."), _("An axis is a nonzero direction."))
    axis = axis / scale  # any nonzero length is accepted: 1e-10 or 1e200 alike
    axis = axis / np.linalg.norm(axis)
    if abs(angle) > 1e6:
        return Feedback.wrong(exercise, _("The angle {angle:g} is far too large to name a rotation precisely.").format(
                                            angle=angle),
                              _("Give an angle in radians, between -2π and 2π."))
    q = qb.from_axis_angle(axis, angle)
    if close_up_to_sign(q, AXIS_ANGLE_Q, HAND_TOL):
        return Feedback.correct_answer(exercise, _("This axis and angle name the rotation."))
    if close_up_to_sign(q, AXIS_ANGLE_Q, 0.05):
        n = AXIS_ANGLE_Q[1:] / np.linalg.norm(AXIS_ANGLE_Q[1:])
        if min(np.linalg.norm(axis - n), np.linalg.norm(axis + n)) <= HAND_TOL:
            nearest = np.pi * round(angle / np.pi)
            part = (_("your angle {angle:.6g} is close to {exact}, but not within 0.001; type it with np.pi, "
              "not as a decimal").format(angle=angle, exact=exact_words(nearest)))
        else:
            part = (_("your axis, normalized {axis}, is near the right direction but not exactly on it; type its "
                      "components exactly (whole numbers will do: any length is accepted)").format(
                        axis=np.round(axis, 4).tolist()))
        return Feedback.wrong(exercise, _("Close, but not exact: {part}.").format(part=part), mistake="rounded")
    if close_up_to_sign(qb.from_axis_angle(axis, 2 * angle), AXIS_ANGLE_Q, HAND_TOL):
        return Feedback.wrong(
            exercise,
            _("Your axis is right, but not the angle."),
            mistake="angle-of-q",
        )
    if close_up_to_sign(qb.from_axis_angle(axis, np.radians(angle)), AXIS_ANGLE_Q, HAND_TOL):
        return Feedback.wrong(exercise, _("{angle:g} looks like degrees.").format(angle=angle), mistake="degrees")
    if close_up_to_sign(qb.from_axis_angle(axis, -angle), AXIS_ANGLE_Q, HAND_TOL):
        return Feedback.wrong(exercise, _("This turns the other way."), mistake="inverse")
    return Feedback.wrong(
        exercise,
        _("This axis and angle name a different rotation."),
        _("Write q = (cos α, n sin α) with a unit vector n: the axis is n, the angle 2α."),
    )


@checker("ex-rotation-compose")
def check_compose(answer):
    """Check the unit quaternion of the quarter turn about x followed by the quarter turn about y.

    Parameters
    ----------
    answer : array_like, shape (4,)
        ``(w, x, y, z)``; ``q`` and ``-q`` are both right.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_compose([0.5, 0.5, 0.5, -0.5]).correct
    True
    >>> check_compose([0.5, 0.5, 0.5, 0.5]).mistake
    'wrong-order'
    """
    q_x = qb.from_axis_angle([1, 0, 0], np.pi / 2)
    q_y = qb.from_axis_angle([0, 1, 0], np.pi / 2)
    expected = qb.multiply(q_y, q_x)
    variants = [
        ("wrong-order", qb.multiply(q_x, q_y)),
        ("inverse", qb.conjugate(expected)),
        ("half-angle", qb.multiply(qb.from_axis_angle([0, 1, 0], np.pi), qb.from_axis_angle([1, 0, 0], np.pi))),
    ]
    return diagnose_quaternion("ex-rotation-compose", as_quaternion(answer), expected, variants, HAND_TOL)


def _x_to_y_residual(matrix):
    import sympy
    from sympy.algebras.quaternion import Quaternion

    q = Quaternion(*matrix)
    image = q * Quaternion(0, 1, 0, 0) * Quaternion(q.a, -q.b, -q.c, -q.d)
    return [image.a, image.b, image.c - 1, image.d, sympy.expand(q.a**2 + q.b**2 + q.c**2 + q.d**2 - 1)]


@checker("ex-rotation-x-to-y")
def check_x_to_y(answer):
    """Check a family of all unit quaternions that rotate (1, 0, 0) to (0, 1, 0).

    The solutions form the great circle ``(cos ψ, sin ψ, sin ψ, cos ψ)/√2`` of
    S^3. The family must be correct (every value is a unit quaternion taking x
    to y) and complete (it passes through every point of that circle).

    Parameters
    ----------
    answer : callable or sympy Matrix, or a pair (family, (t_min, t_max))
        A function ``q(t)`` of one real parameter returning ``(w, x, y, z)``, or
        four sympy expressions in one symbol; the parameter runs over
        ``[0, 2π]`` unless an interval is given.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> family = lambda t: np.array([np.cos(t), np.sin(t), np.sin(t), np.cos(t)]) / np.sqrt(2)
    >>> check_x_to_y(family).correct
    True
    >>> check_x_to_y(lambda t: np.array([1, 0, 0, 1]) / np.sqrt(2)).mistake
    'only-one'
    """
    u = np.array([1.0, 0.0, 0.0, 1.0]) / np.sqrt(2)
    w = np.array([0.0, 1.0, 1.0, 0.0]) / np.sqrt(2)

    def solves(qs):
        norms = np.linalg.norm(qs, axis=1)
        safe = np.where(norms[:, None] > 0, qs, [1.0, 0.0, 0.0, 0.0])
        images = qb.rotate(safe / np.linalg.norm(safe, axis=1, keepdims=True), X)
        return (np.abs(norms - 1) < FAMILY_TOL) & np.all(np.abs(images - Y) < FAMILY_TOL, axis=1)

    def diagnose(q):
        n = np.linalg.norm(q)
        if n == 0:
            return None
        unit = q / n
        if np.allclose(qb.rotate(unit, X), Y, atol=FAMILY_TOL):
            return "non-unit"
        if np.allclose(qb.rotate(unit, Y), X, atol=FAMILY_TOL):
            return "inverse"
        if np.allclose(qb.rotate(np.roll(unit, 1), X), Y, atol=FAMILY_TOL):
            return "scalar-last"
        return None

    return verify_family("ex-rotation-x-to-y", answer, u, w, solves, diagnose, _x_to_y_residual)


COMPOSITE = qb.multiply(qb.from_axis_angle([0, 1, 0], np.pi / 2), qb.from_axis_angle([1, 0, 0], np.pi / 2))


@checker("ex-rotation-compose")
def check_compose_axis_angle(answer):
    """Check the axis and angle of the composite of ex-rotation-compose (the rotation of q_y q_x).

    Parameters
    ----------
    answer : tuple (axis, angle)
        As for :func:`check_axis_angle`: every pair naming the rotation is right.

    Examples
    --------
    >>> check_compose_axis_angle(([1, 1, -1], 2 * np.pi / 3)).correct
    True
    >>> check_compose_axis_angle(([1, 1, 1], 2 * np.pi / 3)).correct
    False
    """
    return _axis_angle_verdict("ex-rotation-compose", answer, COMPOSITE)


def _reflection_env():
    from quatbook.proofs import symbolic as Q

    return {r"\mathbf n": Q.vector3("n"), r"\mathbf r": Q.vector3("r")}


def _unit_n():
    from quatbook.proofs import symbolic as Q

    n = Q.vector3("n")
    return (Q.dot(n, n) - 1,)


REFLECTION = Derivation(
    "ex-rotation-reflections", _reflection_env, r"\mathbf n\,\mathbf r\,\mathbf n",
    r"\mathbf r - 2(\mathbf n\cdot\mathbf r)\,\mathbf n", method="Groebner", hypotheses=_unit_n,
    hypotheses_text="‖n‖² = 1", min_lines=4)


@checker("ex-rotation-reflections", prepare=prepare)
def check_reflections(answer):
    r"""Check a derivation of ``n r n = r - 2(n·r) n`` for a unit vector n (a list of TeX lines).

    Each step is decided by the ledger modulo ``‖n‖² = 1`` (:mod:`._proof`).

    Examples
    --------
    >>> lines = [r"\mathbf n\,\mathbf r\,\mathbf n", r"(-\mathbf n\cdot\mathbf r, \mathbf n\times\mathbf r)\,\mathbf n",
    ...     r"\bigl(0,\ -(\mathbf n\cdot\mathbf r)\mathbf n + (\mathbf n\times\mathbf r)\times\mathbf n\bigr)",
    ...     r"\mathbf r - 2(\mathbf n\cdot\mathbf r)\,\mathbf n"]
    >>> check_reflections(lines).correct
    True
    >>> print(check_reflections([lines[0], lines[1], r"(0, \mathbf r)", lines[3]]).message[:46])
    Line 3 does not follow from line 2: their diff
    """
    return check_derivation(REFLECTION, answer)


def _sandwiches(q, r):
    bar_first = qb.vector(qb.multiply(qb.multiply(qb.conjugate(q), np.r_[0.0, r]), q))
    return bar_first, qb.rotate(q, r)


WRONG_SANDWICH = WrongClaim(
    "ex-rotation-wrong-sandwich", (("q", "unit quaternion"), ("r", "vector")), _sandwiches,
    N_("q is ±1 or a half turn (q̄ = -q up to sign), or r lies on the axis of q"))


@checker("ex-rotation-wrong-sandwich")
def check_wrong_sandwich(answer):
    """Check a counterexample (q, r) to the claim "q̄ r q is the rotation of r by q".

    Examples
    --------
    >>> check_wrong_sandwich(([1, 0, 0, 1], [1, 0, 0])).correct
    True
    >>> check_wrong_sandwich(([1, 0, 0, 1], [0, 0, 1])).correct
    False
    """
    return check_counterexample(WRONG_SANDWICH, answer)


def _orders(p, q, r):
    return qb.rotate(qb.multiply(p, q), r), qb.rotate(q, qb.rotate(p, r))


SWAPPED_ORDER = WrongClaim(
    "ex-rotation-swapped-order", (("p", "unit quaternion"), ("q", "unit quaternion"), ("r", "vector")), _orders,
    N_("p and q commute (the same axis, or one of them ±1) or r is fixed by both orders"))


@checker("ex-rotation-swapped-order")
def check_swapped_order(answer):
    """Check a counterexample (p, q, r) to "rotating by p, then by q, is r ↦ (pq) r (pq)‾".

    Examples
    --------
    >>> check_swapped_order(([1, 1, 0, 0], [1, 0, 1, 0], [0, 0, 1])).correct
    True
    >>> check_swapped_order(([1, 1, 0, 0], [1, 1, 0, 0], [0, 0, 1])).correct
    False
    """
    return check_counterexample(SWAPPED_ORDER, answer)


def _integer_rotors():
    """Integer quaternions with entries in [-2, 2], norm a whole number, not a multiple of 1 and not a half turn."""
    found = []
    for p in np.ndindex(5, 5, 5, 5):
        p = np.array(p) - 2
        n2 = int(p @ p)
        if n2 in (4, 9) and 0 < p[0] ** 2 < n2 and p[0] > 0:
            found.append(p)
    return found


_ROTORS = _integer_rotors()


def rotate_numbers(seed=0):
    """The data of ex-rotation-rotate-fresh for `seed`: an integer quaternion p and a vector r.

    The exercise rotates r by q = p/‖p‖ (the norm ‖p‖ is 2 or 3). Seed 0 is the
    book's example.

    Returns
    -------
    dict
        ``{"p": array of 4 integers, "r": array of 3 integers}``

    Examples
    --------
    >>> data = rotate_numbers(0)
    >>> sorted(data), int(data["p"] @ data["p"]) in (4, 9)
    (['p', 'r'], True)
    """
    gen = rng("ex-rotation-rotate-fresh", seed)
    while True:
        p = _ROTORS[int(gen.integers(len(_ROTORS)))]
        r = gen.integers(-3, 4, 3)
        if np.linalg.norm(np.cross(p[1:], r)) > 0:  # r not on the axis
            return {"p": p.copy(), "r": r}


@checker("ex-rotation-rotate-fresh")
def check_rotate_fresh(answer, seed=0):
    """Check the image q r q̄ of the seed's r under q = p/‖p‖ (see :func:`rotate_numbers`).

    Parameters
    ----------
    answer : array_like, shape (3,)
        The rotated vector (or the pure quaternion ``(0, x, y, z)``).
    seed : int
        The seed the data were drawn with (your student number).

    Examples
    --------
    >>> data = rotate_numbers(7)
    >>> q = data["p"] / np.linalg.norm(data["p"])
    >>> check_rotate_fresh(qb.rotate(q, data["r"]), 7).correct
    True
    >>> check_rotate_fresh(qb.rotate(qb.conjugate(q), data["r"]), 7).mistake
    'inverse'
    """
    data = rotate_numbers(seed)
    q = data["p"] / np.linalg.norm(data["p"])
    return _rotate_verdict("ex-rotation-rotate-fresh", as_vector(answer), q, data["r"].astype(float))
