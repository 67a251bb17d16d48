"""The ledger's machinery: steps, claims, negative twins and the decision procedures.

A *step* is one equality (or one ideal membership, or one inequality) that a decision
procedure settles. A *claim* is a list of steps; a derivation is written as a chain
``E0 = E1 = ... = En`` with :func:`chain`, which makes one step per ``=`` so that the
checker reports the first line that does not follow from the previous one, with its
residual. Every claim carries a *negative twin*: a wrong variant that the same checker
must reject.

Decision procedures (``Step.method``):

``"expand"``
    The residual ``lhs - rhs`` (numerator, after bringing to a common denominator) is
    expanded; the step holds iff it expands to the zero polynomial.
``"trig substitution"``
    Every angle is rescaled so that all sines and cosines are of integer multiples,
    multiple angles are expanded, ``sin t``/``cos t`` become polynomial variables
    ``S``/``C``, and the residual is reduced modulo ``C**2 + S**2 - 1`` (and the
    step's hypotheses) with a Groebner basis: the step holds iff the remainder is 0.
``"Groebner"``
    Ideal membership: the residual is reduced modulo a Groebner basis of the step's
    hypotheses (polynomials assumed to vanish). The step holds iff the remainder is 0.
``"trigsimp"``
    ``sympy.trigsimp`` of the residual; the step holds iff it returns 0.
``"nonzero"``
    The opposite test: the step holds iff the reduced residual is *not* zero (used to
    show that something fails, e.g. that NLERP is not uniform).
``"rewriting"``
    Words in the free algebra on i, j, k with a sign: the step holds iff one
    application of one relation (or an already derived product) turns the left word
    into the right one.
``"inequality"``
    ``lhs`` is an expression in one real variable, ``rhs`` a relation to 0 (``">0"``,
    ``">=0"``, ``"<0"``, ``"<=0"``), ``domain`` an interval and ``hypotheses``
    relations in the same variable; the step holds iff the set of the domain where the
    hypotheses hold lies inside the solution set (both computed with
    ``solve_univariate_inequality``: real-root isolation, not sampling).
``"sum of squares"``
    ``rhs`` is a tuple of polynomials ``p_i``; the step holds iff ``lhs`` is
    ``sum c_i p_i**2`` with rational ``c_i > 0`` (found by linear algebra), so that
    over R, ``lhs = 0`` forces every ``p_i = 0``.
``"prose"``
    Argued in prose and not checked: shown with its own mark, never counted as verified.

Before any procedure runs, :mod:`quatbook.proofs._guards` rejects a step whose two sides
are structurally identical, or which only restates one of its hypotheses; a procedure
that raises makes its step failed (with the exception as residual).

Matrices and vectors are compared entry by entry with the step's method.
"""

from __future__ import annotations

import dataclasses
import functools
import time
from typing import Any, Callable

import sympy as sp

from quatbook.proofs._text import N_, Message

METHODS = ("expand", "trig substitution", "Groebner", "trigsimp", "nonzero", "rewriting",
           "inequality", "sum of squares", "prose")


class InconsistentHypotheses(ValueError):
    """Raised when a step's hypotheses generate the unit ideal (they cannot all hold)."""


class ClaimFailed(AssertionError):
    """Raised when a claim of the ledger does not verify, or its twin is accepted."""


@dataclasses.dataclass(frozen=True)
class Word:
    """A signed word in the free algebra on ``i, j, k``: ``sign * letters``.

    ``Word(1, "")`` is 1, ``Word(-1, "ij")`` is ``-ij``.
    """

    sign: int
    letters: str

    def plain(self) -> str:
        return ("-" if self.sign < 0 else "") + (self.letters or "1")

    def latex(self) -> str:
        body = "".join(rf"\mathbf{{{c}}}" for c in self.letters) or "1"
        return ("-" if self.sign < 0 else "") + body


