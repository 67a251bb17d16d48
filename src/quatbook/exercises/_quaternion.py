"""Comparing a student's quaternion with the expected one, naming the mistake.

Quaternions are numpy arrays ``(w, x, y, z)``, scalar first. Rotation math
comes from the numeric core (:mod:`quatbook`); this module only compares.
"""

from __future__ import annotations

import numpy as np

import quatbook as qb

from ..i18n import translator
from ._feedback import Feedback, near_miss

_ = translator("exercises")

__all__ = ["close_up_to_sign", "axis_angle_variants", "diagnose_quaternion"]


def close_up_to_sign(p, q, tol):
    """Whether ``p == q`` or ``p == -q`` within `tol` (Euclidean distance in R^4).

    Examples
    --------
    >>> close_up_to_sign(np.array([0.0, 0, 0, 1]), np.array([0.0, 0, 0, -1]), 1e-9)
    True
    """
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    return bool(min(np.linalg.norm(p - q), np.linalg.norm(p + q)) <= tol)


def _norm(q):
    """The norm without overflow or underflow (a student may type 1e200 or 1e-200)."""
    scale = np.max(np.abs(q))
    return 0.0 if scale == 0 else float(scale * np.linalg.norm(q / scale))


def axis_angle_variants(axis, angle):
    """The quaternions a student gets from the typical slips for the rotation (axis, angle).

    Returns
    -------
    list of (str, numpy.ndarray)
        Pairs ``(mistake code, quaternion)``: the half angle forgotten, halved
        twice, degrees taken for radians, the inverse rotation.

    Examples
    --------
    >>> codes = [code for code, _ in axis_angle_variants([0, 0, 1], np.pi / 2)]
    >>> codes
    ['half-angle', 'double-angle', 'degrees', 'degrees', 'inverse']
    """
    axis = np.asarray(axis, dtype=float)
    degrees = np.degrees(angle)
    return [
        ("half-angle", qb.from_axis_angle(axis, 2 * angle)),
        ("double-angle", qb.from_axis_angle(axis, angle / 2)),
        ("degrees", qb.from_axis_angle(axis, degrees)),
        ("degrees", qb.from_axis_angle(axis, 2 * degrees)),
        ("inverse", qb.from_axis_angle(axis, -angle)),
    ]


def diagnose_quaternion(exercise, q, expected, variants=(), tol=1e-3, sign_free=True):
    """Compare a coerced answer `q` with `expected`, naming the mistake if it is a known slip.

    Parameters
    ----------
    exercise : str
        The exercise id.
    q, expected : numpy.ndarray, shape (4,)
        The student's quaternion and the (unit) expected one, scalar first.
    variants : sequence of (str, numpy.ndarray)
        Quaternions that typical mistakes produce, with the mistake codes.
    tol : float
        Tolerance in R^4 (hand-typed answers: 1e-3).
    sign_free : bool
        Whether ``-expected`` is as good as `expected` (a rotation).

    Returns
    -------
    Feedback

    Examples
    --------
    >>> e = qb.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> diagnose_quaternion("ex-demo", -e, e).correct
    True
    >>> diagnose_quaternion("ex-demo", np.roll(e, -1), e).mistake
    'scalar-last'
    """
    q = np.asarray(q, dtype=float)
    expected = np.asarray(expected, dtype=float)

    def same(a, b):
        if sign_free:
            return close_up_to_sign(a, b, tol)
        return bool(np.linalg.norm(a - b) <= tol)

    size = _norm(q)
    if size == 0:
        return Feedback.wrong(exercise, _("Your quaternion is zero; it does not describe any rotation."))
    unit = q / size
    if same(q, expected):
        return Feedback.correct_answer(exercise, _("This is the right quaternion."))
    for target in (expected, -expected) if sign_free else (expected,):
        close = near_miss(q, target, tol, "wxyz")
        if close:
            return Feedback.wrong(exercise, close, mistake="rounded")
    if same(unit, expected):
        return Feedback.wrong(
            exercise,
            _("Your quaternion has norm {size:.4g}; divided by its norm it would be right.").format(size=size),
            mistake="non-unit",
        )
    if same(np.roll(unit, 1), expected):
        return Feedback.wrong(exercise, _("The right numbers, in the wrong order."), mistake="scalar-last")
    for code, variant in variants:
        if same(unit, variant):
            return Feedback.wrong(exercise, _("This is not the quaternion asked for."), mistake=code)
    if abs(size - 1) > tol:
        return Feedback.wrong(
            exercise, _("Your quaternion has norm {size:.4g}, not 1, and is not the one asked for.").format(size=size),
            mistake="non-unit",
        )
    return Feedback.wrong(
        exercise,
        _("This unit quaternion describes a different rotation."),
        _("Write the rotation as q = (cos(θ/2), sin(θ/2) n) with a unit axis n and check it with "
          "quatbook.rotate on a vector."),
    )
