r"""The book's TeX notation, read back into sympy objects.

Every formula that the ledger displays (a step's two sides, a claim's statement, a theorem
statement in the book) is written in the book's notation and *parsed back* here, in an
explicit environment that names the claim's objects, so that the checker can show that the
formula on the page is the object that was checked.

Values have one of four kinds, and the operators are type-directed as a reader expects:

- scalars (sympy expressions), vectors of R^3 (3x1 ``Matrix``), quaternions (4x1
  ``Matrix``, scalar first), matrices (any other ``Matrix``);
- juxtaposition is the product: scalar times anything, Hamilton's product of quaternions
  (a vector next to a quaternion is the pure quaternion ``(0, v)``), matrix products;
- ``\cdot`` is the dot product of two vectors (or of two quaternions in R^4), else a product;
  ``\times`` is the cross product;
- ``\bar q``, ``\overline{pq}`` the conjugate; ``\|q\|``, ``\lVert q\rVert``, ``|v|`` the norm;
  ``q^{-1}`` the inverse; ``M^{\mathsf T}`` the transpose;
- ``(s, \mathbf v)`` is a quaternion, ``(a, b, c)`` a vector, ``\begin{pmatrix}...`` a matrix;
- ``\sin t\theta`` is ``sin(tθ)``, ``\sin(1-t)\theta`` is ``sin((1-t)θ)``, and a function's
  argument stops at a spacing command, a bold letter, a parenthesis or another function.

Nothing is evaluated from the string: the tokens are read by a small recursive-descent
parser (sympy's own ``parse_latex`` with the lark backend knows neither bold vectors nor
norms nor pairs, and its products are commutative). Anything it does not know is an error
that names the TeX and the position.

Examples
--------
>>> import sympy as sp
>>> from quatbook.proofs import symbolic as Q
>>> env = {r"\mathbf r": Q.vector3("r"), r"\mathbf n": Q.vector3("n")}
>>> parse(r"\mathbf n\times\mathbf r", env) == Q.cross(Q.vector3("n"), Q.vector3("r"))
True
>>> env = {"p": Q.quaternion("p"), "q": Q.quaternion("q")}
>>> parse(r"\overline{pq}", env) == Q.qmul(Q.qconj(env["q"]), Q.qconj(env["p"]))
True
>>> parse(r"\|q\|^2", env)
q_w**2 + q_x**2 + q_y**2 + q_z**2
>>> parse(r"\sin t\theta", {"t": sp.Symbol("t"), r"\theta": sp.Symbol("theta")})
sin(t*theta)
>>> parse(r"q\,\mathbf x", env)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
quatbook.proofs.notation.NotationError: unknown symbol '\mathbf x' at position 3 of 'q\,\mathbf x'; the names ...
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any, Callable

import sympy as sp

from quatbook.proofs import symbolic as Q
from quatbook.proofs._text import N_, _

__all__ = ["NotationError", "Fn", "quaternion_fn", "Relation", "parse", "parse_relations", "parse_statement",
           "default_env", "RELATIONS"]


class NotationError(ValueError):
    """A formula that the notation parser cannot read (names the TeX and the position)."""


@dataclasses.dataclass(frozen=True)
class Fn:
    """A named function of the environment, e.g. ``R(q)``.

    ``bare`` is the value of the name written without arguments (``E`` for
    ``E(α, β, γ)``), or None if the name must be called.
    """

    f: Callable
    bare: Any = None


@dataclasses.dataclass
class Relation:
    """One relation ``lhs op rhs`` of a formula, parsed into sympy objects.

    Iterating gives ``(lhs, rhs, method, hypotheses)`` (for statements: the decision
    procedure and the hypotheses under which the relation is claimed).
    """

    lhs: Any
    rhs: Any
    op: str = "="
    method: str = "expand"
    hypotheses: tuple = ()
    tex: str = ""
    role: str = "conclusion"  # or "premise"
    ideal: tuple | None = None  # generators written as  X \pmod{\langle ...\rangle}
    clause: int = 0
    sides: tuple = ()  # the two sides as parsed (before norms are squared)

    def __iter__(self):
        return iter((self.lhs, self.rhs, self.method, self.hypotheses))


# relation symbols, normalised
RELATIONS = {"=": "=", r"\neq": r"\neq", r"\ne": r"\neq", "<": "<", ">": ">", r"\le": r"\le",
             r"\leq": r"\le", r"\ge": r"\ge", r"\geq": r"\ge", r"\in": r"\in", r"\equiv": "="}
ARROWS = (r"\implies", r"\iff", r"\Longrightarrow", r"\Leftrightarrow", r"\Rightarrow")

SPACING = {r"\,", r"\:", r"\;", r"\!", r"\ ", r"\quad", r"\qquad", "~", r"\enspace",
           r"\thinspace", r"\displaystyle", r"\textstyle"}
SIZING = {r"\bigl", r"\bigr", r"\Bigl", r"\Bigr", r"\biggl", r"\biggr", r"\left", r"\right",
          r"\big", r"\Big", r"\bigg", r"\bigm", r"\Bigm"}
GREEK = {r"\alpha", r"\beta", r"\gamma", r"\delta", r"\theta", r"\varphi", r"\phi", r"\nu",
         r"\tau", r"\mu", r"\lambda", r"\psi", r"\omega", r"\sigma", r"\rho", r"\varepsilon",
         r"\eta", r"\kappa", r"\xi", r"\chi", r"\zeta"}
FONTS = {r"\mathbf", r"\mathrm", r"\mathsf", r"\boldsymbol", r"\mathit", r"\mathbb"}
TRIG = {r"\sin": sp.sin, r"\cos": sp.cos, r"\tan": sp.tan}

_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\s+|.", re.S)


@dataclasses.dataclass(frozen=True)
class _Tok:
    text: str
    pos: int


def _tokens(tex: str):
    out = []
    for m in _TOKEN.finditer(tex):
        t = m.group()
        if t.isspace():
            continue
        out.append(_Tok(t, m.start()))
    return out


# ------------------------------------------------------------------------------ values

@dataclasses.dataclass
class _V:
    kind: str  # "s" scalar, "v" vector, "q" quaternion, "m" matrix, "fn", "pm", "set"
    val: Any


def _wrap(obj) -> _V:
    if isinstance(obj, _V):
        return obj
    if isinstance(obj, Fn):
        return _V("fn", obj)
    if isinstance(obj, sp.MatrixBase):
        m = sp.Matrix(obj)
        if m.shape == (4, 1):
            return _V("q", m)
        if m.shape == (3, 1):
            return _V("v", m)
        return _V("m", m)
    if isinstance(obj, (int, float)):
        return _V("s", sp.Integer(obj) if isinstance(obj, int) else sp.Float(obj))
    if isinstance(obj, sp.Basic):
        return _V("s", obj)
    raise TypeError(f"Expected a sympy expression, Matrix or Fn in the environment, got {obj!r}.")


def _as_q(v: _V) -> _V:
    if v.kind == "q":
        return v
    if v.kind == "v":
        return _V("q", Q.pure(v.val))
    if v.kind == "s":
        return _V("q", sp.Matrix([v.val, 0, 0, 0]))
    raise ValueError(_("expected a quaternion, got a {kind}").format(kind=_kind(v.kind)))


_KIND = {"s": N_("scalar"), "v": N_("vector"), "q": N_("quaternion"), "m": N_("matrix"), "fn": N_("function"),
         "pm": N_("±-pair"), "set": N_("set")}


def _kind(k: str) -> str:
    """The name of a kind of value (:data:`_KIND`) in the language in use (for an error message)."""
    return _(_KIND[k])


def _pm(op):
    """Lift ``op`` over ±-pairs."""
    def lifted(a, b):
        if a.kind == "pm":
            return _V("pm", tuple(lifted(x, b) for x in a.val))
        if b.kind == "pm":
            return _V("pm", tuple(lifted(a, y) for y in b.val))
        return op(a, b)
    return lifted


@_pm
def _add(a: _V, b: _V) -> _V:
    if a.kind == b.kind and a.kind in "svqm":
        if a.kind == "m" and a.val.shape != b.val.shape:
            raise ValueError(_("cannot add matrices of shapes {a} and {b}").format(a=a.val.shape, b=b.val.shape))
        return _V(a.kind, a.val + b.val)
    if {a.kind, b.kind} <= {"s", "v", "q"} and "q" in (a.kind, b.kind):
        return _V("q", _as_q(a).val + _as_q(b).val)
    raise ValueError(_("cannot add a {a} and a {b}").format(a=_kind(a.kind), b=_kind(b.kind)))


def _neg(a: _V) -> _V:
    if a.kind == "pm":
        return _V("pm", tuple(_neg(x) for x in a.val))
    if a.kind in "svqm":
        return _V(a.kind, -a.val)
    raise ValueError(_("cannot negate a {kind}").format(kind=_kind(a.kind)))


@_pm
def _mul(a: _V, b: _V) -> _V:
    """Juxtaposition."""
    if a.kind == "s":
        return _V(b.kind, a.val * b.val) if b.kind in "svqm" else _bad("multiply", a, b)
    if b.kind == "s":
        return _V(a.kind, a.val * b.val) if a.kind in "vqm" else _bad("multiply", a, b)
    if a.kind in "vq" and b.kind in "vq":
        return _V("q", Q.qmul(_as_q(a).val, _as_q(b).val))
    if a.kind == "m" and b.kind in "mv":
        if a.val.shape[1] != b.val.shape[0]:
            raise ValueError(_("cannot multiply matrices of shapes {a} and {b}").format(a=a.val.shape,
                                                                                        b=b.val.shape))
        return _wrap(a.val * b.val)
    if a.kind == "v" and b.kind == "m":
        return _wrap(a.val * b.val)
    if a.kind == "m" and b.kind == "q" and a.val.shape[1] == 4:  # a 4x4 matrix on the coordinates (s, x, y, z)
        return _wrap(a.val * b.val)
    return _bad("multiply", a, b)


#: what a product cannot do, each a whole message (the words around the two kinds differ in Czech)
_BAD = {"multiply": N_("cannot multiply a {a} and a {b}"), "divide": N_("cannot divide a {a} and a {b}"),
        "take the cross product of": N_("cannot take the cross product of a {a} and a {b}"),
        "take the dot product of": N_("cannot take the dot product of a {a} and a {b}")}


def _bad(what, a, b):
    raise ValueError(_(_BAD[what]).format(a=_kind(a.kind), b=_kind(b.kind)))


@_pm
def _cdot(a: _V, b: _V) -> _V:
    if a.kind == b.kind and a.kind in "vq":
        return _V("s", Q.dot(a.val, b.val))
    if "s" in (a.kind, b.kind):
        return _mul(a, b)
    return _bad("take the dot product of", a, b)


@_pm
def _cross(a: _V, b: _V) -> _V:
    if a.kind == b.kind == "v":
        return _V("v", Q.cross(a.val, b.val))
    return _bad("take the cross product of", a, b)


@_pm
def _div(a: _V, b: _V) -> _V:
    if b.kind == "s" and a.kind in "svqm":
        return _V(a.kind, a.val / b.val)
    return _bad("divide", a, b)


def _conj(a: _V) -> _V:
    if a.kind == "q":
        return _V("q", Q.qconj(a.val))
    if a.kind == "s":
        return _V("s", sp.conjugate(a.val))
    if a.kind == "m":
        return _V("m", a.val.conjugate())
    raise ValueError(_("cannot conjugate a {kind}").format(kind=_kind(a.kind)))


def _norm(a: _V) -> _V:
    if a.kind in "vq":
        return _V("s", sp.sqrt(sp.expand(Q.dot(a.val, a.val))))
    if a.kind == "s":
        return _V("s", sp.Abs(a.val))
    raise ValueError(_("cannot take the norm of a {kind}").format(kind=_kind(a.kind)))


def _power(a: _V, e) -> _V:
    if isinstance(e, str):  # transpose
        if a.kind in "mv":
            return _wrap(a.val.T)
        raise ValueError(_("cannot transpose a {kind}").format(kind=_kind(a.kind)))
    if a.kind == "s":
        return _V("s", a.val ** e)
    if not (isinstance(e, sp.Integer) or (isinstance(e, sp.Basic) and e.is_Integer)):
        raise ValueError(_("expected an integer power of a {kind}, got {power}").format(kind=_kind(a.kind), power=e))
    n = int(e)
    if a.kind == "q":
        base = Q.qinv(a.val) if n < 0 else a.val
        out = sp.Matrix([1, 0, 0, 0])
        for _k in range(abs(n)):
            out = Q.qmul(out, base)
        return _V("q", out)
    if a.kind == "m":
        return _V("m", a.val ** n)
    if a.kind == "v" and n == 2:
        return _V("q", Q.qmul(Q.pure(a.val), Q.pure(a.val)))
    raise ValueError(_("cannot raise a {kind} to the power {power}").format(kind=_kind(a.kind), power=e))


def _from_tuple(items) -> _V:
    kinds = [x.kind for x in items]
    if kinds == ["s", "v"]:
        return _V("q", Q.from_scalar_vector(items[0].val, items[1].val))
    if kinds == ["s"] * 3:
        return _V("v", sp.Matrix([x.val for x in items]))
    if kinds == ["s"] * 4:
        return _V("q", sp.Matrix([x.val for x in items]))
    raise ValueError(_("expected a pair (scalar, vector) or a tuple of 3 or 4 scalars, got ({kinds})").format(
        kinds=", ".join(_kind(k) for k in kinds)))


def _unwrap(v: _V):
    if v.kind in "svqm":
        return v.val
    if v.kind == "fn" and v.val.bare is not None:
        return v.val.bare
    raise ValueError(_("a {kind} is not a value").format(kind=_kind(v.kind)))


def quaternion_fn(f, bare=None) -> Fn:
    """A function of one quaternion: a number or a vector argument is read as a quaternion
    (``M(1)``, ``R(\\mathbf r)``)."""
    def g(x):
        m = sp.Matrix(x) if isinstance(x, sp.MatrixBase) else None
        if m is None:
            x = sp.Matrix([x, 0, 0, 0])
        elif m.shape == (3, 1):
            x = Q.pure(m)
        return f(x)
    return Fn(g, bare)


def default_env():
    r"""The names every environment knows: ``\mathbf i, \mathbf j, \mathbf k``, ``\pi``, ``\det`` ...

    Examples
    --------
    >>> default_env()[r"\mathbf k"].T
    Matrix([[0, 0, 0, 1]])
    """
    return {
        r"\mathbf i": sp.Matrix([0, 1, 0, 0]),
        r"\mathbf j": sp.Matrix([0, 0, 1, 0]),
        r"\mathbf k": sp.Matrix([0, 0, 0, 1]),
        r"\mathbf 0": sp.zeros(3, 1),
        r"\pi": sp.pi,
        r"\det": Fn(lambda m: sp.Matrix(m).det()),
        r"\operatorname{vec}": Fn(Q.vec),
        r"\operatorname{scal}": Fn(lambda q: sp.Matrix(q)[0]),
        r"\operatorname{atan2}": Fn(lambda y, x: sp.atan2(y, x)),
    }


# ------------------------------------------------------------------------------ parser

_STOP = {"+", "-", r"\pm", ",", ";", ")", "]", r"\}", "}", "&", r"\\", r"\cdot", r"\times", "/",
         r"\rVert", r"\|", "|", r"\right", r"\bigr", r"\Bigr", r"\biggr", r"\rangle", r"\pmod",
         ":", r"\text", r"\mapsto", r"\to", r"\end"} | set(RELATIONS) | set(ARROWS)


class _Parser:
    def __init__(self, tex: str, env: dict):
        self.tex = tex
        self.toks = _tokens(tex)
        self.i = 0
        self.env = {}
        for key, value in {**default_env(), **env}.items():
            key = re.sub(r"^\\lVert(.*)\\rVert$", r"\\|\1\\|", key.strip(), flags=re.S)
            if key.startswith("\\|"):
                key = " ".join(t.text for t in _tokens(key) if t.text not in SPACING | SIZING)
            self.env[_normalise_name(key)] = value
        self.norm_depth = 0  # inside |...|: a | closes

    # -- helpers
    def peek(self, k=0):
        j = self.i + k
        return self.toks[j].text if j < len(self.toks) else None

    def pos(self):
        return self.toks[self.i].pos if self.i < len(self.toks) else len(self.tex)

    def error(self, msg, pos=None, hint=""):
        pos = self.pos() if pos is None else pos
        raise NotationError(_("{message} at position {pos} of '{tex}'{hint}").format(message=msg, pos=pos,
                                                                                    tex=self.tex, hint=hint))

    def take(self, expected=None):
        t = self.peek()
        if t is None:
            self.error(_("expected {expected!r}, got the end").format(expected=expected) if expected
                       else _("unexpected end"))
        if expected is not None and t != expected:
            self.error(_("expected {expected!r}, got {got!r}").format(expected=expected, got=t))
        self.i += 1
        return t

    def skip_noise(self):
        """Skip spacing and sizing; True if a spacing command was skipped."""
        spaced = False
        while self.peek() in SPACING or self.peek() in (r"\bigl", r"\Bigl", r"\biggl", r"\left",
                                                        r"\big", r"\Big", r"\bigg"):
            if self.peek() in SPACING:
                spaced = True
            self.i += 1
        return spaced

    def closer(self):
        """Skip a right-size command (\\bigr, \\right) before a closing delimiter."""
        while self.peek() in (r"\bigr", r"\Bigr", r"\biggr", r"\right", r"\big", r"\Big"):
            self.i += 1
        self.skip_noise()

    def group_tokens(self):
        """The raw tokens of one TeX argument: a braced group or a single token."""
        self.skip_noise()
        if self.peek() == "{":
            self.take("{")
            depth, out = 1, []
            while True:
                t = self.take()
                if t == "{":
                    depth += 1
                elif t == "}":
                    depth -= 1
                    if depth == 0:
                        return out
                out.append(t)
        return [self.take()]

    # -- grammar
    def expr(self, allow_pm=True):
        self.skip_noise()
        sign = None
        if self.peek() in ("+", "-", r"\pm"):
            sign = self.take()
        value = self.term()
        if sign == "-":
            value = _neg(value)
        elif sign == r"\pm":
            value = _V("pm", (value, _neg(value)))
        while True:
            self.skip_noise()
            op = self.peek()
            if op not in ("+", "-", r"\pm"):
                return value
            at = self.pos()
            self.take()
            rhs = self.term()
            try:
                if op == "+":
                    value = _add(value, rhs)
                elif op == "-":
                    value = _add(value, _neg(rhs))
                else:
                    value = _V("pm", (_add(value, rhs), _add(value, _neg(rhs))))
            except ValueError as e:
                self.error(str(e), at)

    def term(self):
        value = self.product()
        while True:
            self.skip_noise()
            op = self.peek()
            if op not in (r"\cdot", r"\times", "/"):
                return value
            at = self.pos()
            self.take()
            rhs = self.product()
            try:
                value = {r"\cdot": _cdot, r"\times": _cross, "/": _div}[op](value, rhs)
            except ValueError as e:
                self.error(str(e), at)

    def at_stop(self):
        t = self.peek()
        if t in (r"\|", "|"):
            return self.norm_depth > 0  # a closing bar, else an opening one
        return t is None or t in _STOP

    def product(self):
        self.skip_noise()
        if self.peek() == r"\text":
            self.error(_("prose (\\text) inside a formula"))
        if self.at_stop():
            self.error(_("expected a formula, got {got!r}").format(got=self.peek() or _("the end")))
        at = self.pos()
        value = self.postfix()
        while True:
            self.skip_noise()
            if self.at_stop():
                return value
            at = self.pos()
            rhs = self.postfix()
            try:
                value = _mul(value, rhs)
            except ValueError as e:
                self.error(str(e), at)

    def postfix(self):
        at = self.pos()
        value = self.atom()
        while True:
            if self.peek() == "^":
                self.take("^")
                value = self.superscript(value, at)
            elif (self.peek() in (r"\big", r"\Big", r"\bigr", r"\Bigr") and self.peek(1) == "|"
                  and self.peek(2) == "_"):
                value = self.evaluation(value, at)
            else:
                return value

    def evaluation(self, value, at):
        """``X\big|_{x = a}``: ``X`` with the symbol ``x`` replaced by ``a``."""
        self.i += 3
        self.take("{")
        start, depth = self.i, 1
        while depth:
            t = self.take()
            depth += {"{": 1, "}": -1}.get(t, 0)
        inner = self.tex[self.toks[start].pos:self.toks[self.i - 1].pos]
        sub = _Parser(inner, {})
        sub.env = self.env
        values, ops, _ideal = sub.relation_chain()
        if sub.peek() is not None or ops != ["="]:
            self.error(_("expected x = a after \\big|_"), at)
        old, new = _unwrap(values[0]), _unwrap(values[1])
        if not isinstance(old, sp.Symbol):
            self.error(_("expected a symbol left of = after \\big|_"), at)
        v = _unwrap(value)
        return _wrap(v.xreplace({old: new}))

    def superscript(self, value, at):
        save = self.i
        toks = self.group_tokens()
        if toks in ([r"\mathsf", "T"], [r"\mathsf", "{", "T", "}"], ["T"], [r"\top"], [r"\intercal"]):
            e = "T"
        else:
            self.i = save
            e = self.script_value()
        try:
            return _power(value, e)
        except ValueError as err:
            self.error(str(err), at)

    def script_value(self):
        """A superscript: a braced expression or one token."""
        self.skip_noise()
        if self.peek() == "{":
            self.take("{")
            v = self.expr()
            self.skip_noise()
            self.take("}")
        else:
            v = self.single()
        if v.kind != "s":
            self.error(_("expected a scalar exponent, got a {kind}").format(kind=_kind(v.kind)))
        return v.val

    def single(self):
        """One token as a value (the arguments of \\frac12, \\sqrt2, \\tfrac\\alpha2)."""
        t = self.peek()
        if t is not None and t.isdigit():
            self.take()
            return _V("s", sp.Integer(t))
        if t == "{":
            self.take("{")
            v = self.expr()
            self.skip_noise()
            self.take("}")
            return v
        return self.atom()

    def number(self):
        digits = ""
        while self.peek() is not None and self.peek().isdigit():
            digits += self.take()
        return _V("s", sp.Integer(digits))

    def atom(self):
        self.skip_noise()
        t = self.peek()
        at = self.pos()
        if t is None:
            self.error(_("unexpected end"))
        if t.isdigit():
            return self.number()
        if t == "(":
            return self.paren("(", ")")
        if t == "[":
            return self.paren("[", "]")
        if t == "{":
            self.take("{")
            v = self.expr()
            self.skip_noise()
            self.take("}")
            return v
        if t in (r"\frac", r"\tfrac", r"\dfrac"):
            return self.frac()
        if t == r"\sqrt":
            self.take()
            v = self.single()
            if v.kind == "q" and all(sp.expand(e) == 0 for e in v.val[1:]):
                v = _V("s", sp.expand(v.val[0]))  # a real quaternion, as in sqrt(q q̄)
            if v.kind != "s":
                self.error(_("expected a scalar under the root, got a {kind}").format(kind=_kind(v.kind)), at)
            return _V("s", sp.sqrt(v.val))
        if t in (r"\bar", r"\overline"):
            self.take()
            v = self.single() if t == r"\overline" or self.peek() == "{" else self.name_atom()
            return self.apply(_conj, v, at)
        if t in (r"\|", r"\lVert", "|"):
            return self.norm()
        if t in TRIG:
            return self.trig()
        if t == r"\begin":
            return self.pmatrix()
        if t == r"\mathbf" and self.peek(1) == "{":
            # \mathbf{ij}: a product of bold letters
            self.take()
            self.take("{")
            names = []
            while self.peek() != "}":
                names.append(self.take())
            self.take("}")
            values = [self.lookup(r"\mathbf " + n, at) for n in names]
            if len(values) == 1:
                return self.maybe_call(self.subscripted(r"\mathbf " + names[0], at), at)
            out = values[0]
            for v in values[1:]:
                out = _mul(out, v)
            return out
        if t == r"\text":
            self.error(_("prose (\\text) inside a formula"))
        return self.name_atom()

    def apply(self, f, v, at):
        try:
            return f(v)
        except ValueError as e:
            self.error(str(e), at)

    def name_atom(self):
        at = self.pos()
        name = self.read_name()
        return self.maybe_call(self.subscripted(name, at), at)

    def read_name(self):
        t = self.peek()
        at = self.pos()
        if t in FONTS:
            self.take()
            body = self.group_tokens()
            return t + " " + "".join(body)
        if t == r"\operatorname":
            self.take()
            return r"\operatorname{" + "".join(self.group_tokens()) + "}"
        if t is not None and (t.isalpha() or t in GREEK or t in (r"\pi", r"\det", r"\ell")):
            self.take()
            return t
        self.error(_("unknown symbol {symbol!r}").format(symbol=t), at)

    def subscripted(self, name, at):
        """``name``, its primes and its subscript: the key of the environment."""
        while self.peek() == "'":
            self.take()
            name += "'"
        if self.peek() == "_":
            self.take("_")
            sub = self.group_tokens()
            name += " _ " + (sub[0] if len(sub) == 1 else "{ " + " ".join(sub) + " }")
            name = _normalise_name(name)
        while self.peek() == "'":
            self.take()
            name += "'"
        return self.lookup(name, at)

    def lookup(self, name, at):
        key = _normalise_name(name)
        if key not in self.env:
            known = sorted(_display(k) for k in self.env if not k.startswith("\\operatorname"))
            self.error(_("unknown symbol '{symbol}'").format(symbol=_display(key)), at,
                       hint=_("; the names of this formula's environment are {names}").format(names=", ".join(known)))
        return _wrap(self.env[key])

    def maybe_call(self, v, at):
        if v.kind != "fn":
            return v
        self.skip_noise()
        if self.peek() in ("(", r"\left", r"\bigl", r"\Bigl"):
            args = self.paren("(", ")", raw=True)
        elif v.val.bare is not None:
            return _wrap(v.val.bare)
        else:
            # an operator such as \det applied to the following product
            args = [self.fn_argument()]
        try:
            return _wrap(v.val.f(*[_unwrap(a) for a in args]))
        except (TypeError, ValueError, sp.ShapeError, AttributeError) as e:
            self.error(_("cannot apply the function: {error}").format(error=e), at)

    def fn_argument(self):
        """The argument of ``\\sin t\\theta``, ``\\det J^{\\mathsf T}J``: a first factor, then
        plain letters (no spacing, bold letter, parenthesis or function in between)."""
        value = self.postfix()
        while True:
            t = self.peek()
            if t is None or not (t.isdigit() or (t.isalpha() and len(t) == 1) or t in GREEK):
                return value
            at = self.pos()
            rhs = self.postfix()
            try:
                value = _mul(value, rhs)
            except ValueError as e:
                self.error(str(e), at)

    def trig(self):
        at = self.pos()
        f = TRIG[self.take()]
        power = None
        if self.peek() == "^":
            self.take("^")
            power = self.script_value()
        self.skip_noise()
        arg = self.fn_argument()
        if arg.kind != "s":
            self.error(_("expected a scalar argument, got a {kind}").format(kind=_kind(arg.kind)), at)
        out = f(arg.val)
        return _V("s", out if power is None else out ** power)

    def frac(self):
        at = self.pos()
        self.take()
        save = self.i
        num = self.group_tokens()
        den = self.group_tokens()
        if den and den[0] == "d" and len(den) >= 2 and num and num[0] == "d" and len(num) >= 2:
            # a derivative d X / d t
            self.i = save
            self.take("{")
            self.take("d")
            x = self.expr()
            self.take("}")
            self.take("{")
            self.take("d")
            var = self.read_name()
            self.take("}")
            key = _normalise_name(r"\frac{d}{d" + var + "}")
            if key in self.env:
                return _wrap(self.env[key](_unwrap(x)))
            tv = self.lookup(var, at)
            if tv.kind != "s" or not isinstance(tv.val, sp.Symbol):
                self.error(_("cannot differentiate with respect to {var!r}").format(var=var), at)
            return _wrap(sp.diff(_unwrap(x), tv.val))
        self.i = save
        n = self.single()
        d = self.single()
        try:
            return _div(n, d)
        except ValueError as e:
            self.error(str(e), at)

    def norm(self):
        at = self.pos()
        t = self.take()
        close = {r"\|": r"\|", r"\lVert": r"\rVert", "|": "|"}[t]
        self.norm_depth += 1
        first = self.i
        v = self.expr()
        self.norm_depth -= 1
        inner = " ".join(tok.text for tok in self.toks[first:self.i]
                         if tok.text not in SPACING and tok.text not in SIZING)
        self.closer()
        self.take(close)
        key = _normalise_name(r"\| " + inner + r" \|")
        if key in self.env:  # the environment names this norm (e.g. ‖p‖ = ν with ν² = ‖p‖²)
            return _wrap(self.env[key])
        return self.apply(_norm, v, at)

    def paren(self, open_, close, raw=False):
        at = self.pos()
        self.skip_noise()
        self.take(open_)
        items = []
        while True:
            items.append(self.expr())
            self.skip_noise()
            self.closer()
            if self.peek() == ",":
                self.take(",")
                continue
            self.take(close)
            break
        if raw:
            return items
        if open_ == "[":
            self.error(_("an interval is not a value"), at)
        if len(items) == 1:
            return items[0]
        try:
            return _from_tuple(items)
        except ValueError as e:
            self.error(str(e), at)

    def pmatrix(self):
        at = self.pos()
        self.take(r"\begin")
        env = "".join(self.group_tokens())
        if env not in ("pmatrix", "bmatrix"):
            self.error(_("unknown environment {env!r}").format(env=env), at)
        rows, row = [], []
        while True:
            v = self.expr()
            if v.kind != "s":
                self.error(_("expected a scalar matrix entry, got a {kind}").format(kind=_kind(v.kind)), at)
            row.append(v.val)
            self.skip_noise()
            t = self.take()
            if t == "&":
                continue
            rows.append(row)
            row = []
            if t == r"\\":
                continue
            if t == r"\end":
                if "".join(self.group_tokens()) != env:
                    self.error(_("expected \\end{{{env}}}").format(env=env), at)
                break
            self.error(_("unexpected {token!r} in a matrix").format(token=t))
        if len({len(r) for r in rows}) != 1:
            self.error(_("matrix rows of different lengths"), at)
        return _V("m", sp.Matrix(rows))

    def set_value(self):
        """The right side of ``\\in``: a set (kept as its TeX)."""
        start = self.pos()
        depth = 0
        while self.peek() is not None:
            t = self.peek()
            if depth == 0 and (t in (",", ":", r"\quad", r"\qquad", r"\text") or t in ARROWS
                               or t in RELATIONS):
                break
            if t in ("(", "[", "{"):
                depth += 1
            elif t in (")", "]", "}"):
                if depth == 0:
                    break
                depth -= 1
            self.i += 1
        return _V("set", self.tex[start:self.pos()].strip())

    # -- relations
    def relation_chain(self):
        """``e0 op1 e1 op2 e2 ...``; returns ``(values, ops, ideal)``."""
        values = [self.expr()]
        ops = []
        ideal = None
        while True:
            self.skip_noise()
            t = self.peek()
            if t not in RELATIONS:
                break
            self.take()
            op = RELATIONS[t]
            ops.append(op)
            values.append(self.set_value() if op == r"\in" else self.expr())
        self.skip_noise()
        if self.peek() == r"\pmod":
            self.take()
            self.take("{")
            self.skip_noise()
            self.take(r"\langle")
            gens = []
            while True:
                gens.append(self.expr())
                self.skip_noise()
                if self.peek() == ",":
                    self.take(",")
                    continue
                break
            self.take(r"\rangle")
            self.take("}")
            ideal = tuple(_unwrap(g) for g in gens)
        return values, ops, ideal


def _normalise_name(name: str) -> str:
    r"""The key of a name: ``\mathbf{r}_{1}`` and ``\mathbf r_1`` -> ``\mathbf r _ 1``."""
    toks = [t.text for t in _tokens(name)]
    out = []
    k = 0
    while k < len(toks):
        if toks[k] == "{" and k + 2 < len(toks) and toks[k + 2] == "}":
            out.append(toks[k + 1])
            k += 3
            continue
        out.append(toks[k])
        k += 1
    return " ".join(out)


def _display(key: str) -> str:
    """A key as TeX again (``\\mathbf r _ 1`` -> ``\\mathbf r_1``)."""
    out = ""
    for tok in key.split(" "):
        if out and re.search(r"\\[A-Za-z]+$", out) and tok[:1].isalnum():
            out += " "
        out += tok
    return out


def _values(values):
    out = []
    for v in values:
        if v.kind == "pm":
            out.append(tuple(_unwrap(x) for x in v.val))
        elif v.kind == "set":
            out.append(v.val)
        else:
            out.append(_unwrap(v))
    return out


def parse(tex: str, env: dict):
    """The value of one formula ``tex`` (no relation) in ``env``.

    Parameters
    ----------
    tex : str
        The TeX, in the book's notation.
    env : dict
        name -> value: a sympy expression (scalar), a 3x1 Matrix (vector), a 4x1 Matrix
        (quaternion, scalar first), another Matrix, or an :class:`Fn`.

    Returns
    -------
    sympy expression or Matrix

    Raises
    ------
    NotationError
        Naming the TeX and the position of what could not be read.

    Examples
    --------
    >>> import sympy as sp
    >>> s, x = sp.symbols("s x")
    >>> parse(r"\\bigl(s, (x, 0, 0)\\bigr)", {"s": s, "x": x}).T
    Matrix([[s, x, 0, 0]])
    >>> parse(r"\\cos^2\\alpha", {r"\\alpha": sp.Symbol("alpha")})
    cos(alpha)**2
    """
    p = _Parser(tex, env)
    v = p.expr()
    p.skip_noise()
    if p.peek() is not None:
        p.error(f"unexpected {p.peek()!r}")
    if v.kind == "pm":
        p.error("a ± outside a relation")
    try:
        return _unwrap(v)
    except ValueError as e:
        p.error(str(e), 0)


def parse_relations(tex: str, env: dict):
    """The relations of one formula ``a = b = c``, ``a \\neq b``, ``x \\pmod{\\langle ...\\rangle}``.

    Returns
    -------
    (values, ops, ideal)
        ``values`` has one more entry than ``ops``; a ``\\pm`` side is a tuple of its two
        values, the right side of ``\\in`` is the set's TeX; ``ideal`` is the tuple of
        generators after ``\\pmod``, or None.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> parse_relations("x^2 - 1 = (x - 1)(x + 1)", {"x": x})
    ([x**2 - 1, (x - 1)*(x + 1)], ['='], None)
    """
    p = _Parser(tex, env)
    values, ops, ideal = p.relation_chain()
    p.skip_noise()
    if p.peek() is not None:
        p.error(f"unexpected {p.peek()!r}")
    return _values(values), ops, ideal


def parse_statement(tex: str, env: dict, lenient: bool = False):
    r"""The formulas of a statement: ``premises \implies conclusions``, clauses separated by
    commas, ``\quad`` or ``\text{...}`` (prose, not a formula).

    Returns
    -------
    list of (role, values, ops, tex, clause)
        ``role`` is ``"premise"`` for the formulas left of ``\implies``/``\iff``, else
        ``"conclusion"``; clauses (each with its own premises) are separated by ``;``.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> [(r, o) for r, _, o, _, _ in parse_statement(r"x = 1 \implies x^2 = 1,\quad x \neq 2", {"x": x})]
    [('premise', ['=']), ('conclusion', ['=']), ('conclusion', ['\\neq'])]
    """
    p = _Parser(tex, env)
    out = []
    role = "conclusion"
    clause = 0
    while True:
        p.skip_noise()
        t = p.peek()
        if t is None:
            break
        if t == ";":
            p.take()
            clause += 1
            role = "conclusion"
            continue
        if t in (",", ":", "."):
            p.take()
            continue
        if t == r"\text":
            p.take()
            p.group_tokens()
            continue
        if t in ARROWS:
            if any(r == "premise" and c == clause for r, *_, c in out):
                p.error("more than one implication in a clause (separate clauses with ';')")
            p.take()
            for k, item in enumerate(out):
                if item[-1] == clause:
                    out[k] = ("premise",) + item[1:]
            continue
        start = p.pos()
        values, ops, ideal = p.relation_chain()
        if ideal is not None:
            p.error("\\pmod in a statement", start)
        if not ops:
            if lenient:
                continue
            p.error("expected a relation (=, \\neq, <, \\in, ...)", start)
        ftex = re.sub(r"(\\[,;:! ]|\\q?quad|\s)+$", "", p.tex[start:p.pos()])
        out.append((role, _values(values), ops, ftex.strip(), clause))
    return out


# ------------------------------------------------------------------- the ledger's checks

def _has_root(expr) -> bool:
    return any(not a.base.is_Rational for a in sp.sympify(expr).atoms(sp.Pow)
               if a.exp == sp.Rational(1, 2))


def _as_matrix(x):
    return sp.Matrix(x) if isinstance(x, sp.MatrixBase) else None


def _align(a, b):
    """Bring a 3-vector and a quaternion to one shape (the vector is the pure quaternion)."""
    ma, mb = _as_matrix(a), _as_matrix(b)
    if ma is not None and mb is not None and ma.shape != mb.shape:
        if ma.shape == (3, 1) and mb.shape == (4, 1):
            return Q.pure(ma), mb
        if mb.shape == (3, 1) and ma.shape == (4, 1):
            return ma, Q.pure(mb)
    if ma is not None and mb is None and ma.shape == (4, 1) and sp.sympify(b).is_number is not None:
        return ma, sp.Matrix([b, 0, 0, 0])  # a real number as the quaternion (b, 0)
    if mb is not None and ma is None and mb.shape == (4, 1):
        return sp.Matrix([a, 0, 0, 0]), mb
    if ma is not None and mb is None and ma.shape[0] == ma.shape[1] and b == 0:
        return ma, sp.zeros(*ma.shape)
    return a, b


def _nonneg(e) -> bool:
    """``e >= 0`` by its form: square roots (norms), positive numbers, products, even powers."""
    e = sp.sympify(e)
    if e.is_number:
        return bool(e >= 0)
    if isinstance(e, sp.Pow):
        if e.exp == sp.Rational(1, 2) or (e.exp.is_Integer and e.exp % 2 == 0):
            return True
        return _nonneg(e.base)
    if isinstance(e, sp.Mul):
        return all(_nonneg(f) for f in e.args)
    return bool(e.is_nonnegative)


def _squared(a, b):
    """``a = b`` for two sides that are >= 0 with square roots (norms): compare squares."""
    if (_has_root(a) or _has_root(b)) and _as_matrix(a) is None and _as_matrix(b) is None:
        if _nonneg(a) and _nonneg(b):
            return sp.expand(a**2), sp.expand(b**2)
    return a, b


def _opaque(*objs) -> bool:
    """True if a function that no procedure reduces occurs (atan2): compare by expansion."""
    for o in objs:
        items = list(o) if isinstance(o, sp.MatrixBase) else [o]
        if any(sp.sympify(e).has(sp.atan2) for e in items):
            return True
    return False


def _method_for(objects, hypotheses):
    if _opaque(*objects):
        return "expand"

    def trig(x):
        items = list(x) if isinstance(x, sp.MatrixBase) else [x]
        return any(sp.sympify(e).has(sp.sin, sp.cos, sp.tan) for e in items)
    if any(trig(o) for o in objects) or any(trig(h) for h in hypotheses):
        return "trig substitution"
    return "Groebner" if hypotheses else "expand"


def _polys(a, b):
    """The polynomials ``a - b = 0`` says (entrywise, numerators, nonzero)."""
    a, b = _align(*_squared(a, b))
    diff = (sp.Matrix(a) - sp.Matrix(b)) if _as_matrix(a) is not None else sp.Matrix([a - b])
    out = []
    for e in diff:
        num = sp.expand(sp.fraction(sp.together(e))[0])
        if num != 0:
            out.append(num)
    return out


def _symbols_of_name(x):
    """The entries of ``x`` if it is a name made of independent symbols (``q = (q_w, ...)``)."""
    entries = list(x) if _as_matrix(x) is not None else [x]
    if all(isinstance(e, sp.Symbol) for e in entries) and len(set(entries)) == len(entries):
        return entries
    return None


def _free(x):
    items = list(x) if _as_matrix(x) is not None else [x]
    out = set()
    for e in items:
        out |= sp.sympify(e).free_symbols
    return out


def statement_relations(tex: str, env: dict):
    r"""The relations of a statement, as :class:`Relation` objects with the procedure that
    decides each and the premises of its clause as hypotheses.

    A conclusion ``x = a`` (or ``x = \pm a``) whose left side is a name of independent
    symbols that the right side does not contain is a *solution* of the premises: it is
    checked in the converse direction (every premise holds at ``x = a``), ``op`` "solve".

    Examples
    --------
    >>> import sympy as sp
    >>> from quatbook.proofs import symbolic as Q
    >>> env = {"p": Q.quaternion("p"), "q": Q.quaternion("q")}
    >>> [(r.op, r.method, len(r.hypotheses)) for r in statement_relations(
    ...     r"p\in\mathbb H_1,\ q \in \mathbb H_1 \implies \|pq\| = 1", env)]
    [('\\in', '', 0), ('\\in', '', 0), ('=', 'Groebner', 2)]
    """
    formulas = parse_statement(tex, env)
    relations = []
    hyps_of = {}
    for role, values, ops, ftex, clause in formulas:
        hyps = hyps_of.setdefault(clause, [])
        for a, op, b in zip(values, ops, values[1:]):
            rel = Relation(a, b, op, "", tex=ftex, role=role, sides=(a, b))
            rel.clause = clause
            relations.append(rel)
            if op == r"\in":
                if isinstance(b, str) and re.fullmatch(r"\\mathbb\s*\{?H\}?_\{?1\}?", b.strip()):
                    a2 = Q.dot(a, a) if _as_matrix(a) is not None else a**2
                    if role == "premise":
                        hyps += _polys(a2, 1)
                    else:
                        extra = Relation(a2, sp.Integer(1), "=", tex=ftex, role=role)
                        extra.clause = clause
                        relations.append(extra)
                continue
            if op == "=" and role == "premise" and not (isinstance(a, tuple) or isinstance(b, tuple)):
                if not _opaque(a, b):  # a definition such as tau = atan2(...)/theta is not a polynomial
                    hyps += _polys(a, b)
    for rel in relations:
        hyps = tuple(dict.fromkeys(hyps_of[rel.clause]))
        if rel.role == "premise" or rel.op not in ("=", r"\neq"):
            continue
        rel.hypotheses = hyps
        if rel.op == "=":
            name, other = rel.lhs, rel.rhs
            if isinstance(name, tuple):
                name, other = other, name
            syms = None if isinstance(name, tuple) else _symbols_of_name(name)
            alts = other if isinstance(other, tuple) else (other,)
            if syms is not None and hyps and not any(set(syms) & _free(x) for x in alts):
                rel.op, rel.method, rel.lhs, rel.rhs = "solve", "converse", name, alts
                continue
            if isinstance(rel.lhs, tuple) or isinstance(rel.rhs, tuple):
                rel.op, rel.method = "solve", "converse"  # reported by check_relation
                continue
        lhs, rhs = _align(*_squared(rel.lhs, rel.rhs))
        rel.lhs, rel.rhs = lhs, rhs
        rel.method = "nonzero" if rel.op == r"\neq" else _method_for((lhs, rhs), hyps)
    return relations


def _step(lhs, rhs, method, hypotheses):
    from quatbook.proofs._core import Step

    if method in ("expand", "trigsimp") and hypotheses:
        method = "Groebner"
    if method == "Groebner" and not hypotheses:
        method = "expand"
    return Step(lhs, rhs, method, hypotheses=tuple(hypotheses))


def _holds(lhs, rhs, method, hypotheses) -> str | None:
    """None if ``lhs = rhs`` by ``method`` modulo ``hypotheses``, else why not."""
    from quatbook.proofs._core import _run_procedure as check_step  # the procedure, no guards:
    # a displayed formula is expected to be the checked object itself

    lhs, rhs = _align(lhs, rhs)
    ma, mb = _as_matrix(lhs), _as_matrix(rhs)
    if (ma is None) != (mb is None):
        return "a matrix and a scalar"
    if ma is not None and ma.shape != mb.shape:
        return f"shapes {ma.shape} and {mb.shape}"
    try:
        result = check_step(_step(lhs, rhs, method, hypotheses))
    except Exception as e:  # noqa: BLE001 - a procedure that raises is a failed check
        return f"{type(e).__name__}: {e}"
    if result.ok:
        return None
    res = result.residual
    text = str(res)
    return "residual " + (text if len(text) < 200 else text[:200] + "...")


def check_relation(rel: Relation) -> str | None:
    """None if a statement's relation holds by its procedure, else why not (pm: the converse,
    each alternative satisfies the premises)."""
    if rel.op == "=":
        return _holds(rel.lhs, rel.rhs, rel.method, rel.hypotheses)
    if rel.op == r"\neq":
        from quatbook.proofs._core import _run_procedure as check_step

        lhs, rhs = _align(rel.lhs, rel.rhs)
        if _opaque(lhs, rhs):
            diff = sp.Matrix(lhs) - sp.Matrix(rhs) if _as_matrix(lhs) is not None else lhs - rhs
            return None if sp.expand(diff) != 0 else "the two sides are equal"
        try:
            ok = check_step(_nonzero(lhs, rhs, rel.hypotheses)).ok
        except Exception as e:  # noqa: BLE001
            return f"{type(e).__name__}: {e}"
        return None if ok else "the two sides are equal"
    if rel.op == "solve":
        syms = _symbols_of_name(rel.lhs) if not isinstance(rel.lhs, tuple) else None
        if syms is None or not isinstance(rel.rhs, tuple):
            return "x = a (or x = \\pm a) needs a name x of independent symbols on one side"
        if not any(h.free_symbols & set(syms) for h in rel.hypotheses):
            return "no premise constrains the left side: nothing to check"
        for alt in rel.rhs:
            _lhs, alt = _align(rel.lhs, alt)
            values = list(alt) if _as_matrix(alt) is not None else [alt]
            sub = dict(zip(syms, values))
            others = tuple(h for h in rel.hypotheses if not (h.free_symbols & set(syms)))
            for h in rel.hypotheses:
                if not (h.free_symbols & set(syms)):
                    continue
                hs = sp.expand(h.xreplace(sub))
                why = _holds(hs, 0, _method_for([hs], others), others)
                if why is not None:
                    return f"the premise {h} = 0 fails at {alt}: {why}"
        return None
    return None


def _nonzero(lhs, rhs, hypotheses):
    from quatbook.proofs._core import Step

    return Step(lhs, rhs, "nonzero", hypotheses=tuple(hypotheses))


def _ideal_equal(gens, hypotheses) -> str | None:
    """None if the ideal generated by the entries of ``gens`` is that of ``hypotheses``."""
    from quatbook.proofs._core import reduce_residual

    polys = []
    for g in gens:
        polys += [e for e in (list(g) if _as_matrix(g) is not None else [g]) if sp.expand(e) != 0]
    polys = [sp.expand(sp.fraction(sp.together(p))[0]) for p in polys]
    for h in hypotheses:
        if reduce_residual(h, polys, trig=False) != 0:
            return f"the hypothesis {h} = 0 is not in the ideal written"
    for p in polys:
        if reduce_residual(p, hypotheses, trig=False) != 0:
            return f"the generator {p} is not among the hypotheses"
    return None


def _compare_side(tex, obj, step, env, assume=()):
    """Why the displayed ``tex`` is not the step's object ``obj`` (None if it is).

    The step's method decides, but without the step's hypotheses (only the environment's
    definitions ``ASSUME``): stricter than the step, so that a display may not differ from its
    object by an element of the hypotheses' ideal (``x^2 - y^2 + z^2`` for ``x^2 + y^2 + z^2``).
    """
    try:
        return _compare_side_raising(tex, obj, step, env, assume)
    except Exception as e:  # noqa: BLE001 - a comparison that raises is a mismatch
        return f"'{tex}': {type(e).__name__}: {e}"


def _compare_side_raising(tex, obj, step, env, assume=()):
    try:
        values, ops, ideal = parse_relations(tex, env)
    except NotationError as e:
        return str(e)
    if any(op != "=" for op in ops):
        return f"a side may only contain '=', got {', '.join(ops)}"
    method = step.method
    hyps = tuple(assume)  # stricter than the step: the display must be its object without the step's hypotheses
    if method in ("nonzero", "inequality"):
        method = "trig substitution"
    if method in ("rewriting", "prose", "sum of squares"):
        method = "expand"
    if step.method == "inequality":
        hyps = tuple(assume)  # its hypotheses are relations in the variable, not polynomials
    if any(isinstance(h, sp.core.relational.Relational) for h in hyps):
        hyps = tuple(h for h in hyps if not isinstance(h, sp.core.relational.Relational))
    for v in values:
        if isinstance(v, (tuple, str)):
            return "a \\pm or a set is not a side of a step"
        why = _holds(v, obj, method, hyps)
        if why is not None:
            return f"'{tex}' is not the checked object: {why}"
    if ideal is not None:
        why = _ideal_equal(ideal, step.hypotheses)
        if why is not None:
            return f"'{tex}': {why}"
    return None


ASSUME = ":assume"


def parse_back(claim) -> list:
    """Every displayed TeX of ``claim`` (its steps', its twin's, its statement) parsed back
    in ``claim.env`` and compared with the checked objects by the step's own procedure.

    Returns
    -------
    list of str
        One message per mismatch, naming the claim, the step and the side; empty if every
        formula on the page is the object that was checked.
    """
    env = dict(getattr(claim, "env", None) or {})
    # relations that define an abbreviation of the environment (N with N^2 = ...), used when a
    # displayed formula is compared with its object
    assume = tuple(env.pop(ASSUME, ()))
    problems = []
    groups = [("step", claim.steps, env)]
    twin_env = {**env, **(getattr(claim.twin, "env", None) or {})}
    groups.append(("twin step", claim.twin.steps, twin_env))
    for what, steps, e in groups:
        for k, step in enumerate(steps, 1):
            if step.method in ("prose",):
                continue
            for side, tex, obj in (("left side", step.lhs_latex, step.lhs),
                                   ("right side", step.rhs_latex, step.rhs)):
                if tex is None or obj is None or hasattr(obj, "letters"):
                    continue
                why = _compare_side(tex, obj, step, e, assume)
                if why is not None:
                    problems.append(f"{claim.label}, {what} {k}, {side}: {why}")
            if step.latex is not None:
                try:
                    values, ops, _ideal = parse_relations(step.latex, e)
                    if not ops:
                        raise NotationError(f"expected a relation in '{step.latex}'")
                    for v, obj in ((values[0], step.lhs), (values[-1], step.rhs)):
                        why = _holds(v, obj, step.method if step.method != "nonzero"
                                     else "trig substitution", step.hypotheses)
                        if why is not None:
                            raise NotationError(f"'{step.latex}' is not the checked step: {why}")
                except NotationError as err:
                    problems.append(f"{claim.label}, {what} {k}, whole line: {err}")
    corrected = getattr(claim.twin, "corrected", None)
    if corrected:  # the errata's corrected formula: it must hold
        try:
            for rel in statement_relations(corrected, env):
                why = check_relation(rel) if rel.role == "conclusion" else None
                if why is not None:
                    problems.append(f"{claim.label}, corrected formula '{rel.tex}': {why}")
        except NotationError as err:
            problems.append(f"{claim.label}, corrected formula: {err}")
    try:
        relations = statement_relations(claim.statement, env)
    except NotationError as err:
        problems.append(f"{claim.label}, statement: {err}")
        return problems
    problems += _premise_problems(claim, relations, assume)
    problems += conclusion_problems(claim, relations)
    from quatbook.proofs.reasons import reason_problems  # the math of the rows' reasons

    problems += reason_problems(claim)
    problems += inequality_problems(claim, relations, claim.statement)
    problems += converse_problems(claim, relations, claim.statement)
    failed = {}
    for rel in relations:
        if rel.role != "conclusion":
            continue
        why = check_relation(rel)
        if why is not None:
            failed.setdefault(rel.clause, []).append((rel, why))
    for clause, items in failed.items():
        if not _real_radical([rel for rel, _ in items]):
            for rel, why in items:
                problems.append(f"{claim.label}, statement, formula '{rel.tex}': {why}")
    return problems


def _step_hypotheses(claim, assume=()):
    """The polynomials the claim's steps assume, and the environment's definitions."""
    out = []
    for step in claim.steps:
        for h in step.hypotheses:
            if isinstance(h, sp.Basic) and not isinstance(h, sp.core.relational.Relational):
                out.append(sp.sympify(h))
    return tuple(dict.fromkeys(out + [sp.sympify(a) for a in assume]))


def _lhs_is_name(ftex: str, env: dict) -> bool:
    """True if the formula ``ftex`` starts with a single name of the environment and ``=``."""
    p = _Parser(ftex, env)
    try:
        p.skip_noise()
        at = p.pos()
        p.subscripted(p.read_name(), at)
        p.skip_noise()
        return p.peek() == "="
    except NotationError:
        return False


def _premise_problems(claim, relations, assume=()) -> list:
    r"""A statement's premises must be the ledger's.

    A premise ``x = e`` that defines a name of the environment (``q_t = ...``, ``g = s + x i``)
    must hold identically, unless ``x`` is made of free symbols that ``e`` does not contain (a
    binding, such as ``q = (\cos\alpha, \mathbf n\sin\alpha)``); any other premise whose symbols
    occur in the hypotheses of the ledger's steps must follow from them; equations of a solved
    name are checked by the converse substitution; ``x \neq 0`` must be a denominator.
    """
    env = dict(getattr(claim, "env", None) or {})
    env.pop(ASSUME, None)
    problems = []
    known = _step_hypotheses(claim, assume)
    known_symbols = set().union(*(h.free_symbols for h in known)) if known else set()
    solved = set()
    for rel in relations:
        if rel.op == "solve" and not isinstance(rel.lhs, tuple):
            solved |= set(_symbols_of_name(rel.lhs) or ())
    dens = []
    for rel in relations:
        for side in rel.sides:
            if isinstance(side, (tuple, str)):
                continue
            for e in (list(side) if _as_matrix(side) is not None else [side]):
                dens.append(sp.fraction(sp.together(sp.sympify(e)))[1])
    for rel in relations:
        if rel.role != "premise" or not rel.sides:
            continue
        a, b = rel.sides
        if isinstance(a, (tuple, str)) or isinstance(b, (tuple, str)):
            continue
        if rel.op == r"\neq":
            d = sp.sympify(a - b) if _as_matrix(a) is None else None
            if d is None or d == 0 or not any(sp.fraction(sp.cancel(den / d))[1].free_symbols == set()
                                              for den in dens if den != 1):
                problems.append(f"{claim.label}, statement, premise '{rel.tex}': no formula of the "
                                f"statement divides by its left side")
            continue
        if rel.op == r"\in":
            if not (isinstance(b, str) and re.fullmatch(r"\\mathbb\s*\{?H\}?_\{?1\}?", b.strip())):
                continue
            polys = _polys(Q.dot(a, a) if _as_matrix(a) is not None else a**2, 1)
            definition = False
        elif rel.op == "=":
            if _opaque(a, b):
                continue
            polys = _polys(a, b)
            if polys and not any(e.free_symbols for e in polys):
                # a premise between constants (i^2 = -1 in H) is a fact, not an assumption
                problems.append(f"{claim.label}, statement, premise '{rel.tex}': it is false "
                                f"(the two sides differ by {polys[0]})")
                continue
            syms = _symbols_of_name(a)
            named = _lhs_is_name(rel.tex, env)
            defined = set().union(*(sp.sympify(x).free_symbols for x in assume)) if assume else set()
            if named and syms is not None and not set(syms) & _free(b) and not set(syms) & defined:
                continue  # a binding (a name the environment does not define): it introduces the name x as e (q = (cos α, n sin α))
            definition = named
        else:
            continue
        for poly in polys:
            if poly.free_symbols & solved:
                continue  # an equation of the solved name: the converse check substitutes into it
            if definition:
                why = _holds(poly, 0, _method_for([poly], assume), tuple(assume))
            elif poly.free_symbols & known_symbols:
                why = _holds(poly, 0, _method_for([poly], known), known)
            else:
                continue  # an assumption of its own (a case, a binding)
            if why is not None:
                what = ("it defines a name otherwise than the ledger" if definition else
                        "it does not follow from the hypotheses of the ledger's steps")
                problems.append(f"{claim.label}, statement, premise '{rel.tex}': {what}")
                break
    return problems


def _real_radical(rels) -> bool:
    """True if the equalities ``rels`` (of one clause) follow over R from its premises because
    the sum of the squares of their residuals lies in the premises' ideal."""
    if not rels or any(r.op not in ("=", "solve") or not r.hypotheses for r in rels):
        return False
    hyps = rels[0].hypotheses
    total = sp.S.Zero
    for r in rels:
        sides = (r.lhs, r.rhs) if r.op == "=" else (r.lhs, r.rhs[0]) if len(r.rhs) == 1 else None
        if sides is None:
            return False
        for e in _polys(*sides):
            if not e.is_polynomial() or e.has(sp.I):
                return False
            total += e**2
    return _holds(sp.expand(total), 0, _method_for([total], hyps), hyps) is None