@dataclasses.dataclass(frozen=True)
class Step:
    """One verified line: ``lhs = rhs`` (or ``lhs in <hypotheses>``, or ``lhs != rhs``).

    Parameters
    ----------
    lhs, rhs : sympy expression, sympy Matrix, or Word
        The two sides. Matrices are compared entry by entry.
    method : str
        One of :data:`METHODS`.
    reason : str
        A few words saying why the step holds (shown in the book).
    hypotheses : tuple of sympy expressions
        Polynomials assumed to vanish (e.g. ``s**2 + x**2 + y**2 + z**2 - 1``).
    rules : tuple of (Word, Word)
        For ``"rewriting"``: the relations that may be applied (either direction).
    subs : tuple of (old, new)
        A substitution applied to ``lhs`` before the check (e.g. ``s = cos α``).
    latex : str, optional
        How to print the step; by default the two sides are printed with sympy.
    """

    lhs: Any
    rhs: Any
    method: str = "expand"
    reason: str = ""
    hypotheses: tuple = ()
    rules: tuple = ()
    latex: str | None = None
    lhs_latex: str | None = None
    rhs_latex: str | None = None
    subs: tuple = ()  # (old, new) pairs applied to lhs before the check (a substitution step)
    domain: Any = None  # for "inequality": the interval of the one variable

    def __post_init__(self):
        if self.method not in METHODS:
            raise ValueError(
                f"Unknown method {self.method!r}; expected one of {', '.join(METHODS)}."
            )
        if self.method in ("expand", "trigsimp") and self.hypotheses:
            raise ValueError(
                f"Expected no hypotheses for method {self.method!r} (use 'Groebner'), "
                f"got {len(self.hypotheses)}."
            )
        if self.method == "Groebner" and not self.hypotheses:
            raise ValueError("Expected hypotheses (the ideal's generators) for method 'Groebner', got none.")


@dataclasses.dataclass
class Twin:
    """The negative twin of a claim: a wrong variant that the checker must reject."""

    description: str
    steps: list
    source: str = "mistake"  # "lecture" when it is the lecture's printed formula
    printed: str | None = None  # the printed formula (LaTeX) when source == "lecture"
    corrected: str | None = None  # the corrected formula (LaTeX)
    where: str | None = None  # where in the lecture
    env: Any = None  # extra names for the twin's TeX (see Claim.env)


@dataclasses.dataclass
class Claim:
    """A labelled claim of the book with its proof steps and its negative twin.

    ``conclusion`` is the statement as sympy objects: a list of
    :class:`~quatbook.proofs._guards.Conclusion` (or tuples ``(lhs, rhs[, hypotheses])``);
    each must be the two ends of a chain of the claim's steps (checked, see
    :func:`quatbook.proofs._guards.check_structure`). ``kind`` is derived from the steps;
    ``formal`` links formal proofs elsewhere; ``limits`` says what sympy does not establish.
    """

    label: str
    chapter: str
    title: str
    statement: str  # LaTeX
    steps: list
    twin: Twin
    method: str = ""
    conclusion: Any = None
    formal: tuple = ()
    limits: str = ""
    kind: str = ""
    kinds: tuple = ()
    env: Any = None  # name -> sympy object: the names its TeX uses (quatbook.proofs.notation)
    #: statement formulas that no chain establishes, argued in prose: (formula TeX, reason);
    #: shown with the prose mark and counted with the prose steps
    argued: tuple = ()

    def _print_sides(self):
        """Sides without TeX are printed in the book's notation (and parsed back, see
        :func:`quatbook.proofs.notation.with_latex`)."""
        from quatbook.proofs.notation import with_latex

        env = self.env or {}
        self.steps = with_latex(self.steps, env)
        self.twin.steps = with_latex(self.twin.steps, {**env, **(self.twin.env or {})})

    def statement_objects(self):
        """The statement parsed in :attr:`env`: a list of :class:`~quatbook.proofs.notation.Relation`,
        each iterating as ``(lhs, rhs, method, hypotheses)`` (see :mod:`quatbook.proofs.notation`)."""
        from quatbook.proofs.notation import statement_relations

        return statement_relations(self.statement, self.env or {})

    def __post_init__(self):
        from quatbook.proofs._guards import KINDS, claim_kinds, main_kind, normalise_conclusion

        self.conclusion = normalise_conclusion(self.conclusion)
        self._print_sides()
        kinds = claim_kinds(self.steps)
        if self.argued and "argued in prose" not in kinds:
            kinds = tuple(k for k in KINDS if k in kinds or k == "argued in prose")
        self.kinds = kinds
        # the badge names the kind most checked steps have; the others are listed beside it
        self.kind = main_kind(self.steps) if self.steps else ""
        if not self.formal:
            from quatbook.proofs.formal import FORMAL

            self.formal = FORMAL.get(self.label, ())
        if not self.limits:
            from quatbook.proofs.formal import LIMITS

            self.limits = LIMITS.get(self.label, "")
        if not self.method:
            methods = []
            for step in self.steps:
                if step.method not in methods:
                    methods.append(step.method)
            if any(_is_matrix(s.lhs) for s in self.steps):
                methods.insert(0, "matrix entrywise")
            self.method = ", ".join(methods)

    @property
    def prose_steps(self) -> int:
        """How many steps (and statement formulas, :attr:`argued`) are argued in prose."""
        return sum(s.method == "prose" for s in self.steps) + len(self.argued)


