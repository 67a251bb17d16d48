"""Checkers of the matrix-forms chapter: right answers, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import Feedback
from quatbook.exercises import matrix_forms as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

CHECKERS = [ex.check_complex_matrix, ex.check_determinant, ex.check_left_matrix]
RIGHT = [[1 + 2j, 3 + 4j], [-3 + 4j, 1 - 2j]]
S, X, Y, Z = sp.symbols("s x y z")


def _left(q):
    s, x, y, z = q
    return np.array([[s, -x, -y, -z], [x, s, -z, y], [y, z, s, -x], [z, -y, x, s]])


def _right(q):
    s, x, y, z = q
    return np.array([[s, -x, -y, -z], [x, s, z, -y], [y, -z, s, x], [z, y, -x, s]])


def test_complex_matrix_is_a_homomorphism():
    rng = np.random.default_rng(5)
    p, q = rng.normal(size=(2, 4))
    np.testing.assert_allclose(ex.complex_matrix(qb.multiply(p, q)), ex.complex_matrix(p) @ ex.complex_matrix(q))


@pytest.mark.parametrize("answer", [RIGHT, np.array(RIGHT), sp.Matrix([[1 + 2 * sp.I, 3 + 4 * sp.I], [-3 + 4 * sp.I, 1 - 2 * sp.I]])])
def test_complex_matrix_right(answer):
    assert ex.check_complex_matrix(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    (np.array(RIGHT).T, "transpose"),
    (np.array(RIGHT).conj().T, "inverse"),
    (np.array(RIGHT).conj(), "sign"),
    ([[1 + 2j, 4 + 3j], [-4 + 3j, 1 - 2j]], "swapped"),
    ([[3 + 4j, 1 + 2j], [-1 + 2j, 3 - 4j]], "swapped"),
])
def test_complex_matrix_mistakes(answer, mistake):
    assert ex.check_complex_matrix(answer).mistake == mistake


def test_complex_matrix_other_and_malformed():
    assert ex.check_complex_matrix(np.eye(2)).status == "wrong"
    fb = ex.check_complex_matrix(np.eye(4))
    assert fb.status == "malformed" and "not the real 4×4" in fb.message
    assert ex.check_complex_matrix([["1+2i", 0], [0, 0]]).status == "malformed"


@pytest.mark.parametrize("answer", [
    S**2 + X**2 + Y**2 + Z**2,
    (S + sp.I * X) * (S - sp.I * X) + (Y + sp.I * Z) * (Y - sp.I * Z),
    sp.Matrix([[S + sp.I * X, Y + sp.I * Z], [-Y + sp.I * Z, S - sp.I * X]]).det(),
    sum(v**2 for v in sp.symbols("s x y z", real=True)),
])
def test_determinant_right(answer):
    assert ex.check_determinant(answer).correct


def test_determinant_mistakes_and_malformed():
    assert ex.check_determinant(sp.sqrt(S**2 + X**2 + Y**2 + Z**2)).mistake == "not-squared"
    assert ex.check_determinant(-(S**2 + X**2 + Y**2 + Z**2)).mistake == "sign"
    assert ex.check_determinant(S**2 + X**2 - Y**2 - Z**2).status == "wrong"
    assert ex.check_determinant(sp.Symbol("w")).status == "malformed"
    assert ex.check_determinant(sp.eye(2)).status == "malformed"
    assert ex.check_determinant("s**2").status == "malformed"


def test_left_matrix_right():
    assert ex.check_left_matrix(_left).correct
    assert ex.check_left_matrix(lambda q: _left(q).tolist()).correct
    assert ex.check_left_matrix(lambda q: np.column_stack([qb.multiply(q, e) for e in np.eye(4)])).correct


@pytest.mark.parametrize("function, mistake", [
    (_right, "wrong-order"),
    (lambda q: _left(q).T, "transpose"),
])
def test_left_matrix_mistakes(function, mistake):
    assert ex.check_left_matrix(function).mistake == mistake


def test_left_matrix_printed_matrix_is_named():
    def printed(q):
        s, x, y, z = q
        return np.array([[s, -x, z, -y], [x, s, y, z], [-z, -y, s, x], [y, -z, -x, s]])

    assert "as printed in the lecture" in ex.check_left_matrix(printed).message


@pytest.mark.parametrize("function, fragment", [
    (lambda q: np.eye(3), "shape (4, 4)"),
    (lambda q: None, "returned None"),
    (lambda q, p: q, "raised TypeError"),
    (lambda q: np.zeros((4, 4)), "differs from q p"),
])
def test_left_matrix_student_errors(function, fragment):
    fb = ex.check_left_matrix(function)
    assert fb.status == "wrong" and fragment in fb.message, fb


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_matrix_forms_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"} and fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_matrix_forms_checkers_unanswered(check):
    assert check(...).status == "unanswered"
