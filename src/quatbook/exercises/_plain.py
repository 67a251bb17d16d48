"""A student's answer as plain data: a tree of lists, strings and numbers, read without running its code.

:func:`describe` turns an answer into a *plain tree*, a nested list such as
``["List", ["Integer", "1"], ["Float", 0.5]]``, and it does so by looking only at
exact types (``type(x) is float``, never ``isinstance``, which can call a
property ``__class__`` of the student's object): Python numbers, lists,
tuples, numpy arrays and scalars, sympy numbers, symbols, the functions of
:data:`FUNCTIONS`, ``Add``/``Mul``/``Pow``, matrices and ``Quaternion``. Any
other object becomes a leaf ``["Unknown", "an object of type Foo"]``: no method
of it (``__array__``, ``__float__``, ``tolist``, ``free_symbols``, ...) is ever
called. Undefined sympy functions become ``["Undefined", name]`` and their names
are never executed.

The checkers read the tree in the parent process: :func:`grid` for arrays of
numbers, :func:`evaluate` for the numeric value of an expression (a walk over
the allowed node types; nothing is compiled), :func:`to_sympy` to rebuild a
sympy expression from allowed nodes only, and :func:`terms` for the size an
expansion would have. A tree that came back from a child process is checked by
:func:`validate` first.

Examples
--------
>>> import sympy as sp
>>> describe([1, sp.sqrt(2) / 2])
['List', ['Integer', '1'], ['Mul', ['Rational', '1', '2'], ['Pow', ['Integer', '2'], ['Rational', '1', '2']]]]
>>> describe(sp.Function("f")(sp.Symbol("t")))
['Undefined', 'f']
"""

from __future__ import annotations

import functools
import math
import re
import sys
import types

import numpy as np

from ..i18n import N_, translator

_ = translator("exercises")

__all__ = ["Plain", "describe", "validate", "grid", "evaluate", "to_sympy", "terms", "in_words", "symbols_of",
           "FUNCTIONS", "MAX_NODES", "MAX_TERMS"]

#: Nodes a described answer may have; a larger one becomes ``["TooLarge", ...]``.
MAX_NODES = 20000
#: Terms an expanded expression may have before a symbolic check refuses it as too large.
MAX_TERMS = 2000
#: Digits an integer may have.
MAX_DIGITS = 60
#: Largest integer exponent in a symbolic answer.
MAX_EXPONENT = 200
_MAX_TEXT = 40
_MAX_DEPTH = 60

#: The sympy functions an answer may use: name -> (sympy attribute, numeric function on complex arrays).
FUNCTIONS = {
    "sin": ("sin", np.sin), "cos": ("cos", np.cos), "tan": ("tan", np.tan),
    "cot": ("cot", lambda x: 1 / np.tan(x)), "sec": ("sec", lambda x: 1 / np.cos(x)),
    "csc": ("csc", lambda x: 1 / np.sin(x)),
    "asin": ("asin", np.arcsin), "acos": ("acos", np.arccos), "atan": ("atan", np.arctan),
    "acot": ("acot", lambda x: np.arctan(1 / x)),
    "atan2": ("atan2", lambda y, x: np.arctan2(np.real(y), np.real(x)) + 0j),
    "sinh": ("sinh", np.sinh), "cosh": ("cosh", np.cosh), "tanh": ("tanh", np.tanh),
    "exp": ("exp", np.exp), "log": ("log", np.log), "Abs": ("Abs", lambda x: np.abs(x) + 0j),
    "conjugate": ("conjugate", np.conj), "re": ("re", lambda x: np.real(x) + 0j),
    "im": ("im", lambda x: np.imag(x) + 0j),
}
_ARITY = {"atan2": 2}
_CONSTANTS = {"pi": math.pi, "E": math.e, "I": 1j}
_SPECIAL = ("nan", "oo", "-oo", "zoo")
_HEADS_LEAF = {"None", "Ellipsis", "Bool", "String", "Callable", "Dict", "Set", "Unknown", "TooLarge", "Undefined",
               "Float", "Integer", "Rational", "Complex", "Constant", "Special", "Symbol"}


