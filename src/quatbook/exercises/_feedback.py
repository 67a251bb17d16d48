"""The shared core of the answer checkers: a feedback object and answer coercion.

Every checker in :mod:`quatbook.exercises` returns a :class:`Feedback`. A
checker never raises for a student's answer, whatever it is (a wrong number, a
string, ``None``, ``NaN``, an array of the wrong shape, an object whose methods
raise, a function that raises, hangs or monkeypatches numpy): a wrong answer
gets a hint that names the mistake where it can, a malformed answer gets a
plain message. Only ``Feedback.require()`` raises, and only where the book's
build calls it on the printed solution.

Quaternions are scalar-first ``(w, x, y, z)``, as everywhere in
:mod:`quatbook`. Nothing the student provides becomes code: answers are read
as plain trees without calling their methods (:mod:`._plain`), sympy answers are
rebuilt from allowed nodes and evaluated by a numeric tree walk (no lambdify,
sympify, eval or exec), student functions run in a child process under a hard
time limit (:mod:`._sandbox`), and symbolic proofs run under the same limit.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass

import numpy as np

from ..i18n import N_, translator
from ._plain import (
    MAX_TERMS,
    Plain,
    describe,
    evaluate,
    grid,
    in_words,
    is_expression,
    symbols_of,
    terms,
    to_sympy,
    undefined_of,
)
from ._sandbox import SandboxError, StudentFunction, TimeLimit, run_limited, session

_ = translator("exercises")

__all__ = [
    "Feedback",
    "MISTAKES",
    "Malformed",
    "Unanswered",
    "StudentError",
    "checker",
    "as_array",
    "as_quaternion",
    "as_vector",
    "as_function",
    "call_student",
    "call_many",
    "as_returned",
    "as_sympy",
    "numeric",
    "prove",
    "compare",
    "exact_words",
    "near_miss",
]

#: Hints for the typical mistakes, keyed by a short code. A checker that
#: recognises a mistake returns ``Feedback.wrong(..., mistake=code)``, and its
#: hint starts with ``MISTAKES[code]``.
MISTAKES = {
    "scalar-last": (
        N_("Your components look like scalar-last order (x, y, z, w). This book writes q = (s, v) "
          "scalar first: (w, x, y, z).")
    ),
    "degrees": (
        N_("It looks as if the angle went in in degrees. numpy's and quatbook's trigonometric functions "
          "take radians: use np.pi / 2, not 90.")
    ),
    "non-unit": (
        N_("Your quaternion is not a unit quaternion. A rotation quaternion has norm 1: divide by its norm.")
    ),
    "inverse": (
        N_("This is the inverse rotation: you rotated the other way (q̄ v q instead of q v q̄, or the "
          "conjugate quaternion, or the transposed matrix).")
    ),
    "wrong-order": (
        N_("The product is in the wrong order. Quaternion multiplication is not commutative: q1 q2 and "
          "q2 q1 differ. Applying q1 first and then q2 is q2 q1.")
    ),
    "half-angle": (
        N_("The half angle is missing: the rotation by θ about n is q = (cos(θ/2), sin(θ/2) n), because "
          "v ↦ q v q̄ turns by twice the angle of q.")
    ),
    "angle-of-q": (
        N_("The rotation angle is not the angle α of q = (cos α, n sin α): the map v ↦ q v q̄ turns by "
          "twice that angle, θ = 2α.")
    ),
    "double-angle": (
        N_("This turns by half the intended angle: you halved the angle twice. q = (cos α, n sin α) "
          "already rotates by 2α.")
    ),
    "long-arc": (
        N_("This goes the long way round. When q0 · q1 < 0, take -q1 instead of q1, so that the angle "
          "between them is at most π/2.")
    ),
    "lerp": (
        N_("This is linear interpolation (LERP): (1 - t) q0 + t q1 leaves the unit sphere and does not "
          "move at constant speed.")
    ),
    "nlerp": (
        N_("This is normalized LERP: it stays on the unit sphere but does not move at constant speed; "
          "the angle must grow linearly in t.")
    ),
    "swapped": (
        N_("The two ends are swapped: at t = 0 you should be at q0 and at t = 1 at q1.")
    ),
    "sign": N_("A sign is wrong; compare your answer with the definition term by term."),
    "transpose": (
        N_("This is the transpose of the expected matrix; check which index is the row and which the column.")
    ),
    "incomplete": (
        N_("Every value of your family is a solution, but it does not give all of them.")
    ),
    "minus-q": (
        N_("Both q and -q give the same rotation, so each solution q has a partner -q: the family must "
          "contain both.")
    ),
    "only-one": N_("You found one solution, but the exercise asks for all of them."),
    "near-zero-angle": (
        N_("Your function breaks when the two quaternions (nearly) coincide: sin θ is 0 there. Fall "
          "back to normalized LERP when θ is tiny.")
    ),
    "gimbal-lock": (
        N_("Your function fails at gimbal lock (β = ±π/2), where only α - γ or α + γ is determined: "
          "choose γ = 0 there.")
    ),
    "norm-not-squared": (
        N_("You divided by the norm, but the inverse is q̄ / ‖q‖², with the norm squared.")
    ),
    "conjugate-only": (
        N_("This is the conjugate q̄. It is the inverse only for unit quaternions; in general divide it by ‖q‖².")
    ),
    "not-squared": N_("This is the norm, but the determinant is the norm squared."),
    "rounded": (
        N_("Your numbers are close to the right ones but rounded too coarsely: the checker accepts "
          "differences up to 0.001. Type exact values, such as np.sqrt(3) / 2 instead of 0.87 (or "
          "sp.sqrt(3) / 2 in a formula), or at least four decimals.")
    ),
}

_STATUS_TITLE = {
    "correct": N_("Correct"),
    "wrong": N_("Not yet"),
    "malformed": N_("Cannot check this answer"),
    "unanswered": N_("Not answered yet"),
}
_STATUS_COLOR = {
    "correct": "#1a7f37",
    "wrong": "#9a6700",
    "malformed": "#cf222e",
    "unanswered": "#57606a",
}
_STATUS_MARK = {"correct": "✔", "wrong": "✘", "malformed": "⚠", "unanswered": "…"}


class Malformed(Exception):
    """Raised inside a checker for an answer that cannot be checked."""


class Unanswered(Exception):
    """Raised inside a checker when the starter's ``...`` is still in place."""


