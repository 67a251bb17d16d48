"""Appendix (conventions): the convention switches, each formula of each combination.

Scalar order, Hamilton's or the JPL product, active or passive reading, intrinsic or
extrinsic Euler sequences, column or row vectors: each switch changes a formula, and each
changed formula is a claim here with the wrong variant (the other convention's formula
used in this one) as its negative twin.
"""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import Claim, Step, Twin, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import Fn, quaternion_fn

p, q = Q.quaternion("p"), Q.quaternion("q")
r = Q.vector3("r")
alpha, beta = sp.symbols("alpha beta", real=True)
UNIT = Q.qnorm2(q) - 1
I4 = dict(zip("1ijk", (sp.Matrix(v) for v in sp.eye(4).tolist())))
TRIG = "trig substitution"


def _as_quaternion(a):
    a = sp.Matrix(a)
    return Q.pure(a) if a.shape == (3, 1) else a


def jpl_product(a, b):
    """The JPL product, typed from its definition: the Hamilton formula with the cross
    product's sign changed, ``(s1 s2 - v1.v2, s1 v2 + s2 v1 - v1 x v2)`` (vectors are pure)."""
    a, b = _as_quaternion(a), _as_quaternion(b)
    s1, v1, s2, v2 = a[0], Q.vec(a), b[0], Q.vec(b)
    return Q.from_scalar_vector(s1 * s2 - Q.dot(v1, v2), s1 * v2 + s2 * v1 - Q.cross(v1, v2))


def scalar_last_matrix(u):
    """The rotation matrix written in the components of a scalar-last array
    ``u = (x, y, z, w)`` (the scalar is ``u[3]``), as scalar-last libraries document it."""
    x, y, z, w = u
    return sp.Matrix([
        [w**2 + x**2 - y**2 - z**2, 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), w**2 - x**2 + y**2 - z**2, 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), w**2 - x**2 - y**2 + z**2],
    ])


def elementary(axis, t):
    """The active rotation by ``t`` about the coordinate axis ``axis`` (0, 1, 2)."""
    c, s = sp.cos(t), sp.sin(t)
    i, j = [k for k in range(3) if k != axis]
    M = sp.eye(3)
    M[i, i], M[i, j], M[j, i], M[j, j] = c, -s, s, c
    if axis == 1:  # about y: z -> x is positive
        M[i, j], M[j, i] = s, -s
    return M


def axis_rotation(n, t):
    """Rotation by ``t`` about the unit vector ``n`` (Rodrigues' matrix)."""
    n = sp.Matrix(n)
    cross = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return sp.cos(t) * sp.eye(3) + sp.sin(t) * cross + (1 - sp.cos(t)) * n * n.T


def env(**extra):
    """The names of this appendix's formulas (for :mod:`quatbook.proofs.notation`)."""
    return {"p": p, "q": q, r"\mathbf r": r, "I": sp.eye(3), r"\alpha": alpha, r"\beta": beta,
            "R": quaternion_fn(Q.rotation_matrix), r"\operatorname{jpl}": Fn(jpl_product),
            r"\mathbf i": I4["i"], r"\mathbf j": I4["j"], r"\mathbf k": I4["k"], **extra}


@claim("prop-jpl-product", "conventions")
def _jpl_product():
    J = jpl_product
    return Claim(
        "prop-jpl-product", "conventions",
        N_("The JPL product is Hamilton's reversed"),
        r"\operatorname{jpl}(p, q) = qp,\ \operatorname{jpl}(\mathbf i, \mathbf j) = -\mathbf k,\ "
        r"\operatorname{jpl}(\operatorname{jpl}(q, \mathbf r), \bar q) = \bar q\,\mathbf r\,q",
        [
            Step(Q.held(J, p, q), Q.qmul(q, p), "expand",
                 N_(r"only the cross product changes sign, and $\mathbf v_2\times\mathbf v_1 = -\mathbf v_1\times\mathbf v_2$"),
                 lhs_latex=r"\operatorname{jpl}(p, q)", rhs_latex="qp"),
            Step(Q.held(J, I4["i"], I4["j"]), -I4["k"], "expand", N_(r"so $\operatorname{jpl}(\mathbf i, \mathbf j) = -\mathbf k$, where Hamilton's $\mathbf i\mathbf j = \mathbf k$"),
                 lhs_latex=r"\operatorname{jpl}(\mathbf i, \mathbf j)", rhs_latex=r"-\mathbf k"),
            Step(J(J(q, r), Q.qconj(q)), Q.qmul(Q.qmul(Q.qconj(q), Q.pure(r)), q), "expand",
                 N_(r"the JPL sandwich is Hamilton's with $q$ and $\bar q$ exchanged"),
                 lhs_latex=r"\operatorname{jpl}(\operatorname{jpl}(q, \mathbf r), \bar q)",
                 rhs_latex=r"\bar q\,\mathbf r\,q"),
        ],
        Twin(N_(r"the JPL product is Hamilton's: $\operatorname{jpl}(p, q) = pq$"),
             [Step(J(p, q), Q.qmul(p, q), "expand", N_("the same product"),
                   lhs_latex=r"\operatorname{jpl}(p, q)", rhs_latex="pq")]),
        conclusion=[(Q.held(J, p, q), Q.qmul(q, p)), (Q.held(J, I4["i"], I4["j"]), -I4["k"]),
                    (J(J(q, r), Q.qconj(q)), Q.qmul(Q.qmul(Q.qconj(q), Q.pure(r)), q))],
        env=env(**{r"\mathbf v_1": Q.vec(p), r"\mathbf v_2": Q.vec(q)}),  # the reason's v_1, v_2
    )


