"""Interpolation of rotations: LERP, NLERP, SLERP, piecewise SLERP and a C1 spline (squad).

Conventions (the same in every module of :mod:`quatbook`): a quaternion is a
float array of shape ``(..., 4)``, scalar-first ``(w, x, y, z)`` (the
lecture's ``q = (s, v)``); leading dimensions broadcast like numpy; Hamilton's
product; active rotations ``v -> q v q̄``.

Two-key interpolants take ``(p, q, t)``; the leading shapes of `p`, `q` and the
shape of `t` broadcast, so one pair with ``t`` of shape ``(m,)`` gives ``(m, 4)``,
``n`` pairs with ``t`` of shape ``(n,)`` give ``(n, 4)``, and ``p[:, None]`` with
``t`` of shape ``(m,)`` gives a grid ``(n, m, 4)``.

Many-key interpolants take ``keys`` of shape ``(n, 4)`` with knots at
``t = 0, 1, ..., n - 1`` and ``t`` of any shape in ``[0, n - 1]``; they return
``t.shape + (4,)``. Consecutive keys are first replaced by ``±`` themselves so
that each is in the hemisphere of the previous one (``keys[i]·keys[i+1] >= 0``):
every segment then takes the short way, as the lecture prescribes.

Continuity: :func:`piecewise_slerp` (the lecture's "lomená sférická čára") is
continuous but its velocity jumps at the knots (C0). :func:`spline` is Shoemake's
squad with the tangents of Dam, Koch and Lillholm (Dam, Koch and Lillholm 1998): it passes through the
keys and its first derivative is continuous across the knots (C1); the second
derivative jumps.

References
----------
- K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985.
- E. B. Dam, M. Koch, M. Lillholm, "Quaternions, interpolation and
  animation", Technical Report DIKU-TR-98/5, University of Copenhagen, 1998.
"""

from __future__ import annotations

import numpy as np

from ._validation import as_float_array, as_quaternion, blockwise, broadcast_leading
from .algebra import _unit_rows, exp, log, multiply
from .rotation import _unit

__all__ = ["lerp", "nlerp", "slerp", "piecewise_slerp", "spline", "ANTIPODAL_TOLERANCE"]

#: With ``shortest=False``, :func:`slerp` refuses keys with ``‖p + q‖`` below
#: this: the great circle through antipodal points is not unique.
ANTIPODAL_TOLERANCE = 1e-12


def _pair(p, q, t, unit: bool):
    p = as_quaternion(p, "p")
    q = as_quaternion(q, "q")
    t = as_float_array(t, "t")
    lead = broadcast_leading([("p", p.shape[:-1]), ("q", q.shape[:-1]), ("t", t.shape)])
    if unit:
        p, q = _unit(p, "p"), _unit(q, "q")
    return p, q, t, lead


def lerp(p, q, t) -> np.ndarray:
    """Linear interpolation ``(1 - t) p + t q`` (the lecture's LERP; not unit).

    ``lerp(p, q, 0) == p`` and ``lerp(p, q, 1) == q`` exactly. The result is in
    general not a unit quaternion; it stands for the rotation of its
    normalisation (see :func:`nlerp`). No sign flip is made.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Quaternions ``(w, x, y, z)``.
    t : array_like
        Parameters; the shape of `t` broadcasts with the leading shapes of `p`, `q`.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Leading shape ``broadcast(p.shape[:-1], q.shape[:-1], t.shape)``.

    Raises
    ------
    ValueError
        If the shapes are wrong or do not broadcast, or a value is not finite.

    Examples
    --------
    >>> lerp([1, 0, 0, 0], [0, 0, 0, 1], [0, 0.5, 1])
    array([[1. , 0. , 0. , 0. ],
           [0.5, 0. , 0. , 0.5],
           [0. , 0. , 0. , 1. ]])
    """
    p, q, t, _ = _pair(p, q, t, unit=False)
    t = t[..., None]
    return (1 - t) * p + t * q


def nlerp(p, q, t, shortest=True) -> np.ndarray:
    """Normalised linear interpolation ``normalize((1 - t) p + t q)``.

    Traces the same rotations as :func:`slerp`, but not at a constant rate
    (lecture: "SLERP a LERP probíhá stejné polohy"). With ``shortest=True``
    (the default) `q` is first replaced by `-q` where ``p·q < 0``, so the
    interpolation takes the short way.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Nonzero quaternions; they are normalised first.
    t : array_like
        Parameters; broadcast with the leading shapes of `p`, `q`.
    shortest : bool, optional
        Take the short arc (default True).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        If the shapes are wrong, or the interpolant passes through 0 (antipodal
        keys with ``shortest=False``).

    Examples
    --------
    >>> nlerp([1, 0, 0, 0], [0, 0, 0, 1], 0.5)
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> nlerp([1, 0, 0, 0], [-1, 0, 0, 1e-9], 0.5).round(6) + 0.0
    array([1., 0., 0., 0.])
    """
    p, q, t, _ = _pair(p, q, t, unit=True)
    if shortest:
        q = np.where((np.einsum("...i,...i->...", p, q) < 0)[..., None], -q, q)
    t = t[..., None]
    from .algebra import _normalize

    return _normalize((1 - t) * p + t * q, "lerp(p, q, t)")


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2] + a[:, 3] * b[:, 3]