class StudentError(Exception):
    """Raised inside a checker when the student's function raised or misbehaved."""

    def __init__(self, message, mistake=None):
        super().__init__(message)
        self.mistake = mistake


class RequirementError(AssertionError):
    """Raised by :meth:`Feedback.require` for an answer that is not correct."""


@dataclass(frozen=True)
class Feedback:
    """The verdict of a checker on one answer.

    Parameters
    ----------
    exercise : str
        The exercise id, such as ``"ex-rotation-x-to-y"``.
    status : {"correct", "wrong", "malformed", "unanswered"}
        The verdict.
    message : str
        What was found, in one or two sentences.
    hint : str, optional
        What to look at next (wrong answers only).
    mistake : str, optional
        The code of the recognised mistake, a key of :data:`MISTAKES`.

    Examples
    --------
    >>> fb = Feedback.wrong("ex-demo", "Off by a sign.", mistake="sign")
    >>> fb.correct, fb.mistake
    (False, 'sign')
    >>> print(Feedback.correct_answer("ex-demo", "Well done."))
    ✔ Correct: Well done.
    """

    exercise: str
    status: str
    message: str
    hint: str = ""
    mistake: str | None = None

    @classmethod
    def correct_answer(cls, exercise, message=N_("Your answer is correct.")):
        """A feedback for a correct answer.

        Examples
        --------
        >>> Feedback.correct_answer("ex-demo").correct
        True
        """
        return cls(exercise, "correct", _(message))

    @classmethod
    def wrong(cls, exercise, message, hint="", mistake=None):
        """A feedback for a wrong answer; the hint starts with that of `mistake`, if given.

        Examples
        --------
        >>> Feedback.wrong("ex-demo", "Not unit.", mistake="non-unit").hint[:30]
        'Your quaternion is not a unit '
        """
        if mistake is not None:
            hint = f"{_(MISTAKES[mistake])} {hint}".strip()
        return cls(exercise, "wrong", message, hint, mistake)

    @classmethod
    def malformed(cls, exercise, message):
        """A feedback for an answer that cannot be checked at all.

        Examples
        --------
        >>> Feedback.malformed("ex-demo", "Got None.").status
        'malformed'
        """
        return cls(exercise, "malformed", message)

    @classmethod
    def unanswered(cls, exercise):
        """A feedback for the untouched starter cell (``answer = ...``).

        Examples
        --------
        >>> print(Feedback.unanswered("ex-demo"))
        … Not answered yet: replace the ... in the cell above by your answer and run it again.
        """
        return cls(
            exercise,
            "unanswered",
            _("replace the ... in the cell above by your answer and run it again."),
        )

    @property
    def correct(self):
        """``True`` if and only if the answer is correct."""
        return self.status == "correct"

    def __bool__(self):
        return self.correct

    def __str__(self):
        text = f"{_STATUS_MARK[self.status]} {_(_STATUS_TITLE[self.status])}: {self.message}"
        if self.hint:
            text += "\n" + _("Hint: {hint}").format(hint=self.hint)
        return text

    def __repr__(self):
        return str(self)

    def _repr_html_(self):
        color = _STATUS_COLOR[self.status]
        body = (
            f"<strong>{_STATUS_MARK[self.status]} {html.escape(_(_STATUS_TITLE[self.status]))}:</strong> "
            f"{html.escape(self.message)}"
        )
        if self.hint:
            label = _("Hint:")
            body += f"<br><em>{html.escape(label)}</em> {html.escape(self.hint)}"
        return (
            f'<div class="quatbook-feedback quatbook-feedback-{self.status}" '
            f'style="border-left: 4px solid {color}; padding: 0.4em 0.8em; '
            f'margin: 0.3em 0;">{body}</div>'
        )

    def require(self):
        """Return the feedback if the answer is correct, raise otherwise.

        The book's solution cells call it so that a solution that fails its
        own checker fails the build.

        Returns
        -------
        Feedback
            `self`.

        Raises
        ------
        AssertionError
            If the answer is not correct.

        Examples
        --------
        >>> Feedback.correct_answer("ex-demo").require().correct
        True
        >>> Feedback.wrong("ex-demo", "No.").require()
        Traceback (most recent call last):
        ...
        quatbook.exercises._feedback.RequirementError: ex-demo: ✘ Not yet: No.
        """
        if not self.correct:
            raise RequirementError(f"{self.exercise}: {self}")
        return self


