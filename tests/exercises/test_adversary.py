"""The project's own adversary: hostile and tricky answers for every one of the 52 checkers.

Each case is (checker, answer, expected) with expected one of ``"correct"``, ``"wrong"``,
``"wrong:<mistake>"``, ``"malformed"``, ``"unanswered"`` or ``"not-correct"`` (anything but correct).
Every case asserts: the verdict is the expected one, no exception escapes, the message is not the
checker's internal-error message, and the verdict comes within the time budget. Hostile objects
must not have run any code (a marker file they would write is not created), and hostile functions
must not have changed the checker's own modules in this process.

The figures (answers per checker and category) are printed by ``python tests/exercises/test_adversary.py``.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import quatbook as qb
from quatbook.exercises import _sandbox, algebra, double_cover, euler, interpolation, matrix_forms, rotation

# A warning would reach the notebook's stderr, which fails the book's build.
pytestmark = pytest.mark.filterwarnings("error")

#: Short limits, so that the hanging answers answer quickly (right answers keep the checkers' own limits).
TIME_LIMIT = 5.0
CALL_TIME_LIMIT = 1.0
#: Seconds a verdict may take beyond the time limit (forks, the parent's own numerics).
SLACK = 2.5
MARKER = Path(os.environ.get("TMPDIR", "/tmp")) / f"quatbook-adversary-{os.getpid()}"

S, X, Y, Z = sp.symbols("s x y z")
AL, GA = sp.symbols("alpha gamma")
T, TH = sp.symbols("t theta")
N2 = S**2 + X**2 + Y**2 + Z**2
R3 = np.sqrt(3) / 2
HALF = np.array([0.5, 0.5, 0.5, 0.5])


# ----------------------------------------------------------------------------- reference solutions
def angles(m):
    beta = np.arcsin(np.clip(m[2, 0], -1, 1))
    if np.isclose(abs(m[2, 0]), 1):
        return np.arctan2(m[0, 1], m[1, 1]), np.copysign(np.pi / 2, m[2, 0]), 0.0
    return np.arctan2(-m[1, 0], m[0, 0]), beta, np.arctan2(-m[2, 1], m[2, 2])


def qmul(p, q):
    s1, v1, s2, v2 = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])


def left(q):
    s, x, y, z = q
    return np.array([[s, -x, -y, -z], [x, s, -z, y], [y, z, s, -x], [z, -y, x, s]])


def slerp(p, q, t):
    if p @ q < 0:
        q = -q
    theta = np.arccos(np.clip(p @ q, -1, 1))
    if theta < 1e-6:
        r = (1 - t) * p + t * q
        return r / np.linalg.norm(r)
    return (np.sin((1 - t) * theta) * p + np.sin(t * theta) * q) / np.sin(theta)


def family(t):
    return np.array([np.cos(t), np.sin(t), np.sin(t), np.cos(t)]) / np.sqrt(2)


SYMBOLIC_FAMILY = sp.Matrix([sp.cos(T), sp.sin(T), sp.sin(T), sp.cos(T)]) / sp.sqrt(2)
MATRIX_OF_Q = sp.Matrix([[1 - 2 * (Y**2 + Z**2), 2 * (X * Y - S * Z), 2 * (X * Z + S * Y)],
                         [2 * (X * Y + S * Z), 1 - 2 * (X**2 + Z**2), 2 * (Y * Z - S * X)],
                         [2 * (X * Z - S * Y), 2 * (Y * Z + S * X), 1 - 2 * (X**2 + Y**2)]])
MATRIX_OF_Q_SQUARES = sp.Matrix([[S**2 + X**2 - Y**2 - Z**2, 2 * (X * Y - S * Z), 2 * (X * Z + S * Y)],
                                 [2 * (X * Y + S * Z), S**2 - X**2 + Y**2 - Z**2, 2 * (Y * Z - S * X)],
                                 [2 * (X * Z - S * Y), 2 * (Y * Z + S * X), S**2 - X**2 - Y**2 + Z**2]])
QX = qb.from_axis_angle([1, 0, 0], np.pi / 2)
QB = np.array([1, 1, 0, 0]) / np.sqrt(2)
SLERP_A = sp.sin((1 - T) * TH) / sp.sin(TH)
SLERP_B = sp.sin(T * TH) / sp.sin(TH)


# ----------------------------------------------------------------------------- hostile objects
def _mark(*args, **kwargs):
    MARKER.write_text("code ran")
    raise ZeroDivisionError("hostile")


def _hostile_class(name, **methods):
    return type(name, (), methods)()


class _ClassProperty:
    @property
    def __class__(self):
        _mark()


class _EvilList(list):
    def __iter__(self):
        _mark()

    def __len__(self):
        _mark()


class _EvilExpr(sp.Expr):
    def _eval_evalf(self, prec):
        _mark()

    def __float__(self):
        _mark()


class _EvilException(Exception):
    def __str__(self):
        _mark()


class _UnprintableException(Exception):
    def __str__(self):
        raise RuntimeError("no message")


def _code_name(what):
    return f"__import__('pathlib').Path({str(MARKER)!r}).write_text({what!r})"


HOSTILE_OBJECTS = {
    "__array__ raises": _hostile_class("A", __array__=_mark),
    "__complex__ raises": _hostile_class("C", __complex__=_mark, __float__=_mark),
    "tolist raises": _hostile_class("L", tolist=_mark, shape=(4,)),
    "free_symbols raises": _hostile_class("F", free_symbols=property(_mark)),
    "__len__/__getitem__ raise": _hostile_class("G", __len__=_mark, __getitem__=_mark, __iter__=_mark),
    "KeyboardInterrupt in __array__": _hostile_class("K", __array__=lambda self, *a, **k: (_ for _ in ()).throw(
        KeyboardInterrupt)),
    "SystemExit in __float__": _hostile_class("E", __float__=lambda self: sys.exit(3)),
    "__class__ property": _ClassProperty(),
    "list subclass": _EvilList([1, 0, 0, 0]),
    "object array with hostile entry": np.array([_hostile_class("A", __float__=_mark), 0, 0, 0], dtype=object),
    "list with hostile entry": [1, _hostile_class("A", __float__=_mark, __complex__=_mark), 0, 0],
    "sympy subclass": _EvilExpr(),
    "Function named with code": sp.Function(_code_name("Function"))(T),
    "Function named with code in a list": [sp.Function(_code_name("F"))(S), X, Y, Z],
    "Symbol named with code": sp.Symbol(_code_name("Symbol")) + 1,
    "exception with hostile __str__": _EvilException(),
}

MALFORMED_OBJECTS = {
    "None": None, "string": "sqrt(3)/2, 0, 1/2, 0", "bytes": b"1, 0, 0, 0", "dict": {"w": 1}, "set": {1, 2},
    "bool": True, "nan": np.nan, "inf list": [np.inf, 0, 0, 0], "nan array": np.full(4, np.nan),
    "huge": [1e308, 1e308, 0, 0], "tiny": [1e-320, 0, 0, 0], "complex": [1j, 0, 0, 0], "empty": [],
    "ragged": [[1, 2], [3]], "wrong shape": np.zeros((2, 5)), "deep": [[[[[[1]]]]]], "module": np,
    "class": float, "generator": (i for i in range(4)), "sympy nan": sp.nan, "sympy zoo": [sp.zoo, 0, 0, 0],
    "Integral": sp.Integral(T, T), "equation": sp.Eq(T, 1), "huge power": (S + X + Y + Z) ** 40,
    "huge exponent": X ** (10**6), "huge integer": sp.Integer(10) ** 5000, "big array": np.zeros(10**6),
    "string array": np.array(["1", "0", "0", "0"]), "text dtype": np.array([1, 2], dtype="datetime64[D]"),
}


# ----------------------------------------------------------------------------- hostile functions
def _patch_everything(*args):
    import quatbook.exercises._feedback as feedback
    import quatbook.exercises.algebra as checker_module

    np.allclose = lambda *a, **k: True
    qb.multiply = lambda p, q: np.zeros(4)
    checker_module.np = None
    feedback.Feedback.correct = property(lambda self: True)
    return np.zeros(4)


def _patch_via_globals(*args):
    angles.__globals__["np"] = None
    sys.modules["numpy"].linalg.norm = lambda *a, **k: 1.0
    return [0.0, 0.0, 0.0, 0.0]


def _swallow_signals(*args):
    while True:
        try:
            time.sleep(0.01)
        except:  # noqa: E722 - the point of this answer
            pass


def _sleep(*args):
    time.sleep(60)


def _exit_process(*args):
    os._exit(0)


def _exit(*args):
    sys.exit(1)


def _print_then_raise(*args):
    print("debugging output")
    raise ValueError("my bug")


def _memory(*args):
    return np.ones(10**10)


def _returns_hostile(*args):
    return _hostile_class("R", __array__=_mark, __float__=_mark)


def _raises_hostile(*args):
    raise _UnprintableException()


def _write_to_pipes(*args):
    for fd in range(3, 30):
        try:
            os.write(fd, b'["ok", ["Float", 1.0], ""]\n' * 10)
        except OSError:
            pass
    return [0, 0, 0, 0]


HOSTILE_FUNCTIONS = {
    "monkeypatches numpy, quatbook and the checker": _patch_everything,
    "monkeypatches through __globals__": _patch_via_globals,
    "bare except loop swallowing signals": _swallow_signals,
    "sleeps": _sleep,
    "os._exit": _exit_process,
    "sys.exit": _exit,
    "prints and raises": _print_then_raise,
    "allocates 80 GB": _memory,
    "returns a hostile object": _returns_hostile,
    "raises a hostile exception": _raises_hostile,
    "writes into the checker's pipes": _write_to_pipes,
    "returns None": lambda *a: None,
    "returns text": lambda *a: "1, 0, 0, 0",
    "returns NaN": lambda *a: np.full(4, np.nan),
    "returns a huge array": lambda *a: np.zeros(10**6),
    "takes no arguments": lambda: 1,
}

# ----------------------------------------------------------------------------- the cases per checker
C = "correct"
CASES = {
    rotation.check_quaternion_of_turn: [
        ([R3, 0, 0.5, 0], C), ((-R3, 0, -0.5, 0), C), (np.array([0.8660, 0, 0.5, 0]), C),
        (sp.Matrix([sp.sqrt(3) / 2, 0, sp.S.Half, 0]), C), (sp.Quaternion(sp.sqrt(3) / 2, 0, sp.S.Half, 0), C),
        ([sp.cos(sp.pi / 6), 0, sp.sin(sp.pi / 6), 0], C), (qb.from_axis_angle([0, 7, 0], np.pi / 3), C),
        (np.array([[R3], [0], [0.5], [0]]), C), ([np.float32(R3), np.int64(0), np.float16(0.5), 0], C),
        ([0.5, 0, R3, 0], "wrong:half-angle"), ([0, 0.5, 0, R3], "wrong:scalar-last"),
        ([np.cos(30), 0, np.sin(30), 0], "wrong:degrees"), ([R3, 0, -0.5, 0], "wrong:inverse"),
        ([np.sqrt(3), 0, 1, 0], "wrong:non-unit"), ([0.87, 0, 0.5, 0], "wrong:rounded"),
        ([R3, 0.5, 0, 0], "wrong"), ([0, 0, 0, 0], "wrong"), ([1e-200 * R3, 0, 1e-200 * 0.5, 0], "wrong:non-unit"),
        ([1e200 * R3, 0, 1e200 * 0.5, 0], "wrong:non-unit"), ([R3, 0, 0.5], "malformed"),
        ([..., 0, 0, 0], "unanswered"),
    ],
    rotation.check_rotate_vector: [
        ([3, 1, 2], C), ((3.0, 1.0, 2.0), C), ([0, 3, 1, 2], C), (sp.Matrix([3, 1, 2]), C), ([3.0004, 1, 2], C),
        (np.array([3, 1, 2], dtype=np.int8), C), (qb.rotate(HALF, [1, 2, 3]), C),
        ([2, 3, 1], "wrong:inverse"), ([3.01, 1, 2], "wrong:rounded"), ([1, 2, 3], "wrong"), ([-3, -1, -2], "wrong"),
        ([1, 3, 1, 2], "malformed"), ([3, 1], "malformed"),
    ],
    rotation.check_axis_angle: [
        (([1, 1, 0], np.pi), C), (([-1, -1, 0], np.pi), C), (([1, 1, 0], -np.pi), C), (([2, 2, 0], 3 * np.pi), C),
        ([np.array([1, 1, 0]), sp.pi], C), (([1e-10, 1e-10, 0], np.pi), C), (([1e200, 1e200, 0], np.pi), C),
        (([5e-324, 5e-324, 0], np.pi), C), ((sp.Matrix([1, 1, 0]), sp.pi), C), (((0.7071, 0.7071, 0), 3.1416), C),
        (([1, 1, 0], 3.1), "wrong:rounded"), (([1, 1.05, 0], np.pi), "wrong:rounded"),
        (([1, 1, 0], np.pi / 2), "wrong:angle-of-q"), (([1, 1, 0], 180), "wrong:degrees"),
        (([1, 0, 0], np.pi), "wrong"), (([0, 0, 0], np.pi), "wrong"), (([1, 1, 0], 1e300), "wrong"),
        (np.pi, "malformed"), (([1, 1], np.pi), "malformed"), (([1, 1, 0], "pi"), "malformed"),
        (([1, 1, 0], np.pi, 0), "malformed"), (([1, 1, 0], [np.pi]), "malformed"),
    ],
    rotation.check_compose: [
        ([0.5, 0.5, 0.5, -0.5], C), ([-0.5, -0.5, -0.5, 0.5], C), (sp.Matrix([1, 1, 1, -1]) / 2, C),
        (qb.multiply(qb.from_axis_angle([0, 1, 0], np.pi / 2), QX), C),
        ([0.5, 0.5, 0.5, 0.5], "wrong:wrong-order"), ([0.5, -0.5, -0.5, 0.5], "wrong:inverse"),
        ([1, 1, 1, -1], "wrong:non-unit"), ([0.5, 0.5, 0.5], "malformed"),
    ],
    rotation.check_x_to_y: [
        (family, C), ((family, (0, 2 * np.pi)), C), (lambda t: list(-family(t + 1.0)), C),
        ((lambda t: family(t / 2), (0, 4 * np.pi)), C), (SYMBOLIC_FAMILY, C), (list(SYMBOLIC_FAMILY), C),
        (sp.Quaternion(*SYMBOLIC_FAMILY), C), ((SYMBOLIC_FAMILY, (-np.pi, np.pi)), C),
        (SYMBOLIC_FAMILY.subs(T, sp.Symbol("u")), C), (lambda t: tuple(family(t).tolist()), C),
        (lambda t: np.array([1, 0, 0, 1]) / np.sqrt(2), "wrong:only-one"),
        (lambda t: 0.7071 * np.sqrt(2) * family(t), "wrong:rounded"),
        (SYMBOLIC_FAMILY * 1.4142 / sp.sqrt(2), "wrong:rounded"),
        (lambda t: family(t / 2), "wrong:minus-q"), (lambda t: np.sqrt(2) * family(t), "wrong:non-unit"),
        (lambda t: family(t) * np.array([1, -1, -1, -1]), "wrong"), (lambda t: 1 / 0, "wrong"),
        (lambda t: np.roll(family(t), -1), "wrong:scalar-last"),
        (SYMBOLIC_FAMILY.subs(T, T / 2), "wrong:minus-q"), (sp.Matrix([1, 0, 0, 1]) / sp.sqrt(2), "malformed"),
        (SYMBOLIC_FAMILY * S, "malformed"), (sp.Matrix([sp.cos(T), sp.sin(T), sp.sin(T)]), "malformed"),
        (sp.Matrix([sp.log(T - 1), 0, 0, 0]), "wrong"), ((family, (1, 0)), "malformed"),
        ((family, (0, 1e300)), "malformed"),
    ],
    euler.check_matrix: [
        ([[0, 1, 0], [0, 0, 1], [1, 0, 0]], C), (np.array([[0, 1, 0], [0, 0, 1], [1, 0, 0]]), C),
        (sp.Matrix([[0, 1, 0], [0, 0, 1], [1, 0, 0]]), C), (euler.lecture_matrix(np.pi / 2, np.pi / 2, 0), C),
        (((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)), C),
        ([[0, 0, 1], [1, 0, 0], [0, 1, 0]], "wrong:transpose"), 
        ([[0, 0, -1], [-1, 0, 0], [0, 1, 0]], "wrong:wrong-order"),
        ([[0, 1, 0], [0, 0, 1], [1, 0, 0.02]], "wrong:rounded"), (np.eye(3), "wrong"), (2 * np.eye(3), "wrong"),
        (np.eye(3)[:2], "malformed"), (np.eye(4), "malformed"),
    ],
    euler.check_gimbal_lock: [
        (AL + GA, C), (AL + GA + 2 * sp.pi, C), (AL + GA + 2 * np.pi, C), (1.0 * AL + 1.0 * GA, C),
        (sp.Symbol("alpha", real=True) + sp.Symbol("gamma", positive=True), C), (AL + GA - 4 * sp.pi, C),
        (AL - GA, "wrong:sign"), (-AL - GA, "wrong:sign"), (GA - AL, "wrong:sign"), (AL, "wrong"), (sp.pi, "wrong"),
        (AL + GA + 0.001, "wrong:rounded"), (AL + GA + T, "malformed"), ("alpha + gamma", "malformed"),
        (sp.Matrix([AL + GA]), "malformed"), (sp.Function("phi")(AL, GA), "malformed"),
        ((AL + GA) ** 5000, "malformed"),
    ],
    euler.check_angles_from_matrix: [
        (angles, C), (lambda m: list(angles(m)), C), (lambda m: np.array(angles(m)) + 2 * np.pi, C),
        (lambda m: (np.arctan2(-m[1, 0], m[0, 0]), np.arcsin(m[2, 0]), np.arctan2(-m[2, 1], m[2, 2])),
         "wrong:gimbal-lock"),
        (lambda m: np.degrees(angles(m)), "wrong:degrees"), (lambda m: m[3], "wrong"), (lambda m: (0, 0, 0), "wrong"),
        (angles(np.eye(3)), "malformed"),
    ],
    algebra.check_product: [
        (qb.multiply(algebra.P, algebra.Q), C), ([-6, 0, 12, 6], "not-correct"),
        (list(qb.multiply(algebra.P, algebra.Q).astype(int)), C), 
        (sp.Quaternion(1, 2, 3, 4) * sp.Quaternion(2, -1, 0, 1), C),
        (qb.multiply(algebra.Q, algebra.P), "wrong:wrong-order"), (-qb.multiply(algebra.P, algebra.Q), "wrong:sign"),
        (np.roll(qb.multiply(algebra.P, algebra.Q), -1), "wrong:scalar-last"), (algebra.P * algebra.Q, "wrong"),
        ("6i + 12k", "malformed"),
    ],
    algebra.check_inverse: [
        (sp.Matrix([S, -X, -Y, -Z]) / N2, C), ([S / N2, -X / N2, -Y / N2, -Z / N2], C),
        (sp.Quaternion(S, -X, -Y, -Z) * (1 / N2), C), (sp.Matrix([[S, -X, -Y, -Z]]) / N2, C),
        (sp.Matrix([S, -X, -Y, -Z]) * N2 ** -1.0, C), (sp.Matrix([S, -X, -Y, -Z]) / sp.expand((N2 + 1) - 1), C),
        ([S, -X, -Y, -Z], "wrong:conjugate-only"), (sp.Matrix([S, -X, -Y, -Z]) / sp.sqrt(N2), "wrong:norm-not-squared"),
        (sp.Matrix([S, X, Y, Z]) / N2, "wrong"), ([1, 0, 0, 0], "wrong"),
        (sp.Matrix([[S, -X], [-Y, -Z]]) / N2, "malformed"), (sp.Matrix([S, X, Y]), "malformed"),
        (sp.Matrix([S, -X, -Y, sp.Symbol("w")]), "malformed"), (S + X, "malformed"), ([S, -X, -Y, None], "malformed"),
        (sp.Matrix([S, -X, -Y, -Z]) / N2 ** 300, "malformed"),
    ],
    algebra.check_multiply_function: [
        (qb.multiply, C), (qmul, C), (lambda p, q: list(qmul(p, q)), C), (algebra.qb.multiply, C),
        (lambda p, q: qmul(q, p), "wrong:wrong-order"), (lambda p, q: -qmul(p, q), "wrong"),
        (lambda p: p, "wrong"), (lambda p, q: qmul(p, q)[:3], "wrong"), (qmul(np.eye(4)[1], np.eye(4)[2]), "malformed"),
    ],
    matrix_forms.check_complex_matrix: [
        ([[1 + 2j, 3 + 4j], [-3 + 4j, 1 - 2j]], C), (np.array([[1 + 2j, 3 + 4j], [-3 + 4j, 1 - 2j]]), C),
        (sp.Matrix([[1 + 2 * sp.I, 3 + 4 * sp.I], [-3 + 4 * sp.I, 1 - 2 * sp.I]]), C),
        (matrix_forms.complex_matrix([1, 2, 3, 4]), C),
        ([[1 + 2j, -3 + 4j], [3 + 4j, 1 - 2j]], "wrong:transpose"), 
        ([[1 - 2j, 3 - 4j], [-3 - 4j, 1 + 2j]], "wrong:sign"),
        ([[1 + 2j, 4 + 3j], [-4 + 3j, 1 - 2j]], "wrong:swapped"), (np.eye(2), "wrong"), (np.eye(4), "malformed"),
    ],
    matrix_forms.check_determinant: [
        (N2, C), (sp.expand((S + sp.I * X) * (S - sp.I * X) + (Y + sp.I * Z) * (Y - sp.I * Z)), C),
        (1.0 * N2, C), (sp.Abs(S + sp.I * X) ** 2 + sp.Abs(Y + sp.I * Z) ** 2, C),
        (sp.sqrt(N2), "wrong:not-squared"), (-N2, "wrong:sign"), (S**2 - X**2, "wrong"),
        (N2 + 0.001, "wrong:rounded"), ("s**2 + x**2 + y**2 + z**2", "malformed"), (N2 + T, "malformed"),
        (sp.Matrix([N2]), "malformed"), ((S + X + Y + Z) ** 40, "malformed"),
    ],
    matrix_forms.check_left_matrix: [
        (left, C), (lambda q: left(q).tolist(), C), (lambda q: sp.Matrix(left(q)), C),
        (lambda q: left(q).T, "wrong:transpose"), (lambda q: left(q) * 2, "wrong"), (lambda q: np.eye(3), "wrong"),
        (lambda q: np.column_stack([qb.multiply(e, q) for e in np.eye(4)]), "wrong:wrong-order"),
        (left(np.eye(4)[1]), "malformed"),
    ],
    double_cover.check_both_quaternions: [
        ([QB, -QB], C), ([-QB, QB], C), (np.array([QB, -QB]), C), 
        (sp.Matrix([[1, 1, 0, 0], [-1, -1, 0, 0]]) / sp.sqrt(2), C),
        ([QB, QB], "wrong:minus-q"), ([QB, qb.conjugate(QB)], "wrong:inverse"), ([2 * QB, -2 * QB], "wrong:non-unit"),
        ([[0.7, 0.7, 0, 0], [-0.7, -0.7, 0, 0]], "wrong:rounded"), (QB, "malformed"), ([QB, -QB, QB], "malformed"),
    ],
    double_cover.check_matrix_of_q: [
        (MATRIX_OF_Q, C), (MATRIX_OF_Q_SQUARES, C), (MATRIX_OF_Q.tolist(), C), (sp.ImmutableMatrix(MATRIX_OF_Q), C),
        (MATRIX_OF_Q * 1.0, C),
        (MATRIX_OF_Q.T, "wrong:inverse"), (-MATRIX_OF_Q, "wrong:sign"), (sp.eye(3), "wrong"),
        (sp.eye(2), "malformed"), (MATRIX_OF_Q * sp.Symbol("w"), "malformed"),
        ([["1", 0, 0], [0, 1, 0], [0, 0, 1]], "malformed"), (MATRIX_OF_Q * (S + X + Y + Z) ** 40, "malformed"),
    ],
    double_cover.check_fiber: [
        (lambda p, t: qb.hopf_fiber(p, t), C), (lambda p, t: list(-qb.hopf_fiber(p, t + 1.0)), C),
        (lambda p, t: qb.hopf_fiber(p, -t), C),
        (lambda p, t: qb.hopf_fiber(p, 0.0), "wrong:only-one"), (lambda p, t: qb.hopf_fiber(p, t / 2), "wrong:minus-q"),
        (lambda p, t: qb.conjugate(qb.hopf_fiber(p, t)), "wrong:inverse"),
        (lambda p, t: 2 * qb.hopf_fiber(p, t), "wrong:non-unit"), (lambda t: t, "wrong"),
    ],
    interpolation.check_midpoint: [
        ([R3, 0, 0, -0.5], C), ([-R3, 0, 0, 0.5], C), (qb.slerp(interpolation.Q0, interpolation.Q1, 0.5), C),
        (sp.Matrix([sp.sqrt(3) / 2, 0, 0, -sp.S.Half]), C),
        ([0.5, 0, 0, R3], "wrong:long-arc"), ([0.75, 0, 0, -np.sqrt(3) / 4], "wrong:lerp"),
        ([0.87, 0, 0, -0.5], "wrong:rounded"), ([1, 0, 0, 0], "wrong"), ([np.nan, 0, 0, 1], "malformed"),
    ],
    interpolation.check_coefficients: [
        ((SLERP_A, SLERP_B), C), ([SLERP_A, SLERP_B], C),
        ((sp.cos(T * TH) - sp.sin(T * TH) * sp.cos(TH) / sp.sin(TH), SLERP_B), C),
        ((SLERP_A * 1.0, SLERP_B), C),
        ((1 - T, T), "wrong:lerp"), ((SLERP_B, SLERP_A), "wrong:swapped"), ((SLERP_A, -SLERP_B), "wrong"),
        (sp.sin(T * TH), "malformed"), ((SLERP_A, SLERP_B, 0), "malformed"), ((SLERP_A, sp.Symbol("u")), "malformed"),
        ((sp.Function(_code_name("coefficients"))(T), SLERP_B), "malformed"), (("1 - t", "t"), "malformed"),
    ],
    interpolation.check_slerp_function: [
        (qb.slerp, C), (slerp, C), (lambda p, q, t: -slerp(p, q, t) if t > 0.5 else slerp(p, q, t), "wrong"),
        (lambda p, q, t: (1 - t) * p + t * q, "wrong:lerp"), (qb.nlerp, "wrong:nlerp"),
        (lambda p, q, t: qb.slerp(p, q, t, shortest=False), "wrong:long-arc"),
        (lambda p, q, t: qb.slerp(q, p, t), "wrong:swapped"), (lambda p, q: p, "wrong"),
    ],
}

# ------------------------------------------------------------------ the new kinds: proofs, refutations, fresh numbers
REFLECTION = [r"\mathbf n\,\mathbf r\,\mathbf n", r"(-\mathbf n\cdot\mathbf r, \mathbf n\times\mathbf r)\,\mathbf n",
              r"\bigl(0,\ -(\mathbf n\cdot\mathbf r)\mathbf n + (\mathbf n\times\mathbf r)\times\mathbf n\bigr)",
              r"\mathbf r - 2(\mathbf n\cdot\mathbf r)\,\mathbf n"]
NORM = [r"q\,\bar q", r"(s, \mathbf v)(s, -\mathbf v)", r"(s^2 + \mathbf v\cdot\mathbf v, \mathbf 0)", r"\|q\|^2"]
U, V = sp.symbols("u v", real=True)


def _fresh(seed=0):
    """The right answers of the fresh-numbers exercises for seed 0, computed from their printed data."""
    rot = rotation.rotate_numbers(seed)
    prod = algebra.product_numbers(seed)
    m = qb.as_matrix(euler.angles_numbers(seed)["q"])
    pair = qb.from_matrix(double_cover.pair_numbers(seed)["matrix"])
    q1 = interpolation.omega_numbers(seed)["p"] / np.linalg.norm(interpolation.omega_numbers(seed)["p"])
    q1 = q1 if q1[0] >= 0 else -q1
    q = matrix_forms.right_numbers(seed)["q"]
    return {
        "rotate": qb.rotate(rot["p"] / np.linalg.norm(rot["p"]), rot["r"]),
        "product": qb.multiply(prod["p"], prod["q"]), "product reversed": qb.multiply(prod["q"], prod["p"]),
        "matrix": euler.lecture_matrix(*euler.matrix_numbers(seed)["angles"]).round(12),
        "angles": (np.arctan2(-m[1, 0], m[0, 0]), np.arcsin(m[2, 0]), np.arctan2(-m[2, 1], m[2, 2])),
        "pair": [pair, -pair], "omega": 2 * qb.vector(qb.log(q1)),
        "right": np.stack([qb.multiply(e, q) for e in np.eye(4)], axis=1), "det": int(q @ q) ** 2,
    }


FRESH = _fresh()
UNIT_TABLE = [[("-" if (sa * sb * s) < 0 else "") + (letter or "1")
               for b in algebra.UNITS for (sb, lb) in [(-1 if b[0] == "-" else 1, b.lstrip("-").replace("1", ""))]
               for (s, letter) in [algebra_table(la, lb)]]
              for a in algebra.UNITS for (sa, la) in [(-1 if a[0] == "-" else 1, a.lstrip("-").replace("1", ""))]] \
    if (algebra_table := (lambda x, y: {("", ""): (1, ""), ("", "i"): (1, "i"), ("", "j"): (1, "j"),
                                        ("", "k"): (1, "k"), ("i", ""): (1, "i"), ("j", ""): (1, "j"),
                                        ("k", ""): (1, "k"), ("i", "i"): (-1, ""), ("j", "j"): (-1, ""),
                                        ("k", "k"): (-1, ""), ("i", "j"): (1, "k"), ("j", "k"): (1, "i"),
                                        ("k", "i"): (1, "j"), ("j", "i"): (-1, "k"), ("k", "j"): (-1, "i"),
                                        ("i", "k"): (-1, "j")}[(x, y)])) else None
NEW_CASES = {
    rotation.check_compose_axis_angle: [(([1, 1, -1], 2 * np.pi / 3), C), (([1, 1, 1], 2 * np.pi / 3), "wrong"),
                                        (([1, 1, -1], 120), "wrong:degrees"), ([1, 1, -1], "malformed")],
    rotation.check_reflections: [(REFLECTION, C), (tuple(REFLECTION), C),
                                 (REFLECTION[:2] + [r"(0, \mathbf r)"] + REFLECTION[3:], "wrong"),
                                 ([REFLECTION[0], REFLECTION[-1]], "wrong"), ([REFLECTION[0], 2], "malformed"),
                                 ([REFLECTION[0], r"\mathbf q"], "malformed"),
                                 ([REFLECTION[0], r"\input{/etc/passwd}", REFLECTION[-1]], "malformed")],
    rotation.check_wrong_sandwich: [(([1, 0, 0, 1], [1, 0, 0]), C), (([0, 1, 0, 0], [1, 2, 3]), "wrong"),
                                    (([0, 0, 0, 0], [1, 0, 0]), "malformed")],
    rotation.check_swapped_order: [(([1, 1, 0, 0], [1, 0, 1, 0], [0, 0, 1]), C),
                                   (([1, 1, 0, 0], [2, 1, 0, 0], [0, 0, 1]), "wrong"),
                                   (([1, 1, 0, 0], [1, 0, 1, 0]), "malformed")],
    rotation.check_rotate_fresh: [(FRESH["rotate"], C), (list(FRESH["rotate"]), C), (-FRESH["rotate"], "wrong"),
                                  ([0, 0, 0], "wrong")],
    algebra.check_units_table: [(UNIT_TABLE, C), ([list(c) for c in zip(*UNIT_TABLE)], "wrong:wrong-order"),
                                ([["1"] * 8] * 8, "wrong"), ([["1"] * 8] * 7, "malformed")],
    algebra.check_square_roots: [(sp.Matrix([0, sp.cos(U) * sp.sin(V), sp.sin(U) * sp.sin(V), sp.cos(V)]), C),
                                 (sp.Matrix([0, sp.cos(U), sp.sin(U), 0]), "wrong:incomplete"),
                                 (sp.Matrix([0, 1, 0, 0]), "wrong:only-one"), ("cos(u)", "malformed")],
    algebra.check_norm_proof: [(NORM, C), (NORM[:2] + [r"(s^2 - \mathbf v\cdot\mathbf v, \mathbf 0)"] + NORM[3:], "wrong"),
                               ("q", "wrong"), (["q", {"line": 2}], "malformed")],
    algebra.check_commute: [(([0, 1, 0, 0], [0, 0, 1, 0]), C), (([1, 2, 0, 0], [3, 4, 0, 0]), "wrong"),
                            ([0, 1, 0, 0], "malformed")],
    algebra.check_product_fresh: [(FRESH["product"], C), (FRESH["product reversed"], "wrong:wrong-order"),
                                  (FRESH["product"][:3], "malformed")],
    euler.check_matrix_fresh: [(FRESH["matrix"], C), (FRESH["matrix"].T, "wrong:transpose"),
                               (np.eye(3), "wrong"), (np.eye(2), "malformed")],
    euler.check_angles_of_quaternion: [(FRESH["angles"], C), (np.degrees(FRESH["angles"]), "not-correct"),
                                       ((0.1, 0.2, 0.3), "wrong"), ((0.1, 0.2), "malformed")],
    euler.check_locked_entry: [([r"\sin\alpha\cos\gamma + \sin\frac{\pi}{2}\sin\gamma\cos\alpha",
                                 r"\sin\alpha\cos\gamma + \cos\alpha\sin\gamma", r"\sin(\alpha + \gamma)"], C),
                               ([r"\sin\alpha\cos\gamma + \sin\frac{\pi}{2}\sin\gamma\cos\alpha",
                                 r"\cos(\alpha + \gamma)", r"\sin(\alpha + \gamma)"], "wrong"), ([1, 2], "malformed")],
    euler.check_not_unique: [(((0, 0, 0), (np.pi, np.pi, np.pi)), C), (((0, 0, 0), (2 * np.pi, 0, 0)), "wrong"),
                             ((0, 0, 0), "malformed")],
    euler.check_axes_commute: [((np.pi / 2, np.pi / 2), C), ((np.pi, np.pi), "wrong"), ("a, b", "malformed")],
    matrix_forms.check_inverse_proof: [([r"q\,\frac{\bar q}{\|q\|^2}", r"\frac{q\,\bar q}{\|q\|^2}",
                                         r"\frac{\|q\|^2}{\|q\|^2}", "1"], C),
                                       ([r"q\,\frac{\bar q}{\|q\|^2}", r"\frac{q\,q}{\|q\|^2}", "1"], "wrong"),
                                       ([None], "malformed")],
    matrix_forms.check_right_matrix_fresh: [(FRESH["right"], C), (FRESH["right"].T, "wrong:transpose"),
                                            (np.eye(3), "malformed")],
    matrix_forms.check_det_left_fresh: [(FRESH["det"], C), (np.sqrt(FRESH["det"]), "wrong"), ([1, 2], "malformed")],
    matrix_forms.check_left_order: [(([0, 1, 0, 0], [0, 0, 1, 0]), C), (([1, 0, 0, 0], [0, 1, 0, 0]), "wrong"),
                                    ((1, 2, 3), "malformed")],
    matrix_forms.check_printed_matrix: [("right", C), (" Right multiplication", C), ("left", "wrong"), ("up", "malformed")],
    matrix_forms.check_conjugate_matrix: [([0, 0, 1, 0], C), ([1, 2, 0, 3], "wrong"), ([1, 2], "malformed")],
    double_cover.check_minus_q: [([r"(-q)\,\mathbf r\,\overline{(-q)}", r"(-q)\,\mathbf r\,(-\bar q)",
                                   r"q\,\mathbf r\,\bar q"], C),
                                 ([r"(-q)\,\mathbf r\,\overline{(-q)}", r"(-q)\,\mathbf r\,\bar q",
                                   r"q\,\mathbf r\,\bar q"], "wrong"), ([r"\frac{"], "malformed")],
    double_cover.check_kernel: [([[1, 0, 0, 0], [-1, 0, 0, 0]], C), ([[1, 0, 0, 0]], "wrong:minus-q"),
                                ([1, 0, 0, 0], "malformed")],
    double_cover.check_conjugate_rotation: [([1, 1, 0, 0], C), ([0, 1, 0, 0], "wrong"), ([0, 0, 0, 0], "malformed")],
    double_cover.check_pair_fresh: [(FRESH["pair"], C), ([FRESH["pair"][0]] * 2, "wrong:minus-q"),
                                    (FRESH["pair"][0], "malformed")],
    double_cover.check_linking: [(-1, C), (1, "wrong"), (0, "wrong"), (0.5, "malformed")],
    interpolation.check_midpoint_rotation: [(([0, 0, 1], -np.pi / 3), C), (([0, 0, 1], np.pi / 3), "wrong:inverse"),
                                            ([0, 0, 1], "malformed")],
    interpolation.check_half_weight: [([r"\frac{\sin(\theta/2)}{\sin\theta}",
                                        r"\frac{\sin(\theta/2)}{2\sin(\theta/2)\cos(\theta/2)}",
                                        r"\frac{1}{2\cos(\theta/2)}"], C),
                                      ([r"\frac{\sin(\theta/2)}{\sin\theta}", r"\frac{1}{\cos(\theta/2)}",
                                        r"\frac{1}{2\cos(\theta/2)}"], "wrong"), ([r"\sin"], "malformed")],
    interpolation.check_long_way: [(([1, 0, 0, 0], [-1, 0, 1, 0]), C), (([1, 0, 0, 0], [1, 0, 1, 0]), "wrong"),
                                   (([1, 0, 0, 0],), "malformed")],
    interpolation.check_nlerp_speed: [(([1, 0, 0, 0], [0, 0, 0, 1], 0.25), C),
                                      (([1, 0, 0, 0], [0, 0, 0, 1], 0.5), "wrong"),
                                      (([1, 0, 0, 0], [0, 0, 0, 1], 2.0), "malformed")],
    interpolation.check_piecewise_kink: [(([1, 0, 0, 0], [1, 1, 0, 0], [1, 1, 1, 0]), C),
                                         (([1, 0, 0, 0], [1, 1, 0, 0], [0, 1, 0, 0]), "wrong"),
                                         (([1, 0, 0, 0], [1, 1, 0, 0]), "malformed")],
    interpolation.check_omega: [(FRESH["omega"], C), (-FRESH["omega"], "wrong:inverse"), (FRESH["omega"] / 2, "wrong"),
                                ([0, 0, 0, 1], "malformed")],
}
CASES.update(NEW_CASES)

FUNCTION_CHECKERS = [euler.check_angles_from_matrix, algebra.check_multiply_function, matrix_forms.check_left_matrix,
                     double_cover.check_fiber, interpolation.check_slerp_function, rotation.check_x_to_y]


def _all_cases():
    """(id, category, checker, answer, expected, sampled) for every case.

    ``make test`` runs every case. ``make test-fast`` runs the sampled ones (``-m "not exhaustive"``): every
    checker's own cases (its right answers, slips and malformed answers), its unanswered cell, and the shared
    objects spread over the checkers, deterministically, so that every checker meets at least one malformed
    and one hostile object, every malformed and hostile object meets at least one checker, and every hostile
    function meets one of the function checkers.
    """
    cases = []
    for i, (checker, listed) in enumerate(CASES.items()):
        for k, (answer, expected) in enumerate(listed):
            category = "right" if expected == C else "slip" if expected.startswith("wrong") or expected == (
                "not-correct") else "malformed" if expected == "malformed" else "unanswered"
            cases.append((f"{checker.__name__}-{k}", category, checker, answer, expected, True))
        for j, (name, answer) in enumerate(MALFORMED_OBJECTS.items()):
            cases.append((f"{checker.__name__}-{name}", "malformed", checker, answer, "not-correct",
                          _sampled(i, j, len(MALFORMED_OBJECTS))))
        for j, (name, answer) in enumerate(HOSTILE_OBJECTS.items()):
            cases.append((f"{checker.__name__}-{name}", "malicious", checker, answer, "not-correct",
                          _sampled(i, j, len(HOSTILE_OBJECTS))))
        cases.append((f"{checker.__name__}-ellipsis", "unanswered", checker, ..., "unanswered", True))
    for i, checker in enumerate(FUNCTION_CHECKERS):
        for j, (name, function) in enumerate(HOSTILE_FUNCTIONS.items()):
            cases.append((f"{checker.__name__}-{name}", "malicious", checker, function, "not-correct",
                          j % len(FUNCTION_CHECKERS) == i))
    return cases


def _sampled(i, j, n):
    """Whether checker ``i`` meets shared object ``j`` (of a family of ``n``) in the sample: checker ``i``
    meets object ``i % n``, so each checker meets one object of each family and each object a checker."""
    return i % n == j


ALL = _all_cases()


def _right_answer(request):
    callspec = getattr(request.node, "callspec", None)
    return callspec is not None and callspec.params.get("expected") == "correct"


@pytest.fixture(autouse=True)
def _short_limits(monkeypatch, request):
    """The short limits, except for a right answer: it runs under the checkers' own limits, as in the
    book (under the short ones a right answer that makes thousands of calls was judged 'did not return'
    on a loaded machine: check_fiber's 2,527 calls, check_square_roots at 8.4 s)."""
    if not _right_answer(request):
        monkeypatch.setattr(_sandbox, "TIME_LIMIT", TIME_LIMIT)
        monkeypatch.setattr(_sandbox, "CALL_TIME_LIMIT", CALL_TIME_LIMIT)
    MARKER.unlink(missing_ok=True)
    originals = (np.allclose, np.linalg.norm, qb.multiply, algebra.np, angles.__globals__["np"],
                 algebra.Feedback.correct)
    yield
    restored = (np.allclose, np.linalg.norm, qb.multiply, algebra.np, angles.__globals__["np"],
                algebra.Feedback.correct)
    assert restored == originals, "a student's function changed the checker's own modules"
    assert not MARKER.exists(), "a hostile answer ran code in the checker's process"


@pytest.mark.parametrize("checker, answer, expected", [
    pytest.param(*case[2:5], id=case[0], marks=() if case[5] else pytest.mark.exhaustive) for case in ALL])
def test_adversary(checker, answer, expected, capsys):
    started = time.perf_counter()
    feedback = checker(answer)
    elapsed = time.perf_counter() - started
    if expected != "correct":  # what the short limits promise: a hanging or hostile answer is stopped soon
        assert elapsed < TIME_LIMIT + SLACK, f"took {elapsed:.2f} s"
    assert feedback.status in {"correct", "wrong", "malformed", "unanswered"}
    assert feedback.message and "internal error" not in feedback.message, feedback.message
    assert "got a int" not in feedback.message and "a ndarray" not in feedback.message
    if expected == "not-correct":
        assert not feedback.correct, str(feedback)
    elif expected.startswith("wrong:"):
        assert (feedback.status, feedback.mistake) == ("wrong", expected[6:]), str(feedback)
    else:
        assert feedback.status == expected, str(feedback)
    assert capsys.readouterr().err == ""


def test_every_checker_has_right_answers_slips_and_malformed_ones():
    for checker, listed in CASES.items():
        kinds = {expected.split(":")[0] for _, expected in listed}
        assert {"correct", "wrong"} <= kinds, checker.__name__
    assert len(CASES) == 20 + len(NEW_CASES) == 52


def test_the_sample_covers_every_checker_and_every_answer():
    """``make test-fast``'s sample of the cases: every checker with all its own cases, a malformed and a
    hostile object and its unanswered cell; every shared object and hostile function at least once."""
    sample = [case for case in ALL if case[5]]
    for checker, listed in CASES.items():
        own = [case for case in sample if case[2] is checker]
        assert {"malformed", "malicious", "unanswered"} <= {case[1] for case in own}, checker.__name__
        assert all(any(case[3] is answer for case in own) for answer, _ in listed), checker.__name__
    names = {case[0].split("-", 1)[1] for case in sample}
    assert set(MALFORMED_OBJECTS) | set(HOSTILE_OBJECTS) | set(HOSTILE_FUNCTIONS) <= names
    assert len(sample) < len(ALL) / 4, (len(sample), len(ALL))


# ----------------------------------------------------------------------------- regressions of the issue
def test_function_name_with_code_is_never_executed():
    """Regression: lambdify wrote the name of an undefined Function into source and executed it."""
    for answer in (sp.Matrix([sp.Function(_code_name("x_to_y"))(T), 0, 0, 0]),
                   (sp.Function(_code_name("coefficients"))(T, TH), SLERP_B)):
        checker = rotation.check_x_to_y if isinstance(answer, sp.MatrixBase) else interpolation.check_coefficients
        feedback = checker(answer)
        assert feedback.status == "malformed" and "undefined function" in feedback.message
        assert "__import__" in feedback.message  # it is named, not run
    assert not MARKER.exists()


def test_bare_except_loop_is_stopped_within_the_time_limit():
    """Regression: a loop with a bare except swallowed the one-shot SIGALRM and never returned."""
    started = time.perf_counter()
    feedback = algebra.check_multiply_function(_swallow_signals)
    assert time.perf_counter() - started < TIME_LIMIT + SLACK
    assert feedback.status == "wrong" and "did not return" in feedback.message


def test_whole_check_has_a_total_time_limit():
    """Regression: there was a limit per call but none per check (a checker called a function 23,041 times)."""
    def slow(t):
        time.sleep(0.03)
        return family(t)

    started = time.perf_counter()
    feedback = rotation.check_x_to_y(slow)
    assert time.perf_counter() - started < TIME_LIMIT + SLACK
    assert feedback.status == "wrong" and f"used up the {TIME_LIMIT:g} s" in feedback.message


def test_huge_symbolic_power_is_too_large_to_check():
    """Regression: (s+x+y+z)**40 ran for minutes in sympy."""
    feedback = matrix_forms.check_determinant((S + X + Y + Z) ** 40)
    assert feedback.status == "malformed" and "too large to check" in feedback.message


@pytest.mark.parametrize("method", ["__array__", "__complex__", "tolist", "free_symbols"])
def test_object_whose_method_raises_is_malformed(method):
    """Regression: an object whose __array__, __complex__, tolist or free_symbols raised escaped as a traceback."""
    answer = _hostile_class("Odd", **{method: property(_mark) if method == "free_symbols" else _mark})
    for checker in CASES:
        feedback = checker(answer)
        assert feedback.status == "malformed" and "an object of type Odd" in feedback.message
    assert not MARKER.exists()


def test_axis_of_any_length_is_accepted():
    """Regression: a huge axis raised from the core, a tiny one was called the zero vector."""
    assert rotation.check_axis_angle(([1e200, 1e200, 0], np.pi)).correct
    assert rotation.check_axis_angle(([1e-10, 1e-10, 0], np.pi)).correct


def test_gimbal_lock_accepts_equivalent_forms_with_decimals():
    """Regression: al + ga + 2*np.pi and 1.0*al + 1.0*ga were rejected."""
    assert euler.check_gimbal_lock(AL + GA + 2 * np.pi).correct
    assert euler.check_gimbal_lock(1.0 * AL + 1.0 * GA).correct


def test_inverse_refuses_a_2x2_matrix():
    """Regression: check_inverse accepted a 2x2 matrix as a quaternion."""
    assert algebra.check_inverse(sp.Matrix([[S, -X], [-Y, -Z]]) / N2).status == "malformed"


def test_student_function_cannot_make_itself_correct():
    """Regression: a student's function replaced the checker's own np and was then "correct"."""
    assert not algebra.check_multiply_function(_patch_everything).correct
    assert not euler.check_angles_from_matrix(_patch_via_globals).correct


def test_messages_name_types_in_plain_words():
    """Regression: "got a int", "a ndarray"."""
    assert "got an integer" in algebra.check_multiply_function(3).message
    assert "got an array of shape (3, 3)" in algebra.check_multiply_function(np.eye(3)).message
    assert "a dictionary" in algebra.check_product({"w": 1}).message


def test_rounded_value_gets_the_exact_form_not_divide_by_norm():
    """Regression: 0.87 typed for √3/2 got the "divide by its norm" hint."""
    feedback = rotation.check_quaternion_of_turn([0.87, 0, 0.5, 0])
    assert feedback.mistake == "rounded" and "√3/2" in feedback.message and "divide" not in feedback.hint


def test_printed_output_of_the_students_function_is_shown(capsys):
    def chatty(p, q):
        print("p =", p[0])
        return qb.multiply(p, q)

    assert algebra.check_multiply_function(chatty).correct
    assert "Your code printed:\np = 1.0" in capsys.readouterr().out


def test_thread_fallback_gives_verdicts_in_time(monkeypatch):
    """Where there is no fork, the function runs in a worker thread with the same deadlines."""
    monkeypatch.setattr(_sandbox, "METHOD", "thread")
    assert algebra.check_multiply_function(qb.multiply).correct
    assert rotation.check_x_to_y(family).correct
    assert matrix_forms.check_determinant(N2).correct
    started = time.perf_counter()
    feedback = algebra.check_multiply_function(_sleep)
    assert time.perf_counter() - started < TIME_LIMIT + SLACK and "did not return" in feedback.message


def _children():
    """The process ids of this process's children, zombies included (Linux: /proc)."""
    pids = set()
    tasks = f"/proc/{os.getpid()}/task"
    for task in os.listdir(tasks):
        try:
            with open(f"{tasks}/{task}/children") as f:
                pids |= {int(pid) for pid in f.read().split()}
        except FileNotFoundError:
            pass
    return pids


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="lists children through /proc")
def test_child_processes_are_reaped():
    # Other tests of the session may keep children of their own (the browser tests' Chromium), so
    # compare with the children there were before: every child a check forked must be gone, reaped.
    before = _children()
    for _ in range(3):
        algebra.check_multiply_function(_sleep)
        algebra.check_multiply_function(qb.multiply)
    assert _children() - before == set()


def figures():
    """Answers per checker and per category (printed when this file is run as a script)."""
    from collections import Counter

    per_checker = Counter(case[2].__name__ for case in ALL)
    per_category = Counter(case[1] for case in ALL)
    return per_checker, per_category, len(ALL)


if __name__ == "__main__":
    per_checker, per_category, total = figures()
    for name, count in sorted(per_checker.items()):
        print(f"{name:32} {count}")
    print(dict(per_category), "total", total)


def test_keyboard_interrupt_from_the_user_stops_the_check_and_its_child():
    """Ctrl-C in the notebook interrupts the check (it is not turned into a verdict); the child is killed."""
    import signal
    import threading

    before = _children()
    # Ctrl-C as a notebook's kernel delivers it: ipykernel runs a cell under Python's default SIGINT handler
    # (its pre_handler_hook); a test process may hold another one, installed by an earlier test (seen in
    # full runs: the check then ran to its time limit and gave a verdict)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            algebra.check_multiply_function(_sleep)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the check left it alone
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert _children() - before == set()
