"""The shared core of the answer checkers: a feedback object and answer coercion.

Every checker in :mod:`quatbook.exercises` returns a :class:`Feedback`. A
checker never raises for a student's answer, whatever it is (a wrong number, a
string, ``None``, ``NaN``, an array of the wrong shape, a function that
raises): a wrong answer gets a hint that names the mistake where it can, a
malformed answer gets a plain message. Only ``Feedback.require()`` raises, and
only where the book's build calls it on the printed solution.

Quaternions are scalar-first ``(w, x, y, z)``, as everywhere in
:mod:`quatbook`. Nothing the student types is evaluated: sympy answers are
sympy objects built in the notebook cell; strings are refused with a hint.
"""

from __future__ import annotations

import html
import numbers
from dataclasses import dataclass

import numpy as np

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
    "as_returned",
    "as_sympy",
    "sympy_entries",
]

#: Hints for the typical mistakes, keyed by a short code. A checker that
#: recognises a mistake returns ``Feedback.wrong(..., mistake=code)``, and its
#: hint starts with ``MISTAKES[code]``.
MISTAKES = {
    "scalar-last": (
        "Your components look like scalar-last order (x, y, z, w). This book "
        "writes q = (s, v) scalar first: (w, x, y, z)."
    ),
    "degrees": (
        "It looks as if the angle went in in degrees. numpy's and quatbook's "
        "trigonometric functions take radians: use np.pi / 2, not 90."
    ),
    "non-unit": (
        "Your quaternion is not a unit quaternion. A rotation quaternion has "
        "norm 1: divide by its norm."
    ),
    "inverse": (
        "This is the inverse rotation: you rotated the other way (q̄ v q "
        "instead of q v q̄, or the conjugate quaternion, or the transposed matrix)."
    ),
    "wrong-order": (
        "The product is in the wrong order. Quaternion multiplication is not "
        "commutative: q1 q2 and q2 q1 differ. Applying q1 first and then q2 is "
        "q2 q1."
    ),
    "half-angle": (
        "The half angle is missing: the rotation by θ about n is "
        "q = (cos(θ/2), sin(θ/2) n), because v ↦ q v q̄ turns by twice the "
        "angle of q."
    ),
    "angle-of-q": (
        "The rotation angle is not the angle α of q = (cos α, n sin α): the map "
        "v ↦ q v q̄ turns by twice that angle, θ = 2α."
    ),
    "double-angle": (
        "This turns by half the intended angle: you halved the angle twice. "
        "q = (cos α, n sin α) already rotates by 2α."
    ),
    "long-arc": (
        "This goes the long way round. When q0 · q1 < 0, take -q1 instead of "
        "q1, so that the angle between them is at most π/2."
    ),
    "lerp": (
        "This is linear interpolation (LERP): (1 - t) q0 + t q1 leaves the unit "
        "sphere and does not move at constant speed."
    ),
    "nlerp": (
        "This is normalized LERP: it stays on the unit sphere but does not move "
        "at constant speed; the angle must grow linearly in t."
    ),
    "swapped": (
        "The two ends are swapped: at t = 0 you should be at q0 and at t = 1 at q1."
    ),
    "sign": "A sign is wrong; compare your answer with the definition term by term.",
    "transpose": (
        "This is the transpose of the expected matrix; check which index is the "
        "row and which the column."
    ),
    "incomplete": (
        "Every value of your family is a solution, but it does not give all of them."
    ),
    "minus-q": (
        "Both q and -q give the same rotation, so each solution q has a partner -q: "
        "the family must contain both."
    ),
    "only-one": "You found one solution, but the exercise asks for all of them.",
    "near-zero-angle": (
        "Your function breaks when the two quaternions (nearly) coincide: sin θ "
        "is 0 there. Fall back to normalized LERP when θ is tiny."
    ),
    "gimbal-lock": (
        "Your function fails at gimbal lock (β = ±π/2), where only α - γ or "
        "α + γ is determined: choose γ = 0 there."
    ),
    "norm-not-squared": (
        "You divided by the norm, but the inverse is q̄ / ‖q‖², with the norm squared."
    ),
    "conjugate-only": (
        "This is the conjugate q̄. It is the inverse only for unit quaternions; in "
        "general divide it by ‖q‖²."
    ),
    "not-squared": "This is the norm, but the determinant is the norm squared.",
}

