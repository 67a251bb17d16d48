"""The Hopf fibration S^3 -> S^2 and stereographic projection of S^3 to R^3.

Conventions (the same in every module of :mod:`quatbook`): a quaternion is a
float array of shape ``(..., 4)``, scalar-first ``(w, x, y, z)`` (the
lecture's ``q = (s, v)``); points of R^3 and S^2 have shape ``(..., 3)``;
leading dimensions broadcast like numpy; Hamilton's product; active rotations
``v -> q v q̄``.

The Hopf map used here is ``h(q) = q i q̄``: a unit quaternion goes to the
image of the first basis vector ``e_x = (1, 0, 0)`` under its rotation,
``hopf(q) == rotate(q, [1, 0, 0])``. The unit quaternions over one point of
S^2 form a great circle of S^3 (a fibre), ``{q0 (cos t, sin t, 0, 0)}``, since
``(cos t + i sin t)`` commutes with ``i`` (lecture: "Hopfova fibrace
S^3 -> S^2, kde fíbry jsou ≃ S^1").

Stereographic projection is taken **from the pole -1 = (-1, 0, 0, 0)** onto the
hyperplane ``w = 0``: ``stereographic(q) = v / (1 + w)``. The identity goes to
the origin, rotations by π (``w = 0``) to the unit sphere, and ``-1`` to
infinity; a fibre through ``-1`` becomes a straight line.

References
----------
- H. Hopf, "Über die Abbildungen der dreidimensionalen Sphäre auf die
  Kugelfläche", Mathematische Annalen 104, 1931.
- D. W. Lyons, "An elementary introduction to the Hopf fibration",
  Mathematics Magazine 76(2), 2003.
"""

from __future__ import annotations

import numpy as np

from ._validation import as_float_array, as_quaternion, as_vector, require_nonzero
from .algebra import _norm, _normalize
from .rotation import _unit

__all__ = ["hopf", "hopf_fiber", "stereographic", "inverse_stereographic", "POLE"]

#: The pole of the stereographic projection, the quaternion -1.
POLE = np.array([-1.0, 0.0, 0.0, 0.0])
POLE.setflags(write=False)


def hopf(q) -> np.ndarray:
    """Hopf map ``h(q) = q i q̄``, from unit quaternions (S^3) to the unit sphere S^2.

    ``hopf(q) == rotate(q, [1, 0, 0])``; explicitly, for a unit
    ``q = (w, x, y, z)``,
    ``hopf(q) == (w² + x² - y² - z², 2(xy + wz), 2(xz - wy))``. Constant on the
    fibres: ``hopf(q) == hopf(multiply(q, (cos t, sin t, 0, 0)))``. A non-unit
    nonzero `q` is normalised first.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Nonzero quaternions ``(w, x, y, z)``.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Points of S^2.

    Raises
    ------
    ValueError
        If `q` has the wrong shape, is not finite, or contains the zero quaternion.

    Examples
    --------
    >>> hopf([1, 0, 0, 0])
    array([1., 0., 0.])
    >>> hopf([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]).round(12) + 0.0
    array([0., 1., 0.])
    """
    q = _unit(as_quaternion(q))
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    out = np.empty(q.shape[:-1] + (3,))
    out[..., 0] = (w * w + x * x) - (y * y + z * z)
    out[..., 1] = 2 * (x * y + w * z)
    out[..., 2] = 2 * (x * z - w * y)
    return out


def _section(p: np.ndarray) -> np.ndarray:
    """A unit quaternion q0 with hopf(q0) == p, for unit points p (..., 3)."""
    a, b, c = p[..., 0], p[..., 1], p[..., 2]
    q0 = np.empty(p.shape[:-1] + (4,))
    east = a >= 0
    # a >= 0: the shortest rotation taking e_x to p, (1 + a, 0, -c, b) normalised.
    # a < 0: that rotation for -e_x -> p, composed with k (which takes e_x to -e_x),
    # (b, c, 0, 1 - a) normalised. Each is well conditioned on its half.
    q0[..., 0] = np.where(east, 1 + a, b)
    q0[..., 1] = np.where(east, 0.0, c)
    q0[..., 2] = np.where(east, -c, 0.0)
    q0[..., 3] = np.where(east, b, 1 - a)
    return _normalize(q0)