# ------------------------------------------------------------------- the book's statements

MIRROR = {"<": ">", ">": "<", r"\le": r"\ge", r"\ge": r"\le", "=": "=", r"\neq": r"\neq"}
_RELATION_RE = re.compile(r"=|\\neq?\b|<|>|\\le(q)?\b|\\ge(q)?\b|\\iff\b|\\implies\b")


def has_relation(tex: str) -> bool:
    r"""True if ``tex`` states a relation (``=``, ``\neq``, ``<``, ``\le``, ``\iff`` ...).

    Examples
    --------
    >>> has_relation(r"R(-q) = R(q)"), has_relation(r"\theta\in(0, \pi)"), has_relation(r"\mathbf p")
    (True, False, False)
    """
    return bool(_RELATION_RE.search(tex))


def _book_tex(tex: str) -> str:
    """A displayed block as one line of formulas: environments, alignment marks and line
    breaks of ``aligned``/``gathered`` become separators; a final full stop is dropped."""
    if re.search(r"\\begin\{(aligned|gathered|align\*?|gather\*?|split)\}", tex):
        tex = re.sub(r"\\(begin|end)\{(aligned|gathered|align\*?|gather\*?|split)\}", " ", tex)
        parts = re.split(r"(\\begin\{pmatrix\}.*?\\end\{pmatrix\})", tex, flags=re.S)
        for k in range(0, len(parts), 2):  # outside the matrices
            part = parts[k].replace("{}", " ")
            # a line break before + or - continues the expression, otherwise separates formulas
            part = re.sub(r"\\\\(\s*&?\s*)(?=[+-])", " ", part)
            # a line break before "= ..." (or "&\qquad = ...") continues the chain of equalities
            part = re.sub(r"\\\\(\s*&?\s*(\\q?quad\s*)*)(?==)", " ", part)
            parts[k] = part.replace(r"\\", ",").replace("&", " ")
        tex = "".join(parts)
    return re.sub(r"[\s.,;]+$", "", tex.strip())