_STATUS_TITLE = {
    "correct": "Correct",
    "wrong": "Not yet",
    "malformed": "Cannot check this answer",
    "unanswered": "Not answered yet",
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
    def correct_answer(cls, exercise, message="Your answer is correct."):
        """A feedback for a correct answer.

        Examples
        --------
        >>> Feedback.correct_answer("ex-demo").correct
        True
        """
        return cls(exercise, "correct", message)

    @classmethod
    def wrong(cls, exercise, message, hint="", mistake=None):
        """A feedback for a wrong answer; the hint starts with that of `mistake`, if given.

        Examples
        --------
        >>> Feedback.wrong("ex-demo", "Not unit.", mistake="non-unit").hint[:30]
        'Your quaternion is not a unit '
        """
        if mistake is not None:
            hint = f"{MISTAKES[mistake]} {hint}".strip()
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
            "replace the ... in the cell above by your answer and run it again.",
        )

    @property
    def correct(self):
        """``True`` if and only if the answer is correct."""
        return self.status == "correct"

    def __bool__(self):
        return self.correct

    def __str__(self):
        text = f"{_STATUS_MARK[self.status]} {_STATUS_TITLE[self.status]}: {self.message}"
        if self.hint:
            text += f"\nHint: {self.hint}"
        return text

    def __repr__(self):
        return str(self)

    def _repr_html_(self):
        color = _STATUS_COLOR[self.status]
        body = (
            f"<strong>{_STATUS_MARK[self.status]} {_STATUS_TITLE[self.status]}:</strong> "
            f"{html.escape(self.message)}"
        )
        if self.hint:
            body += f"<br><em>Hint:</em> {html.escape(self.hint)}"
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


def checker(exercise):
    """Decorate a checker: turn Malformed/Unanswered/StudentError into a Feedback.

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
            try:
                return function(answer, *args, **kwargs)
            except Unanswered:
                return Feedback.unanswered(exercise)
            except Malformed as error:
                return Feedback.malformed(exercise, str(error))
            except StudentError as error:
                hint = "" if error.mistake else "Call your function on that input yourself to see what happens."
                return Feedback.wrong(exercise, str(error), hint=hint, mistake=error.mistake)

        wrapper.__name__ = function.__name__
        wrapper.__qualname__ = function.__qualname__
        wrapper.__doc__ = function.__doc__
        wrapper.__module__ = function.__module__
        wrapper.__wrapped__ = function
        wrapper.exercise = exercise
        return wrapper

    return decorate


def _describe(value):
    if value is None:
        return "None"
    if isinstance(value, str):
        return f"the string {value!r}"
    return f"a {type(value).__name__}"


def _to_number(element, allow_complex):
    if isinstance(element, (bool, np.bool_)):
        raise Malformed(f"Expected numbers, got the truth value {element}.")
    if element is Ellipsis:
        raise Unanswered
    if isinstance(element, str):
        raise Malformed(
            f"Expected numbers, got the string {element!r}. Type the number itself "
            "(for example np.sqrt(2) / 2), not text."
        )
    free = getattr(element, "free_symbols", None)
    if free:
        names = ", ".join(sorted(str(s) for s in free))
        raise Malformed(f"Expected numbers, got an expression in {names}; give its value.")
    try:
        value = complex(element)
    except (TypeError, ValueError, AttributeError, OverflowError):
        raise Malformed(f"Expected numbers, got {_describe(element)}.") from None
    if not (np.isfinite(value.real) and np.isfinite(value.imag)):
        raise Malformed("Your answer contains NaN or an infinity; every entry must be a finite number.")
    if allow_complex:
        return value
    if abs(value.imag) > 1e-12 * max(1.0, abs(value.real)):
        raise Malformed(f"Expected real numbers, got the complex number {value}.")
    return value.real


def as_array(answer, shape, *, what="an array", allow_complex=False):
    """Coerce a student's numeric answer to a float (or complex) array of a given shape.

    Accepts numbers, lists, tuples, numpy arrays, sympy numbers and matrices
    and ``sympy.Quaternion`` (as ``(a, b, c, d)``, scalar first).

    Parameters
    ----------
    answer : object
        The student's answer.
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
    if answer is Ellipsis:
        raise Unanswered
    if answer is None:
        raise Malformed(f"Expected {what}, got None. Assign your answer to the variable.")
    if isinstance(answer, (str, bytes)):
        raise Malformed(
            f"Expected {what}, got {_describe(answer)}. Enter numbers (a list or a "
            "numpy array), not text: nothing typed as text is evaluated."
        )
    if callable(answer) and not hasattr(answer, "__array__") and not hasattr(answer, "shape"):
        raise Malformed(f"Expected {what}, got a function. Give the values it computes.")
    if isinstance(answer, (dict, set, frozenset)):
        raise Malformed(f"Expected {what}, got {_describe(answer)}.")
    if type(answer).__name__ == "Quaternion" and hasattr(answer, "a"):
        answer = [answer.a, answer.b, answer.c, answer.d]
    if hasattr(answer, "tolist") and hasattr(answer, "shape") and not isinstance(answer, np.ndarray):
        answer = answer.tolist()
    try:
        raw = np.asarray(answer, dtype=object)
    except (ValueError, TypeError):
        raise Malformed(f"Expected {what}, got a ragged list (rows of different lengths).") from None
    if raw.ndim == 2 and len(shape) == 1 and 1 in raw.shape:
        raw = raw.reshape(-1)
    if raw.shape != tuple(shape):
        raise Malformed(f"Expected {what} with shape {tuple(shape)}, got shape {raw.shape}.")
    dtype = complex if allow_complex else float
    flat = [_to_number(element, allow_complex) for element in raw.reshape(-1)]
    return np.array(flat, dtype=dtype).reshape(shape)