def checker(exercise, prepare=None):
    """Decorate a checker: one time-limited session per check; turn Malformed/Unanswered/StudentError into a Feedback.

    ``prepare``, if given, runs before the session's clock starts (imports a child
    process should inherit, such as the ledger's, which take seconds on a loaded machine).

    Everything the student's code prints in the child process is shown after
    the check. An error in the checker's own code becomes a "malformed" verdict
    that asks for a report, never a traceback.

    Parameters
    ----------
    exercise : str
        The exercise id.

    Examples
    --------
    >>> @checker("ex-demo")
    ... def check_demo(answer):
    ...     x = as_array(answer, (), what="a number")
    ...     return Feedback.correct_answer("ex-demo") if x == 1 else Feedback.wrong("ex-demo", "No.")
    >>> check_demo(1).correct, check_demo("one").status, check_demo(...).status
    (True, 'malformed', 'unanswered')
    """

    def decorate(function):
        def wrapper(answer, *args, **kwargs):
            if answer is Ellipsis:
                return Feedback.unanswered(exercise)
            if prepare is not None:
                prepare()
            with session() as printed:
                feedback = _verdict(exercise, function, answer, args, kwargs)
            text = "".join(printed)
            if text:
                print(_("Your code printed:\n{text}").format(text=text))
            return feedback

        wrapper.__name__ = function.__name__
        wrapper.__qualname__ = function.__qualname__
        wrapper.__doc__ = function.__doc__
        wrapper.__module__ = function.__module__
        wrapper.__wrapped__ = function
        wrapper.exercise = exercise
        return wrapper

    return decorate


def _verdict(exercise, function, answer, args, kwargs):
    try:
        with np.errstate(all="ignore"):
            return function(answer, *args, **kwargs)
    except Unanswered:
        return Feedback.unanswered(exercise)
    except Malformed as error:
        return Feedback.malformed(exercise, str(error))
    except (StudentError, SandboxError) as error:
        mistake = getattr(error, "mistake", None)
        hint = "" if mistake else _("Call your function on that input yourself to see what happens.")
        return Feedback.wrong(exercise, str(error), hint=hint, mistake=mistake)
    except Exception as error:  # a bug of the checker must not show the student a traceback
        return Feedback.malformed(
            exercise,
            _("The checker failed on this answer with an internal error ({name}: {error}). This is a bug of the "
              "checker, not of your answer: please report it.").format(name=type(error).__name__, error=error),
        )