def _condition(a, b) -> bool:
    """``x = c`` between a variable and a constant: a condition of the prose ("at t = 0")."""
    if isinstance(a, str) or isinstance(b, str):
        return False
    for x, c in ((a, b), (b, a)):
        if isinstance(x, tuple):
            continue
        cs = c if isinstance(c, tuple) else (c,)
        if _symbols_of_name(x) is not None and not any(_free(e) for e in cs):
            return True
    return False


def _solves(a, b, relations) -> bool:
    """True if the statement solves for the name on either side with constant solutions
    (``q = \\pm 1``): then ``q = 1`` in the prose is one of them, not a mere condition."""
    for rel in relations:
        if (rel.op == "solve" and not isinstance(rel.lhs, tuple) and isinstance(rel.rhs, tuple)
                and not any(_free(alt) for alt in rel.rhs)):
            for x in (a, b):
                if not isinstance(x, (tuple, str)) and _symbols_of_name(x) is not None and _same(x, rel.lhs, ()):
                    return True
    return False


def _same(x, y, hyps) -> bool:
    x, y = _align(x, y)
    return _holds(x, y, _method_for((x, y), hyps), hyps) is None


def book_formula_problems(tex: str, claim) -> list:
    r"""Why the book's formula ``tex`` (in the statement of ``claim``) is not one of the
    claim's statement formulas; empty if each of its relations is one of them.

    Each relation ``a op b`` of ``tex`` (``\in`` and conditions such as ``t = 0`` are prose)
    must match a relation of the claim's statement with the same symbol, its sides equal to
    the statement's (in either order) by the statement's procedure under its premises.

    Examples
    --------
    >>> from quatbook.proofs import get_claim
    >>> book_formula_problems(r"\overline{pq} = \bar q\,\bar p", get_claim("prop-conjugate-product"))
    []
    >>> book_formula_problems(r"\overline{pq} = \bar p\,\bar q", get_claim("prop-conjugate-product"))
    ... # doctest: +ELLIPSIS
    ["prop-conjugate-product: the formula '\\overline{pq} = \\bar p\\,\\bar q' is not ..."]
    """
    env = dict(getattr(claim, "env", None) or {})
    env.pop(ASSUME, None)
    try:
        relations = statement_relations(claim.statement, env)
    except NotationError as err:
        return [f"{claim.label}: its ledger statement does not parse: {err}"]
    hyps_of = {}
    for rel in relations:
        if rel.role == "conclusion" and rel.hypotheses:
            hyps_of[rel.clause] = rel.hypotheses
    problems = []
    try:
        formulas = parse_statement(_book_tex(tex), env, lenient=True)
    except NotationError as err:
        return [f"{claim.label}: the formula '{tex}' does not parse: {err}"]
    for _role, values, ops, ftex, _where in formulas:
        for a, op, b in zip(values, ops, values[1:]):
            if op == r"\in":
                continue
            if op in ("=", r"\neq") and _condition(a, b) and not (op == "=" and _solves(a, b, relations)):
                continue  # a condition of the prose, unless the statement solves for that name
            if not any(_matches(a, op, b, rel, hyps_of.get(rel.clause, ())) for rel in relations):
                problems.append(f"{claim.label}: the formula '{tex}' is not the ledger's statement: "
                                f"its relation '{ftex}' is none of the statement's formulas "
                                f"'{claim.statement}'")
                break
    return problems