def as_quaternion(answer, what="a quaternion (w, x, y, z)"):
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
    try:
        return as_array(answer, (4,), what=what)
    except Malformed as error:
        message = str(error)
        if "got shape (3,)" in message:
            message += " A quaternion has four components, the scalar first."
        raise Malformed(message) from None


def as_vector(answer, what="a vector (x, y, z)", allow_pure_quaternion=True):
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
    if allow_pure_quaternion:
        try:
            q = as_array(answer, (4,), what=what)
        except Malformed:
            pass
        else:
            if abs(q[0]) > 1e-9:
                raise Malformed(
                    f"Expected {what}; got four numbers whose first (scalar) part "
                    f"{q[0]} is not 0, so it is not a pure quaternion either."
                )
            return q[1:]
    return as_array(answer, (3,), what=what)


def as_function(answer, what="a function"):
    """Check that an answer is a function (callable), else raise Malformed.

    Examples
    --------
    >>> as_function(abs) is abs
    True
    >>> as_function(3)
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected a function, got a int. Define it with def and assign the function itself (no parentheses).
    """
    if answer is Ellipsis:
        raise Unanswered
    if not callable(answer):
        raise Malformed(
            f"Expected {what}, got {_describe(answer)}. Define it with def and assign "
            "the function itself (no parentheses)."
        )
    return answer


#: Seconds one call of a student's function may take (where the platform allows a limit).
CALL_TIME_LIMIT = 5.0


class _TimeLimit(BaseException):
    """Raised by the alarm inside a student's function that runs too long."""


def _limited(function, args, seconds):
    import signal
    import threading

    if not hasattr(signal, "setitimer") or threading.current_thread() is not threading.main_thread():
        return function(*args)

    def alarm(signum, frame):
        raise _TimeLimit

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return function(*args)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def call_student(function, *args, time_limit=None):
    """Call the student's function; turn any exception (or a call that hangs) into a StudentError.

    Parameters
    ----------
    function : callable
    *args
        Its arguments.
    time_limit : float, optional
        Seconds the call may take; :data:`CALL_TIME_LIMIT` by default. The
        limit is enforced with SIGALRM on POSIX in the main thread (where
        notebook cells run), and not enforced elsewhere.

    Examples
    --------
    >>> call_student(lambda x: 1 / x, 2)
    0.5
    >>> call_student(lambda x: 1 / x, 0)
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.StudentError: Your function raised ZeroDivisionError (division by zero) for the input 0.
    """
    shown = ", ".join(_short(a) for a in args)
    seconds = CALL_TIME_LIMIT if time_limit is None else time_limit
    try:
        with np.errstate(all="ignore"):
            return _limited(function, args, seconds)
    except _TimeLimit:
        raise StudentError(
            f"Your function did not return within {seconds:g} s for the input {shown}. "
            "Is there a loop that never ends?"
        ) from None
    except Exception as error:  # the student's code may raise anything
        raise StudentError(
            f"Your function raised {type(error).__name__} ({error}) for the input {shown}."
        ) from None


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
    if value is Ellipsis:
        raise Unanswered
    if value is None:
        raise StudentError(
            f"{context} your function returned None, not {what}. Does it end with a return statement?"
        )
    try:
        return as_array(value, shape, what=what)
    except Malformed as error:
        raise StudentError(f"{context} your function returned something unusable: {error}") from None