def _tree(answer):
    return answer.tree if type(answer) is Plain else describe(answer)


def _what_it_is(tree):
    """A message fragment for an answer that is not numbers: what it is, in words."""
    return in_words(tree)


def _refuse_leaf(tree, what):
    """Raise the message for a leaf that is not a number (or return if it is one)."""
    what = _(what)
    head = tree[0]
    if head == "Ellipsis":
        raise Unanswered
    if head == "Bool":
        raise Malformed(_("Expected {what}, got the truth value {got}.").format(what=what, got=tree[1]))
    if head == "String":
        raise Malformed(
            _("Expected {what}, got the string {got!r}. Type the number itself (for example np.sqrt(2) "
              "/ 2), not text: nothing typed as text is evaluated.").format(what=what, got=tree[1])
        )
    if head == "None":
        raise Malformed(_("Expected {what}, got None.").format(what=what))
    if head == "Special":
        raise Malformed(_("Your answer contains NaN or an infinity; every entry must be a finite number."))
    if not is_expression(tree):
        extra = _(" Give a list, a tuple or a numpy array of numbers.") if head == "Unknown" else ""
        raise Malformed(_("Expected {what}, got {got}.{extra}").format(what=what, got=_what_it_is(tree), extra=extra))
    strangers = undefined_of(tree)
    if strangers:
        raise Malformed(_("Expected {what}; your answer contains {strangers}, which the checker does not evaluate.").format(
                            what=what, strangers=', '.join(strangers)))
    names = symbols_of(tree)
    if names:
        raise Malformed(_("Expected {what}, got an expression in {names}; give its value.").format(
                            what=what, names=', '.join(sorted(names))))


def _to_number(tree, allow_complex):
    if tree[0] == "Float" and math.isfinite(tree[1]):
        return tree[1]
    _refuse_leaf(tree, N_("numbers"))
    value = complex(evaluate(tree))
    if not (np.isfinite(value.real) and np.isfinite(value.imag)):
        raise Malformed(_("Your answer contains NaN or an infinity (or a number too large for a float); every entry "
          "must be a finite number."))
    if allow_complex:
        return value
    if abs(value.imag) > 1e-12 * max(1.0, abs(value.real)):
        raise Malformed(_("Expected real numbers, got the complex number {value}.").format(value=value))
    return value.real


def as_array(answer, shape, *, what=N_("an array"), allow_complex=False):
    """Coerce a student's numeric answer to a float (or complex) array of a given shape.

    Accepts numbers, lists, tuples, numpy arrays, sympy numbers and matrices
    and ``sympy.Quaternion`` (as ``(a, b, c, d)``, scalar first). It reads the
    answer as a plain tree (:func:`~quatbook.exercises._plain.describe`), so no
    method of the answer is called: an object of another type is refused.

    Parameters
    ----------
    answer : object or Plain
        The student's answer (or its plain tree).
    shape : tuple of int
        The expected shape. A sympy column or row matrix is accepted for a 1-d shape.
    what : str
        How to name the expected value in the message.
    allow_complex : bool
        Whether complex entries are allowed.

    Returns
    -------
    numpy.ndarray
        The answer as an array of the given shape.

    Raises
    ------
    Malformed
        If the answer is not numbers of that shape.
    Unanswered
        If the answer still contains ``...``.

    Examples
    --------
    >>> import sympy
    >>> as_array([1, sympy.sqrt(2) / 2, 0], (3,))
    array([1.        , 0.70710678, 0.        ])
    >>> as_array([1, 2], (3,), what="a vector")
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a vector with shape (3,), got shape (2,).
    """
    what = _(what)
    tree = _tree(answer)
    head = tree[0]
    if head == "Ellipsis":
        raise Unanswered
    if head == "None":
        raise Malformed(_("Expected {what}, got None. Assign your answer to the variable.").format(what=what))
    if head == "String":
        raise Malformed(
            _("Expected {what}, got the string {got!r}. Enter numbers (a list or a numpy array), not "
              "text: nothing typed as text is evaluated.").format(what=what, got=tree[1])
        )
    if head == "Callable":
        raise Malformed(_("Expected {what}, got a function. Give the values it computes.").format(what=what))
    if head in ("Dict", "Set", "Unknown", "TooLarge"):
        extra = _(" Give a list, a tuple or a numpy array of numbers.") if head == "Unknown" else ""
        raise Malformed(_("Expected {what}, got {got}.{extra}").format(what=what, got=_what_it_is(tree), extra=extra))
    try:
        got, leaves = grid(tree)
    except ValueError:
        raise Malformed(_("Expected {what}, got a ragged list (rows of different lengths).").format(what=what)) from None
    if len(got) == 2 and len(shape) == 1 and 1 in got:
        got = (got[0] * got[1],)
    if got != tuple(shape):
        error = Malformed(_("Expected {what} with shape {shape}, got shape {got}.").format(
            what=what, shape=tuple(shape), got=got))
        error.got_shape = got
        raise error
    dtype = complex if allow_complex else float
    flat = [_to_number(leaf, allow_complex) for leaf in leaves]
    return np.array(flat, dtype=dtype).reshape(shape)