class Plain:
    """A described answer: the plain tree, marked so that the coercion helpers know it is not a raw answer.

    Examples
    --------
    >>> Plain(["Float", 1.0]).tree
    ['Float', 1.0]
    """

    __slots__ = ("tree",)

    def __init__(self, tree):
        self.tree = tree

    def __repr__(self):
        return f"Plain({self.tree!r})"


class _TooLarge(Exception):
    pass


def _type_name(cls):
    """The name of a class, read without running a metaclass property."""
    return type.__dict__["__name__"].__get__(cls, type)


def _short(text):
    return text if len(text) <= _MAX_TEXT else text[:_MAX_TEXT] + "…"


def _sympy_tables():
    """Exact sympy classes -> how to describe them (empty if sympy was never imported)."""
    sp = sys.modules.get("sympy")
    if sp is None:
        return None
    tables = getattr(_sympy_tables, "cache", None)
    if tables is not None:
        return tables
    from sympy.algebras.quaternion import Quaternion
    from sympy.core import numbers as n
    from sympy.core.function import UndefinedFunction

    integers = {n.Integer, n.Zero, n.One, n.NegativeOne}
    rationals = {n.Rational, n.Half}
    special = {n.NaN: "nan", n.Infinity: "oo", n.NegativeInfinity: "-oo", n.ComplexInfinity: "zoo"}
    constants = {n.Pi: "pi", n.Exp1: "E", n.ImaginaryUnit: "I"}
    functions = {getattr(sp, attribute): name for name, (attribute, _) in FUNCTIONS.items()}
    operations = {sp.Add: "Add", sp.Mul: "Mul", sp.Pow: "Pow"}
    matrices = {sp.MutableDenseMatrix, sp.ImmutableDenseMatrix, sp.MutableSparseMatrix, sp.ImmutableSparseMatrix}
    tables = dict(integers=integers, rationals=rationals, special=special, constants=constants,
                  functions=functions, operations=operations, matrices=matrices, quaternion=Quaternion,
                  symbols={sp.Symbol, sp.Dummy}, float=n.Float, undefined=UndefinedFunction, basic=sp.Basic,
                  matrix_base=sp.MatrixBase)
    _sympy_tables.cache = tables
    return tables


_FUNCTION_TYPES = {types.FunctionType, types.BuiltinFunctionType, types.MethodType, functools.partial, np.ufunc}
_NUMPY_FLOATS = {t for t in set(np.sctypeDict.values()) if issubclass(t, np.floating)}
_NUMPY_INTEGERS = {t for t in set(np.sctypeDict.values()) if issubclass(t, np.integer)}
_NUMPY_COMPLEX = {t for t in set(np.sctypeDict.values()) if issubclass(t, np.complexfloating)}


def describe(answer):
    """The plain tree of an answer; never raises, never calls a method of the answer.

    Parameters
    ----------
    answer : object
        Anything.

    Returns
    -------
    list
        The tree (see the module docstring).

    Examples
    --------
    >>> describe((np.array([1.5, 2.0]), None))
    ['Tuple', ['Array', [2], ['Float', 1.5], ['Float', 2.0]], ['None']]
    >>> class Hostile:
    ...     def __array__(self, *args, **kwargs):
    ...         raise RuntimeError("never called")
    >>> describe(Hostile())
    ['Unknown', 'an object of type Hostile']
    """
    budget = [MAX_NODES]
    try:
        return _describe(answer, budget, 0)
    except _TooLarge:
        return ["TooLarge", f"more than {MAX_NODES} numbers or terms"]
    except RecursionError:
        return ["TooLarge", "nested too deeply"]


def _integer(value):
    text = str(value) if abs(value) < 10 ** MAX_DIGITS else None
    return ["Integer", text] if text is not None else ["TooLarge", f"an integer with more than {MAX_DIGITS} digits"]