def _matches(a, op, b, rel, hyps) -> bool:
    if not rel.sides:
        return False
    ra, rb = rel.sides
    if op == "=" and rel.op in ("=", "solve"):
        pairs = [(a, b, ra, rb), (b, a, ra, rb)]
    elif op == r"\neq" and rel.op == r"\neq":
        pairs = [(a, b, ra, rb), (b, a, ra, rb)]
    elif op in MIRROR and rel.op in MIRROR:
        pairs = [(a, b, ra, rb)] if op == rel.op else [(b, a, ra, rb)] if MIRROR[op] == rel.op else []
    else:
        return False
    for x, y, u, w in pairs:
        try:
            if isinstance(u, tuple) or isinstance(w, tuple) or isinstance(x, tuple) or isinstance(y, tuple):
                xs = x if isinstance(x, tuple) else (x,)
                ys = y if isinstance(y, tuple) else (y,)
                us = u if isinstance(u, tuple) else (u,)
                ws = w if isinstance(w, tuple) else (w,)
                if (all(any(_same(p, q, hyps) for q in us) for p in xs)
                        and all(any(_same(p, q, hyps) for q in ws) for p in ys)):
                    return True
                continue
            if isinstance(x, str) or isinstance(u, str):
                continue
            if _same(x, u, hyps) and _same(y, w, hyps):
                return True
        except NotationError:
            continue
    return False