def as_quaternion(answer, what=N_("a quaternion (w, x, y, z)")):
    """Coerce an answer to a quaternion, shape (4,), scalar first.

    Examples
    --------
    >>> as_quaternion((1, 0, 0, 0))
    array([1., 0., 0., 0.])
    >>> as_quaternion([0, 0, 1])
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a quaternion (w, x, y, z) with shape (4,), got shape (3,). A quaternion has four components, the scalar first.
    """
    what = _(what)
    try:
        return as_array(answer, (4,), what=what)
    except Malformed as error:
        message = str(error)
        if getattr(error, "got_shape", None) == (3,):
            message += _(" A quaternion has four components, the scalar first.")
        raise Malformed(message) from None


def as_vector(answer, what=N_("a vector (x, y, z)"), allow_pure_quaternion=True):
    """Coerce an answer to a 3-vector; a pure quaternion ``(0, x, y, z)`` is accepted too.

    Examples
    --------
    >>> as_vector([0, 3, 1, 2])
    array([3., 1., 2.])
    >>> as_vector([1, 3, 1, 2])
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a vector (x, y, z); got four numbers whose first (scalar) part 1.0 is not 0, so it is not a pure quaternion either.
    """
    what = _(what)
    plain = Plain(_tree(answer))
    if allow_pure_quaternion:
        try:
            q = as_array(plain, (4,), what=what)
        except Malformed:
            pass
        else:
            if abs(q[0]) > 1e-9:
                raise Malformed(
                    _("Expected {what}; got four numbers whose first (scalar) part {scalar} is not 0, "
                      "so it is not a pure quaternion either.").format(what=what, scalar=q[0])
                )
            return q[1:]
    return as_array(plain, (3,), what=what)


def as_function(answer, what=N_("a function")):
    """Check that an answer is a function; return it wrapped to run in a child process (see :mod:`._sandbox`).

    Examples
    --------
    >>> as_function(abs).call(-2.0).tree
    ['Float', 2.0]
    >>> as_function(3)
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a function, got an integer. Define it with def and assign the function itself (no parentheses).
    """
    what = _(what)
    if type(answer) is StudentFunction:
        return answer
    tree = describe(answer)
    if tree[0] == "Ellipsis":
        raise Unanswered
    if tree[0] != "Callable":
        raise Malformed(
            _("Expected {what}, got {got}. Define it with def and assign the function itself (no parentheses).").format(
                what=what, got=_what_it_is(tree))
        )
    return StudentFunction(answer)


def _short(value):
    if isinstance(value, np.ndarray):
        return np.array2string(value, precision=4, separator=", ", suppress_small=True)
    return f"{value:.4g}" if isinstance(value, float) else repr(value)


def show_input(args):
    """How an input of the student's function is shown in a message.

    Examples
    --------
    >>> show_input((np.array([1.0, 0.0]), 0.5))
    '[1., 0.], 0.5'
    """
    return ", ".join(_short(a) for a in args)


#: what the child process reports instead of an exception's name (see ``_sandbox``)
_UNNAMED = (N_("an exception"), N_("an unreadable result"))


