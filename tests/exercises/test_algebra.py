"""Checkers of the quaternion-algebra chapter: right answers, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import Feedback
from quatbook.exercises import algebra as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

CHECKERS = [ex.check_product, ex.check_inverse, ex.check_multiply_function]
S, X, Y, Z = sp.symbols("s x y z")
N2 = S**2 + X**2 + Y**2 + Z**2


def _qmul(p, q):
    s1, v1, s2, v2 = p[0], np.asarray(p[1:]), q[0], np.asarray(q[1:])
    return np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])


@pytest.mark.parametrize("answer", [[0, 6, 0, 12], (0.0, 6.0, 0.0, 12.0), np.array([0, 6, 0, 12]),
                                    sp.Matrix([0, 6, 0, 12]), sp.Quaternion(0, 6, 0, 12)])
def test_product_right(answer):
    assert ex.check_product(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    ([0, 0, 12, 6], "wrong-order"),
    ([6, 0, 12, 0], "scalar-last"),
    ([0, -6, 0, -12], "sign"),
])
def test_product_mistakes(answer, mistake):
    assert ex.check_product(answer).mistake == mistake


def test_product_named_slips_without_code():
    assert "cross product" in ex.check_product([0, 3, 6, 9]).message
    assert "componentwise" in ex.check_product([2, -2, 0, 4]).message
    assert ex.check_product([1, 1, 1, 1]).status == "wrong"


@pytest.mark.parametrize("answer", [
    sp.Matrix([S, -X, -Y, -Z]) / N2,
    [S / N2, -X / N2, -Y / N2, -Z / N2],
    sp.Matrix([S, -X, -Y, -Z]) * (1 / sp.expand((S + sp.I * X) * (S - sp.I * X) + Y**2 + Z**2)),
    sp.Matrix(sp.symbols("s x y z", real=True)).multiply_elementwise(sp.Matrix([1, -1, -1, -1])) / N2,
    sp.Quaternion(S, X, Y, Z).inverse(),
])
def test_inverse_right(answer):
    fb = ex.check_inverse(answer)
    assert fb.correct, fb


@pytest.mark.parametrize("answer, mistake", [
    ([S, -X, -Y, -Z], "conjugate-only"),
    (sp.Matrix([S, -X, -Y, -Z]) / sp.sqrt(N2), "norm-not-squared"),
])
def test_inverse_mistakes(answer, mistake):
    assert ex.check_inverse(answer).mistake == mistake


def test_inverse_without_conjugate_and_other():
    assert "without the conjugate" in ex.check_inverse(sp.Matrix([S, X, Y, Z]) / N2).message
    assert ex.check_inverse([1, 0, 0, 0]).status == "wrong"


@pytest.mark.parametrize("answer", [
    "s/(s^2+x^2+y^2+z^2)", ["s", "-x", "-y", "-z"], sp.Matrix([S, X, Y]), sp.Matrix([S, X, Y, sp.Symbol("w")]),
    S + X, [S, -X, -Y, None],
])
def test_inverse_malformed(answer):
    assert ex.check_inverse(answer).status == "malformed"


def test_multiply_function_right():
    assert ex.check_multiply_function(_qmul).correct
    assert ex.check_multiply_function(lambda p, q: list(_qmul(p, q))).correct


@pytest.mark.parametrize("function, mistake", [
    (lambda p, q: _qmul(q, p), "wrong-order"),
    (lambda p, q: np.roll(_qmul(np.roll(p, 1), np.roll(q, 1)), -1), "scalar-last"),
])
def test_multiply_function_mistakes(function, mistake):
    assert ex.check_multiply_function(function).mistake == mistake


@pytest.mark.parametrize("function, fragment", [
    (lambda p, q: np.r_[p[0] * q[0] - p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:]], "cross product"),
    (lambda p, q: p * q, "your function returns"),
    (lambda p: p, "raised TypeError"),
    (lambda p, q: None, "returned None"),
    (lambda p, q: _qmul(p, q)[1:], "shape (4,)"),
    (lambda p, q: np.full(4, np.nan), "NaN"),
])
def test_multiply_function_student_errors(function, fragment):
    fb = ex.check_multiply_function(function)
    assert fb.status == "wrong" and fragment in fb.message, fb


def test_multiply_function_does_not_let_the_student_mutate_inputs():
    def mutating(p, q):
        out = _qmul(p, q)
        p[:] = 0
        return out

    assert ex.check_multiply_function(mutating).correct
    np.testing.assert_allclose(qb.multiply(ex.P, ex.Q), [0, 6, 0, 12])


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_algebra_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"} and fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_algebra_checkers_unanswered(check):
    assert check(...).status == "unanswered"