def _describe(x, budget, depth):
    budget[0] -= 1
    if budget[0] < 0:
        raise _TooLarge
    if depth > _MAX_DEPTH:
        return ["TooLarge", "nested too deeply"]
    t = type(x)
    if x is None:
        return ["None"]
    if x is Ellipsis:
        return ["Ellipsis"]
    if t is bool or t is np.bool_:
        return ["Bool", bool(x)]
    if t is float or t in _NUMPY_FLOATS:
        return ["Float", float(x)]
    if t is int or t in _NUMPY_INTEGERS:
        return _integer(int(x))
    if t is complex or t in _NUMPY_COMPLEX:
        value = complex(x)
        return ["Complex", value.real, value.imag]
    if t is str:
        return ["String", _short(x)]
    if t is bytes:
        return ["String", _short(x.decode("utf-8", "replace"))]
    if t is list or t is tuple:
        if len(x) > MAX_NODES:
            raise _TooLarge
        return ["List" if t is list else "Tuple", *(_describe(item, budget, depth + 1) for item in x)]
    if t is dict:
        return ["Dict"]
    if t is set or t is frozenset:
        return ["Set"]
    if t is np.ndarray or t is np.matrix:
        return _describe_array(x, budget, depth)
    tables = _sympy_tables()
    if tables is not None:
        described = _describe_sympy(x, t, tables, budget, depth)
        if described is not None:
            return described
    if callable(x):
        kind = "function" if t in _FUNCTION_TYPES else f"callable object of type {_short(_type_name(t))}"
        return ["Callable", kind]
    return ["Unknown", f"an object of type {_short(_type_name(t))}"]


def _describe_array(x, budget, depth):
    kind = x.dtype.kind
    shape = [int(n) for n in x.shape]
    if x.size > MAX_NODES or x.size > budget[0]:
        raise _TooLarge
    budget[0] -= x.size
    flat = np.asarray(x).reshape(-1)
    if kind == "f":
        items = [["Float", float(v)] for v in flat.astype(float)]
    elif kind in "iu":
        items = [_integer(int(v)) for v in flat]
    elif kind == "c":
        items = [["Complex", float(v.real), float(v.imag)] for v in flat.astype(complex)]
    elif kind == "b":
        items = [["Bool", bool(v)] for v in flat]
    elif kind in "US":
        items = [["String", _short(str(v))] for v in flat]
    elif kind == "O":
        items = [_describe(v, budget, depth + 1) for v in flat.tolist()]
    else:
        return ["Unknown", f"an array of dtype {_short(str(x.dtype))}"]
    return ["Array", shape, *items]


def _describe_sympy(x, t, tables, budget, depth):
    if t in tables["integers"]:
        return _integer(x.p)
    if t in tables["rationals"]:
        if abs(x.p) >= 10 ** MAX_DIGITS or x.q >= 10 ** MAX_DIGITS:
            return ["TooLarge", f"a fraction with more than {MAX_DIGITS} digits"]
        return ["Rational", str(x.p), str(x.q)]
    if t is tables["float"]:
        return ["Float", float(x)]
    if t in tables["constants"]:
        return ["Constant", tables["constants"][t]]
    if t in tables["special"]:
        return ["Special", tables["special"][t]]
    if t in tables["symbols"]:
        return ["Symbol", _short(x.name)] if type(x.name) is str else ["Unknown", "a symbol without a name"]
    if t in tables["operations"]:
        return [tables["operations"][t], *(_describe(a, budget, depth + 1) for a in x.args)]
    if t in tables["functions"]:
        return ["Function", tables["functions"][t], *(_describe(a, budget, depth + 1) for a in x.args)]
    if type(t) is tables["undefined"]:
        return ["Undefined", _short(_type_name(t))]
    if t in tables["matrices"]:
        rows, cols = x.shape
        if rows * cols > MAX_NODES:
            raise _TooLarge
        return ["Matrix", [int(rows), int(cols)], *(_describe(e, budget, depth + 1) for e in x)]
    if t is tables["quaternion"]:
        return ["Quaternion", *(_describe(e, budget, depth + 1) for e in (x.a, x.b, x.c, x.d))]
    if issubclass(t, (tables["basic"], tables["matrix_base"])):
        return ["Unknown", f"the sympy object {_short(_type_name(t))}"]
    return None