def call_many(function, argument_lists, time_limit=None):
    """Call the student's function (in its child process) on each argument list; the results as Plain trees.

    Raises
    ------
    StudentError
        At the first call that raises, does not return within
        :data:`~quatbook.exercises._sandbox.CALL_TIME_LIMIT` (or `time_limit`)
        seconds, or ends the process; or when the whole check runs out of time.
    """
    from . import _sandbox

    student = as_function(function)
    argument_lists = [tuple(args) for args in argument_lists]
    saved = _sandbox.CALL_TIME_LIMIT
    if time_limit is not None:
        _sandbox.CALL_TIME_LIMIT = time_limit
    try:
        results = student.map(argument_lists, show=show_input)
    except SandboxError as error:
        raise StudentError(str(error)) from None
    finally:
        _sandbox.CALL_TIME_LIMIT = saved
        if student is not function:
            student.close()
    for args, result in zip(argument_lists, results):
        if type(result) is tuple:
            _kind, name, message = result
            if name in _UNNAMED:  # the child's words for an exception without a readable name
                name = _(name)
            detail = f" ({message})" if message else ""
            raise StudentError(_("Your function raised {name}{detail} for the input {input}.").format(
                                   name=name, detail=detail, input=show_input(args)))
    return results


def call_student(function, *args, time_limit=None):
    """Call the student's function once, in its child process; the result as a Plain tree.

    Parameters
    ----------
    function : StudentFunction or callable
        From :func:`as_function` (a plain callable gets a child of its own).
    *args
        Floats and float arrays.
    time_limit : float, optional
        Seconds the call may take; :data:`~quatbook.exercises._sandbox.CALL_TIME_LIMIT` by default.

    Examples
    --------
    >>> call_student(lambda x: 1 / x, 2.0).tree
    ['Float', 0.5]
    >>> call_student(lambda x: 1 / x, 0.0)
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.StudentError: Your function raised ZeroDivisionError (float division by zero) for the input 0.
    """
    return call_many(function, [args], time_limit=time_limit)[0]


def as_returned(value, shape, what, context):
    """Coerce what the student's function returned; a malformed value is the function's mistake.

    Examples
    --------
    >>> as_returned([1, 2, 3], (3,), "three angles", "For the identity matrix")
    array([1., 2., 3.])
    >>> as_returned(None, (3,), "three angles", "For the identity matrix")
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.StudentError: For the identity matrix your function returned None, not three angles. Does it end with a return statement?
    """
    what = _(what)
    tree = _tree(value)
    if tree[0] == "Ellipsis":
        raise Unanswered
    if tree[0] == "None":
        raise StudentError(
            _("{context} your function returned None, not {what}. Does it end with a return statement?").format(
                context=context, what=what)
        )
    try:
        return as_array(Plain(tree), shape, what=what)
    except Malformed as error:
        raise StudentError(_("{context} your function returned something unusable: {error}").format(
                               context=context, error=error)) from None


_RELATIONS = {"Equality", "Unequality", "StrictLessThan", "LessThan", "StrictGreaterThan", "GreaterThan",
              "BooleanTrue", "BooleanFalse", "And", "Or", "Not"}