@dataclasses.dataclass
class StepResult:
    step: Step
    ok: bool
    residual: Any
    note: str = ""  # what the procedure used (for rewriting: the relation applied)
    error: str | None = None  # "TypeName: message" when the procedure raised

    @property
    def status(self) -> str:
        """``"verified"``, ``"failed"`` or ``"argued"`` (a prose step, not checked)."""
        if self.step.method == "prose":
            return "argued"
        return "verified" if self.ok else "failed"

    def residual_latex(self) -> str:
        if isinstance(self.residual, str):
            return r"\text{" + self.residual + "}"
        return sp.latex(self.residual)


@dataclasses.dataclass
class ClaimResult:
    """What the checker found for one claim and its twin."""

    claim: Claim
    steps: list
    twin_steps: list
    seconds: float
    structure: list = dataclasses.field(default_factory=list)  # problems found by the guards
    notation: list = dataclasses.field(default_factory=list)  # displayed TeX that is not what was checked

    @property
    def verified(self) -> bool:
        return all(r.ok for r in self.steps) and not self.structure and not self.notation

    @property
    def argued(self) -> int:
        """Steps (and statement formulas) argued in prose (shown, never counted as verified)."""
        return sum(r.status == "argued" for r in self.steps) + len(self.claim.argued)

    @property
    def twin_rejected(self) -> bool:
        return not all(r.ok for r in self.twin_steps)

    @property
    def ok(self) -> bool:
        return self.verified and self.twin_rejected

    @property
    def status(self) -> str:
        if not self.verified:
            return "FAILED"
        if not self.twin_rejected:
            return "TWIN ACCEPTED"
        return "ok"

    def first_failure(self):
        return next((r for r in self.steps if not r.ok), None)

    def twin_failure(self):
        return next((r for r in self.twin_steps if not r.ok), None)


def chain(lines, methods, reasons=None, hypotheses=(), latex=None):
    """Steps for the chain ``lines[0] = lines[1] = ... = lines[-1]``.

    Parameters
    ----------
    lines : sequence
        The lines of the derivation (sympy expressions or matrices).
    methods : str or sequence of str
        The method of each ``=`` (one for all, or one per step).
    reasons : sequence of str, optional
        The reason of each ``=``.
    hypotheses : tuple
        Hypotheses shared by every step.
    latex : sequence of str, optional
        LaTeX for each line (defaults to ``sympy.latex``).

    Returns
    -------
    list of Step

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> steps = chain([(x + 1)**2, x**2 + 2*x + 1, 1 + x*(x + 2)], "expand")
    >>> [check_step(s).ok for s in steps]
    [True, True]
    """
    n = len(lines) - 1
    if isinstance(methods, str):
        methods = [methods] * n
    reasons = list(reasons) if reasons is not None else [""] * n
    if not (len(methods) == len(reasons) == n):
        raise ValueError(
            f"Expected {n} methods and reasons for {n + 1} lines, "
            f"got {len(methods)} and {len(reasons)}."
        )
    steps = []
    for k in range(n):
        steps.append(
            Step(
                lines[k],
                lines[k + 1],
                methods[k],
                reasons[k],
                hypotheses=tuple(hypotheses),
                lhs_latex=None if latex is None else latex[k],
                rhs_latex=None if latex is None else latex[k + 1],
            )
        )
    return steps


def _is_matrix(obj) -> bool:
    return isinstance(obj, sp.MatrixBase)


# --------------------------------------------------------------------------- reduction


def _linear_parts(arg):
    """Coefficients of ``arg`` as a linear form in its symbols, plus the constant."""
    arg = sp.expand(arg)
    syms = sorted(arg.free_symbols, key=str)
    coeffs = {}
    for s in syms:
        c = arg.coeff(s)
        if c.free_symbols or not c.is_Rational:
            raise ValueError(
                f"Expected trigonometric arguments linear in the angles with rational "
                f"coefficients, got {arg}."
            )
        coeffs[s] = c
    const = arg.subs({s: 0 for s in syms})
    return coeffs, const


