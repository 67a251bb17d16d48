"""Checkers of the rotation chapter: right answers in several spellings, typical mistakes, malformed input."""

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import Feedback
from quatbook.exercises import rotation as ex

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

S3 = np.sqrt(3) / 2
CHECKERS = [ex.check_quaternion_of_turn, ex.check_rotate_vector, ex.check_axis_angle, ex.check_compose, ex.check_x_to_y]


@pytest.mark.parametrize("answer", [
    [S3, 0, 0.5, 0], (-S3, 0, -0.5, 0), np.array([0.8660, 0, 0.5, 0]),
    sp.Matrix([sp.sqrt(3) / 2, 0, sp.S.Half, 0]), qb.from_axis_angle([0, 2, 0], np.pi / 3),
])
def test_quaternion_of_turn_right(answer):
    assert ex.check_quaternion_of_turn(answer).correct


@pytest.mark.parametrize("answer, mistake", [
    ([0.5, 0, S3, 0], "half-angle"),
    ([0, 0.5, 0, S3], "scalar-last"),
    ([np.cos(30), 0, np.sin(30), 0], "degrees"),
    ([np.cos(60), 0, np.sin(60), 0], "degrees"),
    ([S3, 0, -0.5, 0], "inverse"),
    ([np.sqrt(3), 0, 1, 0], "non-unit"),
    ([2, 0, 2, 0], "non-unit"),
    ([np.cos(np.pi / 12), 0, np.sin(np.pi / 12), 0], "double-angle"),
])
def test_quaternion_of_turn_mistakes(answer, mistake):
    fb = ex.check_quaternion_of_turn(answer)
    assert fb.status == "wrong" and fb.mistake == mistake


def test_quaternion_of_turn_other_rotation_and_zero():
    assert ex.check_quaternion_of_turn([S3, 0.5, 0, 0]).status == "wrong"
    assert "zero" in ex.check_quaternion_of_turn([0, 0, 0, 0]).message


@pytest.mark.parametrize("answer", [[3, 1, 2], (3.0, 1.0, 2.0), [0, 3, 1, 2], sp.Matrix([3, 1, 2]), [3.0004, 1, 2]])
def test_rotate_vector_right(answer):
    assert ex.check_rotate_vector(answer).correct


def test_rotate_vector_mistakes():
    assert ex.check_rotate_vector([2, 3, 1]).mistake == "inverse"
    half = qb.rotate(qb.from_axis_angle([1, 1, 1], np.pi / 3), [1, 2, 3])
    assert ex.check_rotate_vector(half).mistake == "double-angle"
    no_bar = qb.vector(qb.multiply(qb.multiply([0.5] * 4, [0, 1, 2, 3]), [0.5] * 4))
    assert "without the conjugate" in ex.check_rotate_vector(no_bar).message
    assert "length" in ex.check_rotate_vector([1, 1, 1]).message
    assert "right length" in ex.check_rotate_vector([1, 2, 3]).message


@pytest.mark.parametrize("answer", [
    ([1, 1, 0], np.pi), ([-1, -1, 0], np.pi), ([1, 1, 0], -np.pi), ((0.7071, 0.7071, 0), np.pi),
    ([2, 2, 0], 3 * np.pi), [np.array([1, 1, 0]), sp.pi],
])
def test_axis_angle_right(answer):
    assert ex.check_axis_angle(answer).correct


def test_axis_angle_mistakes_and_malformed():
    assert ex.check_axis_angle(([1, 1, 0], np.pi / 2)).mistake == "angle-of-q"
    assert ex.check_axis_angle(([1, 1, 0], 180)).mistake == "degrees"
    assert ex.check_axis_angle(([1, 0, 0], np.pi)).status == "wrong"
    assert "zero vector" in ex.check_axis_angle(([0, 0, 0], 1.0)).message
    assert ex.check_axis_angle(np.pi).status == "malformed"
    assert ex.check_axis_angle(([1, 1], np.pi)).status == "malformed"
    assert ex.check_axis_angle(([1, 1, 0], "pi")).status == "malformed"


@pytest.mark.parametrize("answer", [[0.5, 0.5, 0.5, -0.5], [-0.5, -0.5, -0.5, 0.5], (0.5, 0.5, 0.5, -0.5),
                                    sp.Matrix([1, 1, 1, -1]) / 2])
def test_compose_right(answer):
    assert ex.check_compose(answer).correct


def test_compose_is_the_product_applied_right_to_left():
    q = np.array([0.5, 0.5, 0.5, -0.5])
    v = np.array([0.3, -1.2, 2.0])
    step = qb.rotate(qb.from_axis_angle([0, 1, 0], np.pi / 2), qb.rotate(qb.from_axis_angle([1, 0, 0], np.pi / 2), v))
    np.testing.assert_allclose(qb.rotate(q, v), step, atol=1e-12)


@pytest.mark.parametrize("answer, mistake", [
    ([0.5, 0.5, 0.5, 0.5], "wrong-order"),
    ([0.5, -0.5, -0.5, 0.5], "inverse"),
    ([1, 1, 1, -1], "non-unit"),
    ([0.5, 0.5, -0.5, 0.5], "scalar-last"),
    ([0, 0, 0, 1], "half-angle"),
])
def test_compose_mistakes(answer, mistake):
    assert ex.check_compose(answer).mistake == mistake


