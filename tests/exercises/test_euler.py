"""Checkers of the Euler-angles chapter: right answers in several spellings, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

from quatbook.exercises import Feedback
from quatbook.exercises import euler as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

CHECKERS = [ex.check_matrix, ex.check_gimbal_lock, ex.check_angles_from_matrix]
RIGHT_MATRIX = [[0, 1, 0], [0, 0, 1], [1, 0, 0]]


def _angles(m):
    if np.isclose(abs(m[2, 0]), 1.0):
        return np.arctan2(m[0, 1], m[1, 1]), np.copysign(np.pi / 2, m[2, 0]), 0.0
    return np.arctan2(-m[1, 0], m[0, 0]), np.arcsin(m[2, 0]), np.arctan2(-m[2, 1], m[2, 2])


def _angles_no_lock(m):
    return np.arctan2(-m[1, 0], m[0, 0]), np.arcsin(m[2, 0]), np.arctan2(-m[2, 1], m[2, 2])


def test_lecture_matrix_is_the_printed_product():
    from quatbook.proofs.lecture import euler_matrix

    a, b, g = 0.3, -0.7, 1.9
    expected = np.array(euler_matrix(a, b, g).evalf(), dtype=float)
    np.testing.assert_allclose(ex.lecture_matrix(a, b, g), expected, atol=1e-12)


@pytest.mark.parametrize("answer", [RIGHT_MATRIX, np.array(RIGHT_MATRIX, dtype=float), sp.Matrix(RIGHT_MATRIX),
                                    [[1e-4, 1, 0], [0, 0, 1], [1, 0, 0]]])
def test_matrix_right(answer):
    assert ex.check_matrix(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    (np.array(RIGHT_MATRIX).T, "transpose"),
    ([[0, 0, -1], [-1, 0, 0], [0, 1, 0]], "wrong-order"),
    (ex.lecture_matrix(90, 90, 0), "degrees"),
    (ex.lecture_matrix(np.pi / 2, 0, 0).T @ ex.lecture_matrix(0, np.pi / 2, 0).T, "sign"),
])
def test_matrix_mistakes(answer, mistake):
    fb = ex.check_matrix(answer)
    assert fb.status == "wrong" and fb.mistake == mistake, fb


def test_matrix_not_orthogonal_and_other_rotation():
    assert "not orthogonal" in ex.check_matrix(np.ones((3, 3))).message
    assert "rotation matrix, but not" in ex.check_matrix(np.eye(3)).message
    assert ex.check_matrix(np.eye(3).ravel()).status == "malformed"


ALPHA, GAMMA = sp.symbols("alpha gamma")


@pytest.mark.parametrize("answer", [ALPHA + GAMMA, GAMMA + ALPHA + 2 * sp.pi, sp.Symbol("alpha", real=True) + GAMMA,
                                    sp.atan2(sp.sin(ALPHA + GAMMA), sp.cos(ALPHA + GAMMA))])
def test_gimbal_lock_right(answer):
    fb = ex.check_gimbal_lock(answer)
    assert fb.correct, fb


@pytest.mark.parametrize("answer", [ALPHA - GAMMA, GAMMA - ALPHA, -ALPHA - GAMMA])
def test_gimbal_lock_sign(answer):
    assert ex.check_gimbal_lock(answer).mistake == "sign"


def test_gimbal_lock_wrong_and_malformed():
    assert ex.check_gimbal_lock(ALPHA).status == "wrong"
    assert "constant" in ex.check_gimbal_lock(sp.Integer(0)).message
    assert ex.check_gimbal_lock(sp.Symbol("beta")).status == "malformed"
    assert ex.check_gimbal_lock(sp.Matrix([ALPHA])).status == "malformed"
    assert ex.check_gimbal_lock(sp.Eq(ALPHA, GAMMA)).status == "malformed"
    assert ex.check_gimbal_lock("alpha + gamma").status == "malformed"


def test_angles_from_matrix_right():
    assert ex.check_angles_from_matrix(_angles).correct
    assert ex.check_angles_from_matrix(lambda m: list(_angles(m))).correct
    assert ex.check_angles_from_matrix(lambda m: sp.Matrix(_angles(m))).correct


def test_angles_from_matrix_shifted_angles_are_right():
    def shifted(m):
        a, b, g = _angles(m)
        return a + 2 * np.pi, b, g - 2 * np.pi

    assert ex.check_angles_from_matrix(shifted).correct


@pytest.mark.parametrize("function, mistake", [
    (_angles_no_lock, "gimbal-lock"),
    (lambda m: np.degrees(_angles(m)), "degrees"),
    (lambda m: _angles(m.T), "transpose"),
])
def test_angles_from_matrix_mistakes(function, mistake):
    fb = ex.check_angles_from_matrix(function)
    assert fb.status == "wrong" and fb.mistake == mistake, fb


def test_angles_from_matrix_gimbal_lock_raising_is_named():
    def raising_at_lock(m):
        if np.isclose(abs(m[2, 0]), 1.0):
            raise ZeroDivisionError("cos beta = 0")
        return _angles(m)

    assert ex.check_angles_from_matrix(raising_at_lock).mistake == "gimbal-lock"


@pytest.mark.parametrize("function, fragment", [
    (lambda m: None, "returned None"),
    (lambda m: (1, 2), "shape (3,)"),
    (lambda m: m[5], "raised IndexError"),
    (lambda m: "a, b, c", "string"),
    (lambda m: (np.nan, 0, 0), "NaN"),
    (lambda m: (0, 0, 0), "different matrix"),
])
def test_angles_from_matrix_student_errors(function, fragment):
    fb = ex.check_angles_from_matrix(function)
    assert fb.status == "wrong" and fragment in fb.message, fb


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_euler_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"} and fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_euler_checkers_unanswered(check):
    assert check(...).status == "unanswered"