@functools.lru_cache(maxsize=4096)
def _groebner(relations: tuple, gens: tuple):
    return sp.groebner(list(relations), *gens, order="grevlex")


def _polynomialize(exprs, hypotheses, trig=True):
    """Turn trig functions and square roots into variables with their relations.

    Returns ``(polys, relations, back)`` where ``polys`` are the numerators of the
    expressions, ``relations`` the polynomials assumed zero, and ``back`` a
    substitution turning the new variables back into the original functions.
    """
    from quatbook.proofs.symbolic import unhold

    exprs = [sp.sympify(e) for e in exprs]
    held = [e.has(sp.Subs, sp.UnevaluatedExpr) for e in exprs]
    exprs = [unhold(e) for e in exprs]  # held sides (symbolic.held) evaluated
    hypotheses = [sp.sympify(h) for h in hypotheses]
    everything = exprs + hypotheses
    trig_atoms = set()
    for e in everything if trig else ():
        trig_atoms |= e.atoms(sp.sin, sp.cos, sp.tan)
    back = {}
    relations = []
    if not trig:
        # plain expansion: sines and cosines are opaque; they become fresh variables so
        # that no generator of a Groebner basis contains another (sympy's PolynomialError)
        opaque = set()
        for e in everything:
            opaque |= e.atoms(sp.sin, sp.cos, sp.tan)
        sub = {a: sp.Dummy("f") for a in opaque}
        everything = [e.xreplace(sub) for e in everything]
        back.update({d: a for a, d in sub.items()})
    if trig_atoms:
        scale = {}
        for atom in trig_atoms:
            coeffs, _ = _linear_parts(atom.args[0])
            for s, c in coeffs.items():
                scale[s] = sp.ilcm(scale.get(s, 1), sp.Rational(c).q)
        fresh = {s: sp.Dummy(f"{s}") for s in scale}
        to_fresh = {s: scale[s] * fresh[s] for s in scale}
        everything = [
            sp.expand_trig(e.subs(to_fresh).rewrite(sp.tan, sp.sin) if e.has(sp.tan) else e.subs(to_fresh))
            for e in everything
        ]
        everything = [sp.expand(e, trig=True) for e in everything]
        sub = {}
        for s, f in fresh.items():
            S, C = sp.Dummy(f"S_{s}"), sp.Dummy(f"C_{s}")
            sub[sp.sin(f)] = S
            sub[sp.cos(f)] = C
            relations.append(S**2 + C**2 - 1)
            back[S] = sp.sin(s / scale[s])
            back[C] = sp.cos(s / scale[s])
            back[f] = s / scale[s]
        everything = [e.xreplace(sub) for e in everything]
        leftover = set()
        for e in everything:
            leftover |= e.atoms(sp.sin, sp.cos)
        if leftover:
            raise ValueError(f"Could not polynomialize the trigonometric terms {leftover}.")
    # square roots of rationals become variables r with r**2 = n (r > 0 is not needed
    # for the identities that are checked)
    roots = set()
    for e in everything:
        roots |= {a for a in e.atoms(sp.Pow) if a.exp.is_Rational and not a.exp.is_Integer and a.base.is_Rational}
    for root in roots:
        r = sp.Dummy("r")
        q = root.exp.q
        everything = [e.xreplace({root: r**root.exp.p}) for e in everything]
        relations.append(r**q - root.base)
        back[r] = root.base ** sp.Rational(1, q)
    polys, dens = [], []
    for k, e in enumerate(everything):
        num, den = _fraction(e) if k < len(held) and held[k] else sp.fraction(sp.together(e))
        polys.append(sp.expand(num))
        dens.append(den)
    n = len(exprs)
    back["denominators"] = dens[:n]
    return polys[:n], relations + polys[n:], back


def _fraction(e):
    """Numerator and denominator of the rational expression ``e``, computed in a field of
    rational functions (sparse polynomials): much faster than ``together`` on the unexpanded
    products that a held side (:func:`quatbook.proofs.symbolic.held`) evaluates to."""
    try:
        _, f = sp.polys.fields.sfield(e)
    except Exception:  # noqa: BLE001 - not a rational function of its generators: the general way
        return sp.fraction(sp.together(e))
    return f.numer.as_expr(), f.denom.as_expr()