def _slerp_kernel(p, q, t, shortest, out):
    if shortest:
        q = q * np.where(_dot(p, q) < 0, -1.0, 1.0)[:, None]
    d, s = p - q, p + q
    # θ, the angle between p and q in R^4, accurate also when it is tiny.
    theta = 2.0 * np.arctan2(np.sqrt(_dot(d, d)), np.sqrt(_dot(s, s)))
    # sin((1 - t)θ) / sin θ and sin(tθ) / sin θ; their limits 1 - t and t at θ = 0.
    # At t = 0 and t = 1 they are exactly 1 and 0 (or 0 and 1).
    u = 1.0 - t
    sin_theta = np.sin(theta)
    moving = sin_theta != 0
    c0 = np.divide(np.sin(u * theta), sin_theta, out=u.copy(), where=moving)
    c1 = np.divide(np.sin(t * theta), sin_theta, out=t.copy(), where=moving)
    np.add(c0[:, None] * p, c1[:, None] * q, out=out)


def _slerp(p, q, t, shortest, lead):
    """Slerp of validated nonzero quaternions; `lead` is the broadcast leading shape.

    The keys are made unit block by block inside the kernel (unit keys pass
    through unchanged), except with ``shortest=False``, where the antipodal
    check needs them unit first.
    """
    if not shortest:
        p, q = _unit(p, "p"), _unit(q, "q")
        gap = np.sqrt(np.einsum("...i,...i->...", p + q, p + q))
        near = gap < ANTIPODAL_TOLERANCE
        if near.any():
            index = tuple(int(i) for i in np.argwhere(np.broadcast_to(near, gap.shape))[0])
            where = f" at index {index}" if index else ""
            raise ValueError(
                "Expected `p` and `q` not to be antipodal when shortest=False (the great "
                f"circle through them is not unique), got p = -q{where}."
            )
    def kernel(start, a, b, c, out):
        a = _unit_rows(a, start, lead, "p")
        b = _unit_rows(b, start, lead, "q")
        _slerp_kernel(a, b, c, shortest, out)

    return blockwise(kernel, [p, q, t], [(4,), (4,), ()], (4,), lead, pass_start=True, pass_out=True)


def slerp(p, q, t, shortest=True) -> np.ndarray:
    """Spherical linear interpolation from `p` (t = 0) to `q` (t = 1), at constant speed.

    ``slerp(p, q, t) == sin((1 - t)θ)/sin θ · p + sin(tθ)/sin θ · q``, the
    lecture's formula (3), with ``θ`` the angle between `p` and `q` in R^4: the
    uniform parametrisation of the great-circle arc from `p` to `q`, equal to
    ``p (p̄ q)^t``. **Takes the short arc** when ``shortest=True`` (the
    default): where ``p·q < 0``, `q` is replaced by `-q` (the same rotation),
    so ``θ <= π/2`` and the rotation angle changes by at most π; with
    ``shortest=False`` it follows the arc to `q` as given, which for ``p·q < 0``
    is the long way round.

    The key points are hit exactly: ``slerp(p, q, 0) == p`` and
    ``slerp(p, q, 1) == q`` (``-q`` if it was flipped), bit for bit, for unit
    keys. As ``θ -> 0`` the coefficients tend continuously to ``1 - t`` and ``t``
    (no division by ~0). The results have unit norm to within a few ulp. The
    arguments are not modified. Non-unit keys are normalised first.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Nonzero quaternions ``(w, x, y, z)``.
    t : array_like
        Parameters, usually in [0, 1]; the shape of `t` broadcasts with the
        leading shapes of `p` and `q`.
    shortest : bool, optional
        Take the short arc (default True).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Unit quaternions; leading shape ``broadcast(p.shape[:-1], q.shape[:-1], t.shape)``.

    Raises
    ------
    ValueError
        If shapes are wrong or do not broadcast, a value is not finite, a key is
        zero, or ``shortest=False`` and ``p = -q`` (no unique great circle).

    Examples
    --------
    >>> p, q = [1, 0, 0, 0], [0, 0, 0, 1]
    >>> slerp(p, q, [0, 0.5, 1])
    array([[1.        , 0.        , 0.        , 0.        ],
           [0.70710678, 0.        , 0.        , 0.70710678],
           [0.        , 0.        , 0.        , 1.        ]])
    >>> slerp(p, [-1, 0, 0, 0], 0.5)  # -1 is the identity rotation: stay put
    array([1., 0., 0., 0.])
    """
    p, q, t, lead = _pair(p, q, t, unit=False)
    return _slerp(p, q, t, bool(shortest), lead)


