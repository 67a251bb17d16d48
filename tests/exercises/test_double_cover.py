"""Checkers of the double-cover chapter: right answers, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import Feedback
from quatbook.exercises import double_cover as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

CHECKERS = [ex.check_both_quaternions, ex.check_matrix_of_q, ex.check_fiber]
Q = np.array([1.0, 1.0, 0.0, 0.0]) / np.sqrt(2)
S, X, Y, Z = sp.symbols("s x y z")
MATRIX = sp.Matrix([
    [1 - 2 * (Y**2 + Z**2), 2 * (X * Y - S * Z), 2 * (X * Z + S * Y)],
    [2 * (X * Y + S * Z), 1 - 2 * (X**2 + Z**2), 2 * (Y * Z - S * X)],
    [2 * (X * Z - S * Y), 2 * (Y * Z + S * X), 1 - 2 * (X**2 + Y**2)],
])


def _fiber(p, t):
    a, b, c = p
    if a > -0.5:
        q0 = np.array([1 + a, 0, -c, b]) / np.sqrt(2 * (1 + a))
    else:
        q0 = qb.multiply(np.array([1 - a, 0, c, -b]) / np.sqrt(2 * (1 - a)), [0, 0, 0, 1])
    return qb.multiply(q0, [np.cos(t), np.sin(t), 0, 0])


def test_matrix_is_the_rotation_of_q():
    np.testing.assert_allclose(qb.as_matrix(Q), ex.MATRIX, atol=1e-12)


@pytest.mark.parametrize("answer", [[Q, -Q], [-Q, Q], np.array([Q, -Q]), [[0.7071, 0.7071, 0, 0], [-0.7071, -0.7071, 0, 0]],
                                    sp.Matrix([[1, 1, 0, 0], [-1, -1, 0, 0]]) / sp.sqrt(2)])
def test_both_quaternions_right(answer):
    assert ex.check_both_quaternions(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    ([Q, Q], "minus-q"),
    ([Q, qb.conjugate(Q)], "inverse"),
    ([np.roll(Q, -1), -Q], "scalar-last"),
    ([[1, 1, 0, 0], [-1, -1, 0, 0]], "non-unit"),
])
def test_both_quaternions_mistakes(answer, mistake):
    assert ex.check_both_quaternions(answer).mistake == mistake


def test_both_quaternions_malformed():
    assert ex.check_both_quaternions(Q).status == "malformed"
    assert ex.check_both_quaternions([Q, Q, Q]).status == "malformed"


@pytest.mark.parametrize("answer", [
    MATRIX,
    MATRIX.subs({MATRIX[0, 0]: 0}, simultaneous=True) + sp.diag(S**2 + X**2 - Y**2 - Z**2, 0, 0),
    MATRIX * (S**2 + X**2 + Y**2 + Z**2),
    MATRIX.tolist(),
    MATRIX.subs({v: sp.Symbol(str(v), real=True) for v in (S, X, Y, Z)}),
])
def test_matrix_of_q_right(answer):
    fb = ex.check_matrix_of_q(answer)
    assert fb.correct and "unchanged by q ↦ -q" in fb.message, fb


def test_matrix_of_q_mistakes_and_malformed():
    assert ex.check_matrix_of_q(MATRIX.T).mistake == "inverse"
    assert ex.check_matrix_of_q(-MATRIX).mistake == "sign"
    assert ex.check_matrix_of_q(sp.eye(3)).status == "wrong"
    assert ex.check_matrix_of_q(sp.eye(2)).status == "malformed"
    assert ex.check_matrix_of_q(MATRIX * sp.Symbol("w")).status == "malformed"
    assert ex.check_matrix_of_q([["1", 0, 0], [0, 1, 0], [0, 0, 1]]).status == "malformed"


def test_fiber_right():
    assert ex.check_fiber(_fiber).correct
    assert ex.check_fiber(lambda p, t: list(-_fiber(p, t + 1.0))).correct
    assert ex.check_fiber(lambda p, t: qb.hopf_fiber(p, -t)).correct


@pytest.mark.parametrize("function, mistake", [
    (lambda p, t: _fiber(p, 0.0), "only-one"),
    (lambda p, t: _fiber(p, t / 2), "minus-q"),
    (lambda p, t: _fiber(p, t / 4), "incomplete"),
    (lambda p, t: qb.conjugate(_fiber(p, t)), "inverse"),
    (lambda p, t: 2 * _fiber(p, t), "non-unit"),
])
def test_fiber_mistakes(function, mistake):
    fb = ex.check_fiber(function)
    assert fb.mistake == mistake and fb.message.startswith("For p = "), fb


def test_fiber_pole_failure_names_the_point():
    def naive(p, t):
        a, b, c = p
        return qb.multiply(np.array([1 + a, 0, -c, b]) / np.sqrt(2 * (1 + a)), [np.cos(t), np.sin(t), 0, 0])

    fb = ex.check_fiber(naive)
    assert fb.status == "wrong" and "For p = [-1.0, 0.0, 0.0]" in fb.message, fb


@pytest.mark.parametrize("function", [lambda p: p, lambda p, t: None, lambda p, t: [0, 0, 1]])
def test_fiber_student_errors(function):
    fb = ex.check_fiber(function)
    assert fb.status == "wrong" and fb.message.startswith("For p = "), fb


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_double_cover_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"} and fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_double_cover_checkers_unanswered(check):
    assert check(...).status == "unanswered"


def test_fiber_circle_is_the_whole_preimage():
    """Every unit q lies on the circle the checker builds over hopf(q): the fibres are those circles."""
    rng = np.random.default_rng(11)
    for q in rng.normal(size=(50, 4)):
        q /= np.linalg.norm(q)
        u = qb.hopf_fiber(qb.hopf(q), 0.0)
        w = qb.multiply(u, [0, 1, 0, 0])
        assert abs(u @ w) < 1e-12
        assert np.isclose((q @ u) ** 2 + (q @ w) ** 2, 1.0)