def reduce_residual(expr, hypotheses=(), trig=True):
    """The remainder of ``expr`` modulo the ideal of ``hypotheses`` (and trig relations).

    Sines and cosines (of angles linear in the symbols, with rational coefficients) and
    square roots of rationals become polynomial variables tied by their relations; with
    ``trig=False`` sines and cosines stay opaque symbols (plain expansion).

    Parameters
    ----------
    expr : sympy expression
    hypotheses : sequence of sympy expressions
        Polynomials assumed to vanish.

    Returns
    -------
    sympy expression
        Zero iff ``expr`` lies in the ideal (for polynomial input).

    Examples
    --------
    >>> import sympy as sp
    >>> a, b = sp.symbols("a b")
    >>> reduce_residual(a**2 + b**2 - 1, [a**2 + b**2 - 1])
    0
    >>> t = sp.Symbol("t")
    >>> reduce_residual(sp.sin(2*t) - 2*sp.sin(t)*sp.cos(t))
    0
    """
    (poly,), relations, back = _polynomialize([expr], hypotheses, trig=trig)
    (den,) = back.pop("denominators")
    if poly == 0:
        return sp.S.Zero
    relations = [r for r in relations if r != 0]
    if not relations:
        return _tidy(poly.xreplace(back)) / den.xreplace(back)
    gens = set(poly.free_symbols)
    for r in relations:
        gens |= r.free_symbols
    gens = tuple(sorted(gens, key=lambda g: (str(g), g.dummy_index if isinstance(g, sp.Dummy) else 0)))
    G = _groebner(tuple(relations), gens)
    if list(G.exprs) == [1]:
        raise InconsistentHypotheses(
            "the hypotheses are inconsistent (1 lies in their ideal): every step would follow from them")
    _, rem = G.reduce(poly)
    if rem != 0 and den.free_symbols <= set(gens):
        _, den = G.reduce(sp.expand(den))  # a nonzero denominator, in normal form
    rem = sp.expand(rem)
    if rem == 0:
        return sp.S.Zero
    return _tidy(rem.xreplace(back)) / _tidy(den.xreplace(back))


MAX_FACTOR_TERMS = 150


def _tidy(expr):
    """Factor a (nonzero) residual for display, unless it is too large to be worth it."""
    if len(sp.Add.make_args(expr)) <= MAX_FACTOR_TERMS:
        return sp.factor(expr)
    return expr


# ------------------------------------------------------------------------------ checks


def _rewrites(a: Word, b: Word, rules):
    """The relation ``(u, v)`` whose one application turns ``a`` into ``b``, or None."""
    for u, v in rules:
        for (x, y) in ((u, v), (v, u)):
            # replacing x.letters by y.letters multiplies the sign by x.sign * y.sign
            factor = x.sign * y.sign
            start = 0
            while True:
                pos = a.letters.find(x.letters, start)
                if pos < 0:
                    break
                new = a.letters[:pos] + y.letters + a.letters[pos + len(x.letters):]
                if new == b.letters and a.sign * factor == b.sign:
                    return (u, v)
                if pos >= len(a.letters):
                    break
                start = pos + 1
    return None


def _scalar_residual(lhs, rhs, step: Step):
    # doit: a held side (symbolic.held, an unevaluated application) is evaluated here
    from quatbook.proofs.symbolic import unhold

    # a held side (symbolic.held, an unevaluated application) is evaluated by the procedure
    diff = sp.sympify(lhs) - sp.sympify(rhs)
    if step.method == "trigsimp":
        return sp.trigsimp(sp.expand(unhold(diff)))
    return reduce_residual(diff, step.hypotheses, trig=step.method != "expand")


def check_step(step: Step) -> StepResult:
    """Run the guards, then the step's decision procedure; never raises.

    A guard's objection, or an exception raised by the procedure, makes the step failed
    with the objection (or ``"TypeName: message"``) as its residual.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> check_step(Step(x, x)).residual
    'guard: both sides are structurally identical (the step cannot fail)'
    >>> check_step(Step(sp.sin(x**2), 0, "trig substitution")).error  # doctest: +ELLIPSIS
    'ValueError: Could not polynomialize the trigonometric terms ...'
    """
    from quatbook.proofs._guards import guard_step

    objection = guard_step(step)
    if objection is not None:
        return StepResult(step, False, "guard: " + objection, error="guard")
    try:
        return _run_procedure(step)
    except Exception as exc:  # a procedure that raises fails its step, the run goes on
        message = f"{type(exc).__name__}: {exc}"
        return StepResult(step, False, message, error=message)