def as_sympy(answer, names=None, what=N_("a sympy expression")):
    """Rebuild a student's sympy answer from allowed nodes only: an expression, or a Matrix for a list or matrix.

    Nothing is evaluated or compiled: the answer is read as a plain tree and
    rebuilt with the checker's own sympy constructors and symbols. Undefined
    functions, unknown symbols, text, NaN and infinities are refused with a
    message naming them, and so is an expression whose expansion would be
    larger than :data:`~quatbook.exercises._plain.MAX_TERMS` terms.

    Parameters
    ----------
    answer : object
    names : dict, optional
        Symbol name -> the checker's sympy Symbol. Without it, every symbol
        becomes a real Symbol of the same name.
    what : str

    Examples
    --------
    >>> import sympy
    >>> t = sympy.Symbol("t")
    >>> as_sympy(sympy.cos(t) ** 2)
    cos(t)**2
    >>> as_sympy("cos(t)")
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a sympy expression, got the string 'cos(t)'. Build the expression from sympy symbols, e.g. t = sympy.Symbol('t'); answer = sympy.cos(t) (text is not evaluated).
    >>> as_sympy(sympy.Function("f")(t))
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a sympy expression; yours contains the undefined function 'f', which the checker does not evaluate. Use sympy's own functions (sin, cos, sqrt, exp, ...) and symbols.
    """
    what = _(what)
    import sympy

    tree = _tree(answer)
    head = tree[0]
    if head == "Ellipsis":
        raise Unanswered
    if head == "None":
        raise Malformed(_("Expected {what}, got None.").format(what=what))
    if head == "String":
        raise Malformed(
            _("Expected {what}, got the string {got!r}. Build the expression from sympy symbols, e.g. "
              "t = sympy.Symbol('t'); answer = sympy.cos(t) (text is not evaluated).").format(what=what, got=tree[1])
        )
    if head == "Bool":
        raise Malformed(_("Expected {what}, got the truth value {got}.").format(what=what, got=tree[1]))
    if head == "Unknown" and tree[1].startswith("the sympy object ") and tree[1][17:] in _RELATIONS:
        raise Malformed(_("Expected {what}, got an equation or truth value ({relation}); give the expression itself.").format(
                            what=what, relation=tree[1][17:]))
    if head == "TooLarge":
        raise Malformed(_("Your answer is too large to check: {got}.").format(got=tree[1]))
    if head in ("List", "Tuple", "Array", "Matrix", "Quaternion"):
        try:
            shape, leaves = grid(tree)
        except ValueError:
            shape, leaves = None, []
        if shape is None or len(shape) not in (1, 2) or not leaves:
            raise Malformed(_("Expected {what}, got a list or array that is not a matrix of sympy expressions.").format(
                                what=what))
    elif is_expression(tree):
        shape, leaves = None, [tree]
    else:
        raise Malformed(_("Expected {what}, got {got}.").format(what=what, got=_what_it_is(tree)))
    for leaf in leaves:
        if leaf[0] == "Unknown" and leaf[1].startswith("the sympy object ") and leaf[1][17:] in _RELATIONS:
            raise Malformed(_("Expected {what}; an entry is an equation or truth value, not an expression.").format(
                                what=what))
        if not is_expression(leaf):
            raise Malformed(_("Expected {what}; an entry is {got}.").format(what=what, got=_what_it_is(leaf)))
    strangers = [s for leaf in leaves for s in undefined_of(leaf)]
    if strangers:
        raise Malformed(_("Expected {what}; yours contains {strangers}, which the checker does not evaluate. Use "
                          "sympy's own functions (sin, cos, sqrt, exp, ...) and symbols.").format(
                            what=what, strangers=', '.join(dict.fromkeys(strangers))))
    found = set().union(*(symbols_of(leaf) for leaf in leaves))
    if names is not None:
        unknown = sorted(found - set(names))
        if unknown:
            raise Malformed(_("Use only the symbols {names}; yours contains {unknown}.").format(
                                names=', '.join(names), unknown=', '.join(unknown)))
    else:
        names = {name: sympy.Symbol(name, real=True) for name in found}
    size = max(terms(leaf) for leaf in leaves)
    if size > MAX_TERMS:
        raise Malformed(
            _("Your expression is too large to check: expanded, it would have about {size} terms (the "
              "checker stops at {max_terms}). Simplify it first, for example with sympy.simplify or "
              "sympy.factor.").format(size=size, max_terms=MAX_TERMS)
        )
    try:
        entries = [to_sympy(leaf, names) for leaf in leaves]
    except ValueError as error:
        if "too large" in str(error):
            raise Malformed(_("Your expression is too large to check: it has a power with a huge exponent.")) from None
        raise Malformed(_("Expected {what}; yours contains NaN or an infinity (a division by zero?).").format(
                            what=what)) from None
    if shape is None:
        return entries[0]
    if len(shape) == 1:
        return sympy.Matrix(entries)
    return sympy.Matrix(shape[0], shape[1], entries)


def numeric(expr, values):
    """The value of a (rebuilt, trusted) sympy expression or Matrix at `values`, by a numeric tree walk.

    Parameters
    ----------
    expr : sympy expression or Matrix
    values : dict
        Symbol name -> number or array.

    Returns
    -------
    numpy.ndarray of complex
        Shape ``matrix shape + broadcast shape`` (no leading axes for an expression).

    Examples
    --------
    >>> import sympy
    >>> t = sympy.Symbol("t")
    >>> numeric(sympy.Matrix([t, 2 * t]), {"t": np.array([1.0, 2.0])})[:, 0].real
    array([[1., 2.],
           [2., 4.]])
    """
    tree = describe(expr)
    common = np.broadcast_shapes(*(np.shape(v) for v in values.values()))
    if tree[0] == "Matrix":
        shape = tuple(tree[1])
        parts = [np.broadcast_to(np.asarray(evaluate(leaf, values), dtype=complex), common) for leaf in tree[2:]]
        return np.array(parts).reshape(shape + common)
    return np.broadcast_to(np.asarray(evaluate(tree, values), dtype=complex), common).copy()