# -------------------------------------------------------------- printing in the book's notation

def latex(obj, env: dict) -> str:
    r"""``obj`` printed in the book's notation, with the names of ``env``: a quaternion or a
    vector as a tuple, a matrix as ``pmatrix``, symbols by their names in ``env``.

    Examples
    --------
    >>> import sympy as sp
    >>> from quatbook.proofs import symbolic as Q
    >>> q = Q.quaternion("q")
    >>> latex(Q.qconj(q), {"s": q[0], "x": q[1], "y": q[2], "z": q[3]})
    '\\left(s, - x, - y, - z\\right)'
    """
    names = {}
    for key, value in env.items():
        if isinstance(value, sp.Symbol) and value not in names and not key.startswith(":"):
            names[value] = key
    def scalar(e):
        return sp.latex(sp.sympify(e), symbol_names=names, fold_func_brackets=True)
    if isinstance(obj, sp.MatrixBase):
        m = sp.Matrix(obj)
        if m.shape in ((4, 1), (3, 1)):
            return r"\left(" + ", ".join(scalar(e) for e in m) + r"\right)"
        rows = [" & ".join(scalar(e) for e in m.row(i)) for i in range(m.rows)]
        return r"\begin{pmatrix} " + r" \\ ".join(rows) + r" \end{pmatrix}"
    return scalar(obj)