@claim("prop-four-readings", "conventions")
def _four_readings():
    R = Q.rotation_matrix
    qb = Q.qconj(q)
    return Claim(
        "prop-four-readings", "conventions",
        N_("Active and passive matrices of one quaternion"),
        r"q\,\mathbf r\,\bar q = (0, R(q)\,\mathbf r),\ \bar q\,\mathbf r\,q = (0, R(q)^{\mathsf T}\mathbf r),\ "
        r"R(\bar q) = R(q)^{\mathsf T},\ R(pq) = R(p)\,R(q),\ R(pq)^{\mathsf T} = R(q)^{\mathsf T}R(p)^{\mathsf T};\ "
        r"q \in \mathbb H_1 \implies R(q)^{\mathsf T}R(q) = I",
        [
            Step(Q.qmul(Q.qmul(q, Q.pure(r)), qb), Q.pure(R(q) * r), "expand",
                 N_(r"Hamilton's sandwich: the active rotation, the matrix $R(q)$"),
                 lhs_latex=r"q\,\mathbf r\,\bar q", rhs_latex=r"(0, R(q)\,\mathbf r)"),
            Step(Q.qmul(Q.qmul(qb, Q.pure(r)), q), Q.pure(R(q).T * r), "expand",
                 N_(r"the sandwich the other way round (Hamilton passive, or JPL's sandwich): the transpose"),
                 lhs_latex=r"\bar q\,\mathbf r\,q", rhs_latex=r"(0, R(q)^{\mathsf T}\mathbf r)"),
            Step(Q.held(R, qb), R(q).T, "expand", N_(r"the transpose is the matrix of the conjugate"),
                 lhs_latex=r"R(\bar q)", rhs_latex=r"R(q)^{\mathsf T}"),
            Step(R(Q.qmul(p, q)), R(p) * R(q), "expand",
                 N_(r"active: $pq$ applies $q$ first, then $p$"),
                 lhs_latex="R(pq)", rhs_latex=r"R(p)\,R(q)"),
            Step(R(Q.qmul(p, q)).T, R(q).T * R(p).T, "expand",
                 N_(r"passive: the same product changes coordinates by $p$ first, then by $q$"),
                 lhs_latex=r"R(pq)^{\mathsf T}", rhs_latex=r"R(q)^{\mathsf T}R(p)^{\mathsf T}"),
            Step(R(q).T * R(q), sp.eye(3), "Groebner",
                 N_(r"for a unit $q$ the transpose is the inverse: the passive matrix undoes the active one"),
                 hypotheses=(UNIT,), lhs_latex=r"R(q)^{\mathsf T}R(q)", rhs_latex="I"),
        ],
        Twin(N_(r"the passive sandwich gives the same matrix: $\bar q\,\mathbf r\,q = (0, R(q)\,\mathbf r)$"),
             [Step(Q.qmul(Q.qmul(qb, Q.pure(r)), q), Q.pure(R(q) * r), "expand", N_("the sandwich"),
                   lhs_latex=r"\bar q\,\mathbf r\,q", rhs_latex=r"(0, R(q)\,\mathbf r)")]),
        conclusion=[(Q.qmul(Q.qmul(q, Q.pure(r)), qb), Q.pure(R(q) * r)),
                    (Q.qmul(Q.qmul(qb, Q.pure(r)), q), Q.pure(R(q).T * r)),
                    (Q.held(R, qb), R(q).T), (R(Q.qmul(p, q)), R(p) * R(q)),
                    (R(Q.qmul(p, q)).T, R(q).T * R(p).T),
                    (R(q).T * R(q), sp.eye(3), (UNIT,))],
        env=env(),
    )


@claim("prop-scalar-last", "conventions")
def _scalar_last():
    w, x, y, z = q
    u = sp.Matrix([x, y, z, w])  # the same quaternion stored scalar last
    R = Q.rotation_matrix
    return Claim(
        "prop-scalar-last", "conventions",
        N_("Scalar-last storage"),
        r"q = (w, x, y, z),\ u = (x, y, z, w) \implies R_{\mathrm{last}}(u) = R(q)",
        [
            Step(Q.held(scalar_last_matrix, u), R(q), "expand",
                 N_(r"the scalar-last formula, read with $u = (x, y, z, w)$, is $R(q)$: every index of "
                 r"the scalar moves from first to last"),
                 lhs_latex=r"R_{\mathrm{last}}(u)", rhs_latex="R(q)"),
        ],
        Twin(N_(r"the stored numbers read scalar first: $R(u) = R(q)$"),
             [Step(R(u), R(q), "expand", N_("the same matrix"), lhs_latex="R(u)", rhs_latex="R(q)")]),
        conclusion=[(Q.held(scalar_last_matrix, u), R(q))],
        env=env(u=u, w=w, x=x, y=y, z=z, **{r"R_{\mathrm{last}}": quaternion_fn(scalar_last_matrix)}),
    )