def prove(function, *args):
    """Run the checker's symbolic `function(*args)` (True/False) in a time-limited child; None if out of time.

    Examples
    --------
    >>> prove(lambda: True)
    True
    """
    try:
        return bool(run_limited(function, *args))
    except TimeLimit:
        return None


#: Relative difference up to which two numeric values of expressions are the same.
SAME = 1e-8
#: Relative difference up to which they are "close" (a rounded number in a formula).
CLOSE = 1e-2


def compare(got, expected):
    """``"same"``, ``"close"`` or ``"different"``: two arrays of values of expressions at the same points.

    Examples
    --------
    >>> compare(np.array([1.0, 2.0]), np.array([1.0, 2.0 + 1e-12])), compare(np.array([0.87]), np.array([0.866]))
    ('same', 'close')
    """
    got = np.asarray(got, dtype=complex)
    expected = np.asarray(expected, dtype=complex)
    with np.errstate(all="ignore"):
        scale = 1 + np.abs(expected)
        diff = np.abs(got - expected) / scale
    if not np.all(np.isfinite(got)) or not np.all(np.isfinite(diff)):
        return "different"
    worst = float(np.max(diff)) if diff.size else 0.0
    return "same" if worst <= SAME else "close" if worst <= CLOSE else "different"


def _exact_table():
    r2, r3, r6 = np.sqrt(2), np.sqrt(3), np.sqrt(6)
    table = {"π": np.pi, "π/2": np.pi / 2, "π/3": np.pi / 3, "π/4": np.pi / 4, "π/6": np.pi / 6,
             "2π/3": 2 * np.pi / 3, "2π": 2 * np.pi, "3π": 3 * np.pi,
             "√2/2": r2 / 2, "√3/2": r3 / 2, "√3/3": r3 / 3,
             "√2": r2, "√3": r3, "√6/4": r6 / 4, "√2/4": r2 / 4, "(√6 + √2)/4": (r6 + r2) / 4,
             "(√6 - √2)/4": (r6 - r2) / 4, "1/2": 0.5, "1/4": 0.25, "3/4": 0.75, "1/3": 1 / 3, "2/3": 2 / 3}
    return table


def exact_words(value):
    """A number as a student would write it exactly, where it is a common one: "√3/2 ≈ 0.866025".

    Examples
    --------
    >>> exact_words(np.sqrt(3) / 2), exact_words(-0.5), exact_words(2.0), exact_words(0.123)
    ('√3/2 ≈ 0.866025', '-1/2 = -0.5', '2', '0.123')
    """
    value = float(value)
    if abs(value - round(value)) < 1e-9:
        return f"{round(value)}"
    for name, exact in _exact_table().items():
        for sign, signed in (("", exact), ("-", -exact)):
            if abs(value - signed) < 1e-9:
                joiner = "=" if name in ("1/2", "1/4", "3/4") else "≈"
                return f"{sign}{name} {joiner} {signed:.6g}"
    return f"{value:.6g}"


def near_miss(got, expected, tol, labels, near=0.05):
    """If `got` is within `near` of `expected` but not within `tol`: a message naming the entries that are off.

    Parameters
    ----------
    got, expected : numpy.ndarray
        Same shape.
    tol, near : float
        Accepted and "close" differences (largest entry).
    labels : sequence of str
        The names of the entries, in flat order.

    Returns
    -------
    str or None

    Examples
    --------
    >>> e = np.array([np.sqrt(3) / 2, 0, 0.5, 0])
    >>> near_miss(np.array([0.87, 0, 0.5, 0]), e, 1e-3, "wxyz")
    'Close, but not exact: your w = 0.87, the exact value is √3/2 ≈ 0.866025.'
    """
    got = np.asarray(got).reshape(-1)
    expected = np.asarray(expected).reshape(-1)
    diff = np.abs(got - expected)
    if not np.all(np.isfinite(diff)) or diff.max() <= tol or diff.max() > near:
        return None
    parts = [_("your {label} = {got:.6g}, the exact value is {exact}").format(
        label=labels[k], got=got[k].real, exact=exact_words(expected[k].real)) for k in np.nonzero(diff > tol)[0][:4]]
    return _("Close, but not exact: {entries}.").format(entries="; ".join(parts))
