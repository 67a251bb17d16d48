"""Exercises for the chapter on quaternion algebra: the product, the conjugate, the inverse.

Quaternions are scalar-first ``(w, x, y, z)`` = the lecture's ``(s, v)``;
the product is Hamilton's, ``(s1, v1)(s2, v2) = (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2)``.

The exercises, by id, with their checkers:

ex-algebra-product
    :func:`check_product`: compute p q for p = 1 + 2i + 3j + 4k, q = 2 - i + k by hand.
ex-algebra-inverse
    :func:`check_inverse`: the inverse of q = (s, x, y, z) as sympy expressions, checked symbolically.
ex-algebra-multiply-function
    :func:`check_multiply_function`: a program computing the Hamilton product.
ex-algebra-units-table
    :func:`check_units_table`: the multiplication table of the group {±1, ±i, ±j, ±k}.
ex-algebra-square-minus-one
    :func:`check_square_roots`: all solutions of q² = -1, as a family in two parameters.
ex-algebra-norm-proof
    :func:`check_norm_proof` (proof): q q̄ = ‖q‖², step by step.
ex-algebra-commute
    :func:`check_commute` (refutation): a counterexample to pq = qp.
ex-algebra-product-fresh
    :func:`product_numbers`, :func:`check_product_fresh` (fresh numbers): the product of the seed's p and q.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._feedback import (
    Feedback,
    Malformed,
    as_function,
    as_quaternion,
    as_returned,
    as_sympy,
    call_many,
    checker,
    compare,
    near_miss,
    numeric,
    prove,
)
from ._plain import describe, in_words
from ._proof import Derivation, check_derivation, prepare
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng

_ = translator("exercises")

__all__ = ["check_product", "check_inverse", "check_multiply_function", "check_units_table", "check_square_roots",
           "check_norm_proof", "check_commute", "product_numbers", "check_product_fresh", "UNITS", "P", "Q"]

P = np.array([1.0, 2.0, 3.0, 4.0])
Q = np.array([2.0, -1.0, 0.0, 1.0])
#: Tolerance for hand-computed integers and for programs.
TOL = 1e-6
_RNG_SEED = 1843


def _without_cross(p, q):
    return np.r_[p[0] * q[0] - p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:]]


@checker("ex-algebra-product")
def check_product(answer):
    """Check the Hamilton product p q of p = 1 + 2i + 3j + 4k and q = 2 - i + k.

    Parameters
    ----------
    answer : array_like, shape (4,)
        ``(w, x, y, z)``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_product(qb.multiply(P, Q)).correct
    True
    >>> check_product(qb.multiply(Q, P)).mistake
    'wrong-order'
    """
    exercise = "ex-algebra-product"
    answer = as_quaternion(answer)
    expected = qb.multiply(P, Q)
    if np.allclose(answer, expected, atol=TOL):
        return Feedback.correct_answer(exercise, _("p q = {product}.").format(product=expected.tolist()))
    close = near_miss(answer, expected, TOL, "wxyz")
    if close:
        return Feedback.wrong(exercise, close, mistake="rounded")
    if np.allclose(answer, qb.multiply(Q, P), atol=TOL):
        return Feedback.wrong(exercise, _("This is q p, not p q."), mistake="wrong-order")
    if np.allclose(np.roll(answer, 1), expected, atol=TOL):
        return Feedback.wrong(exercise, _("The right numbers, in the wrong order."), mistake="scalar-last")
    if np.allclose(answer, -expected, atol=TOL):
        return Feedback.wrong(exercise, _("This is -p q: every sign is flipped."), mistake="sign")
    if np.allclose(answer, _without_cross(P, Q), atol=TOL):
        return Feedback.wrong(
            exercise,
            _("The cross product term is missing."),
            _("The vector part is s1 v2 + s2 v1 + v1 × v2: the products ij = k, jk = i, ki = j (and ji "
              "= -k, ...) contribute v1 × v2."),
        )
    if np.allclose(answer, P * Q, atol=TOL):
        return Feedback.wrong(
            exercise,
            _("This is the componentwise product, not the quaternion product."),
            _("Expand (1 + 2i + 3j + 4k)(2 - i + k) term by term with i² = j² = k² = ijk = -1."),
        )
    return Feedback.wrong(
        exercise,
        _("This is not p q."),
        _("Use (s1, v1)(s2, v2) = (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2) and check each component."),
    )


def _symbols():
    import sympy as sp

    return sp.symbols("s x y z", real=True)


def _as_symbolic_quaternion(answer, names):
    import sympy as sp

    expr = as_sympy(answer, names, what=_("four sympy expressions (a Matrix or a list)"))
    if not isinstance(expr, sp.MatrixBase) or expr.shape not in ((4, 1), (1, 4)):
        shape = (_("a {rows}×{cols} matrix").format(rows=expr.shape[0], cols=expr.shape[1])
                 if isinstance(expr, sp.MatrixBase) else _("one expression"))
        raise Malformed(_("Expected four components (w, x, y, z): a sympy Matrix or a list of four expressions; got "
                          "{shape}.").format(shape=shape))
    return sp.Matrix(list(expr))


#: Random quaternions (s, x, y, z) at which the numeric checks are made.
_POINTS = np.random.default_rng(_RNG_SEED).uniform(-2, 2, size=(4, 25))


def _inverse_holds(inv):
    import sympy as sp

    from quatbook.proofs.symbolic import qmul

    s, x, y, z = _symbols()
    q = sp.Matrix([s, x, y, z])
    one = sp.Matrix([1, 0, 0, 0])
    return all(sp.simplify(sp.together(e)) == 0 for e in list(qmul(q, inv) - one) + list(qmul(inv, q) - one))


@checker("ex-algebra-inverse")
def check_inverse(answer):
    """Check the inverse of a general nonzero quaternion q = (s, x, y, z).

    The answer is right if ``q q⁻¹ = q⁻¹ q = 1`` holds identically, whatever its
    form: numerically at 25 random q, then by sympy within the time limit.

    Parameters
    ----------
    answer : sympy Matrix or list of four sympy expressions
        In the symbols named ``s, x, y, z``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> import sympy as sp
    >>> s, x, y, z = sp.symbols("s x y z")
    >>> n2 = s**2 + x**2 + y**2 + z**2
    >>> check_inverse(sp.Matrix([s, -x, -y, -z]) / n2).correct
    True
    >>> check_inverse([s, -x, -y, -z]).mistake
    'conjugate-only'
    """
    import sympy as sp

    exercise = "ex-algebra-inverse"
    s, x, y, z = _symbols()
    inv = _as_symbolic_quaternion(answer, {"s": s, "x": x, "y": y, "z": z})
    q = _POINTS
    values = np.broadcast_to(numeric(inv, dict(zip("sxyz", q)))[:, 0], q.shape)
    one = np.zeros_like(q)
    one[0] = 1
    left = qb.multiply(q.T, values.T.real).T if np.all(np.abs(values.imag) < 1e-12) else np.full(q.shape, np.nan)
    right = qb.multiply(values.T.real, q.T).T if np.all(np.abs(values.imag) < 1e-12) else np.full(q.shape, np.nan)
    verdict = compare(np.concatenate([left, right]), np.concatenate([one, one]))
    if verdict == "same":
        if inv.atoms(sp.Float):
            how = _("numerically at 25 random q; your answer has decimal numbers")
        elif prove(_inverse_holds, inv):
            how = _("by sympy, identically")
        else:
            how = _("numerically at 25 random q; sympy did not finish the proof in the time limit")
        return Feedback.correct_answer(exercise, _("q q⁻¹ = q⁻¹ q = 1 holds (checked {how}).").format(how=how))
    if verdict == "close":
        return Feedback.wrong(exercise, _("q times your answer is close to 1, but not exactly 1."), mistake="rounded")
    n2 = np.sum(q**2, axis=0)
    conj = q * np.array([[1], [-1], [-1], [-1]])

    def equals(expected):
        return compare(values, expected) == "same"

    if equals(conj):
        return Feedback.wrong(exercise, _("This is q̄."), mistake="conjugate-only")
    if equals(conj / np.sqrt(n2)):
        return Feedback.wrong(exercise, _("This is q̄ / ‖q‖."), mistake="norm-not-squared")
    if equals(q / n2):
        return Feedback.wrong(
            exercise, _("This is q / ‖q‖², without the conjugate."),
            _("The inverse is q̄ / ‖q‖²: q q̄ = ‖q‖² is real, so q (q̄ / ‖q‖²) = 1."),
        )
    return Feedback.wrong(
        exercise,
        _("q times your answer is not 1."),
        _("Compute q q̄ first: it is a real number. What must you divide q̄ by?"),
    )


@checker("ex-algebra-multiply-function")
def check_multiply_function(answer):
    """Check a function ``qmul(p, q)`` returning the Hamilton product, scalar first.

    It is compared with :func:`quatbook.multiply` on the basis units and on
    seeded random quaternions.

    Parameters
    ----------
    answer : callable
        Takes two numpy arrays of shape (4,), returns the product ``(w, x, y, z)``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_multiply_function(qb.multiply).correct
    True
    >>> check_multiply_function(lambda p, q: qb.multiply(q, p)).mistake
    'wrong-order'
    """
    exercise = "ex-algebra-multiply-function"
    function = as_function(answer, what=_("a function qmul(p, q)"))
    rng = np.random.default_rng(_RNG_SEED)
    units = list(np.eye(4))
    pairs = [(a, b) for a in units for b in units] + [tuple(rng.normal(size=(2, 4))) for _ in range(20)]
    for (p, q), value in zip(pairs, call_many(function, pairs)):
        context = _("For p = {p}, q = {q}").format(p=p.round(4).tolist(), q=q.round(4).tolist())
        got = as_returned(value, (4,), _("a quaternion (w, x, y, z)"), context)
        expected = qb.multiply(p, q)
        if np.allclose(got, expected, atol=TOL):
            continue
        if np.allclose(got, qb.multiply(q, p), atol=TOL):
            return Feedback.wrong(exercise, _("{context} your function returns q p.").format(context=context), mistake="wrong-order")
        if np.allclose(got, np.roll(qb.multiply(np.roll(p, 1), np.roll(q, 1)), -1), atol=TOL):
            return Feedback.wrong(
                exercise, _("{context} your function treats the last component as the scalar.").format(context=context),
                mistake="scalar-last",
            )
        if np.allclose(got, _without_cross(p, q), atol=TOL):
            return Feedback.wrong(
                exercise, _("{context} the cross product v1 × v2 is missing from the vector part.").format(
                              context=context),
                _("The vector part is s1 v2 + s2 v1 + v1 × v2."),
            )
        return Feedback.wrong(
            exercise,
            _("{context} your function returns {got}, but p q = {expected}.").format(
                context=context, got=np.round(got, 4).tolist(), expected=np.round(expected, 4).tolist()),
            _("Check it on the units first: i j = k, j k = i, k i = j, i² = -1."),
        )
    return Feedback.correct_answer(exercise, _("Your function agrees with the Hamilton product on {count} pairs.").format(
                                                 count=len(pairs)))


#: The rows and columns of the table of ex-algebra-units-table, in this order.
UNITS = ("1", "-1", "i", "-i", "j", "-j", "k", "-k")
_UNIT_Q = {name: (-1 if name.startswith("-") else 1) * np.eye(4)["1ijk".index(name.lstrip("-"))] for name in UNITS}


def _unit_name(q):
    for name, value in _UNIT_Q.items():
        if np.array_equal(q, value):
            return name
    raise ValueError(q)


def _unit_of(item, row, col):
    if item[0] != "String":
        raise Malformed(_("Row {row}, column {col}: expected one of {units} as a string, such as '-k'; got {got}.").format(
                            row=row, col=col, units=', '.join(UNITS), got=in_words(item)))
    text = "".join(item[1].split()).lstrip("+")
    if text not in UNITS:
        raise Malformed(_("Row {row}, column {col}: expected one of {units}, got {got!r}.").format(
                            row=row, col=col, units=', '.join(UNITS), got=item[1]))
    return text


@checker("ex-algebra-units-table")
def check_units_table(answer):
    """Check the 8x8 multiplication table of {±1, ±i, ±j, ±k}: row a, column b holds ab (strings, :data:`UNITS` order).

    Examples
    --------
    >>> table = [[_unit_name(qb.multiply(_UNIT_Q[a], _UNIT_Q[b])) for b in UNITS] for a in UNITS]
    >>> check_units_table(table).correct
    True
    >>> table[2][4] = "-k"
    >>> check_units_table(table).mistake
    'wrong-order'
    """
    exercise = "ex-algebra-units-table"
    tree = describe(answer)
    if tree[0] not in ("List", "Tuple") or len(tree) != 9 or any(r[0] not in ("List", "Tuple") or len(r) != 9
                                                                   for r in tree[1:]):
        raise Malformed(_("Expected a table: 8 rows of 8 strings (rows and columns in the order {units}); got {got}.").format(
                            units=', '.join(UNITS), got=in_words(tree)))
    wrong = []
    for r, (a, row) in enumerate(zip(UNITS, tree[1:]), 1):
        for c, (b, item) in enumerate(zip(UNITS, row[1:]), 1):
            got = _unit_of(item, r, c)
            expected = _unit_name(qb.multiply(_UNIT_Q[a], _UNIT_Q[b]))
            if got != expected:
                wrong.append((a, b, got, expected))
    if not wrong:
        return Feedback.correct_answer(exercise, _("All 64 products are right: a group of order 8 (the quaternion "
                                                   "group Q₈), not commutative, with -1 the only element of order 2."))
    a, b, got, expected = wrong[0]
    reversed_order = _unit_name(qb.multiply(_UNIT_Q[b], _UNIT_Q[a]))
    message = _("{count} of the 64 entries are wrong; the first is row {a}, column {b}: {a}·{b} is not {got}.").format(
                  count=len(wrong), a=a, b=b, got=got)
    if got == reversed_order:
        return Feedback.wrong(exercise, message, _("Row a, column b is a·b (a on the left)."), mistake="wrong-order")
    return Feedback.wrong(exercise, message, _("Use i² = j² = k² = ijk = -1: ij = k, jk = i, ki = j, and the "
                                               "reversed products have the opposite sign."))


#: Every Fibonacci point of the unit sphere must be this near a value of a family of square roots of -1.
_COVER = 0.15


def _sphere_points(n=400):
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    phi = np.pi * (1 + 5**0.5) * k
    r = np.sqrt(1 - z**2)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _parse_box(tree):
    from ._plain import Plain
    from ._feedback import as_array

    box = as_array(Plain(tree), (2, 2), what=_("a box ((u_min, u_max), (v_min, v_max))"))
    if not (box[0, 0] < box[0, 1] and box[1, 0] < box[1, 1]) or np.max(np.abs(box)) > 1e3:
        raise Malformed(_("Expected a box ((u_min, u_max), (v_min, v_max)) with min < max and entries below 1000, "
                          "got {box}.").format(box=box.tolist()))
    return box


@checker("ex-algebra-square-minus-one")
def check_square_roots(answer):
    """Check a family of all quaternions with q² = -1: four sympy expressions in two symbols (u, v).

    The parameters run over u in [0, 2π] and v in [0, π] unless a box is given:
    ``(family, ((u_min, u_max), (v_min, v_max)))``. Correct: q² = -1 at every value
    (symbolically when possible, and on a grid); complete: every point of the unit
    sphere of pure quaternions is within 0.15 of a value.

    Examples
    --------
    >>> import sympy as sp
    >>> u, v = sp.symbols("u v", real=True)
    >>> check_square_roots(sp.Matrix([0, sp.cos(u) * sp.sin(v), sp.sin(u) * sp.sin(v), sp.cos(v)])).correct
    True
    >>> check_square_roots(sp.Matrix([0, sp.cos(u), sp.sin(u), 0 * v])).mistake
    'incomplete'
    """
    exercise = "ex-algebra-square-minus-one"
    tree = describe(answer)
    box = np.array([[0.0, 2 * np.pi], [0.0, np.pi]])
    if tree[0] == "Tuple" and len(tree) == 3:
        answer, box = answer[0], _parse_box(tree[2])
    if describe(answer)[0] == "Callable":
        raise Malformed(_("Give the family as four sympy expressions in two symbols (a function is not accepted here), "
          "e.g. sp.Matrix([0, sp.cos(u), sp.sin(u), 0]) for one circle."))
    import sympy as sp

    matrix = as_sympy(answer, what=_("four sympy expressions in two symbols u, v"))
    if not isinstance(matrix, sp.MatrixBase):
        raise Malformed(_("Expected four components (w, x, y, z) as a list or a sympy Matrix, got one expression."))
    if matrix.shape not in ((4, 1), (1, 4)):
        raise Malformed(_("Expected four components (w, x, y, z), got shape {shape}.").format(shape=matrix.shape))
    matrix = matrix.reshape(4, 1)
    names = sorted(str(sym) for sym in matrix.free_symbols)
    if len(names) > 2:
        raise Malformed(_("Use at most two parameters; your answer contains {names}.").format(names=', '.join(names)))
    if not names:
        return Feedback.wrong(exercise, _("This is a single quaternion: the exercise asks for all solutions."),
                              mistake="only-one")
    grid = np.meshgrid(np.linspace(*box[0], 121), np.linspace(*box[1], 61), indexing="ij")
    values = {name: g.ravel() for name, g in zip(names, grid)}
    if len(names) == 1:
        values = {names[0]: np.linspace(*box[0], 2001)}
    qs = numeric(matrix, values)[:, 0]
    qs = np.broadcast_to(qs, (4, max(q.size for q in qs))).T if qs.ndim == 1 else qs.T
    if not np.all(np.isfinite(qs)) or np.max(np.abs(qs.imag)) > 1e-9:
        return Feedback.wrong(exercise, _("Your family is undefined or not real at some parameters."),
                              _("Use sines and cosines of the parameters, which are defined everywhere."))
    qs = np.ascontiguousarray(qs.real)
    squares = qb.multiply(qs, qs)
    bad = np.max(np.abs(squares - [-1.0, 0, 0, 0]), axis=1)
    if np.max(bad) > 1e-8:
        k = int(np.argmax(bad))
        shown = np.array2string(qs[k], precision=4, separator=", ", suppress_small=True)
        return Feedback.wrong(exercise, _("Your family contains q = {shown}, whose square is {square}, not -1.").format(
                                            shown=shown,
                                            square=np.array2string(squares[k], precision=4, separator=', ')),
                              _("Write q = (s, v): q² = (s² - ‖v‖², 2 s v). Which s and v make that (-1, 0)?"))
    near = np.min(np.linalg.norm(_sphere_points()[:, None, :] - qs[None, :, 1:], axis=2), axis=1)
    if np.max(near) > _COVER:
        missed = _sphere_points()[int(np.argmax(near))]
        return Feedback.wrong(exercise, _("Every value is a solution, but the family misses some: for example q = "
                                          "(0, {x:.3f}, {y:.3f}, {z:.3f}).").format(
                                            x=missed[0], y=missed[1], z=missed[2]),
                              _("The solutions form a whole sphere: two parameters are needed."), mistake="incomplete")
    return Feedback.correct_answer(exercise, _("Every value squares to -1 and the family covers the whole sphere {s "
                                               "= 0, x² + y² + z² = 1} of unit pure quaternions."))


def _quaternion_env():
    import sympy as sp

    s, x, y, z = sp.symbols("s x y z", real=True)
    return {"q": sp.Matrix([s, x, y, z]), "s": s, "x": x, "y": y, "z": z, r"\mathbf v": sp.Matrix([x, y, z])}


NORM_PROOF = Derivation("ex-algebra-norm-proof", _quaternion_env, r"q\,\bar q", r"\|q\|^2", min_lines=4)


@checker("ex-algebra-norm-proof", prepare=prepare)
def check_norm_proof(answer):
    r"""Check a derivation of ``q q̄ = ‖q‖²`` for q = (s, v) (a list of TeX lines; expand).

    Examples
    --------
    >>> check_norm_proof([r"q\,\bar q", r"(s, \mathbf v)(s, -\mathbf v)",
    ...     r"(s^2 + \mathbf v\cdot\mathbf v, -s\mathbf v + s\mathbf v - \mathbf v\times\mathbf v)",
    ...     r"(s^2 + \mathbf v\cdot\mathbf v, \mathbf 0)", r"\|q\|^2"]).correct
    True
    """
    return check_derivation(NORM_PROOF, answer)


COMMUTE = WrongClaim("ex-algebra-commute", (("p", "quaternion"), ("q", "quaternion")),
                     lambda p, q: (qb.multiply(p, q), qb.multiply(q, p)),
                     N_("the vector parts of p and q are parallel (then p × q = 0), or one of them is real"))


@checker("ex-algebra-commute")
def check_commute(answer):
    """Check a counterexample (p, q) to "quaternion multiplication is commutative".

    Examples
    --------
    >>> check_commute(([0, 1, 0, 0], [0, 0, 1, 0])).correct
    True
    >>> check_commute(([0, 1, 0, 0], [3, 2, 0, 0])).correct
    False
    """
    return check_counterexample(COMMUTE, answer)


def product_numbers(seed=0):
    """The data of ex-algebra-product-fresh: two integer quaternions with entries in [-3, 3].

    Examples
    --------
    >>> sorted(product_numbers(5))
    ['p', 'q']
    """
    gen = rng("ex-algebra-product-fresh", seed)
    while True:
        p, q = gen.integers(-3, 4, 4), gen.integers(-3, 4, 4)
        if np.linalg.norm(np.cross(p[1:], q[1:])) > 0:  # pq and qp differ
            return {"p": p, "q": q}


@checker("ex-algebra-product-fresh")
def check_product_fresh(answer, seed=0):
    """Check the product p q of the seed's quaternions (see :func:`product_numbers`).

    Examples
    --------
    >>> d = product_numbers(11)
    >>> check_product_fresh(qb.multiply(d["p"], d["q"]), 11).correct
    True
    >>> check_product_fresh(qb.multiply(d["q"], d["p"]), 11).mistake
    'wrong-order'
    """
    exercise = "ex-algebra-product-fresh"
    d = product_numbers(seed)
    p, q = d["p"].astype(float), d["q"].astype(float)
    got = as_quaternion(answer)
    expected = qb.multiply(p, q)
    if np.allclose(got, expected, atol=TOL):
        return Feedback.correct_answer(exercise, _("p q = {product}.").format(product=expected.astype(int).tolist()))
    if np.allclose(got, qb.multiply(q, p), atol=TOL):
        return Feedback.wrong(exercise, _("This is q p."), mistake="wrong-order")
    if np.allclose(got, p * q, atol=TOL):
        return Feedback.wrong(exercise, _("This is the componentwise product."),
                              _("Use (s1, v1)(s2, v2) = (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2)."))
    close = [name for name, a, b in zip("wxyz", got, expected) if abs(a - b) > TOL]
    return Feedback.wrong(exercise, _("The components {components} are wrong.").format(components=', '.join(close)),
                          _("Recompute them from (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2); the cross "
                            "product's signs are the usual slip."), mistake=None)