def with_latex(steps, env: dict) -> list:
    """``steps`` with every side that has no TeX printed by :func:`latex`, where the printed
    TeX parses back to the side's object (else the side is left to the renderer)."""
    if not env:
        return list(steps)
    env = {k: v for k, v in env.items() if k != ASSUME}
    out = []
    for step in steps:
        if step.method in ("prose", "rewriting", "inequality"):
            out.append(step)
            continue
        changes = {}
        for field, obj in (("lhs_latex", step.lhs), ("rhs_latex", step.rhs)):
            if getattr(step, field) is not None or obj is None or isinstance(obj, (str, tuple)):
                continue
            try:
                tex = latex(obj, env)
                back = parse(tex, env)
            except (NotationError, TypeError, ValueError):
                continue
            a, b = _align(back, obj)
            same = (sp.Matrix(a) - sp.Matrix(b)).applyfunc(sp.expand) == sp.zeros(*sp.Matrix(a).shape) \
                if _as_matrix(a) is not None and _as_matrix(b) is not None and sp.Matrix(a).shape == sp.Matrix(b).shape \
                else (_as_matrix(a) is None and _as_matrix(b) is None and sp.expand(a - b) == 0)
            if same:
                changes[field] = tex
        out.append(dataclasses.replace(step, **changes) if changes else step)
    return out


