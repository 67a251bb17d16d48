"""Exercises for the chapter on interpolating rotations: LERP, SLERP and the short arc.

Quaternions are scalar-first ``(w, x, y, z)``. SLERP is the lecture's formula
(3), ``q_t = sin((1 - t)θ)/sin θ · q0 + sin(tθ)/sin θ · q1`` with θ the angle
between q0 and q1 in R^4, after replacing q1 by -q1 when ``q0 · q1 < 0``
(the short arc); :func:`quatbook.slerp` is the reference.

The exercises, by id, with their checkers:

ex-interpolation-midpoint
    :func:`check_midpoint`: the SLERP midpoint of 1 and (-1/2, 0, 0, √3/2), by hand.
ex-interpolation-coefficients
    :func:`check_coefficients`: the coefficients of SLERP, derived and checked symbolically.
    :func:`check_midpoint_rotation`: which rotation that midpoint is (axis and angle).
ex-interpolation-slerp-function
    :func:`check_slerp_function`: a program for SLERP, checked against the ledger's properties.
ex-interpolation-half-weight
    :func:`check_half_weight` (proof, trig substitution): sin(θ/2)/sin θ = 1/(2 cos(θ/2)).
ex-interpolation-long-way
    :func:`check_long_way` (refutation): SLERP without the sign test does not take the short way.
ex-interpolation-nlerp-speed
    :func:`check_nlerp_speed` (refutation): NLERP does not move at constant speed.
ex-interpolation-piecewise-kink
    :func:`check_piecewise_kink` (refutation): piecewise SLERP is not C^1 at its keys (squad is).
ex-interpolation-omega
    :func:`omega_numbers`, :func:`check_omega` (fresh numbers): the angular velocity ω of q(t) with q̇ = ½ ω q.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import N_, translator
from ._feedback import Feedback, Malformed, StudentError, as_function, as_quaternion, as_returned, as_sympy
from ._feedback import call_many, checker, compare, numeric, prove
from ._plain import Plain, describe, in_words
from ._proof import Derivation, check_derivation, prepare
from ._quaternion import close_up_to_sign, diagnose_quaternion
from ._refute import WrongClaim, check_counterexample
from ._seeded import rng

_ = translator("exercises")

__all__ = ["check_midpoint", "check_midpoint_rotation", "check_coefficients", "check_slerp_function",
           "check_half_weight", "check_long_way", "check_nlerp_speed", "check_piecewise_kink", "omega_numbers",
           "check_omega", "Q0", "Q1"]

Q0 = np.array([1.0, 0.0, 0.0, 0.0])
Q1 = np.array([-0.5, 0.0, 0.0, np.sqrt(3) / 2])
HAND_TOL = 1e-3
PROGRAM_TOL = 1e-9
TIMES = np.linspace(0.0, 1.0, 11)
_RNG_SEED = 1843_10_16


@checker("ex-interpolation-midpoint")
def check_midpoint(answer):
    """Check the SLERP midpoint (t = 1/2) of q0 = 1 and q1 = (-1/2, 0, 0, √3/2), short arc.

    Both ``q`` and ``-q`` are accepted (the same rotation).

    Parameters
    ----------
    answer : array_like, shape (4,)

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_midpoint([np.sqrt(3) / 2, 0, 0, -1 / 2]).correct
    True
    >>> check_midpoint([1 / 2, 0, 0, np.sqrt(3) / 2]).mistake
    'long-arc'
    """
    exercise = "ex-interpolation-midpoint"
    q = as_quaternion(answer)
    expected = qb.slerp(Q0, Q1, 0.5)
    for lerped in (qb.lerp(Q0, Q1, 0.5), qb.lerp(Q0, -Q1, 0.5)):
        if close_up_to_sign(q, lerped, HAND_TOL):
            return Feedback.wrong(exercise, _("This is the LERP midpoint (q0 + q1)/2, not normalized."), mistake="lerp")
    return diagnose_quaternion(
        exercise, q, expected, [("long-arc", qb.slerp(Q0, Q1, 0.5, shortest=False))], HAND_TOL
    )


#: Random (t, θ) at which the numeric checks are made, shape (2, 25).
_POINTS = np.array([np.random.default_rng(_RNG_SEED).uniform(0, 1, 25),
                    np.random.default_rng(_RNG_SEED + 1).uniform(0.1, 3.0, 25)])


def _conditions_hold(a, b):
    import sympy as sp

    t, theta = sp.symbols("t theta", real=True)
    equations = [a + b * sp.cos(theta) - sp.cos(t * theta), b * sp.sin(theta) - sp.sin(t * theta)]
    return all(sp.simplify(sp.expand_trig(e)) == 0 for e in equations)


@checker("ex-interpolation-coefficients")
def check_coefficients(answer):
    """Check coefficients (a, b) with q_t = a q0 + b q1 the point at angle tθ from q0 on the arc.

    With q0 = (1, 0) and q1 = (cos θ, sin θ) in the plane of the arc, the
    answer is right if ``a + b cos θ = cos tθ`` and ``b sin θ = sin tθ``
    identically: q_t is a unit vector at angle tθ from q0 (uniform speed).
    Checked numerically at 25 random (t, θ), then by sympy within the time limit.

    Parameters
    ----------
    answer : tuple (a, b)
        Two sympy expressions in the symbols named ``t`` and ``theta``.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> import sympy as sp
    >>> t, theta = sp.symbols("t theta")
    >>> check_coefficients((sp.sin((1 - t) * theta) / sp.sin(theta), sp.sin(t * theta) / sp.sin(theta))).correct
    True
    >>> check_coefficients((1 - t, t)).mistake
    'lerp'
    """
    import sympy as sp

    exercise = "ex-interpolation-coefficients"
    tree = describe(answer)
    if tree[0] not in ("Tuple", "List") or len(tree) != 3:
        raise Malformed(_("Expected a pair (a, b) of sympy expressions in t and theta; got {got}.").format(
                            got=in_words(tree)))
    t, theta = sp.symbols("t theta", real=True)
    names = {"t": t, "theta": theta}
    pair = []
    for part in tree[1:]:
        expr = as_sympy(Plain(part), names, what=_("a sympy expression in t and theta"))
        if isinstance(expr, sp.MatrixBase):
            raise Malformed(_("Expected two expressions a and b, not matrices."))
        pair.append(expr)
    a, b = pair
    ts, thetas = _POINTS
    values = [np.broadcast_to(numeric(e, {"t": ts, "theta": thetas}), ts.shape) for e in pair]
    cos_t, sin_t = np.cos(ts * thetas), np.sin(ts * thetas)

    def agreement(a_values, b_values):
        return compare(np.concatenate([a_values + b_values * np.cos(thetas), b_values * np.sin(thetas)]),
                       np.concatenate([cos_t, sin_t]))

    verdict = agreement(*values)
    if verdict == "same":
        if a.atoms(sp.Float) or b.atoms(sp.Float):
            how = _("numerically at 25 random (t, θ); your answer has decimal numbers")
        elif prove(_conditions_hold, a, b):
            how = "symbolically"
        else:
            how = _("numerically at 25 random (t, θ); sympy did not finish the proof in the time limit")
        return Feedback.correct_answer(
            exercise,
            _("q_t = a q0 + b q1 is the unit vector at angle tθ from q0, for all t and θ (checked "
              "{how}): SLERP runs along the arc at constant speed.").format(how=how),
        )
    if verdict == "close":
        return Feedback.wrong(exercise, _("These coefficients are close to SLERP's, but not equal to them."),
                              mistake="rounded")
    if compare(values[0], 1 - ts) == "same" and compare(values[1], ts) == "same":
        return Feedback.wrong(exercise, _("These are LERP's coefficients."), mistake="lerp")
    if agreement(values[1], values[0]) == "same":
        return Feedback.wrong(exercise, _("The coefficients of q0 and q1 are swapped."), mistake="swapped")
    return Feedback.wrong(
        exercise,
        _("With these coefficients q_t is not at angle tθ from q0 on the unit circle."),
        _("Write q_t = (cos tθ, sin tθ) in the basis q0 = (1, 0), q1 = (cos θ, sin θ) and solve for a and b."),
    )


def _test_pairs():
    rng = np.random.default_rng(_RNG_SEED)
    keys = rng.normal(size=(12, 4))
    keys /= np.linalg.norm(keys, axis=1, keepdims=True)
    pairs = [(keys[k], keys[k + 1]) for k in range(0, 12, 2)]
    p = qb.from_axis_angle([0, 0, 1], 0.4)
    pairs.append((p, -qb.from_axis_angle([0, 0, 1], 2.0)))  # p · q < 0: the short arc needs -q
    close = [(p, qb.multiply(p, qb.from_axis_angle([1, 0, 0], 1e-9))), (p, p.copy())]
    return pairs, close


def _classify(p, q, got):
    """Name the interpolation `got` (values at TIMES) follows, if it is a known slip."""
    candidates = [
        ("swapped", qb.slerp(q, p, TIMES)),
        ("long-arc", qb.slerp(p, q, TIMES, shortest=False)),
        ("nlerp", qb.nlerp(p, q, TIMES)),
        ("nlerp", qb.nlerp(p, q, TIMES, shortest=False)),
        ("lerp", qb.lerp(p, q, TIMES)),
        ("lerp", qb.lerp(p, np.sign(p @ q) * q, TIMES)),
    ]
    for code, values in candidates:
        if np.allclose(got, values, atol=1e-6):
            return code
    return None


@checker("ex-interpolation-slerp-function")
def check_slerp_function(answer):
    """Check a function ``slerp(p, q, t)`` against the properties of SLERP.

    On seeded random pairs of unit quaternions (one with ``p · q < 0``) and
    ``t = 0, 0.1, ..., 1`` the values must have unit norm, start at p and end
    at q (or -q on the short arc), keep the angle from p equal to ``t θ``
    (uniform speed) with ``θ ≤ π/2`` (short arc), and so agree with
    :func:`quatbook.slerp`. Then it must also work for (nearly) equal p and q.

    Parameters
    ----------
    answer : callable
        ``slerp(p, q, t)`` with p, q numpy arrays of shape (4,) and t a float.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> check_slerp_function(qb.slerp).correct
    True
    >>> check_slerp_function(qb.nlerp).mistake
    'nlerp'
    """
    exercise = "ex-interpolation-slerp-function"
    function = as_function(answer, what=_("a function slerp(p, q, t)"))
    pairs, close = _test_pairs()

    def values(p, q):
        results = call_many(function, [(p, q, float(t)) for t in TIMES])
        return np.array([
            as_returned(value, (4,), _("a quaternion (w, x, y, z)"),
                        _("For p = {p}, q = {q}, t = {t:.1f}").format(
                            p=p.round(4).tolist(), q=q.round(4).tolist(), t=t))
            for t, value in zip(TIMES, results)
        ])

    for p, q in pairs:
        got = values(p, q)
        expected = qb.slerp(p, q, TIMES)
        if np.allclose(got, expected, atol=PROGRAM_TOL):
            continue
        shown = _("p = {p}, q = {q}").format(p=p.round(4).tolist(), q=q.round(4).tolist())
        code = _classify(p, q, got)
        if code:
            return Feedback.wrong(exercise, _("For {shown} your function follows another curve.").format(shown=shown), mistake=code)
        norms = np.linalg.norm(got, axis=1)
        if not np.allclose(norms, 1, atol=1e-6):
            return Feedback.wrong(exercise, _("For {shown} the norms of your values range over [{min:.4g}, "
                                              "{max:.4g}].").format(shown=shown, min=norms.min(), max=norms.max()), mistake="non-unit")
        if not np.allclose(got[0], p, atol=1e-6):
            return Feedback.wrong(exercise, _("For {shown} your value at t = 0 is not p.").format(shown=shown),
                                  _("At t = 0 the interpolation must start at p."))
        end = q if p @ q >= 0 else -q
        if not np.allclose(got[-1], end, atol=1e-6):
            return Feedback.wrong(exercise, _("For {shown} your value at t = 1 is not q (or -q on the short arc).").format(
                                                shown=shown),
                                  _("At t = 1 the interpolation must arrive at q (or at -q, if you flipped it)."))
        return Feedback.wrong(
            exercise,
            _("For {shown} your values have unit norm and the right ends, but the angle from p does "
              "not grow as t θ.").format(shown=shown),
            _("Use the lecture's formula (3): sin((1 - t)θ)/sin θ · p + sin(tθ)/sin θ · q, with θ = "
              "arccos(p · q)."),
        )
    for p, q in close:
        try:
            got = values(p, q)
        except StudentError as error:
            return Feedback.wrong(exercise, str(error), mistake="near-zero-angle")
        if not np.allclose(got, qb.slerp(p, q, TIMES), atol=1e-6):
            return Feedback.wrong(exercise, _("For p = q (or nearly) your values leave p."), mistake="near-zero-angle")
    return Feedback.correct_answer(
        exercise,
        _("On {count} pairs and {size} times each your function has unit norm, the right ends, uniform "
          "angle and takes the short arc; it also handles p = q.").format(count=len(pairs), size=TIMES.size),
    )


@checker("ex-interpolation-midpoint")
def check_midpoint_rotation(answer):
    """Check an axis-angle pair for the rotation of the SLERP midpoint of ex-interpolation-midpoint.

    Examples
    --------
    >>> check_midpoint_rotation(([0, 0, 1], -np.pi / 3)).correct
    True
    >>> check_midpoint_rotation(([0, 0, 1], np.pi / 3)).correct
    False
    """
    from .rotation import _axis_angle_verdict

    return _axis_angle_verdict("ex-interpolation-midpoint", answer, qb.slerp(Q0, Q1, 0.5))


def _theta_env():
    import sympy as sp

    return {r"\theta": sp.Symbol("theta")}


HALF_WEIGHT = Derivation("ex-interpolation-half-weight", _theta_env, r"\frac{\sin(\theta/2)}{\sin\theta}",
                         r"\frac{1}{2\cos(\theta/2)}", method="trig substitution")


@checker("ex-interpolation-half-weight", prepare=prepare)
def check_half_weight(answer):
    r"""Check a derivation of ``sin(θ/2)/sin θ = 1/(2 cos(θ/2))`` (a list of TeX lines; trig substitution).

    Examples
    --------
    >>> check_half_weight([r"\frac{\sin(\theta/2)}{\sin\theta}",
    ...     r"\frac{\sin(\theta/2)}{2\sin(\theta/2)\cos(\theta/2)}", r"\frac{1}{2\cos(\theta/2)}"]).correct
    True
    """
    return check_derivation(HALF_WEIGHT, answer)


def _same_rotation(p, q):
    return abs(abs(float(p @ q)) - 1) < 1e-12


def _long_way_sides(q0, q1):
    travelled = 2 * np.arccos(np.clip(q0 @ q1, -1, 1))  # the formula without the sign test follows this arc
    shortest = 2 * np.arccos(np.clip(abs(q0 @ q1), -1, 1))
    return travelled, shortest


LONG_WAY = WrongClaim(
    "ex-interpolation-long-way", (("q0", "unit quaternion"), ("q1", "unit quaternion")), _long_way_sides,
    N_("q0 · q1 ≥ 0"), check=lambda q0, q1: _("q0 and q1 give the same rotation (q1 = ±q0), where sin θ = 0 or there "
                                              "is nothing to interpolate.") if _same_rotation(q0, q1) else None)


@checker("ex-interpolation-long-way")
def check_long_way(answer):
    """Check a counterexample (q0, q1) to "SLERP without the sign test turns the shortest way".

    Examples
    --------
    >>> check_long_way(([1, 0, 0, 0], [-0.5, 0, 0, np.sqrt(3) / 2])).correct
    True
    >>> check_long_way(([1, 0, 0, 0], [0.5, 0, 0, np.sqrt(3) / 2])).correct
    False
    """
    return check_counterexample(LONG_WAY, answer)


def _nlerp_sides(q0, q1, t):
    theta = np.arccos(np.clip(abs(q0 @ q1), -1, 1))
    q_t = qb.nlerp(q0, q1, t)
    return np.arccos(np.clip(q0 @ q_t, -1, 1)), t * theta


NLERP_SPEED = WrongClaim(
    "ex-interpolation-nlerp-speed", (("q0", "unit quaternion"), ("q1", "unit quaternion"), ("t", "parameter")),
    _nlerp_sides, N_("t is 0, 1/2 or 1, or q1 = ±q0 (NLERP halves the arc exactly, by symmetry)"),
    check=lambda q0, q1, t: _("q1 = -q0: NLERP is undefined there.") if abs(q0 @ q1 + 1) < 1e-12 else None)


@checker("ex-interpolation-nlerp-speed")
def check_nlerp_speed(answer):
    """Check a counterexample (q0, q1, t) to "the angle from q0 to NLERP(q0, q1, t) is t θ".

    Examples
    --------
    >>> check_nlerp_speed(([1, 0, 0, 0], [0, 0, 0, 1], 0.25)).correct
    True
    >>> check_nlerp_speed(([1, 0, 0, 0], [0, 0, 0, 1], 0.5)).correct
    False
    """
    return check_counterexample(NLERP_SPEED, answer)


def _segment_velocity(p, q):
    """The body velocity q̄(t) q̇(t) of the short-arc SLERP from p to q (constant along the segment)."""
    if p @ q < 0:
        q = -q
    return qb.vector(qb.log(qb.multiply(qb.conjugate(p), q)))


def _kink_sides(q0, q1, q2):
    return _segment_velocity(q0, q1), _segment_velocity(q1, q2)


PIECEWISE_KINK = WrongClaim(
    "ex-interpolation-piecewise-kink",
    (("q0", "unit quaternion"), ("q1", "unit quaternion"), ("q2", "unit quaternion")), _kink_sides,
    N_("q̄0 q1 = ±q̄1 q2: the three keys are equally spaced on one great circle"))


@checker("ex-interpolation-piecewise-kink")
def check_piecewise_kink(answer):
    """Check three keys (q0, q1, q2) at which piecewise SLERP's velocity jumps at q1.

    The velocity compared is the body velocity ``q̄ q̇`` (the same for q and -q) at the
    end of the first segment and at the start of the second.

    Examples
    --------
    >>> check_piecewise_kink(([1, 0, 0, 0], [1, 1, 0, 0], [1, 1, 1, 0])).correct
    True
    >>> check_piecewise_kink(([1, 0, 0, 0], [1, 1, 0, 0], [0, 1, 0, 0])).correct
    False
    """
    return check_counterexample(PIECEWISE_KINK, answer)


def omega_numbers(seed=0):
    """The data of ex-interpolation-omega for `seed`: the end key q1 = p/‖p‖ of q(t) = SLERP(1, q1, t).

    Examples
    --------
    >>> int(omega_numbers(0)["p"] @ omega_numbers(0)["p"]) in (4, 9)
    True
    """
    from .rotation import _ROTORS

    gen = rng("ex-interpolation-omega", seed)
    p = _ROTORS[int(gen.integers(len(_ROTORS)))].copy()
    if gen.integers(2):
        p = -p  # half of the seeds need the sign test
    return {"p": p}


@checker("ex-interpolation-omega")
def check_omega(answer, seed=0):
    """Check the angular velocity ω (world frame, rad per unit t) with q̇ = ½ ω q for q(t) = SLERP(1, q1, t).

    Examples
    --------
    >>> q1 = omega_numbers(3)["p"] / np.linalg.norm(omega_numbers(3)["p"])
    >>> check_omega(2 * qb.vector(qb.log(q1 if q1[0] >= 0 else -q1)), 3).correct
    True
    >>> check_omega(qb.vector(qb.log(q1 if q1[0] >= 0 else -q1)), 3).message
    'This is half of ω.'
    """
    exercise = "ex-interpolation-omega"
    p = omega_numbers(seed)["p"]
    q1 = p / np.linalg.norm(p)
    short = q1 if q1[0] >= 0 else -q1
    omega = 2 * qb.vector(qb.log(short))
    from ._feedback import as_vector

    got = as_vector(answer, what=_("an angular velocity (x, y, z)"), allow_pure_quaternion=False)
    if np.allclose(got, omega, atol=HAND_TOL):
        return Feedback.correct_answer(exercise, _("ω = {omega}: q(t) turns about ω/|ω| at |ω| = {norm:.6g} rad per "
                                                   "unit of t.").format(
                                                     omega=np.round(omega, 6).tolist(), norm=np.linalg.norm(omega)))
    if np.allclose(got, omega / 2, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("This is half of ω."),
                              _("q̇ = (log q1) q and q̇ = ½ ω q give ω = 2 log q1: the factor ½ is on "
                                "the side of ω."))
    if q1[0] < 0 and np.allclose(got, 2 * qb.vector(qb.log(q1)), atol=HAND_TOL):
        return Feedback.wrong(exercise, _("This is the angular velocity of the long way round."), mistake="long-arc")
    if np.allclose(got, -omega, atol=HAND_TOL):
        return Feedback.wrong(exercise, _("This turns the other way."), mistake="inverse")
    return Feedback.wrong(exercise, _("This is not the angular velocity of q(t)."),
                          _("q(t) = q1^t = exp(t log q1) (short arc), so q̇ = (log q1) q; compare with ½ ω q."))