def _run_procedure(step: Step) -> StepResult:
    """Run the step's decision procedure.

    Returns
    -------
    StepResult
        ``ok`` tells whether the step holds; ``residual`` is the reduced ``lhs - rhs``
        (zero when it holds, except for ``"nonzero"`` steps), entrywise for matrices.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> _run_procedure(Step(x**2 - 1, (x - 1)*(x + 1))).ok
    True
    >>> r = _run_procedure(Step(x**2 + 1, (x - 1)*(x + 1)))
    >>> r.ok, r.residual
    (False, 2)
    """
    if step.method in ("prose", "inequality", "sum of squares"):
        from quatbook.proofs._guards import run_special

        return run_special(step)
    if step.method == "rewriting":
        rule = _rewrites(step.lhs, step.rhs, step.rules)
        if rule is None:
            return StepResult(step, False, Message(N_("no single relation rewrites {lhs} into {rhs}"),
                                                   lhs=step.lhs.plain(), rhs=step.rhs.plain()))
        return StepResult(step, True, 0, note=f"{rule[0].plain()} = {rule[1].plain()}")
    lhs, rhs = step.lhs, step.rhs
    if step.subs:
        lhs = lhs.xreplace(dict(step.subs)) if _is_matrix(lhs) else sp.sympify(lhs).xreplace(dict(step.subs))
    if _is_matrix(lhs) or _is_matrix(rhs):
        lhs, rhs = sp.Matrix(lhs), sp.Matrix(rhs)
        if lhs.shape != rhs.shape:
            return StepResult(step, False, Message(N_("shapes {lhs} and {rhs} differ"), lhs=lhs.shape,
                                                   rhs=rhs.shape))
        residual = sp.Matrix(lhs.shape[0], lhs.shape[1],
                             [_scalar_residual(a, b, step) for a, b in zip(lhs, rhs)])
        zero = all(e == 0 for e in residual)
    else:
        residual = _scalar_residual(lhs, rhs, step)
        zero = residual == 0
    ok = (not zero) if step.method == "nonzero" else zero
    return StepResult(step, ok, residual)


# ---------------------------------------------------------------------------- registry

_BUILDERS: dict[str, tuple[str, Callable[[], Claim]]] = {}


def claim(label: str, chapter: str):
    """Register a function that builds the claim ``label`` of ``chapter``."""

    def register(builder):
        if label in _BUILDERS:
            raise ValueError(f"Duplicate claim label {label!r}.")
        _BUILDERS[label] = (chapter, builder)
        return builder

    return register


@functools.lru_cache(maxsize=None)
def build(label: str) -> Claim:
    if label not in _BUILDERS:
        raise ValueError(
            f"Unknown claim label {label!r}; known labels: {', '.join(_BUILDERS)}."
        )
    result = _BUILDERS[label][1]()
    if result.label != label:
        raise ValueError(f"Builder for {label!r} returned claim {result.label!r}.")
    return result


#: the environment variable naming a folder where checked claims are kept (see :func:`run`)
CACHE_VARIABLE = "QUATBOOK_LEDGER_CACHE"


@functools.lru_cache(maxsize=1)
def source_digest() -> str:
    """A digest of what a check's result depends on: every module of quatbook, sympy's and Python's version.

    >>> len(source_digest())
    64
    """
    import hashlib
    import platform
    from pathlib import Path

    import sympy

    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256(f"sympy {sympy.__version__} python {platform.python_version()}".encode())
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


class _Unfingerprintable(Exception):
    """An object whose content cannot be written down deterministically (its claim is checked, not cached)."""


_SYMPY_DIGESTS: dict = {}  # id(expression) -> (expression, digest): sympy objects are immutable