# ------------------------------------------------------------------- statement inequalities

_INEQ = {"<": (">0", lambda a, b: b - a), r"\le": (">=0", lambda a, b: b - a),
         ">": (">0", lambda a, b: a - b), r"\ge": (">=0", lambda a, b: a - b)}
_REL = {">0": sp.StrictGreaterThan, ">=0": sp.GreaterThan}


def _clause_arrows(tex: str) -> dict:
    r"""The arrow of each clause of a statement (``\iff`` or ``\implies``), by clause number."""
    arrows, clause = {}, 0
    for tok in _TOKEN.findall(tex):
        if tok == ";":
            clause += 1
        elif tok in ARROWS:
            arrows[clause] = r"\iff" if tok in (r"\iff", r"\Leftrightarrow") else r"\implies"
    return arrows


def _ledger_domains(claim) -> dict:
    """The interval of each variable of the claim's decided inequalities (steps and conclusion)."""
    out = {}
    items = list(claim.steps) + list(getattr(claim, "conclusion", None) or [])
    for item in items:
        dom = getattr(item, "domain", None)
        lhs = getattr(item, "lhs", None)
        if isinstance(dom, sp.Set) and isinstance(lhs, sp.Expr) and len(lhs.free_symbols) == 1:
            out[next(iter(lhs.free_symbols))] = dom
    return out


def _univariate_in(expr, definitions, domains):
    """``expr`` with the statement's definitions ``L = R`` (R in one ledger variable) put in, and
    that variable; (None, None) if it does not become an expression of one ledger variable."""
    e = sp.expand(expr)
    for L, R in definitions:
        for sign in (1, -1):
            rest = sp.expand(e - sign * L)
            if rest.free_symbols <= set(domains) and rest != e:
                e = rest + sign * R
                break
    e = sp.sympify(e)
    if len(e.free_symbols) == 1 and next(iter(e.free_symbols)) in domains:
        return e, next(iter(e.free_symbols))
    return None, None


def inequality_problems(claim, relations, tex: str) -> list:
    r"""The statement's inequalities, decided by the ledger's inequality procedure.

    Each inequality of a clause's conclusions must follow from the clause's inequality
    premises on the interval of its variable that the ledger's inequality steps give (the
    angle θ ∈ [0, π]); the statement's equations ``L = R`` with ``R`` in that variable
    (``q_0\cdot q_1 = \cos\theta``) are definitions, put into the premises. In a clause with
    ``\iff`` each conclusion must also imply the premises: the book writes several
    restatements of one condition, and each is required to be one (stricter than the
    conjunction). An inequality that does not become one of one ledger variable is reported.
    """
    domains = _ledger_domains(claim)
    arrows = _clause_arrows(tex)
    definitions = []
    for rel in relations:
        if rel.role == "premise" and rel.op == "=" and rel.sides:
            a, b = rel.sides
            if isinstance(a, sp.Expr) and isinstance(b, sp.Expr):
                for L, R in ((a, b), (b, a)):
                    if L.free_symbols and not (L.free_symbols & set(domains)) \
                            and R.free_symbols and R.free_symbols <= set(domains):
                        definitions.append((sp.expand(L), R))
    problems = []

    def as_step(rel):
        relation, side = _INEQ[rel.op]
        a, b = rel.sides
        e, var = _univariate_in(side(a, b), definitions, domains)
        return e, var, relation

    for rel in relations:
        if rel.role != "conclusion" or rel.op not in _INEQ:
            continue
        from quatbook.proofs._core import Step, _run_procedure

        e, var, relation = as_step(rel)
        if e is None:
            problems.append(f"{claim.label}, statement, formula '{rel.tex}': not an inequality "
                            f"in one variable of the ledger's inequality steps, not decided")
            continue
        premises = []
        for p in relations:
            if p.role == "premise" and p.clause == rel.clause and p.op in _INEQ:
                pe, pvar, prel = as_step(p)
                if pe is None or pvar != var:
                    problems.append(f"{claim.label}, statement, premise '{p.tex}': not an "
                                    f"inequality in {var}, not decided")
                    premises = None
                    break
                premises.append((pe, prel))
        if premises is None:
            continue
        dom = domains[var]
        checks = [(e, relation, tuple(_REL[r](x, 0) for x, r in premises), "does not follow from "
                   "its premises")]
        if arrows.get(rel.clause) == r"\iff":
            checks += [(x, r, (_REL[relation](e, 0),), "does not imply the premises (\\iff)")
                       for x, r in premises]
        for lhs, r, hyps, what in checks:
            try:
                result = _run_procedure(Step(lhs, r, "inequality", hypotheses=hyps, domain=dom))
                why = None if result.ok else f"fails on {result.residual}"
            except Exception as exc:  # noqa: BLE001 - a procedure that raises is a failed check
                why = f"{type(exc).__name__}: {exc}"
            if why is not None:
                problems.append(f"{claim.label}, statement, formula '{rel.tex}': {what} for "
                                f"{var} in {dom}: {why}")
    return problems


def converse_problems(claim, relations, tex: str) -> list:
    r"""The converse of an ``\iff`` clause of equations. Its premises are standing assumptions
    and one condition, so at least one premise ``p = 0`` (the condition) must follow over R from
    the clause's conclusions and the other premises, checked as ``p^2`` in their ideal by the
    clause's procedure: ``\cos\beta = 0 \iff \det(J^{\mathsf T}J) = 0`` needs ``\cos^2\beta``
    in the ideal of ``8\cos^2\beta``. (Clauses that solve for a name are checked by substitution.)"""
    arrows = _clause_arrows(tex)
    problems = []
    for clause, arrow in arrows.items():
        if arrow != r"\iff":
            continue
        eqs = [r for r in relations if r.clause == clause and r.role == "conclusion" and r.op == "="]
        if not eqs or not eqs[0].hypotheses:
            continue
        concl = []
        for r in eqs:
            concl += [sp.expand(e) for e in _polys(r.lhs, r.rhs)]
        concl = tuple(dict.fromkeys(e for e in concl if e != 0))
        hyps = eqs[0].hypotheses
        whys = []
        for k, p in enumerate(hyps):
            gens = concl + tuple(h for j, h in enumerate(hyps) if j != k)
            why = _holds(sp.expand(p**2), 0, _method_for([p, *gens], gens), gens)
            if why is None:
                break
            whys.append(f"{p} = 0: {why}")
        else:
            problems.append(f"{claim.label}, statement, clause {clause + 1}: no premise follows from "
                            f"its conclusions and the other premises (\\iff): {'; '.join(whys)}")
    return problems


# ---------------------------------------------------------- the statement is the conclusion

def _word_value(w):
    """A signed word in i, j, k (:class:`~quatbook.proofs._core.Word`) as a quaternion."""
    if not hasattr(w, "letters"):
        return w
    out = sp.Matrix([1, 0, 0, 0])
    for ch in w.letters:
        unit = sp.zeros(4, 1)
        unit[Q.UNITS.index(ch)] = 1
        out = Q.qmul(out, unit)
    return w.sign * out


def _difference(a, b):
    a, b = _align(a, b)
    return (sp.Matrix(a) - sp.Matrix(b)) if _as_matrix(a) is not None else sp.sympify(a - b)


_PROBE = {}


def _variety_point(hyps):
    """A rational point where every hypothesis vanishes, for hypotheses of the form
    ``v_1^2 + ... + v_n^2 - 1`` in disjoint variables (unit quaternions and axes: stereographic
    projection of a rational point); None for any other hypotheses."""
    point, used = {}, set()
    for k, h in enumerate(hyps):
        h = sp.expand(sp.sympify(h))
        vs = sorted(h.free_symbols, key=str)
        if not vs or used & set(vs) or sp.expand(h - sum(v**2 for v in vs) + 1) != 0:
            return None
        used |= set(vs)
        us = [sp.Rational(k + j + 2, 3 * j + 7) for j in range(len(vs) - 1)]
        n2 = sum(u**2 for u in us)
        for v, u in zip(vs, us):
            point[v] = 2 * u / (1 + n2)
        point[vs[-1]] = (n2 - 1) / (1 + n2)
    return point


def _differ_at_a_point(a, b, hyps=()) -> bool:
    """True if ``a`` and ``b`` take different values at one rational point where the hypotheses
    vanish (so ``a - b`` is not in their ideal): a quick, sound test before the procedure."""
    try:
        point = _variety_point(hyps) if hyps else {}
        if point is None:
            return False
        ea = list(a) if _as_matrix(a) is not None else [a]
        eb = list(b) if _as_matrix(b) is not None else [b]
        if len(ea) != len(eb):
            return True
        syms = set()
        for e in ea + eb:
            syms |= sp.sympify(e).free_symbols
        point.update({s: _PROBE.setdefault(s, sp.Rational(2 + 3 * (len(_PROBE) % 7), 5 + len(_PROBE) % 11))
                      for s in sorted(syms, key=str) if s not in point})
        for x, y in zip(ea, eb):
            vx, vy = sp.sympify(x).xreplace(point), sp.sympify(y).xreplace(point)
            d = sp.N(vx - vy, 30)
            if d.is_number and abs(d) > 1e-12:
                return True
        return False
    except Exception:  # noqa: BLE001 - no quick answer: let the procedure decide
        return False


def _equal(a, b, hyps) -> bool:
    if _differ_at_a_point(a, b, hyps):
        return False
    try:
        return _same(a, b, hyps)
    except Exception:  # noqa: BLE001 - objects that cannot be compared are not equal
        return False


def _shape(x):
    m = _as_matrix(x)
    return None if m is None else m.shape


def _follows_from(h, hyps) -> bool:
    h = sp.sympify(h)
    return _holds(h, 0, _method_for([h], hyps), tuple(hyps)) is None


def _conclusion_matches(lhs, rhs, c, hyps, both=False) -> bool:
    """``lhs = rhs`` (a statement's relation under its premises ``hyps``) is the conclusion ``c``.

    Both are checked true elsewhere (the relation by :func:`check_relation`, the conclusion as
    the ends of a chain of verified steps), so one side of each being equal makes them the same
    equation: a side of the relation equals a side of ``c`` by the statement's procedure modulo
    the premises (and the witness equations of an existence conclusion), or the relation's
    ``lhs - rhs`` is structurally ``c``'s (``q_t|_{t=0} - q_0 = 0``). Every hypothesis of ``c``
    must follow from the premises (the steps assume no more than the statement).
    """
    from quatbook.proofs._guards import evaluated, same

    # a held side (symbolic.held) is compared by its value
    cl, cr = _align(*_squared(_word_value(evaluated(c.lhs)), _word_value(evaluated(c.rhs))))
    lhs, rhs = _align(lhs, rhs)
    wide = tuple(hyps) + tuple(sp.sympify(w) for w in c.witness)
    pairs = [_align(x, y) for x in (lhs, rhs) for y in (cl, cr)]
    pairs = [(x, y) for x, y in pairs if _shape(x) == _shape(y)]
    if both:
        return (any(all(_equal(x, y, wide) for x, y in zip(o, (cl, cr))) for o in ((lhs, rhs), (rhs, lhs)))
                and all(_follows_from(h, hyps) for h in c.hypotheses
                        if not isinstance(h, sp.core.relational.Relational)))
    ok = any(same(x, y) for x, y in pairs)
    if not ok and _shape(lhs) == _shape(cl) and not _identical(cl, cr):
        try:
            ok = any(same(_difference(x, y), _difference(cl, cr)) for x, y in ((lhs, rhs), (rhs, lhs)))
        except Exception:  # noqa: BLE001 - not the same equation
            ok = False
    if not ok:
        ok = any(_equal(x, y, wide) for x, y in pairs
                 if not (_free(x) and not _free(y)) and not (_free(y) and not _free(x)))
    if not ok:
        return False
    return all(_follows_from(h, hyps) for h in c.hypotheses
               if not isinstance(h, sp.core.relational.Relational))