def _as_keys(keys) -> np.ndarray:
    k = as_quaternion(keys, "keys")
    if k.ndim != 2 or k.shape[0] < 2:
        raise ValueError(f"Expected `keys` to have shape (n, 4) with n >= 2, got {k.shape}.")
    k = _unit(k, "keys")
    # Put each key in the hemisphere of the previous one: signs flip cumulatively.
    flips = np.einsum("ij,ij->i", k[:-1], k[1:]) < 0
    sign = np.concatenate([[1.0], np.where(np.cumsum(flips) % 2 == 1, -1.0, 1.0)])
    return k * sign[:, None]


def _as_knot_times(t, n: int):
    t = as_float_array(t, "t")
    if t.size and (t.min() < 0 or t.max() > n - 1):
        raise ValueError(
            f"Expected `t` to lie in [0, {n - 1}] (the knots 0, 1, ..., n - 1 of the keys), "
            f"got values from {t.min():g} to {t.max():g}."
        )
    segment = np.minimum(np.floor(t).astype(np.intp), n - 2)
    return t, segment, t - segment


def piecewise_slerp(keys, t) -> np.ndarray:
    """Slerp between consecutive keys: a broken great-circle line through them (C0).

    ``piecewise_slerp(keys, t) == slerp(keys[i], keys[i + 1], t - i)`` for
    ``i <= t <= i + 1``, after each key has been put in the hemisphere of the
    previous one. Continuous and through every key (up to sign), but the
    angular velocity jumps at the knots: it is **not** C1 (see :func:`spline`).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Nonzero quaternions, ``n >= 2``, at knots ``t = 0, 1, ..., n - 1``.
    t : array_like
        Times in ``[0, n - 1]``, any shape.

    Returns
    -------
    numpy.ndarray, shape t.shape + (4,)
        Unit quaternions.

    Raises
    ------
    ValueError
        If `keys` is not (n, 4) with n >= 2, or `t` leaves ``[0, n - 1]``.

    Examples
    --------
    >>> keys = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 0]]
    >>> piecewise_slerp(keys, [0.5, 1, 2])
    array([[0.70710678, 0.70710678, 0.        , 0.        ],
           [0.        , 1.        , 0.        , 0.        ],
           [0.        , 0.70710678, 0.70710678, 0.        ]])
    """
    k = _as_keys(keys)
    t, segment, u = _as_knot_times(t, len(k))
    return _slerp(k[segment], k[segment + 1], u, False, t.shape)


def _squad_controls(k: np.ndarray) -> np.ndarray:
    """Shoemake's inner control points s_i = q_i exp(-(log(q̄_i q_{i+1}) + log(q̄_i q_{i-1})) / 4)."""
    s = k.copy()
    if len(k) > 2:
        mid = k[1:-1]
        bar = mid * np.array([1.0, -1.0, -1.0, -1.0])
        tangent = log(multiply(bar, k[2:])) + log(multiply(bar, k[:-2]))
        s[1:-1] = multiply(mid, exp(-0.25 * tangent))
    return s


def spline(keys, t) -> np.ndarray:
    """C1 spherical spline through the keys (squad), knots at ``t = 0, 1, ..., n - 1``.

    On ``[i, i + 1]`` with ``h = t - i``:
    ``spline(keys, t) == slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 - h))``
    with Shoemake's inner points
    ``s_i = q_i exp(-(log(q̄_i q_{i+1}) + log(q̄_i q_{i-1})) / 4)`` (and
    ``s_0 = q_0``, ``s_{n-1} = q_{n-1}``). It passes through every key (up to
    sign) and its first derivative is continuous across the knots (C1);
    the second derivative is not. For two keys it is :func:`slerp`.

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Nonzero quaternions, ``n >= 2``; consecutive keys are put in the same
        hemisphere first.
    t : array_like
        Times in ``[0, n - 1]``, any shape.

    Returns
    -------
    numpy.ndarray, shape t.shape + (4,)
        Unit quaternions.

    Raises
    ------
    ValueError
        If `keys` is not (n, 4) with n >= 2, or `t` leaves ``[0, n - 1]``.

    Examples
    --------
    >>> keys = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 0]]
    >>> spline(keys, [0, 1, 2])
    array([[1.        , 0.        , 0.        , 0.        ],
           [0.        , 1.        , 0.        , 0.        ],
           [0.        , 0.70710678, 0.70710678, 0.        ]])
    >>> spline(keys[:2], 0.5)
    array([0.70710678, 0.70710678, 0.        , 0.        ])
    """
    k = _as_keys(keys)
    t, i, h = _as_knot_times(t, len(k))
    s = _squad_controls(k)
    lead = t.shape
    outer = _slerp(k[i], k[i + 1], h, False, lead)
    inner = _slerp(s[i], s[i + 1], h, False, lead)
    return _slerp(outer, inner, 2.0 * h * (1.0 - h), False, lead)
