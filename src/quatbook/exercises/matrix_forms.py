"""Exercises for the chapter on matrix forms of quaternions: complex 2×2 and real 4×4 matrices.

Quaternions are scalar-first ``(w, x, y, z)`` = ``s + x i + y j + z k``. The
lecture represents ``1, i, j, k`` by the complex matrices
``I, [[i, 0], [0, -i]], [[0, 1], [-1, 0]], [[0, i], [i, 0]]``, so that
``s + x i + y j + z k = [[g, h], [-h̄, ḡ]]`` with ``g = s + x i``, ``h = y + z i``.

The exercises, by id, with their checkers:

ex-matrix-forms-complex-matrix
    :func:`check_complex_matrix`: the complex 2×2 matrix of 1 + 2i + 3j + 4k.
ex-matrix-forms-determinant
    :func:`check_determinant`: its determinant for a general q, symbolically (the norm is multiplicative).
ex-matrix-forms-left-matrix
    :func:`check_left_matrix`: a program for the real 4×4 matrix L(q) with L(q) p = q p;
    :func:`check_printed_matrix`: which multiplication the lecture's printed M_4 performs.
ex-matrix-forms-inverse-proof
    :func:`check_inverse_proof` (proof): q (q̄/‖q‖²) = 1, step by step.
ex-matrix-forms-right-fresh
    :func:`right_numbers`, :func:`check_right_matrix_fresh` (fresh numbers): R(q) with p q = R(q) p for the seed's q.
ex-matrix-forms-det-fresh
    :func:`check_det_left_fresh` (fresh numbers): det L(q) for the seed's q.
ex-matrix-forms-left-order
    :func:`check_left_order` (refutation): L(pq) = L(q) L(p) is false.
ex-matrix-forms-conjugate-matrix
    :func:`check_conjugate_matrix` (refutation): the matrix of q̄ is not the entrywise conjugate of that of q.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._feedback import Feedback, Malformed, as_array, as_function, as_returned, as_sympy, call_many, checker
from ._feedback import as_quaternion, compare, near_miss, numeric, prove
from ._plain import describe, in_words
from ._proof import Derivation, check_derivation, prepare
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng

_ = translator("exercises")

__all__ = ["check_complex_matrix", "check_determinant", "check_left_matrix", "complex_matrix", "check_inverse_proof",
           "right_numbers", "check_right_matrix_fresh", "check_det_left_fresh", "check_left_order",
           "check_conjugate_matrix", "printed_multiplication", "check_printed_matrix", "Q"]

Q = np.array([1.0, 2.0, 3.0, 4.0])
#: Tolerance for hand-computed entries and for programs.
TOL = 1e-6
_RNG_SEED = 2026
_UNITS = np.array([
    [[1, 0], [0, 1]],
    [[1j, 0], [0, -1j]],
    [[0, 1], [-1, 0]],
    [[0, 1j], [1j, 0]],
])


def complex_matrix(q):
    """The lecture's complex 2×2 matrix of q = (s, x, y, z): s·1 + x·i + y·j + z·k.

    Examples
    --------
    >>> complex_matrix([1, 2, 3, 4])
    array([[ 1.+2.j,  3.+4.j],
           [-3.+4.j,  1.-2.j]])
    """
    return np.tensordot(np.asarray(q, dtype=float), _UNITS, axes=1)


@checker("ex-matrix-forms-complex-matrix")
def check_complex_matrix(answer):
    """Check the complex 2×2 matrix of q = 1 + 2i + 3j + 4k.

    Parameters
    ----------
    answer : array_like, shape (2, 2), complex
        Python complex numbers (``1 + 2j``), numpy arrays or sympy (``1 + 2*sp.I``).

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_complex_matrix([[1 + 2j, 3 + 4j], [-3 + 4j, 1 - 2j]]).correct
    True
    >>> check_complex_matrix([[1 + 2j, 4 + 3j], [-4 + 3j, 1 - 2j]]).mistake
    'swapped'
    """
    exercise = "ex-matrix-forms-complex-matrix"
    try:
        m = as_array(answer, (2, 2), what=_("a complex 2×2 matrix"), allow_complex=True)
    except Malformed as error:
        if "(4, 4)" in str(error):
            raise Malformed(_("{error} This exercise asks for the complex 2×2 form, not the real 4×4 one.").format(
                                error=error)) from None
        raise
    expected = complex_matrix(Q)
    g, h = expected[0]
    if np.allclose(m, expected, atol=TOL):
        return Feedback.correct_answer(exercise, _("This is the matrix [[g, h], [-h̄, ḡ]] of q."))
    close = near_miss(m, expected, TOL, [_("entry (1, 1)"), _("entry (1, 2)"), _("entry (2, 1)"), _("entry (2, 2)")])
    if close:
        return Feedback.wrong(exercise, close, mistake="rounded")
    variants = [
        ("transpose", expected.T, _("This is the transpose of the matrix of q.")),
        ("inverse", expected.conj().T, _("This is the matrix of q̄ (the conjugate transpose).")),
        ("sign", expected.conj(), _("Every i has the wrong sign: the unit i is [[i, 0], [0, -i]].")),
        ("swapped", complex_matrix([1, 2, 4, 3]), _("You took h = z + y i; the lecture has h = y + z i.")),
        ("swapped", np.array([[h, g], [-g.conjugate(), h.conjugate()]]), _("g and h are swapped: g = s + x i, h = y "
                                                                           "+ z i.")),
    ]
    for code, variant, message in variants:
        if np.allclose(m, variant, atol=TOL):
            return Feedback.wrong(exercise, message, mistake=code)
    return Feedback.wrong(
        exercise,
        _("This is not the matrix of q."),
        _("Add up 1·I + 2·[[i, 0], [0, -i]] + 3·[[0, 1], [-1, 0]] + 4·[[0, i], [i, 0]]."),
    )


#: Random quaternions (s, x, y, z) at which the numeric checks are made.
_POINTS = np.random.default_rng(_RNG_SEED).uniform(-2, 2, size=(4, 25))


def _determinant_holds(expr):
    import sympy as sp

    s, x, y, z = sp.symbols("s x y z", real=True)
    det = sp.expand(sp.Matrix([[s + sp.I * x, y + sp.I * z], [-y + sp.I * z, s - sp.I * x]]).det())
    return sp.simplify(sp.expand(expr - det)) == 0


@checker("ex-matrix-forms-determinant")
def check_determinant(answer):
    """Check the determinant of the complex matrix of a general q = (s, x, y, z).

    Numerically at 25 random q first, then by sympy within the time limit.

    Parameters
    ----------
    answer : sympy expression
        In the symbols named ``s, x, y, z``; every equivalent form is right.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> import sympy as sp
    >>> s, x, y, z = sp.symbols("s x y z")
    >>> check_determinant(s**2 + x**2 + y**2 + z**2).correct
    True
    >>> check_determinant(sp.sqrt(s**2 + x**2 + y**2 + z**2)).mistake
    'not-squared'
    """
    import sympy as sp

    exercise = "ex-matrix-forms-determinant"
    symbols = dict(zip("sxyz", sp.symbols("s x y z", real=True)))
    expr = as_sympy(answer, symbols, what=_("a sympy expression in s, x, y, z"))
    if isinstance(expr, sp.MatrixBase):
        raise Malformed(_("Expected the determinant, one expression in s, x, y, z, not a matrix."))
    values = np.broadcast_to(numeric(expr, dict(zip("sxyz", _POINTS))), _POINTS.shape[1:])
    det = np.array([np.linalg.det(complex_matrix(q)) for q in _POINTS.T])
    verdict = compare(values, det)
    if verdict == "same":
        if expr.atoms(sp.Float):
            how = _("numerically at 25 random q; your answer has decimal numbers")
        elif prove(_determinant_holds, expr):
            how = "by sympy"
        else:
            how = _("numerically at 25 random q; sympy did not finish the proof in the time limit")
        return Feedback.correct_answer(
            exercise,
            _("det = s² + x² + y² + z² = ‖q‖² (checked {how}). As det(AB) = det A det B, ‖pq‖² = ‖p‖² ‖q‖².").format(
                how=how),
        )
    if verdict == "close":
        return Feedback.wrong(exercise, _("This is close to the determinant, but not equal to it."), mistake="rounded")
    if compare(values, np.sqrt(det)) == "same":
        return Feedback.wrong(exercise, _("This is ‖q‖."), mistake="not-squared")
    if compare(values, -det) == "same":
        return Feedback.wrong(exercise, _("The sign is wrong: det [[a, b], [c, d]] = ad - bc."), mistake="sign")
    return Feedback.wrong(
        exercise,
        _("This is not the determinant."),
        _("det [[g, h], [-h̄, ḡ]] = g ḡ + h h̄ = |g|² + |h|² with g = s + x i, h = y + z i."),
    )


def _printed(q):
    s, x, y, z = q
    return np.array([[s, -x, z, -y], [x, s, y, z], [-z, -y, s, x], [y, -z, -x, s]])


@checker("ex-matrix-forms-left-matrix")
def check_left_matrix(answer):
    """Check a function ``L(q)`` returning the real 4×4 matrix with ``L(q) @ p == q p``, scalar first.

    Parameters
    ----------
    answer : callable
        Takes a numpy array of shape (4,), returns an array of shape (4, 4).

    Returns
    -------
    Feedback

    Examples
    --------
    >>> def left(q):
    ...     s, x, y, z = q
    ...     return np.array([[s, -x, -y, -z], [x, s, -z, y], [y, z, s, -x], [z, -y, x, s]])
    >>> check_left_matrix(left).correct
    True
    >>> check_left_matrix(lambda q: left(q).T).mistake
    'transpose'
    """
    exercise = "ex-matrix-forms-left-matrix"
    function = as_function(answer, what=_("a function L(q) returning a 4×4 matrix"))
    rng = np.random.default_rng(_RNG_SEED)
    basis = np.eye(4)
    tests = list(basis) + list(rng.normal(size=(8, 4)))
    got = [as_returned(value, (4, 4), _("a 4×4 matrix"), _("For q = {q}").format(q=q.round(4).tolist()))
           for q, value in zip(tests, call_many(function, [(q,) for q in tests]))]
    models = {
        "left": [np.column_stack([qb.multiply(q, e) for e in basis]) for q in tests],
        "right": [np.column_stack([qb.multiply(e, q) for e in basis]) for q in tests],
        "printed": [_printed(q) for q in tests],
    }
    models["transpose"] = [m.T for m in models["left"]]

    def fits(name):
        return all(np.allclose(g, m, atol=TOL) for g, m in zip(got, models[name]))

    if fits("printed"):
        return Feedback.wrong(
            exercise,
            _("This is the 4×4 matrix as printed in the lecture, which is not L(q)."),
            _("The printed matrix has a misprint (see the errata); derive L(q) from its columns: "
              "column k of L(q) is q times the k-th unit 1, i, j, k."),
        )
    if fits("right"):
        return Feedback.wrong(
            exercise, _("Your matrix multiplies on the other side: it gives p q, not q p."), mistake="wrong-order"
        )
    if fits("transpose"):
        return Feedback.wrong(exercise, _("Your matrix is the transpose of L(q)."), mistake="transpose")
    for q, g, m in zip(tests, got, models["left"]):
        if not np.allclose(g, m, atol=TOL):
            return Feedback.wrong(
                exercise,
                _("For q = {q} L(q) p differs from q p.").format(q=q.round(4).tolist()),
                _("Column k of L(q) is the product q e_k with the units e_0 = 1, e_1 = i, e_2 = j, e_3 = k."),
            )
    return Feedback.correct_answer(exercise, _("L(q) p = q p for every test quaternion: the columns are q·1, q·i, "
                                               "q·j, q·k."))


def _quaternion_env():
    import sympy as sp

    s, x, y, z = sp.symbols("s x y z", real=True)
    return {"q": sp.Matrix([s, x, y, z]), "s": s, "x": x, "y": y, "z": z, r"\mathbf v": sp.Matrix([x, y, z])}


INVERSE_PROOF = Derivation("ex-matrix-forms-inverse-proof", _quaternion_env, r"q\,\frac{\bar q}{\|q\|^2}", "1")


@checker("ex-matrix-forms-inverse-proof", prepare=prepare)
def check_inverse_proof(answer):
    r"""Check a derivation of ``q (q̄/‖q‖²) = 1`` (a list of TeX lines; expansion).

    Examples
    --------
    >>> check_inverse_proof([r"q\,\frac{\bar q}{\|q\|^2}", r"\frac{q\,\bar q}{\|q\|^2}",
    ...     r"\frac{\|q\|^2}{\|q\|^2}", "1"]).correct
    True
    """
    return check_derivation(INVERSE_PROOF, answer)


def _left(q):
    """L(q): the columns are q·1, q·i, q·j, q·k (from the numeric core's product)."""
    return np.stack([qb.multiply(q, e) for e in np.eye(4)], axis=1)


def _right(q):
    """R(q): p q = R(q) p; the columns are 1·q, i·q, j·q, k·q."""
    return np.stack([qb.multiply(e, q) for e in np.eye(4)], axis=1)


def right_numbers(seed=0):
    """The quaternion of ex-matrix-forms-right-fresh and -det-fresh for `seed`: integers in [-3, 3], not real.

    Examples
    --------
    >>> q = right_numbers(3)["q"]
    >>> q.shape, bool(np.any(q[1:]))
    ((4,), True)
    """
    gen = rng("ex-matrix-forms-right-fresh", seed)
    while True:
        q = gen.integers(-3, 4, 4)
        if np.count_nonzero(q[1:]) >= 2:
            return {"q": q}


@checker("ex-matrix-forms-right-fresh")
def check_right_matrix_fresh(answer, seed=0):
    """Check the 4x4 matrix R(q) with p q = R(q) p for the seed's q (see :func:`right_numbers`).

    Examples
    --------
    >>> q = right_numbers(1)["q"]
    >>> check_right_matrix_fresh(_right(q), 1).correct
    True
    >>> check_right_matrix_fresh(_left(q), 1).correct
    False
    """
    exercise = "ex-matrix-forms-right-fresh"
    q = right_numbers(seed)["q"].astype(float)
    got = as_array(answer, (4, 4), what=_("a 4x4 matrix"))
    expected = _right(q)
    if np.allclose(got, expected, atol=TOL):
        return Feedback.correct_answer(exercise, _("R(q) p = p q for every p."))
    if np.allclose(got, _left(q), atol=TOL):
        return Feedback.wrong(exercise, _("This is L(q), the matrix of p ↦ q p."),
                              _("Right multiplication differs from left multiplication in the signs of "
                                "the cross product terms: compute the columns 1·q, i·q, j·q, k·q."))
    if np.allclose(got, expected.T, atol=TOL):
        return Feedback.wrong(exercise, _("This is the transpose of R(q)."), mistake="transpose")
    column = next(j for j in range(4) if not np.allclose(got[:, j], expected[:, j], atol=TOL))
    return Feedback.wrong(exercise, _("Column {column} is wrong.").format(column=column + 1),
                          _("Column {column} is {unit}·q: the product of the basis quaternion and q.").format(
                              column=column + 1, unit='1ijk'[column]))


@checker("ex-matrix-forms-det-fresh")
def check_det_left_fresh(answer, seed=0):
    """Check det L(q) for the seed's q (the same q as ex-matrix-forms-right-fresh).

    Examples
    --------
    >>> q = right_numbers(2)["q"]
    >>> check_det_left_fresh(int(q @ q) ** 2, 2).correct
    True
    >>> check_det_left_fresh(int(q @ q), 2).correct
    False
    """
    exercise = "ex-matrix-forms-det-fresh"
    q = right_numbers(seed)["q"].astype(float)
    got = float(as_array(answer, (), what="a number"))
    expected = float(np.linalg.det(_left(q)))
    if abs(got - expected) <= TOL * max(1.0, abs(expected)):
        return Feedback.correct_answer(exercise, _("det L(q) = {expected:.0f} = ‖q‖⁴.").format(expected=expected))
    n2 = float(q @ q)
    if abs(got - n2) <= TOL * n2:
        return Feedback.wrong(exercise, _("This is ‖q‖², the determinant of the complex 2x2 matrix."),
                              _("L(q) is 4x4: L(q)ᵀL(q) = ‖q‖² I, so (det L(q))² = ‖q‖⁸."))
    if abs(got - np.sqrt(n2)) <= TOL * n2:
        return Feedback.wrong(exercise, _("This is ‖q‖."), _("L(q)ᵀL(q) = ‖q‖² I; take determinants of both sides."))
    return Feedback.wrong(exercise, _("det L(q) is not {got:g}.").format(got=got), _("L(q)ᵀL(q) = ‖q‖² I, and det "
                                                                                     "L(q) > 0 for q ≠ 0."))


LEFT_ORDER = WrongClaim("ex-matrix-forms-left-order", (("p", "quaternion"), ("q", "quaternion")),
                        lambda p, q: (_left(qb.multiply(p, q)), _left(q) @ _left(p)),
                        N_("p and q commute (parallel vector parts, or one of them real)"))


@checker("ex-matrix-forms-left-order")
def check_left_order(answer):
    """Check a counterexample (p, q) to "L(pq) = L(q) L(p)" (it is L(p) L(q)).

    Examples
    --------
    >>> check_left_order(([0, 1, 0, 0], [0, 0, 1, 0])).correct
    True
    >>> check_left_order(([0, 1, 0, 0], [2, 1, 0, 0])).correct
    False
    """
    return check_counterexample(LEFT_ORDER, answer)


def _conjugate_sides(q):
    m_bar, conj = complex_matrix(qb.conjugate(q)), np.conj(complex_matrix(q))
    return np.concatenate([m_bar.real, m_bar.imag]), np.concatenate([conj.real, conj.imag])


CONJUGATE_MATRIX = WrongClaim(
    "ex-matrix-forms-conjugate-matrix", (("q", "quaternion"),), _conjugate_sides,
    N_("y = 0 (then the two matrices agree; in general the matrix of q̄ is the conjugate transpose)"))


@checker("ex-matrix-forms-conjugate-matrix")
def check_conjugate_matrix(answer):
    """Check a counterexample q to "the complex matrix of q̄ is the entrywise conjugate of that of q".

    Examples
    --------
    >>> check_conjugate_matrix([0, 0, 1, 0]).correct
    True
    >>> check_conjugate_matrix([1, 2, 0, 0]).correct
    False
    """
    return check_counterexample(CONJUGATE_MATRIX, answer)


def printed_multiplication():
    """Which multiplication the lecture's printed 4x4 matrix M_4 performs, "left" or "right", computed.

    A matrix form of left multiplication keeps the order of products, M(p) M(q) = M(pq); one of right
    multiplication reverses it, M(p) M(q) = M(qp). The test uses the printed matrix
    (:func:`quatbook.proofs.lecture.real_matrix`) at two quaternions that do not commute.

    Examples
    --------
    >>> printed_multiplication() in ("left", "right")
    True
    """
    import sympy as sp

    from quatbook.proofs.lecture import real_matrix

    p, q = np.array([1, 2, -1, 3]), np.array([2, 0, 1, -1])

    def m4(r):
        return sp.Matrix(real_matrix(sp.Matrix([int(c) for c in r])))

    product = m4(p) * m4(q)
    found = [name for name, r in (("left", qb.multiply(p, q)), ("right", qb.multiply(q, p)))
             if product == m4(np.rint(r).astype(int))]
    if len(found) != 1:
        raise RuntimeError(f"the printed matrix is neither a left nor a right multiplication form: {found}")
    return found[0]


@checker("ex-matrix-forms-left-matrix")
def check_printed_matrix(answer):
    """Check which multiplication the printed M_4 performs: "left" or "right" (see :func:`printed_multiplication`).

    Examples
    --------
    >>> check_printed_matrix(printed_multiplication()).correct
    True
    >>> check_printed_matrix("up").status
    'malformed'

    The Czech edition's words are understood too: "zleva" (from the left) and "zprava" (from the right),
    with or without "násobení".

    >>> check_printed_matrix("násobení " + {"left": "zleva", "right": "zprava"}[printed_multiplication()]).correct
    True
    """
    exercise = "ex-matrix-forms-left-matrix"
    tree = describe(answer)
    words = tree[1].strip().lower().removesuffix(" multiplication").removeprefix("násobení ") \
        if tree[0] == "String" else ""
    got = {"zleva": "left", "zprava": "right"}.get(words, words)
    if got not in ("left", "right"):
        raise Malformed(_("Expected the string \"left\" or \"right\", got {got}.").format(got=in_words(tree)))
    expected = printed_multiplication()
    if got == expected:
        return Feedback.correct_answer(
            exercise, _("M_4 performs left multiplication: M_4(p) M_4(q) = M_4(pq).") if expected == "left" else
            _("M_4 performs right multiplication: M_4(p) M_4(q) = M_4(qp)."))
    return Feedback.wrong(exercise, _("M_4 does not perform left multiplication.") if got == "left" else
                          _("M_4 does not perform right multiplication."),
                          _("Compare M_4(p) M_4(q) with M_4(pq) and with M_4(qp) for two quaternions "
                            "that do not commute: a left form keeps the order, a right form reverses "
                            "it."))