def _facts(claim, hyps):
    """Polynomials that vanish by the claim's conclusions whose hypotheses follow from ``hyps``:
    ``lhs - rhs`` of an equation, each ``p_i`` of a sum of squares ``lhs = sum c_i p_i^2`` whose
    ``lhs`` vanishes."""
    out, zero = [], []
    for c in claim.conclusion or ():
        if c.witness or not all(_follows_from(h, hyps) for h in c.hypotheses
                                if not isinstance(h, sp.core.relational.Relational)):
            continue
        if c.relation == "=":
            from quatbook.proofs._guards import evaluated

            try:
                d = _difference(_word_value(evaluated(c.lhs)), _word_value(evaluated(c.rhs)))
            except Exception:  # noqa: BLE001
                continue
            out += [sp.expand(e) for e in (list(d) if _as_matrix(d) is not None else [d]) if sp.expand(e) != 0]
            if c.rhs == 0:
                zero.append(sp.expand(c.lhs))
    for c in claim.conclusion or ():
        if c.relation == "sos" and any(sp.expand(c.lhs - z) == 0 for z in zero):
            out += [sp.expand(p) for p in c.rhs]
    return out


def _solved_by(rel, claim) -> bool:
    """``premises => x in {a_1, ..., a_m}`` follows from the claim's conclusions: for every choice
    of one entry per alternative, the product of ``x_j - a_j`` lies in the radical of the ideal
    of the premises and the conclusions' facts (its square is in the ideal)."""
    import itertools

    hyps = tuple(rel.hypotheses)
    gens = tuple(dict.fromkeys(hyps + tuple(_facts(claim, hyps))))
    if not gens:
        return False
    name = rel.lhs
    diffs = []
    for alt in rel.rhs:
        d = _difference(name, alt)
        diffs.append([sp.expand(e) for e in (list(d) if _as_matrix(d) is not None else [d])])
    for choice in itertools.product(*diffs):
        prod = sp.expand(sp.Mul(*choice))
        if prod == 0:
            continue
        if not any(_holds(sp.expand(prod**k), 0, _method_for([prod], gens), gens) is None for k in (1, 2)):
            return False
    return True


def _identical(a, b) -> bool:
    from quatbook.proofs._guards import same

    a, b = _align(a, b)
    return same(a, b)


def conclusion_problems(claim, relations) -> list:
    r"""Each of the statement's conclusions must be what the ledger's steps establish.

    An equation (or ``\neq``) must be one of :attr:`Claim.conclusion` (the two ends of a checked
    chain, see :func:`quatbook.proofs._guards.check_structure`), compared by the statement's
    procedure under its premises, with no hypothesis the statement does not make; an equation
    whose two sides parse to the same object is true by the notation's definition
    (``q^{-1} = \bar q/\|q\|^2``) and is counted as such. ``x = \pm a`` must follow from the
    premises and the conclusions' facts by ideal membership (:func:`_solved_by`), or be an
    existence conclusion (one alternative, equal modulo the witness equations). Inequalities are
    decided on the statement's own objects (:func:`inequality_problems`).

    Examples
    --------
    >>> from quatbook.proofs import get_claim
    >>> c = get_claim("prop-conjugate-product")
    >>> conclusion_problems(c, statement_relations(c.statement, c.env))
    []
    """
    problems = []
    for rel in relations:
        if rel.role != "conclusion" or rel.op not in ("=", r"\neq", "solve"):
            continue
        concl = claim.conclusion or ()
        if _argued(claim, rel.tex) is not None:  # listed as argued in prose (counted, never ✔)
            rel.argued = _argued(claim, rel.tex)
            continue
        if rel.op == "=":
            if any(c.relation == "=" and _conclusion_matches(rel.lhs, rel.rhs, c, rel.hypotheses)
                   for c in concl):
                continue
            if _identical(rel.lhs, rel.rhs):
                rel.by_definition = True
                continue
        elif rel.op == r"\neq":
            if any(c.relation == "!=" and _conclusion_matches(rel.lhs, rel.rhs, c, rel.hypotheses)
                   for c in concl):
                continue
        else:  # solve
            if isinstance(rel.rhs, tuple) and not isinstance(rel.lhs, tuple):
                if len(rel.rhs) == 1 and any(c.relation == "=" and _conclusion_matches(
                        rel.lhs, rel.rhs[0], c, rel.hypotheses, both=True) for c in concl):
                    continue
                try:
                    if _solved_by(rel, claim):
                        continue
                except Exception:  # noqa: BLE001 - reported below
                    pass
        problems.append(f"{claim.label}, statement, formula '{rel.tex}': it is none of the claim's "
                        f"conclusions (what its steps establish)")
    return problems


def _argued(claim, tex):
    """The reason given in :attr:`Claim.argued` for the statement formula ``tex``, or None."""
    for formula, reason in getattr(claim, "argued", ()) or ():
        if formula.strip() == tex.strip():
            return reason
    return None


def statement_kinds(claim) -> dict:
    """How each conclusion of the statement is established: ``"conclusion"`` (one of the ends
    of a checked chain), ``"evaluation"`` (both sides parse to the same object: a definition of
    the notation or an evaluation, ``R(1) = I``), ``"decided"`` (an inequality decided on the
    statement's own objects), ``"argued"`` (argued in prose, :attr:`Claim.argued`); and
    ``"problems"``, the formulas that are none of these."""
    env = dict(getattr(claim, "env", None) or {})
    env.pop(ASSUME, None)
    relations = statement_relations(claim.statement, env)
    problems = conclusion_problems(claim, relations)
    out = {"conclusion": [], "evaluation": [], "decided": [], "argued": [], "problems": problems}
    for rel in relations:
        if rel.role != "conclusion" or rel.op == r"\in":
            continue
        if getattr(rel, "argued", None):
            out["argued"].append(rel.tex)
        elif getattr(rel, "by_definition", False):
            out["evaluation"].append(rel.tex)
        elif rel.op in _INEQ:
            out["decided"].append(rel.tex)
        else:
            out["conclusion"].append(rel.tex)
    return out


# ------------------------------------------------------------ the prose proofs' derivations

def _step_sides(claim):
    """``(side, component, hypotheses, substitution)`` for both sides of every checked equality
    step; steps linked end to start (``steps[k].rhs`` is ``steps[j].lhs``) share a component (one
    chain)."""
    from quatbook.proofs._guards import EQUALITY_METHODS, same

    steps = [s for s in claim.steps if s.method in EQUALITY_METHODS and not hasattr(s.lhs, "letters")]
    parent = list(range(len(steps)))

    def find(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for k, s in enumerate(steps):
        for j, t in enumerate(steps):
            if j != k and same(s.rhs, t.lhs):
                parent[find(k)] = find(j)
    out = []
    for k, s in enumerate(steps):
        hyps = tuple(h for h in s.hypotheses if not isinstance(h, sp.core.relational.Relational))
        lhs = s.lhs.xreplace(dict(s.subs)) if s.subs and _as_matrix(s.lhs) is not None else (
            sp.sympify(s.lhs).xreplace(dict(s.subs)) if s.subs else s.lhs)
        out.append((lhs, find(k), hyps, dict(s.subs)))
        out.append((s.rhs, find(k), hyps, dict(s.subs)))
    return out


def display_problems(tex: str, claim) -> list:
    r"""Why a displayed derivation of the prose proof of ``claim`` is not the ledger's.

    ``tex`` is parsed in the claim's environment (:func:`parse_statement`, ``aligned`` lines
    joined); each equation ``a = b`` in it must be a checked link of the ledger (``a`` and ``b``
    equal, by the step's procedure modulo the step's hypotheses, to sides of checked steps on one
    chain), or else be decided true in place by the same procedures, as an identity or under the
    premises of the statement's implication clauses. A display that does not parse is a problem too: no free TeX in a proof.

    Examples
    --------
    >>> from quatbook.proofs import get_claim
    >>> c = get_claim("prop-norm-multiplicative")
    >>> display_problems(r"\|pq\|^2 = (pq)\,\overline{pq}", c)
    []
    >>> display_problems(r"\|pq\|^2 = -(pq)\,\overline{pq}", c)  # doctest: +ELLIPSIS
    ["prop-norm-multiplicative, proof: the line '...' is false: ..."]
    """
    env = dict(getattr(claim, "env", None) or {})
    env.pop(ASSUME, None)
    try:
        formulas = parse_statement(_book_tex(tex), env, lenient=True)
    except NotationError as err:
        return [f"{claim.label}, proof: the display '{tex.strip()[:80]}' does not parse: {err}"]
    sides = _step_sides(claim)
    # the standing premises of the statement's \implies clauses (|q_0| = 1, q_0 . q_1 = cos θ), not
    # the conditions of an \iff clause (cos β = 0)
    premises = ()
    try:
        arrows = _clause_arrows(claim.statement)
        for rel in statement_relations(claim.statement, env):
            if arrows.get(rel.clause) == r"\implies":
                premises += tuple(h for h in rel.hypotheses if h not in premises)
    except NotationError:
        pass
    problems = []
    for _role, values, ops, ftex, _where in formulas:
        for a, op, b in zip(values, ops, values[1:]):
            if op != "=" or isinstance(a, (tuple, str)) or isinstance(b, (tuple, str)):
                continue

            def where(x):
                found = set()
                for side, comp, hyps, subs in sides:
                    if comp in found or _shape(_align(x, side)[0]) != _shape(_align(x, side)[1]):
                        continue
                    # a line of the proof may be written after the step's substitution (s = cos α)
                    # modulo the step's hypotheses only when they are unit norms (|n| = 1): a
                    # larger ideal (u i u* = i) may contain the very terms a wrong line changes
                    unit = hyps if hyps and _variety_point(hyps) is not None else ()
                    for y in ((x, x.xreplace(subs)) if subs else (x,)):
                        if _equal(*_align(y, side), ()) or (unit and _equal(*_align(y, side), unit)):
                            found.add(comp)
                            break
                return found

            if where(a) & where(b):
                continue
            # not a link of the ledger's chains: decided in place by the procedure the ledger uses
            # for such objects, as an identity or under the standing premises (not under the steps'
            # hypotheses: an ideal such as u i u* = i contains c and d; nor under an iff's condition)
            if _equal(*_align(a, b), ()) or (premises and _equal(*_align(a, b), premises)):
                continue
            problems.append(f"{claim.label}, proof: the line '{ftex[:100]}' is false: neither a "
                            f"checked link of the ledger nor decided true by its procedure")
    return problems