class Garbled(Exception):
    """A tree (from a child process) that is not a well-formed plain tree."""


def validate(tree, _depth=0, _count=None):
    """Check that `tree` (parsed JSON from a child process) is a well-formed plain tree, else raise Garbled.

    Examples
    --------
    >>> validate(["List", ["Float", 1.0]])
    >>> validate(["Float", "1"])
    Traceback (most recent call last):
    ...
    quatbook.exercises._plain.Garbled: malformed leaf ['Float', '1']
    """
    count = [MAX_NODES * 2] if _count is None else _count
    count[0] -= 1
    if count[0] < 0 or _depth > _MAX_DEPTH + 2:
        raise Garbled("too large")
    if type(tree) is not list or not tree or type(tree[0]) is not str:
        raise Garbled(f"not a node: {tree!r:.60}")
    head, rest = tree[0], tree[1:]
    leaf = _LEAF_CHECKS.get(head)
    if leaf is not None:
        if not leaf(rest):
            raise Garbled(f"malformed leaf {tree!r:.60}")
        return
    if head in ("List", "Tuple", "Add", "Mul"):
        children = rest
    elif head == "Pow":
        if len(rest) != 2:
            raise Garbled("Pow needs two arguments")
        children = rest
    elif head == "Function":
        if not rest or type(rest[0]) is not str or rest[0] not in FUNCTIONS:
            raise Garbled("unknown function")
        children = rest[1:]
        if len(children) != _ARITY.get(rest[0], 1):
            raise Garbled("wrong number of arguments")
    elif head in ("Array", "Matrix"):
        if not rest or type(rest[0]) is not list or not all(type(n) is int and 0 <= n <= MAX_NODES for n in rest[0]):
            raise Garbled("bad shape")
        if head == "Matrix" and len(rest[0]) != 2:
            raise Garbled("bad matrix shape")
        if math.prod(rest[0]) != len(rest) - 1:
            raise Garbled("shape does not match the entries")
        children = rest[1:]
    elif head == "Quaternion":
        if len(rest) != 4:
            raise Garbled("a quaternion has four parts")
        children = rest
    else:
        raise Garbled(f"unknown node {head!r:.40}")
    for child in children:
        validate(child, _depth + 1, count)


def _strings(rest, n):
    return len(rest) == n and all(type(v) is str for v in rest)


def _floats(rest, n):
    return len(rest) == n and all(type(v) in (float, int) for v in rest)


_LEAF_CHECKS = {
    "None": lambda r: not r, "Ellipsis": lambda r: not r, "Dict": lambda r: not r, "Set": lambda r: not r,
    "Bool": lambda r: len(r) == 1 and type(r[0]) is bool,
    "String": lambda r: _strings(r, 1), "Callable": lambda r: _strings(r, 1), "Unknown": lambda r: _strings(r, 1),
    "TooLarge": lambda r: _strings(r, 1), "Undefined": lambda r: _strings(r, 1), "Symbol": lambda r: _strings(r, 1),
    "Float": lambda r: len(r) == 1 and type(r[0]) in (float, int), "Complex": lambda r: _floats(r, 2),
    "Integer": lambda r: _strings(r, 1) and _is_int(r[0]),
    "Rational": lambda r: _strings(r, 2) and _is_int(r[0]) and _is_int(r[1]) and int(r[1]) > 0,
    "Constant": lambda r: _strings(r, 1) and r[0] in _CONSTANTS,
    "Special": lambda r: _strings(r, 1) and r[0] in _SPECIAL,
}


def _is_int(text):
    return 0 < len(text) <= MAX_DIGITS + 1 and (text.isdigit() or (text[0] == "-" and text[1:].isdigit()))