@claim("prop-intrinsic-extrinsic", "conventions")
def _intrinsic_extrinsic():
    Rx, Ry = (lambda t: elementary(0, t)), (lambda t: elementary(1, t))
    n = Rx(alpha) * sp.Matrix([0, 1, 0])  # the body's y axis after the first turn
    Rn = axis_rotation(n, beta)
    return Claim(
        "prop-intrinsic-extrinsic", "conventions",
        N_("Intrinsic is extrinsic reversed"),
        r"\mathbf n = R_x(\alpha)\,\mathbf e_y \implies "
        r"R_{\mathbf n}(\beta) = R_x(\alpha)\,R_y(\beta)\,R_x(\alpha)^{\mathsf T},\ "
        r"R_{\mathbf n}(\beta)\,R_x(\alpha) = R_x(\alpha)\,R_y(\beta)",
        [
            Step(Rn, Rx(alpha) * Ry(beta) * Rx(alpha).T, TRIG,
                 N_(r"a turn about the moved axis $\mathbf n = R_x(\alpha)\mathbf e_y$ is the turn about "
                 r"$\mathbf e_y$ conjugated by $R_x(\alpha)$"),
                 lhs_latex=r"R_{\mathbf n}(\beta)", rhs_latex=r"R_x(\alpha)\,R_y(\beta)\,R_x(\alpha)^{\mathsf T}"),
            Step(Rn * Rx(alpha), Rx(alpha) * Ry(beta), TRIG,
                 N_(r"so turning by $\alpha$ about $\mathbf e_x$ and then by $\beta$ about the moved axis $\mathbf n$ is "
                 r"$R_x(\alpha)R_y(\beta)$: the factors in the order the letters are read"),
                 lhs_latex=r"R_{\mathbf n}(\beta)\,R_x(\alpha)", rhs_latex=r"R_x(\alpha)\,R_y(\beta)"),
        ],
        Twin(N_(r"the second turn about the fixed $y$ axis gives the same: $R_y(\beta)R_x(\alpha) = R_x(\alpha)R_y(\beta)$"),
             [Step(Ry(beta) * Rx(alpha), Rx(alpha) * Ry(beta), TRIG, N_("the same product"),
                   lhs_latex=r"R_y(\beta)\,R_x(\alpha)", rhs_latex=r"R_x(\alpha)\,R_y(\beta)")]),
        conclusion=[(Rn, Rx(alpha) * Ry(beta) * Rx(alpha).T), (Rn * Rx(alpha), Rx(alpha) * Ry(beta))],
        env=env(**{"R_x": Fn(Rx), "R_y": Fn(Ry), r"R_{\mathbf n}": Fn(lambda t: axis_rotation(n, t)),
                   r"\mathbf n": n, r"\mathbf e_y": sp.Matrix([0, 1, 0])}),
    )


@claim("prop-row-vectors", "conventions")
def _row_vectors():
    A = sp.Matrix(3, 3, sp.symbols("a0:9", real=True))
    B = sp.Matrix(3, 3, sp.symbols("b0:9", real=True))
    return Claim(
        "prop-row-vectors", "conventions",
        N_("Row vectors transpose the matrices"),
        r"(A\,\mathbf r)^{\mathsf T} = \mathbf r^{\mathsf T}A^{\mathsf T},\ "
        r"(B\,A\,\mathbf r)^{\mathsf T} = \mathbf r^{\mathsf T}A^{\mathsf T}B^{\mathsf T}",
        [
            Step(Q.held(lambda M, v: (M * v).T, A, r), r.T * A.T, "expand",
                 N_(r"a row-vector library stores $A^{\mathsf T}$ and multiplies on the right"),
                 lhs_latex=r"(A\,\mathbf r)^{\mathsf T}", rhs_latex=r"\mathbf r^{\mathsf T}A^{\mathsf T}"),
            Step((B * A * r).T, r.T * A.T * B.T, "expand",
                 N_(r"and composes left to right: first $A$, then $B$"),
                 lhs_latex=r"(B\,A\,\mathbf r)^{\mathsf T}",
                 rhs_latex=r"\mathbf r^{\mathsf T}A^{\mathsf T}B^{\mathsf T}"),
        ],
        Twin(N_(r"the column-vector matrix used on a row vector: $\mathbf r^{\mathsf T}A = (A\,\mathbf r)^{\mathsf T}$"),
             [Step(r.T * A, (A * r).T, "expand", N_("the same vector"),
                   lhs_latex=r"\mathbf r^{\mathsf T}A", rhs_latex=r"(A\,\mathbf r)^{\mathsf T}")]),
        conclusion=[(Q.held(lambda M, v: (M * v).T, A, r), r.T * A.T), ((B * A * r).T, r.T * A.T * B.T)],
        env=env(A=A, B=B),
    )