def _sympy_digest(e) -> str:
    """A digest of the sympy object ``e`` that is the same in every process: its class and, recursively, its
    arguments' digests (a leaf by ``srepr``: names, assumptions, numbers), each shared subtree digested once.

    It names what ``srepr`` would write (a Poly, whose domain is not among its arguments, and a matrix, by
    its shape and entries, included) at a fraction of the printing.

    >>> x, y = sp.symbols("x y")
    >>> _sympy_digest(x + y) == _sympy_digest(y + x), _sympy_digest(x + y) == _sympy_digest(x - y)
    (True, False)
    >>> _sympy_digest(sp.Symbol("x", positive=True)) == _sympy_digest(x)
    False
    """
    import hashlib

    known = _SYMPY_DIGESTS.get(id(e))
    if known is not None and known[0] is e:
        return known[1]
    if isinstance(e, sp.MatrixBase):
        text = f"{type(e).__name__}{e.shape}(" + ",".join(_sympy_digest(entry) for entry in e) + ")"
    elif not e.args or isinstance(e, sp.Poly):
        text = sp.srepr(e)
    else:
        text = f"{type(e).__name__}(" + ",".join(
            _sympy_digest(a) if isinstance(a, (sp.Basic, sp.MatrixBase)) else repr(a) for a in e.args) + ")"
    digest = hashlib.sha1(text.encode()).hexdigest()
    if not isinstance(e, sp.MatrixBase):  # (a mutable matrix can change under its id)
        if len(_SYMPY_DIGESTS) > 200_000:
            _SYMPY_DIGESTS.clear()
        _SYMPY_DIGESTS[id(e)] = (e, digest)
    return digest


def _fingerprint(obj, _seen=None) -> str:
    """A text that is the same for equal claims in any process: what the cache's key digests.

    Sympy objects are written as a digest of their tree (:func:`_sympy_digest`), containers element by
    element (sets and dicts sorted), a function by its name, its code (bytecode, constants, names) and the
    contents of its closure, so that a claim built otherwise, even by a changed local function of its
    ``env``, gets another key. An object without a deterministic form (whose ``repr`` shows an address)
    raises :class:`_Unfingerprintable`.

    >>> _fingerprint((1, "a", sp.Symbol("x") + 1)) == _fingerprint((1, "a", 1 + sp.Symbol("x")))
    True
    >>> _fingerprint(lambda t: t + 1) != _fingerprint(lambda t: t + 2)
    True
    """
    import types

    seen = set() if _seen is None else _seen
    if obj is None or isinstance(obj, (bool, int, float, complex, bytes)):
        return repr(obj)
    if isinstance(obj, str):  # (a Message is its English text; its template and fields say the same)
        return repr(str(obj))
    if isinstance(obj, (sp.Basic, sp.MatrixBase)):
        return _sympy_digest(obj)
    if id(obj) in seen:
        return "<cycle>"
    seen.add(id(obj))
    try:
        def each(items):
            return ",".join(_fingerprint(item, seen) for item in items)

        if isinstance(obj, (list, tuple)):
            return f"{type(obj).__name__}({each(obj)})"
        if isinstance(obj, (set, frozenset)):
            return f"{type(obj).__name__}({','.join(sorted(_fingerprint(item, seen) for item in obj))})"
        if isinstance(obj, dict):
            pairs = sorted(f"{_fingerprint(k, seen)}:{_fingerprint(v, seen)}" for k, v in obj.items())
            return f"dict({','.join(pairs)})"
        if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
            fields = (f"{f.name}={_fingerprint(getattr(obj, f.name), seen)}" for f in dataclasses.fields(obj))
            return f"{type(obj).__qualname__}({','.join(fields)})"
        if isinstance(obj, types.CodeType):
            return (f"code({obj.co_name},{obj.co_code.hex()},{each(obj.co_consts)},{obj.co_names},"
                    f"{obj.co_varnames},{obj.co_freevars})")
        if isinstance(obj, functools.partial):
            return f"partial({_fingerprint(obj.func, seen)},{each(obj.args)},{_fingerprint(obj.keywords, seen)})"
        if isinstance(obj, types.FunctionType):
            cells = [cell.cell_contents for cell in obj.__closure__ or ()]
            return (f"function({obj.__module__}.{obj.__qualname__},{_fingerprint(obj.__code__, seen)},"
                    f"{each(cells)},{_fingerprint(obj.__defaults__, seen)},{_fingerprint(obj.__kwdefaults__, seen)})")
        if isinstance(obj, (type, types.ModuleType, types.BuiltinFunctionType)):
            return f"{type(obj).__name__}({getattr(obj, '__module__', '')}.{getattr(obj, '__qualname__', obj.__name__)})"
        if type(obj).__module__ == "numpy" and hasattr(obj, "tobytes"):  # an array or a numpy scalar
            return f"numpy({obj.dtype},{getattr(obj, 'shape', ())},{obj.tobytes().hex()})"
        if hasattr(obj, "__dict__") and type(obj).__repr__ is object.__repr__:
            return f"{type(obj).__module__}.{type(obj).__qualname__}({_fingerprint(vars(obj), seen)})"
        text = repr(obj)
        if " at 0x" in text or "object at" in text:
            raise _Unfingerprintable(type(obj).__qualname__)
        return f"{type(obj).__module__}.{type(obj).__qualname__}:{text}"
    finally:
        seen.discard(id(obj))