def _short(value):
    if isinstance(value, np.ndarray):
        return np.array2string(value, precision=4, separator=", ")
    return repr(value)


def sympy_entries(values, what="sympy expressions"):
    """Convert each value to a sympy expression (strictly: text is refused), or raise Malformed.

    Examples
    --------
    >>> sympy_entries([1, 0.5])
    [1, 0.500000000000000]
    >>> sympy_entries(["x"])
    Traceback (most recent call last):
    ...
    quatbook.exercises._feedback.Malformed: Expected sympy expressions; an entry is the string 'x' (text is not evaluated).
    """
    import sympy

    out = []
    for value in values:
        if isinstance(value, (str, bytes)):
            raise Malformed(f"Expected {what}; an entry is the string {value!r} (text is not evaluated).")
        if isinstance(value, bool) or value is None or value is Ellipsis:
            raise Malformed(f"Expected {what}; an entry is {value!r}.")
        try:
            expr = sympy.sympify(value, strict=True)
        except Exception:  # sympify raises several kinds of errors on odd input
            raise Malformed(f"Expected {what}; an entry is {_describe(value)}.") from None
        if not isinstance(expr, sympy.Expr):
            raise Malformed(f"Expected {what}; an entry is {_describe(value)}, not an expression.")
        out.append(expr)
    return out


def as_sympy(answer, what="a sympy expression"):
    """Coerce an answer to a sympy object (expression or matrix), refusing strings.

    Python numbers are turned into sympy numbers; floats are kept as floats.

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
    """
    import sympy

    if answer is Ellipsis:
        raise Unanswered
    if answer is None:
        raise Malformed(f"Expected {what}, got None.")
    if isinstance(answer, (str, bytes)):
        raise Malformed(
            f"Expected {what}, got {_describe(answer)}. Build the expression from sympy "
            "symbols, e.g. t = sympy.Symbol('t'); answer = sympy.cos(t) (text is not evaluated)."
        )
    if isinstance(answer, bool):
        raise Malformed(f"Expected {what}, got the truth value {answer}.")
    if isinstance(answer, (sympy.Basic, sympy.MatrixBase)):
        expr = answer
    elif isinstance(answer, numbers.Number):
        expr = sympy.sympify(answer, strict=True)
    elif isinstance(answer, (list, tuple, np.ndarray)):
        try:
            entries = np.array(answer, dtype=object)
        except Exception:  # numpy refuses ragged nesting in several ways
            entries = None
        if entries is None or entries.ndim not in (1, 2) or entries.size == 0:
            raise Malformed(f"Expected {what}, got a list or array that is not a matrix of sympy expressions.")
        values = sympy_entries(entries.ravel().tolist(), what)
        rows = entries.shape[0]
        expr = sympy.Matrix(rows, len(values) // rows, values)
    else:
        raise Malformed(f"Expected {what}, got {_describe(answer)}.")
    if isinstance(expr, sympy.MatrixBase):
        values = list(expr)
    else:
        values = [expr]
    for value in values:
        if value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
            raise Malformed(f"Expected {what}; yours contains NaN or an infinity.")
        boolean = (sympy.logic.boolalg.BooleanAtom, sympy.logic.boolalg.BooleanFunction, sympy.Rel)
        if isinstance(value, boolean):
            raise Malformed(
                f"Expected {what}, got an equation or truth value ({value}); give the expression itself."
            )
    return expr