T = sp.Symbol("t", real=True)
FAMILY = sp.Matrix([sp.cos(T), sp.sin(T), sp.sin(T), sp.cos(T)]) / sp.sqrt(2)


@pytest.mark.parametrize("answer", [
    FAMILY,
    list(FAMILY),
    sp.Matrix([sp.cos(sp.Symbol("s")), sp.sin(sp.Symbol("s")), sp.sin(sp.Symbol("s")), sp.cos(sp.Symbol("s"))]) / sp.sqrt(2),
    lambda t: np.array([np.cos(t), np.sin(t), np.sin(t), np.cos(t)]) / np.sqrt(2),
    lambda t: qb.multiply(qb.from_axis_angle([0, 0, 1], np.pi / 2), [np.cos(t), np.sin(t), 0, 0]),
    (FAMILY.subs(T, T / 2), (0, 4 * sp.pi)),
    (lambda t: np.array([1 - t * t, 2 * t, 2 * t, 1 - t * t]) / (1 + t * t) / np.sqrt(2), (-1e3, 1e3)),
    (lambda t: np.array([np.cos(t), np.sin(t), np.sin(t), np.cos(t)]) / np.sqrt(2), (-np.pi, np.pi)),
])
def test_x_to_y_right(answer):
    fb = ex.check_x_to_y(answer)
    assert fb.correct, fb


def test_x_to_y_sympy_family_is_checked_symbolically():
    assert "symbolically" in ex.check_x_to_y(FAMILY).message


@pytest.mark.parametrize("answer, mistake", [
    (lambda t: np.array([1, 0, 0, 1]) / np.sqrt(2), "only-one"),
    (lambda t: np.sign(np.cos(t) + 0.1) * np.array([1, 0, 0, 1]) / np.sqrt(2), "only-one"),
    (FAMILY.subs(T, T / 2), "minus-q"),
    (FAMILY.subs(T, T / 4), "incomplete"),
    (lambda t: [np.cos(t), np.sin(t), np.sin(t), np.cos(t)], "non-unit"),
    (lambda t: np.array([np.sin(t), np.sin(t), np.cos(t), np.cos(t)]) / np.sqrt(2), "scalar-last"),
    (lambda t: np.array([np.cos(t), np.sin(t), np.sin(t), -np.cos(t)]) / np.sqrt(2), "inverse"),
])
def test_x_to_y_mistakes(answer, mistake):
    fb = ex.check_x_to_y(answer)
    assert fb.status == "wrong" and fb.mistake == mistake, fb


def test_x_to_y_wrong_family_names_a_parameter():
    fb = ex.check_x_to_y(lambda t: np.array([np.cos(t), np.sin(t), 0, 0]))
    assert fb.status == "wrong" and "For t = " in fb.message


@pytest.mark.parametrize("answer, status", [
    (lambda t: 1 / 0, "wrong"),
    (lambda t: [1, 0, 0], "wrong"),
    (lambda t: "q", "wrong"),
    (lambda t: ..., "unanswered"),
    ("cos(t)", "malformed"),
    (sp.Matrix([1, 0, 0, 1]) / sp.sqrt(2), "malformed"),
    (sp.Matrix([T, sp.Symbol("u"), 0, 0]), "malformed"),
    (sp.Matrix([T, 0, 0]), "malformed"),
    ((FAMILY, (1, 0)), "malformed"),
    ((FAMILY, "0..2pi"), "malformed"),
    (sp.Matrix([1 / T, 0, 0, 0]), "wrong"),
    (sp.Matrix([sp.sqrt(T - 10), 0, 0, 0]), "wrong"),
])
def test_x_to_y_malformed_and_raising(answer, status):
    fb = ex.check_x_to_y(answer)
    assert isinstance(fb, Feedback) and fb.status == status, fb


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_rotation_checkers_never_raise_on_malformed(check, malformed):
    fb = check(malformed)
    assert isinstance(fb, Feedback) and fb.status in {"malformed", "wrong"}
    assert fb.message


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_rotation_checkers_unanswered(check):
    assert check(...).status == "unanswered"


def test_x_to_y_solution_set_is_the_circle_the_checker_covers():
    """The checker's circle (a, b, b, a), a² + b² = 1/2, is exactly the solution set of q i q̄ = j, ‖q‖ = 1."""
    from quatbook.proofs.symbolic import qconj, qmul

    w, x, y, z = sp.symbols("w x y z", real=True)
    q = sp.Matrix([w, x, y, z])
    image = qmul(qmul(q, sp.Matrix([0, 1, 0, 0])), qconj(q))
    equations = list(image - sp.Matrix([0, 0, 1, 0])) + [w**2 + x**2 + y**2 + z**2 - 1]
    basis = sp.groebner(equations, z, y, w, x, order="lex")
    assert z - w in basis.exprs and y - x in basis.exprs
    assert any(sp.expand(e - (2 * w**2 + 2 * x**2 - 1)) == 0 or sp.expand(e - (w**2 + x**2 - sp.S.Half)) == 0
               for e in basis.exprs)