def _cache_file(c: Claim):
    """Where the check of the built claim ``c`` is kept, or None when no cache folder is set.

    The file is named by the claim's label and a digest of the claim itself (:func:`_fingerprint`), so that
    a claim built otherwise (a test's variant of a builder) is never answered by another's check.
    """
    import hashlib
    import os
    from pathlib import Path

    folder = os.environ.get(CACHE_VARIABLE, "").strip()
    if not folder or not c.label.replace("-", "").isalnum():
        return None
    try:
        claim_digest = hashlib.sha256(_fingerprint(c).encode()).hexdigest()[:20]
    except _Unfingerprintable:  # a claim holding an object without a deterministic form is checked, not cached
        return None
    return Path(folder) / source_digest() / f"{c.label}-{claim_digest}.pickle"


def _stored(result: ClaimResult) -> ClaimResult:
    """``result`` as the cache keeps it: without the claim and its steps (they may hold local functions,
    which do not pickle); :func:`_restored` gives them back from the claim built again."""
    bare = [dataclasses.replace(r, step=None) for r in result.steps]
    twin = [dataclasses.replace(r, step=None) for r in result.twin_steps]
    return dataclasses.replace(result, claim=None, steps=bare, twin_steps=twin)


def _restored(entry, c: Claim):
    """The cached ``entry`` for the claim ``c`` with its claim and steps put back, or None if it does not fit."""
    if not isinstance(entry, ClaimResult) or len(entry.steps) != len(c.steps) \
            or len(entry.twin_steps) != len(c.twin.steps) \
            or not all(isinstance(r, StepResult) for r in entry.steps + entry.twin_steps):
        return None
    steps = [dataclasses.replace(r, step=s) for r, s in zip(entry.steps, c.steps)]
    twin = [dataclasses.replace(r, step=s) for r, s in zip(entry.twin_steps, c.twin.steps)]
    return dataclasses.replace(entry, claim=c, steps=steps, twin_steps=twin)


@functools.lru_cache(maxsize=None)
def run(label: str) -> ClaimResult:
    """Build and check the claim ``label`` and its twin (cached).

    The result is cached in the process, and on disk when ``QUATBOOK_LEDGER_CACHE`` names a folder: the book
    build sets it to a folder of its build directory, so that the kernels of both editions check each claim
    once per build and source (a clean build, as CI's, checks every claim). The key is the package's code,
    sympy's version (:func:`source_digest`) and the built claim itself.
    """
    import os
    import pickle
    import tempfile

    c = build(label)
    cached = _cache_file(c)
    if cached is not None and cached.is_file():
        try:
            with cached.open("rb") as handle:
                result = _restored(pickle.load(handle), c)
            if result is not None:
                return result
        except Exception:  # noqa: BLE001 - an unreadable entry (a torn or foreign file): check again
            pass
    result = _check(c)
    if cached is not None:
        cached.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=cached.parent, delete=False, suffix=".tmp") as handle:
            pickle.dump(_stored(result), handle)
        os.replace(handle.name, cached)  # atomic: a reader sees the whole entry or none
    return result


def _check(c: Claim) -> ClaimResult:
    from quatbook.proofs._guards import check_structure

    start = time.perf_counter()
    steps = [check_step(s) for s in c.steps]
    twin = [check_step(s) for s in c.twin.steps]
    structure = check_structure(c, steps, twin)
    notation = _parse_back(c)
    return ClaimResult(c, steps, twin, time.perf_counter() - start, structure, notation)


def _parse_back(c: Claim) -> list:
    """Every displayed TeX of ``c`` parsed back and compared with the checked objects."""
    from quatbook.proofs.notation import parse_back

    try:
        return parse_back(c)
    except Exception as e:  # noqa: BLE001 - a parse-back that raises fails the claim, the run goes on
        return [f"{c.label}: parse-back raised {type(e).__name__}: {e}"]
