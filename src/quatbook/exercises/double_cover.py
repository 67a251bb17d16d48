"""Exercises for the chapter on the double cover S^3 → SO(3) and the Hopf fibration.

Quaternions are scalar-first ``(w, x, y, z)``; a unit quaternion q acts by
``v ↦ q v q̄``, and q, -q give the same rotation. The Hopf map is
``h(q) = q i q̄`` (:func:`quatbook.hopf`).

The exercises, by id, with their checkers:

ex-double-cover-both-quaternions
    :func:`check_both_quaternions`: both unit quaternions of a given rotation matrix.
ex-double-cover-matrix-of-q
    :func:`check_matrix_of_q`: the matrix of v ↦ q v q̄ in terms of q, symbolically (quadratic, so even in q).
ex-double-cover-fiber
    :func:`check_fiber`: a program for the whole Hopf fibre over any point of S^2.
ex-double-cover-minus-q
    :func:`check_minus_q` (proof): (-q) r (-q)‾ = q r q̄, step by step.
ex-double-cover-kernel
    :func:`check_kernel`: all unit quaternions whose rotation is the identity.
ex-double-cover-conjugate
    :func:`check_conjugate_rotation` (refutation): R(q̄) = R(q) is false (R(q̄) = R(q)ᵀ).
ex-double-cover-pair-fresh
    :func:`pair_numbers`, :func:`check_pair_fresh` (fresh numbers): both quaternions of the seed's matrix.
ex-double-cover-linking
    :func:`linking_numbers`, :func:`linking_number`, :func:`check_linking` (fresh numbers): the linking number
    of the Hopf fibres over the seed's two points.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._family import verify_family
from ._family import function_family
from ._feedback import Feedback, Malformed, StudentError, as_array, as_function, as_sympy, checker
from ._feedback import compare, numeric, prove
from ._plain import Plain, describe, in_words
from ._proof import Derivation, check_derivation, prepare
from ._quaternion import diagnose_quaternion
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng

_ = translator("exercises")

__all__ = ["check_both_quaternions", "check_matrix_of_q", "check_fiber", "check_minus_q", "check_kernel",
           "check_conjugate_rotation", "pair_numbers", "check_pair_fresh", "linking_numbers", "linking_number",
           "check_linking", "MATRIX"]

#: The rotation of the first exercise: a quarter turn about the x axis.
MATRIX = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
HAND_TOL = 1e-3
PROGRAM_TOL = 1e-8
#: Points of S^2 the fibre program is tested on: the poles ±i of the Hopf map among them.
FIBER_POINTS = np.array([
    [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0],
    [0.6, 0.0, 0.8], [-0.36, 0.48, 0.8], [2 / 3, -2 / 3, 1 / 3],
])


@checker("ex-double-cover-both-quaternions")
def check_both_quaternions(answer):
    """Check the pair of unit quaternions whose rotation has the matrix :data:`MATRIX`.

    Parameters
    ----------
    answer : array_like, shape (2, 4)
        Two quaternions ``(w, x, y, z)``, in either order.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> q = np.array([1, 1, 0, 0]) / np.sqrt(2)
    >>> check_both_quaternions([q, -q]).correct
    True
    >>> check_both_quaternions([q, q]).mistake
    'minus-q'
    """
    return _both_verdict("ex-double-cover-both-quaternions", answer, MATRIX)


def _both_verdict(exercise, answer, matrix):
    """The verdict on a pair [q, -q] as the two unit quaternions of the rotation matrix `matrix`."""
    pair = as_array(answer, (2, 4), what=_("two quaternions [q1, q2]"))
    expected = qb.from_matrix(matrix)
    for q in pair:
        verdict = diagnose_quaternion(exercise, q, expected, [("inverse", qb.conjugate(expected))], HAND_TOL)
        if not verdict.correct:
            return verdict
    if np.allclose(pair[0], -pair[1], atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("q and -q: the two unit quaternions of this rotation."))
    return Feedback.wrong(exercise, _("You gave the same quaternion twice."), mistake="minus-q")


def _symbols():
    import sympy as sp

    return sp.symbols("s x y z", real=True)


@checker("ex-double-cover-matrix-of-q")
def check_matrix_of_q(answer):
    """Check the 3×3 matrix of v ↦ q v q̄ for a unit q = (s, x, y, z), symbolically.

    Entries are compared on the unit sphere: the answer is reduced modulo
    ``s² + x² + y² + z² - 1``, so every correct form is right (for example
    ``1 - 2(y² + z²)`` and ``s² + x² - y² - z²`` for the first entry).

    Parameters
    ----------
    answer : sympy Matrix, shape (3, 3)
        In the symbols named ``s, x, y, z``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> import sympy as sp
    >>> s, x, y, z = sp.symbols("s x y z")
    >>> m = sp.Matrix([[1 - 2*(y**2 + z**2), 2*(x*y - s*z), 2*(x*z + s*y)],
    ...                [2*(x*y + s*z), 1 - 2*(x**2 + z**2), 2*(y*z - s*x)],
    ...                [2*(x*z - s*y), 2*(y*z + s*x), 1 - 2*(x**2 + y**2)]])
    >>> check_matrix_of_q(m).correct
    True
    >>> check_matrix_of_q(m.T).mistake
    'inverse'
    """
    import sympy as sp

    exercise = "ex-double-cover-matrix-of-q"
    s, x, y, z = _symbols()
    names = {"s": s, "x": x, "y": y, "z": z}
    m = as_sympy(answer, names, what=_("a 3×3 sympy Matrix in s, x, y, z"))
    if not isinstance(m, sp.MatrixBase) or m.shape != (3, 3):
        got = (_("a {rows}×{cols} matrix").format(rows=m.shape[0], cols=m.shape[1])
               if isinstance(m, sp.MatrixBase) else _("one expression"))
        raise Malformed(_("Expected a 3×3 sympy Matrix in s, x, y, z; got {got}.").format(got=got))
    q = _UNIT_POINTS
    values = np.broadcast_to(numeric(m, dict(zip("sxyz", q))), (3, 3, q.shape[1]))
    expected = np.moveaxis(qb.as_matrix(q.T), 0, -1)
    flipped = np.broadcast_to(numeric(m, dict(zip("sxyz", -q))), values.shape)
    verdict = compare(values, expected)
    if verdict == "same":
        even = compare(flipped, values) == "same"
        if m.atoms(sp.Float):
            how = _("numerically at 25 random unit q; your answer has decimal numbers")
        elif prove(_on_sphere, m):
            how = _("by sympy on ‖q‖ = 1")
        else:
            how = _("numerically at 25 random unit q; sympy did not finish the proof in the time limit")
        extra = _(" Every entry is unchanged by q ↦ -q, so q and -q give the same rotation.") if even else ""
        return Feedback.correct_answer(exercise, _("This is the matrix of v ↦ q v q̄ (checked {how}).").format(
                                                     how=how) + extra)
    if verdict == "close":
        return Feedback.wrong(exercise, _("This is close to the matrix of v ↦ q v q̄, but not equal to it."),
                              mistake="rounded")
    if compare(values, np.swapaxes(expected, 0, 1)) == "same":
        return Feedback.wrong(exercise, _("This is the transpose: the matrix of v ↦ q̄ v q."), mistake="inverse")
    if compare(values, -expected) == "same":
        return Feedback.wrong(exercise, _("Every entry has the wrong sign."), mistake="sign")
    return Feedback.wrong(
        exercise,
        _("This is not the matrix of v ↦ q v q̄."),
        _("Column k is the image of the k-th unit vector: compute q i q̄, q j q̄ and q k q̄."),
    )


def _random_units():
    q = np.random.default_rng(20261215).normal(size=(25, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).T


#: Random unit quaternions (s, x, y, z) at which the numeric checks are made, shape (4, 25).
_UNIT_POINTS = _random_units()


def _on_sphere(m):
    import sympy as sp

    from quatbook.proofs.symbolic import qconj, qmul

    s, x, y, z = _symbols()
    q = sp.Matrix([s, x, y, z])
    columns = [qmul(qmul(q, sp.Matrix([0, *e])), qconj(q))[1:, 0] for e in sp.eye(3).tolist()]
    expected = sp.Matrix.hstack(*columns)
    relation = s**2 + x**2 + y**2 + z**2 - 1
    for entry in m - expected:
        numerator, _denominator = sp.fraction(sp.together(sp.expand(entry)))
        if sp.reduced(sp.expand(numerator), [relation], s, x, y, z)[1] != 0:
            return False
    return True


@checker("ex-double-cover-fiber")
def check_fiber(answer):
    """Check a function ``fiber(p, t)`` parametrizing the whole Hopf fibre over each point p of S^2.

    For each test point p (see :data:`FIBER_POINTS`, the poles ±i included),
    ``t ↦ fiber(p, t)`` on ``[0, 2π]`` must be correct (``q i q̄ = p``, ``‖q‖ = 1``) and
    complete (it passes through the whole great circle ``h⁻¹(p)``).

    Parameters
    ----------
    answer : callable
        ``fiber(p, t)`` with p a numpy array of shape (3,) and t a float; returns ``(w, x, y, z)``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_fiber(lambda p, t: qb.hopf_fiber(p, t)).correct
    True
    >>> check_fiber(lambda p, t: qb.hopf_fiber(p, 0.0)).mistake
    'only-one'
    """
    exercise = "ex-double-cover-fiber"
    function = as_function(answer, what=_("a function fiber(p, t)"))
    i = np.array([0.0, 1.0, 0.0, 0.0])
    for p in FIBER_POINTS:
        u = qb.hopf_fiber(p, 0.0)
        w = qb.multiply(u, i)

        def solves(qs, p=p):
            norms = np.linalg.norm(qs, axis=1)
            safe = np.where(norms[:, None] > 0, qs, [1.0, 0.0, 0.0, 0.0])
            images = np.where(norms[:, None] > 0, qb.hopf(safe / np.linalg.norm(safe, axis=1, keepdims=True)), 0.0)
            return (np.abs(norms - 1) < PROGRAM_TOL) & np.all(np.abs(images - p) < PROGRAM_TOL, axis=1)

        def diagnose(q, p=p):
            n = np.linalg.norm(q)
            if n == 0:
                return None
            unit = q / n
            if np.allclose(qb.hopf(unit), p, atol=PROGRAM_TOL):
                return "non-unit"
            if np.allclose(qb.hopf(qb.conjugate(unit)), p, atol=PROGRAM_TOL):
                return "inverse"
            if np.allclose(qb.hopf(np.roll(unit, 1)), p, atol=PROGRAM_TOL):
                return "scalar-last"
            return None

        try:
            verdict = verify_family(exercise, function_family(function, (0.0, 2 * np.pi), prefix=(p,)), u, w,
                                    solves, diagnose, lambda m: [])
        except StudentError as error:
            raise StudentError(_("For p = {p}: {error}").format(p=p.round(4).tolist(), error=error), error.mistake) from None
        if not verdict.correct:
            return Feedback(exercise, verdict.status, _("For p = {p}: {message}").format(
                                                          p=p.round(4).tolist(), message=verdict.message),
                            verdict.hint, verdict.mistake)
    return Feedback.correct_answer(
        exercise,
        _("For each of the {count} test points p (the poles ±i included) your curve stays in the fibre "
          "h⁻¹(p) and runs through all of it.").format(count=len(FIBER_POINTS)),
    )


def _minus_q_env():
    from quatbook.proofs import symbolic as Q

    return {"q": Q.quaternion("q"), r"\mathbf r": Q.vector3("r")}


MINUS_Q = Derivation("ex-double-cover-minus-q", _minus_q_env, r"(-q)\,\mathbf r\,\overline{(-q)}",
                     r"q\,\mathbf r\,\bar q")


@checker("ex-double-cover-minus-q", prepare=prepare)
def check_minus_q(answer):
    r"""Check a derivation of ``(-q) r (-q)‾ = q r q̄`` (a list of TeX lines; expansion).

    Examples
    --------
    >>> check_minus_q([r"(-q)\,\mathbf r\,\overline{(-q)}", r"(-q)\,\mathbf r\,(-\bar q)",
    ...     r"(-1)(-1)\,q\,\mathbf r\,\bar q", r"q\,\mathbf r\,\bar q"]).correct
    True
    """
    return check_derivation(MINUS_Q, answer)


@checker("ex-double-cover-kernel")
def check_kernel(answer):
    """Check the list of all unit quaternions q with R(q) = I (the kernel of the double cover): 1 and -1.

    Examples
    --------
    >>> check_kernel([[1, 0, 0, 0], [-1, 0, 0, 0]]).correct
    True
    >>> check_kernel([[1, 0, 0, 0]]).mistake
    'minus-q'
    """
    exercise = "ex-double-cover-kernel"
    tree = describe(answer)
    if tree[0] not in ("List", "Tuple", "Array", "Matrix") or tree[0] == "Array" and len(tree[1]) != 2:
        raise Malformed(_("Expected a list of quaternions, such as [[1, 0, 0, 0], ...]; got {got}.").format(
                            got=in_words(tree)))
    count = tree[1][0] if tree[0] in ("Array", "Matrix") else len(tree) - 1
    if not 1 <= count <= 16:
        raise Malformed(_("Expected a list of 1 to 16 quaternions, got {count} items.").format(count=count))
    qs = as_array(Plain(tree), (count, 4), what=_("a list of {count} quaternions (w, x, y, z)").format(count=count))
    for q in qs:
        norm = np.linalg.norm(q)
        if abs(norm - 1) > HAND_TOL:
            return Feedback.wrong(exercise, _("{q} is not a unit quaternion.").format(q=q.tolist()), mistake="non-unit")
        if not np.allclose(qb.as_matrix(q / norm), np.eye(3), atol=HAND_TOL):
            return Feedback.wrong(exercise, _("{q} does not give the identity rotation.").format(q=q.tolist()),
                                  _("R(q) = I means q r q̄ = r for every vector r: q commutes with i, j and k."))
    signs = {int(np.sign(q[0])) for q in qs}
    if len(qs) != len({tuple(np.round(q, 3)) for q in qs}):
        return Feedback.wrong(exercise, _("Your list repeats a quaternion."), _("List each solution once."))
    if signs != {1, -1}:
        return Feedback.wrong(exercise, _("Your list misses a solution."), mistake="minus-q")
    return Feedback.correct_answer(exercise, _("1 and -1: the kernel of q ↦ R(q) is {±1}, so every rotation has "
                                               "exactly two quaternions."))


def _conjugate_sides(q):
    return qb.as_matrix(qb.conjugate(q)), qb.as_matrix(q)


CONJUGATE_ROTATION = WrongClaim("ex-double-cover-conjugate", (("q", "unit quaternion"),), _conjugate_sides,
                                N_("q = ±1 or q is a half turn (scalar part 0): then q̄ = ±q"))


@checker("ex-double-cover-conjugate")
def check_conjugate_rotation(answer):
    """Check a counterexample q to "q̄ and q give the same rotation" (the ledger's twin R(q̄) = R(q)).

    Examples
    --------
    >>> check_conjugate_rotation([1, 1, 0, 0]).correct
    True
    >>> check_conjugate_rotation([0, 1, 0, 0]).correct
    False
    """
    return check_counterexample(CONJUGATE_ROTATION, answer)


def pair_numbers(seed=0):
    """The rotation matrix of ex-double-cover-pair-fresh for `seed`: R(p/‖p‖) for an integer p with ‖p‖ = 3.

    Returns ``{"matrix": 3x3 array, "nine_times": the integer matrix 9 R}``.

    Examples
    --------
    >>> d = pair_numbers(0)
    >>> np.allclose(d["matrix"] * 9, d["nine_times"])
    True
    """
    gen = rng("ex-double-cover-pair-fresh", seed)
    rotors = [np.array(p) - 2 for p in np.ndindex(5, 5, 5, 5)]
    rotors = [p for p in rotors if p @ p == 9 and 0 < p[0] ** 2 < 9]
    p = rotors[int(gen.integers(len(rotors)))]
    m = qb.as_matrix(p / 3.0)
    return {"matrix": m, "nine_times": np.rint(9 * m).astype(int)}


@checker("ex-double-cover-pair-fresh")
def check_pair_fresh(answer, seed=0):
    """Check both unit quaternions [q, -q] of the seed's rotation matrix (see :func:`pair_numbers`).

    Examples
    --------
    >>> q = qb.from_matrix(pair_numbers(4)["matrix"])
    >>> check_pair_fresh([q, -q], 4).correct
    True
    >>> check_pair_fresh([q, q], 4).mistake
    'minus-q'
    """
    return _both_verdict("ex-double-cover-pair-fresh", answer, pair_numbers(seed)["matrix"])


_LINK_SAMPLES = 720


def linking_numbers(seed=0):
    """Two points of S^2 for ex-double-cover-linking: apart, and away from the fibre through the projection pole.

    Examples
    --------
    >>> d = linking_numbers(0)
    >>> bool(np.linalg.norm(d["p1"] - d["p2"]) > 0.5)
    True
    """
    gen = rng("ex-double-cover-linking", seed)
    at_infinity = qb.hopf(np.array([-1.0, 0.0, 0.0, 0.0]))  # the fibre through the projection's pole
    while True:
        p1, p2 = (v / np.linalg.norm(v) for v in gen.normal(size=(2, 3)))
        far = min(np.linalg.norm(p1 - at_infinity), np.linalg.norm(p2 - at_infinity))
        if np.linalg.norm(p1 - p2) > 0.5 and far > 0.5:
            return {"p1": np.round(p1, 3), "p2": np.round(p2, 3)}


def linking_number(p1, p2, samples=_LINK_SAMPLES):
    """Gauss's linking integral of the stereographic images of the Hopf fibres over p1 and p2 (t increasing).

    Examples
    --------
    >>> round(linking_number(np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])))
    -1
    """
    t = np.linspace(0, 2 * np.pi, samples, endpoint=False)
    curves = [qb.stereographic(qb.hopf_fiber(p / np.linalg.norm(p), t)) for p in (p1, p2)]
    steps = [np.roll(c, -1, axis=0) - c for c in curves]
    mids = [c + d / 2 for c, d in zip(curves, steps)]
    r = mids[0][:, None, :] - mids[1][None, :, :]
    cross = np.cross(steps[0][:, None, :], steps[1][None, :, :])
    return float(np.sum(np.einsum("ijk,ijk->ij", r, cross) / np.linalg.norm(r, axis=2) ** 3) / (4 * np.pi))


@checker("ex-double-cover-linking")
def check_linking(answer, seed=0):
    """Check the linking number of the fibres over the seed's two points (see :func:`linking_number`).

    Examples
    --------
    >>> check_linking(-1, 0).correct
    True
    >>> check_linking(0, 0).correct
    False
    """
    exercise = "ex-double-cover-linking"
    d = linking_numbers(seed)
    value = linking_number(d["p1"], d["p2"])
    expected = round(value)
    if abs(value - expected) > 0.01:  # the checker's own integral must be an integer: else it says so
        raise RuntimeError(f"the linking integral {value} is not close to an integer")
    tree = describe(answer)
    if tree[0] != "Integer":
        number = float(as_array(Plain(tree), (), what=_("an integer")))
        if number != round(number):
            raise Malformed(_("Expected an integer (a linking number), got {number:g}.").format(number=number))
        got = int(round(number))
    else:
        got = int(tree[1])
    if got == expected:
        return Feedback.correct_answer(exercise, _("The linking number is {expected} (Gauss's integral gives "
                                                   "{value:.4f}): any two Hopf fibres are linked once.").format(
                                                     expected=expected, value=value))
    if got == -expected:
        return Feedback.wrong(exercise, _("The size is right, the sign is not."),
                              _("Orient both fibres by increasing t in qb.hopf_fiber(p, t) and use "
                                "Gauss's formula (1/4π) ∮∮ (r1 - r2)·(dr1 × dr2)/|r1 - r2|³ with that "
                                "orientation."))
    if got == 0:
        return Feedback.wrong(exercise, _("The fibres are linked: their linking number is not 0."),
                              _("Project both fibres with qb.stereographic and draw them: each passes "
                                "once through the disc bounded by the other."))
    return Feedback.wrong(exercise, _("The linking number is not {got}.").format(got=got),
                          _("Each fibre passes through the disc bounded by the other exactly once."))