#: what :func:`describe` writes into a leaf (plain English data, also from a child process), and how
#: :func:`in_words` says it in the language in use
_DESCRIBED = [
    (re.compile(r"an object of type (?P<name>.*)", re.S), N_("an object of type {name}")),
    (re.compile(r"callable object of type (?P<name>.*)", re.S), N_("callable object of type {name}")),
    (re.compile(r"an array of dtype (?P<dtype>.*)", re.S), N_("an array of dtype {dtype}")),
    (re.compile(r"the sympy object (?P<name>.*)", re.S), N_("the sympy object {name}")),
    (re.compile(r"a symbol without a name"), N_("a symbol without a name")),
    (re.compile(r"more than (?P<count>\d+) numbers or terms"), N_("more than {count} numbers or terms")),
    (re.compile(r"nested too deeply"), N_("nested too deeply")),
    (re.compile(r"an integer with more than (?P<digits>\d+) digits"), N_("an integer with more than {digits} digits")),
    (re.compile(r"a fraction with more than (?P<digits>\d+) digits"), N_("a fraction with more than {digits} digits")),
]


def described(text):
    """One of :func:`describe`'s phrases (``["Unknown", "an object of type Foo"]``) in the language in use.

    >>> described("an object of type Foo"), described("something else")
    ('an object of type Foo', 'something else')
    """
    for pattern, message in _DESCRIBED:
        match = pattern.fullmatch(text)
        if match:
            return _(message).format(**match.groupdict())
    return text


def in_words(tree):
    """How to name what a leaf or container is, in a message: "an integer", "a list of 3 items", ...

    Examples
    --------
    >>> in_words(describe(3)), in_words(describe(np.zeros((2, 5)))), in_words(describe({"w": 1}))
    ('an integer', 'an array of shape (2, 5)', 'a dictionary')
    >>> in_words(describe([1])), in_words(describe((1, 2))), in_words(describe([]))
    ('a list of 1 item', 'a tuple of 2 items', 'an empty list')
    """
    head = tree[0]
    if head in ("List", "Tuple"):
        n = len(tree) - 1
        if head == "List":
            return _("an empty list") if n == 0 else _("a list of 1 item") if n == 1 else \
                _("a list of {n} items").format(n=n)
        return _("an empty tuple") if n == 0 else _("a tuple of 1 item") if n == 1 else \
            _("a tuple of {n} items").format(n=n)
    if head == "Array":
        return _("an array of shape {shape}").format(shape=tuple(tree[1]))
    if head == "Matrix":
        return _("a {rows}×{cols} sympy Matrix").format(rows=tree[1][0], cols=tree[1][1])
    words = {
        "None": "None", "Ellipsis": "...", "Dict": N_("a dictionary"), "Set": N_("a set"), "Float": N_("a number"),
        "Integer": N_("an integer"), "Rational": N_("a fraction"), "Complex": N_("a complex number"),
        "Constant": N_("a constant"), "Quaternion": N_("a sympy Quaternion"), "Symbol": N_("a symbol"),
        "Special": N_("NaN or an infinity"),
    }
    if head in words:
        return _(words[head]) if head not in ("None", "Ellipsis") else words[head]
    if head == "Bool":
        return _("the truth value {value}").format(value=tree[1])
    if head == "String":
        return _("the string {text!r}").format(text=tree[1])
    if head == "Callable":
        return _("a function") if tree[1] == "function" else _("a {kind}").format(kind=described(tree[1]))
    if head in ("Unknown", "TooLarge"):
        return described(tree[1]) if head == "Unknown" else \
            _("something too large to check ({reason})").format(reason=described(tree[1]))
    if head == "Undefined":
        return _("the undefined function {name}").format(name=tree[1])
    return _("an expression")


def symbols_of(tree, found=None):
    """The names of the symbols in a tree.

    Examples
    --------
    >>> import sympy as sp
    >>> sorted(symbols_of(describe(sp.Symbol("t") * sp.Symbol("s") + 1)))
    ['s', 't']
    """
    found = set() if found is None else found
    if tree[0] == "Symbol":
        found.add(tree[1])
    elif tree[0] in ("List", "Tuple", "Add", "Mul", "Pow", "Quaternion"):
        for child in tree[1:]:
            symbols_of(child, found)
    elif tree[0] == "Function":
        for child in tree[2:]:
            symbols_of(child, found)
    elif tree[0] in ("Array", "Matrix"):
        for child in tree[2:]:
            symbols_of(child, found)
    return found