def hopf_fiber(point, t) -> np.ndarray:
    """Points of the Hopf fibre (a great circle of S^3) over a point of S^2.

    ``hopf(hopf_fiber(p, t)) == p`` for every `t`; the fibre is
    ``q0 (cos t, sin t, 0, 0)`` for a fixed ``q0`` with ``hopf(q0) == p``, so
    ``t`` in ``[0, 2π)`` runs once round the circle (``t`` and ``t + π`` give
    ``±q``, the same rotation). ``q0`` is the shortest rotation taking ``e_x`` to
    `p` when ``p_x >= 0``, and ``(shortest rotation -e_x -> p) · k`` otherwise.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        Nonzero points; they are normalised onto S^2.
    t : array_like
        Angles along the fibre, any shape.

    Returns
    -------
    numpy.ndarray, shape point.shape[:-1] + t.shape + (4,)
        Unit quaternions.

    Raises
    ------
    ValueError
        If `point` has the wrong shape or contains the zero vector, or a value is
        not finite.

    Examples
    --------
    >>> hopf_fiber([1, 0, 0], [0, np.pi / 2]).round(12) + 0.0
    array([[1., 0., 0., 0.],
           [0., 1., 0., 0.]])
    >>> hopf_fiber([[1, 0, 0], [0, 0, 1]], np.linspace(0, np.pi, 5)).shape
    (2, 5, 4)
    """
    p = as_vector(point, "point")
    t = as_float_array(t, "t")
    n = _norm(p)
    require_nonzero(n, "point", "vector")
    q0 = _section(p / n[..., None])
    q0 = q0.reshape(q0.shape[:-1] + (1,) * t.ndim + (4,))
    w, x, y, z = q0[..., 0], q0[..., 1], q0[..., 2], q0[..., 3]
    c, s = np.cos(t), np.sin(t)
    out = np.empty(p.shape[:-1] + t.shape + (4,))
    # q0 (c, s, 0, 0), the Hamilton product written out.
    out[..., 0] = w * c - x * s
    out[..., 1] = w * s + x * c
    out[..., 2] = y * c + z * s
    out[..., 3] = z * c - y * s
    return out


def stereographic(q) -> np.ndarray:
    """Stereographic projection of S^3 minus the pole -1 onto R^3: ``v / (1 + w)``.

    Projects from ``-1 = (-1, 0, 0, 0)`` onto the hyperplane ``w = 0``;
    ``inverse_stereographic(stereographic(q)) == q`` for unit `q`. Computed as
    ``v / (1 + w)`` for ``w >= 0`` and as the equal ``v (1 - w) / ‖v‖²`` for
    ``w < 0``, which does not lose digits near the pole. Non-unit `q` are
    normalised first.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Nonzero quaternions other than negative reals (the pole).

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Points of R^3.

    Raises
    ------
    ValueError
        If `q` is zero, or (after normalisation) the pole ``-1``.

    Examples
    --------
    >>> stereographic([1, 0, 0, 0])
    array([0., 0., 0.])
    >>> stereographic([0, 0, 1, 0])
    array([0., 1., 0.])
    >>> stereographic([-1, 0, 0, 0])
    Traceback (most recent call last):
        ...
    ValueError: Expected `q` not to be the pole (-1, 0, 0, 0) of the projection, got it.
    """
    q = _unit(as_quaternion(q))
    w, v = q[..., 0], q[..., 1:]
    r2 = np.einsum("...i,...i->...", v, v)
    pole = (w < 0) & (r2 == 0)
    if pole.any():
        index = tuple(int(i) for i in np.argwhere(pole)[0])
        where = f" at index {index}" if index else ""
        raise ValueError(
            f"Expected `q` not to be the pole (-1, 0, 0, 0) of the projection, got it{where}."
        )
    north = w >= 0
    denominator_north = np.where(north, 1 + w, 1.0)
    factor = np.where(north, 1 / denominator_north, (1 - w) / np.where(north, 1.0, r2))
    return factor[..., None] * v


def inverse_stereographic(x) -> np.ndarray:
    """Inverse stereographic projection R^3 -> S^3 minus the pole -1.

    ``inverse_stereographic(x) == ((1 - ‖x‖²) / (1 + ‖x‖²), 2x / (1 + ‖x‖²))`` and
    ``stereographic(inverse_stereographic(x)) == x``. Written in ``1 / ‖x‖`` for
    ``‖x‖ > 1``, so large points do not overflow (they approach the pole).

    Parameters
    ----------
    x : array_like, shape (..., 3)
        Points of R^3.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Unit quaternions.

    Examples
    --------
    >>> inverse_stereographic([0, 0, 0])
    array([1., 0., 0., 0.])
    >>> inverse_stereographic([0, 1, 0])
    array([0., 0., 1., 0.])
    >>> inverse_stereographic([1e300, 0, 0])
    array([-1.e+00,  2.e-300,  0.e+00,  0.e+00])
    """
    x = as_vector(x, "x")
    r = _norm(x)
    inside = r <= 1
    # For r > 1 use u = 1/r: (1 - r²)/(1 + r²) = (u² - 1)/(u² + 1), 2x/(1 + r²) = 2(x/r) u/(u² + 1).
    r_in = np.where(inside, r, 0.0)
    u = np.where(inside, 1.0, 1 / np.where(inside, 1.0, r))
    out = np.empty(x.shape[:-1] + (4,))
    w_in = (1 - r_in * r_in) / (1 + r_in * r_in)
    w_out = (u * u - 1) / (u * u + 1)
    out[..., 0] = np.where(inside, w_in, w_out)
    scale_in = (2 / (1 + r_in * r_in))[..., None] * x
    scale_out = (u[..., None] * x) * (2 * u / (u * u + 1))[..., None]
    out[..., 1:] = np.where(inside[..., None], scale_in, scale_out)
    return out
