"""Checkers of the interpolation chapter: right answers, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import Feedback
from quatbook.exercises import interpolation as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

CHECKERS = [ex.check_midpoint, ex.check_coefficients, ex.check_slerp_function]
T, THETA = sp.symbols("t theta")
RIGHT_MIDPOINT = [np.sqrt(3) / 2, 0, 0, -0.5]


def _slerp(p, q, t):
    d = p @ q
    if d < 0:
        q, d = -q, -d
    theta = np.arccos(min(d, 1.0))
    if theta < 1e-6:
        r = (1 - t) * p + t * q
        return r / np.linalg.norm(r)
    return (np.sin((1 - t) * theta) * p + np.sin(t * theta) * q) / np.sin(theta)


def _slerp_no_fallback(p, q, t):
    if p @ q < 0:
        q = -q
    theta = np.arccos(p @ q)
    return (np.sin((1 - t) * theta) * p + np.sin(t * theta) * q) / np.sin(theta)


def _slerp_long(p, q, t):
    theta = np.arccos(np.clip(p @ q, -1, 1))
    return (np.sin((1 - t) * theta) * p + np.sin(t * theta) * q) / np.sin(theta)


@pytest.mark.parametrize("answer", [RIGHT_MIDPOINT, [-0.866, 0, 0, 0.5], sp.Matrix([sp.sqrt(3) / 2, 0, 0, -sp.S.Half]),
                                    qb.from_axis_angle([0, 0, 1], -np.pi / 3)])
def test_midpoint_right(answer):
    assert ex.check_midpoint(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    ([0.5, 0, 0, np.sqrt(3) / 2], "long-arc"),
    ([0.75, 0, 0, -np.sqrt(3) / 4], "lerp"),
    ([0.25, 0, 0, np.sqrt(3) / 4], "lerp"),
    ([0, 0, -0.5, np.sqrt(3) / 2], "scalar-last"),
    ([np.sqrt(3), 0, 0, -1], "non-unit"),
])
def test_midpoint_mistakes(answer, mistake):
    assert ex.check_midpoint(answer).mistake == mistake


@pytest.mark.parametrize("answer", [
    (sp.sin((1 - T) * THETA) / sp.sin(THETA), sp.sin(T * THETA) / sp.sin(THETA)),
    [sp.cos(T * THETA) - sp.sin(T * THETA) * sp.cot(THETA), sp.sin(T * THETA) / sp.sin(THETA)],
    (sp.sin((1 - T) * sp.Symbol("theta", real=True)) / sp.sin(sp.Symbol("theta", real=True)),
     sp.sin(T * sp.Symbol("theta", real=True)) / sp.sin(sp.Symbol("theta", real=True))),
])
def test_coefficients_right(answer):
    fb = ex.check_coefficients(answer)
    assert fb.correct, fb


def test_coefficients_mistakes():
    assert ex.check_coefficients((1 - T, T)).mistake == "lerp"
    swapped = (sp.sin(T * THETA) / sp.sin(THETA), sp.sin((1 - T) * THETA) / sp.sin(THETA))
    assert ex.check_coefficients(swapped).mistake == "swapped"
    assert ex.check_coefficients((sp.cos(T * THETA), sp.sin(T * THETA))).status == "wrong"


@pytest.mark.parametrize("answer", [sp.sin(T), (T,), (T, "t"), (T, sp.Symbol("u")), (sp.eye(2), T), ("1-t", "t")])
def test_coefficients_malformed(answer):
    assert ex.check_coefficients(answer).status == "malformed"


def test_slerp_function_right():
    assert ex.check_slerp_function(_slerp).correct
    assert ex.check_slerp_function(lambda p, q, t: list(_slerp(p, q, t))).correct
    assert ex.check_slerp_function(qb.slerp).correct


@pytest.mark.parametrize("function, mistake", [
    (qb.lerp, "lerp"),
    (lambda p, q, t: qb.nlerp(p, q, t), "nlerp"),
    (_slerp_long, "long-arc"),
    (lambda p, q, t: _slerp(q, p, t), "swapped"),
    (_slerp_no_fallback, "near-zero-angle"),
    (lambda p, q, t: 2 * _slerp(p, q, t ** 2), "non-unit"),
])
def test_slerp_function_mistakes(function, mistake):
    fb = ex.check_slerp_function(function)
    assert fb.mistake == mistake, fb


@pytest.mark.parametrize("function, fragment", [
    (lambda p, q, t: _slerp(p, q, t ** 2), "does not grow as t θ"),
    (lambda p, q, t: _slerp(q, p, 0.0) if t == 0 else _slerp(p, q, t), "at t = 0"),
    (lambda p, q, t: p, "at t = 1"),
    (lambda p, q: p, "raised TypeError"),
    (lambda p, q, t: None, "returned None"),
    (lambda p, q, t: p[:3], "shape (4,)"),
])
def test_slerp_function_student_errors(function, fragment):
    fb = ex.check_slerp_function(function)
    assert fb.status == "wrong" and fragment in fb.message, fb


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_interpolation_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"} and fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_interpolation_checkers_unanswered(check):
    assert check(...).status == "unanswered"