def undefined_of(tree, found=None):
    """The names of undefined functions (and unknown objects) in a tree, as words for a message."""
    found = [] if found is None else found
    head = tree[0]
    if head == "Undefined":
        found.append(f"the undefined function {tree[1]!r}")
    elif head == "Unknown":
        found.append(tree[1])
    elif head in ("List", "Tuple", "Add", "Mul", "Pow", "Quaternion"):
        for child in tree[1:]:
            undefined_of(child, found)
    elif head in ("Function", "Array", "Matrix"):
        for child in tree[2:]:
            undefined_of(child, found)
    return found


_EXPRESSION_HEADS = {"Float", "Integer", "Rational", "Complex", "Constant", "Special", "Symbol", "Add", "Mul", "Pow",
                     "Function", "Undefined"}


def is_expression(tree):
    """Whether a node is a number or an expression (not a container, text, None, ...)."""
    return tree[0] in _EXPRESSION_HEADS


def grid(tree):
    """Split a container tree into its shape and the flat list of its leaves (numbers or expressions).

    Returns
    -------
    shape : tuple of int
    leaves : list

    Raises
    ------
    ValueError
        For a ragged nesting (rows of different lengths).

    Examples
    --------
    >>> grid(describe([[1, 2], [3, 4]]))[0]
    (2, 2)
    """
    head = tree[0]
    if head == "Array" or head == "Matrix":
        shape, items = tuple(tree[1]), tree[2:]
        if all(not _is_container(item) for item in items):
            return shape, list(items)
        parts = [grid(item) for item in items]
    elif head == "Quaternion":
        return (4,), list(tree[1:])
    elif head in ("List", "Tuple"):
        shape, parts = (len(tree) - 1,), [grid(item) for item in tree[1:]]
    else:
        return (), [tree]
    inner = {p[0] for p in parts}
    if len(inner) > 1:
        raise ValueError("ragged")
    inner_shape = inner.pop() if inner else ()
    return shape + inner_shape, [leaf for _, leaves in parts for leaf in leaves]


def _is_container(tree):
    return tree[0] in ("Array", "Matrix", "Quaternion", "List", "Tuple")


def evaluate(tree, values=None):
    """The numeric value of an expression tree, as complex numbers; symbols take their `values`.

    A walk over the allowed nodes with numpy; nothing is compiled or executed.

    Parameters
    ----------
    tree : list
        An expression tree (see :func:`is_expression`).
    values : dict, optional
        Symbol name -> number or array (arrays broadcast).

    Returns
    -------
    complex or numpy.ndarray of complex

    Raises
    ------
    KeyError
        For a symbol without a value.
    ValueError
        For a node that is not a number or an allowed operation.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> evaluate(describe(sp.cos(t) ** 2 + sp.sin(t) ** 2), {"t": np.array([0.3, 1.2])}).real
    array([1., 1.])
    """
    values = values or {}
    with np.errstate(all="ignore"):
        return _evaluate(tree, values)


def _evaluate(tree, values):
    head = tree[0]
    if head == "Float":
        return complex(tree[1])
    if head == "Integer":
        return complex(float(int(tree[1])))
    if head == "Rational":
        return complex(int(tree[1]) / int(tree[2]))
    if head == "Complex":
        return complex(tree[1], tree[2])
    if head == "Constant":
        return complex(_CONSTANTS[tree[1]])
    if head == "Special":
        return complex(math.nan, math.nan)
    if head == "Symbol":
        return np.asarray(values[tree[1]], dtype=complex) if not np.isscalar(values[tree[1]]) else complex(
            values[tree[1]])
    if head == "Add":
        total = 0j
        for child in tree[1:]:
            total = total + _evaluate(child, values)
        return total
    if head == "Mul":
        product = 1 + 0j
        for child in tree[1:]:
            product = product * _evaluate(child, values)
        return product
    if head == "Pow":
        base, exponent = _evaluate(tree[1], values), _evaluate(tree[2], values)
        if tree[2][0] == "Integer" and abs(int(tree[2][1])) <= MAX_EXPONENT:
            n = int(tree[2][1])
            return np.power(base, n) if n >= 0 else 1 / np.power(base, -n)
        if np.ndim(base) == 0 and np.ndim(exponent) == 0:
            try:
                return complex(base) ** complex(exponent) if base != 0 else (
                    0j if exponent.real > 0 else complex(math.inf, 0))
            except (OverflowError, ZeroDivisionError):
                return complex(math.nan, math.nan)
        return np.power(np.asarray(base, dtype=complex), exponent)
    if head == "Function":
        function = FUNCTIONS[tree[1]][1]
        args = [np.asarray(_evaluate(child, values), dtype=complex) for child in tree[2:]]
        result = function(*args)
        return complex(result) if np.ndim(result) == 0 else result
    raise ValueError(f"not a number: {head}")


def to_sympy(tree, symbols):
    """Rebuild a sympy expression from an expression tree, with allowed nodes and the given symbols only.

    Parameters
    ----------
    tree : list
        An expression tree.
    symbols : dict
        Symbol name -> the sympy Symbol to use (the checker's own, with its assumptions).

    Returns
    -------
    sympy.Expr

    Raises
    ------
    ValueError
        For anything else: text, an undefined function, an unknown symbol, NaN or an infinity.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t", real=True)
    >>> to_sympy(describe(sp.cos(sp.Symbol("t")) / 2), {"t": t})
    cos(t)/2
    """
    import sympy as sp

    def build(node):
        head = node[0]
        if head == "Float":
            if not math.isfinite(node[1]):
                raise ValueError("NaN or an infinity")
            return sp.Float(node[1])
        if head == "Integer":
            return sp.Integer(int(node[1]))
        if head == "Rational":
            return sp.Rational(int(node[1]), int(node[2]))
        if head == "Complex":
            if not (math.isfinite(node[1]) and math.isfinite(node[2])):
                raise ValueError("NaN or an infinity")
            return sp.Float(node[1]) + sp.I * sp.Float(node[2])
        if head == "Constant":
            return {"pi": sp.pi, "E": sp.E, "I": sp.I}[node[1]]
        if head == "Symbol":
            return symbols[node[1]]
        if head == "Add":
            return sp.Add(*map(build, node[1:]))
        if head == "Mul":
            return sp.Mul(*map(build, node[1:]))
        if head == "Pow":
            if node[2][0] == "Integer" and abs(int(node[2][1])) > MAX_EXPONENT:
                raise ValueError("too large")
            return sp.Pow(build(node[1]), build(node[2]))
        if head == "Function":
            return getattr(sp, FUNCTIONS[node[1]][0])(*map(build, node[2:]))
        raise ValueError(head)

    expr = build(tree)
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ValueError("NaN or an infinity")
    return expr


def terms(tree):
    """An upper bound on the number of terms the expansion of an expression tree has.

    Examples
    --------
    >>> import sympy as sp
    >>> s, x, y, z = sp.symbols("s x y z")
    >>> terms(describe((s + x + y + z) ** 40))
    12341
    """
    head = tree[0]
    if head == "Add":
        return sum(terms(c) for c in tree[1:])
    if head == "Mul":
        return math.prod(min(terms(c), 10**9) for c in tree[1:])
    if head == "Pow":
        base = terms(tree[1])
        if tree[2][0] == "Integer":
            n = abs(int(tree[2][1]))
            if base == 1:
                return 1
            return math.comb(min(base, 10**6) + n - 1, n) if n < 10**4 else 10**12
        return max(base, terms(tree[2]))
    if head == "Function":
        return max([1] + [terms(c) for c in tree[2:]])
    return 1
