"""Chapter 3 (matrix_forms): complex and real matrix forms, norm, inverse, unit group."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import Claim, Step, Twin, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import Fn, quaternion_fn
from quatbook.proofs._guards import Conclusion

p, q, r = Q.quaternion("p"), Q.quaternion("q"), Q.quaternion("r")
ONE, I_, J_, K_ = (sp.Matrix(v) for v in ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]))


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`)."""
    s, x, y, z = q
    return {"p": p, "q": q, "r": r, "s": s, "x": x, "y": y, "z": z, "i": sp.I,
            "g": s + sp.I * x, "h": y + sp.I * z, "I": sp.eye(4),
            "M": quaternion_fn(L.complex_matrix), "N": quaternion_fn(corrected_real_matrix),
            "M_4": quaternion_fn(L.real_matrix), r"\operatorname{real}": Fn(realify),
            r"\mathsf L": quaternion_fn(left_matrix), r"\mathsf R": quaternion_fn(right_matrix),
            "D": D_SIGN, "P": P_SWAP, **extra}


G_H_TEX = r"\begin{pmatrix} g & h \\ -\bar h & \bar g\end{pmatrix}"
N_TEX = (r"\begin{pmatrix} s & -x & y & -z \\ x & s & z & y \\ -y & -z & s & x \\ z & -y & -x & s"
         r" \end{pmatrix}")


L_TEX = (r"\begin{pmatrix} s & -x & -y & -z \\ x & s & -z & y \\ y & z & s & -x \\ z & -y & x & s"
         r" \end{pmatrix}")
R_TEX = (r"\begin{pmatrix} s & -x & -y & -z \\ x & s & z & -y \\ y & -z & s & x \\ z & y & -x & s"
         r" \end{pmatrix}")
D_SIGN = sp.diag(1, 1, -1, 1)  # D: the sign of the j coordinate changed
P_SWAP = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, -1], [0, 0, 1, 0]])  # P: j -> k, k -> -j


def _times(*factors):
    """The product of ``factors`` (matrices, or a matrix and a column), held: a step's
    unevaluated left side (:func:`quatbook.proofs.symbolic.held`)."""
    def product(*xs):
        out = xs[0]
        for x in xs[1:]:
            out = out * x
        return out
    return Q.held(product, *factors)


def left_matrix(q):
    """The matrix of left multiplication ``p -> q p`` in the basis (1, i, j, k).

    Column k is ``q e_k`` (typed out, not computed from the product)."""
    s, x, y, z = q
    return sp.Matrix([
        [s, -x, -y, -z],
        [x, s, -z, y],
        [y, z, s, -x],
        [z, -y, x, s],
    ])


def right_matrix(q):
    """The matrix of right multiplication ``p -> p q`` in the basis (1, i, j, k).

    Column k is ``e_k q`` (typed out, not computed from the product)."""
    s, x, y, z = q
    return sp.Matrix([
        [s, -x, -y, -z],
        [x, s, z, -y],
        [y, -z, s, x],
        [z, y, -x, s],
    ])


def corrected_real_matrix(q):
    """The 4x4 real form obtained from ``[[g, h], [-h̄, ḡ]]`` by writing each complex
    entry ``a + bi`` as the real block ``[[a, -b], [b, a]]``: the printed matrix with
    ``y`` and ``z`` exchanged."""
    s, x, y, z = q
    return sp.Matrix([
        [s, -x, y, -z],
        [x, s, z, y],
        [-y, -z, s, x],
        [z, -y, -x, s],
    ])


def realify(M):
    """Replace each complex entry a + bi of M by [[a, -b], [b, a]]."""
    rows = []
    for i in range(M.rows):
        top, bottom = [], []
        for j in range(M.cols):
            a, b = sp.re(M[i, j]), sp.im(M[i, j])
            top += [a, -b]
            bottom += [b, a]
        rows += [top, bottom]
    return sp.Matrix(rows)


@claim("thm-complex-matrix-form", "matrix_forms")
def _complex_form():
    U = L.COMPLEX_UNITS
    s, x, y, z = q
    M = L.complex_matrix
    return Claim(
        "thm-complex-matrix-form", "matrix_forms",
        N_("The complex matrix form is a representation"),
        r"g = s + x i,\ h = y + z i \implies M(q) = " + G_H_TEX + r",\ "
        r"M(q) = s\,M(1) + x\,M(\mathbf i) + y\,M(\mathbf j) + z\,M(\mathbf k),\ "
        r"M(pq) = M(p)\,M(q),\ M(p + q) = M(p) + M(q)",
        [
            Step(_times(U["i"], U["i"]), -U["1"], "expand", N_(r"$\mathbf i^2 = -1$"), lhs_latex=r"M(\mathbf i)^2"),
            Step(_times(U["j"], U["j"]), -U["1"], "expand", N_(r"$\mathbf j^2 = -1$"), lhs_latex=r"M(\mathbf j)^2"),
            Step(_times(U["k"], U["k"]), -U["1"], "expand", N_(r"$\mathbf k^2 = -1$"), lhs_latex=r"M(\mathbf k)^2"),
            Step(_times(U["i"], U["j"], U["k"]), -U["1"], "expand", N_(r"$\mathbf i\mathbf j\mathbf k = -1$"),
                 lhs_latex=r"M(\mathbf i)M(\mathbf j)M(\mathbf k)"),
            Step(Q.held(M, q), s * U["1"] + x * U["i"] + y * U["j"] + z * U["k"], "expand",
                 N_(r"the printed form is $s\cdot 1 + x\mathbf i + y\mathbf j + z\mathbf k$ in the printed units"),
                 lhs_latex=G_H_TEX,
                 rhs_latex=r"s\,M(1) + x\,M(\mathbf i) + y\,M(\mathbf j) + z\,M(\mathbf k)"),
            Step(M(p) * M(q), M(Q.qmul(p, q)), "expand", N_("hence multiplicative"),
                 lhs_latex="M(p)M(q)", rhs_latex="M(pq)"),
            Step(M(p) + M(q), M(L.addition(p, q)), "expand", N_("and additive"),
                 lhs_latex="M(p)+M(q)", rhs_latex="M(p+q)"),
        ],
        Twin(N_(r"the order reversed: $M(p)M(q) = M(qp)$"),
             [Step(M(p) * M(q), M(Q.qmul(q, p)), "expand", N_("multiplicative"),
                   lhs_latex="M(p)M(q)", rhs_latex="M(qp)")]),
        env=env(),
        conclusion=[(_times(U["i"], U["i"]), -U["1"]), (_times(U["j"], U["j"]), -U["1"]), (_times(U["k"], U["k"]), -U["1"]),
                    (_times(U["i"], U["j"], U["k"]), -U["1"]),
                    (Q.held(M, q), s * U["1"] + x * U["i"] + y * U["j"] + z * U["k"]),
                    (M(p) * M(q), M(Q.qmul(p, q))), (M(p) + M(q), M(L.addition(p, q)))],
    )


@claim("prop-multiplication-matrices", "matrix_forms")
def _multiplication_matrices():
    Lm, Rm = left_matrix, right_matrix
    return Claim(
        "prop-multiplication-matrices", "matrix_forms",
        N_("Left and right multiplication matrices"),
        r"\mathsf L(q) = " + L_TEX + r",\ \mathsf R(q) = " + R_TEX + r";\ "
        r"\mathsf L(pq) = \mathsf L(p)\,\mathsf L(q),\ \mathsf R(pq) = \mathsf R(q)\,\mathsf R(p),\ "
        r"\mathsf L(p)\,\mathsf R(q) = \mathsf R(q)\,\mathsf L(p)",
        [
            Step(_times(Lm(q), p), Q.qmul(q, p), "expand",
                 N_(r"$\mathsf L(q)$ applied to $p$ is the product $qp$ (its columns are $q\cdot 1, q\mathbf i, "
                 r"q\mathbf j, q\mathbf k$)"), lhs_latex=r"\mathsf L(q)\,p", rhs_latex="qp"),
            Step(_times(Rm(q), p), Q.qmul(p, q), "expand",
                 N_(r"$\mathsf R(q)$ applied to $p$ is the product $pq$ (its columns are $1\cdot q, \mathbf i q, "
                 r"\mathbf j q, \mathbf k q$)"), lhs_latex=r"\mathsf R(q)\,p", rhs_latex="pq"),
            Step(_times(Lm(p), Lm(q)), Lm(Q.qmul(p, q)), "expand",
                 N_(r"left multiplications compose in order: $p(qr) = (pq)r$"),
                 lhs_latex=r"\mathsf L(p)\,\mathsf L(q)", rhs_latex=r"\mathsf L(pq)"),
            Step(_times(Rm(q), Rm(p)), Rm(Q.qmul(p, q)), "expand",
                 N_(r"right multiplications compose in reverse: $(rp)q = r(pq)$"),
                 lhs_latex=r"\mathsf R(q)\,\mathsf R(p)", rhs_latex=r"\mathsf R(pq)"),
            Step(_times(Lm(p), Rm(q)), Rm(q) * Lm(p), "expand",
                 N_(r"left and right multiplications commute: $p(rq) = (pr)q$"),
                 lhs_latex=r"\mathsf L(p)\,\mathsf R(q)", rhs_latex=r"\mathsf R(q)\,\mathsf L(p)"),
        ],
        Twin(N_(r"right multiplication kept in order: $\mathsf R(p)\,\mathsf R(q) = \mathsf R(pq)$"),
             [Step(Rm(p) * Rm(q), Rm(Q.qmul(p, q)), "expand", N_("composition of right multiplications"),
                   lhs_latex=r"\mathsf R(p)\,\mathsf R(q)", rhs_latex=r"\mathsf R(pq)")]),
        conclusion=[(_times(Lm(q), p), Q.qmul(q, p)), (_times(Rm(q), p), Q.qmul(p, q)),
                    (_times(Lm(p), Lm(q)), Lm(Q.qmul(p, q))), (_times(Rm(q), Rm(p)), Rm(Q.qmul(p, q))),
                    (_times(Lm(p), Rm(q)), Rm(q) * Lm(p))],
        env=env(),
    )


@claim("thm-real-matrix-form", "matrix_forms")
def _real_form():
    M4 = L.real_matrix
    C = corrected_real_matrix
    Lm, Rm, D, P = left_matrix, right_matrix, D_SIGN, P_SWAP
    return Claim(
        "thm-real-matrix-form", "matrix_forms",
        N_("The real matrix form (corrected)"),
        r"N(q) = " + N_TEX + r",\ N(q) = D\,\mathsf L(q)\,D,\ N(pq) = N(p)\,N(q),\ N(1) = I;\ "
        r"M_4(q) = P\,\mathsf R(q)\,P^{\mathsf T},\ M_4(pq) = M_4(q)\,M_4(p),\ "
        r"M_4(\mathbf i)M_4(\mathbf j) = -M_4(\mathbf k)",
        [
            Step(Q.held(realify, L.complex_matrix(q)), C(q), "expand",
                 N_(r"write each complex entry of $\begin{pmatrix} g & h \\ -\bar h & \bar g \end{pmatrix}$ as a real block, $g = s + x i$ as $\begin{pmatrix} s & -x \\ x & s \end{pmatrix}$"),
                 lhs_latex=r"\operatorname{real}" + G_H_TEX, rhs_latex=N_TEX),
            Step(Q.held(C, q), D * Lm(q) * D, "expand",
                 N_(r"$N(q)$ is $\mathsf L(q)$ with the sign of the $\mathbf j$ row and the $\mathbf j$ column "
                 r"changed: left multiplication in the basis $(1, \mathbf i, -\mathbf j, \mathbf k)$"),
                 lhs_latex="N(q)", rhs_latex=r"D\,\mathsf L(q)\,D"),
            Step(_times(C(p), C(q)), C(Q.qmul(p, q)), "expand",
                 N_(r"multiplicative, as $D^2 = I$ and $\mathsf L(p)\mathsf L(q) = \mathsf L(pq)$"),
                 lhs_latex="N(p)N(q)", rhs_latex="N(pq)"),
            Step(Q.held(C, ONE), sp.eye(4), "expand", N_("unital"), lhs_latex=r"N(1)"),
            Step(Q.held(M4, q), P * Rm(q) * P.T, "expand",
                 N_(r"the printed $M_4(q)$ is right multiplication in the basis $(1, \mathbf i, -\mathbf k, \mathbf j)$"),
                 lhs_latex="M_4(q)", rhs_latex=r"P\,\mathsf R(q)\,P^{\mathsf T}"),
            Step(_times(M4(q), M4(p)), M4(Q.qmul(p, q)), "expand",
                 N_(r"so $M_4$ reverses products, as $\mathsf R$ does: an anti-homomorphism"),
                 lhs_latex="M_4(q)M_4(p)", rhs_latex="M_4(pq)"),
            Step(_times(M4(I_), M4(J_)), -M4(K_), "expand", N_("in particular"),
                 lhs_latex=r"M_4(\mathbf i)M_4(\mathbf j)", rhs_latex=r"-M_4(\mathbf k)"),
        ],
        Twin(N_("the matrix as printed in the lecture is multiplicative"),
             [Step(M4(I_) * M4(J_), M4(K_), "expand",
                   N_(r"the printed $M_4(\mathbf i)M_4(\mathbf j)$ is $M_4(\mathbf k)$, as $\mathbf{ij} = \mathbf k$ requires"),
                   lhs_latex=r"M_4(\mathbf i)M_4(\mathbf j)", rhs_latex=r"M_4(\mathbf k)"),
              Step(M4(p) * M4(q), M4(Q.qmul(p, q)), "expand", N_("multiplicative"),
                   lhs_latex="M_4(p)M_4(q)", rhs_latex="M_4(pq)")],
             source="lecture",
             where=N_("slide 'Maticové zápisy kvaternionů' (line 80), the 4x4 real matrix"),
             printed=r"M_4(q) = " + sp.latex(M4(sp.symbols("s x y z"))),
             corrected=r"N(q) = D\,\mathsf L(q)\,D = " + N_TEX),
        conclusion=[(Q.held(realify, L.complex_matrix(q)), C(q)), (Q.held(C, q), D * Lm(q) * D),
                    (_times(C(p), C(q)), C(Q.qmul(p, q))), (Q.held(C, ONE), sp.eye(4)), (Q.held(M4, q), P * Rm(q) * P.T),
                    (_times(M4(q), M4(p)), M4(Q.qmul(p, q))), (_times(M4(I_), M4(J_)), -M4(K_))],
        env=env(),
    )


@claim("prop-printed-matrix-right", "matrix_forms")
def _printed_is_right():
    M4, Lm, Rm, P = L.real_matrix, left_matrix, right_matrix, P_SWAP
    return Claim(
        "prop-printed-matrix-right", "matrix_forms",
        N_("The printed matrix multiplies on the right"),
        r"M_4(q) = P\,\mathsf R(q)\,P^{\mathsf T},\ P^{\mathsf T}P = I",
        [
            Step(_times(P.T, P), sp.eye(4), "expand", N_(r"$P$ is orthogonal (a signed permutation)"),
                 lhs_latex=r"P^{\mathsf T}P", rhs_latex="I"),
            Step(Q.held(M4, q), P * Rm(q) * P.T, "expand",
                 N_(r"entry by entry: $P$ takes $\mathbf j$ to $\mathbf k$ and $\mathbf k$ to $-\mathbf j$"),
                 lhs_latex="M_4(q)", rhs_latex=r"P\,\mathsf R(q)\,P^{\mathsf T}"),
        ],
        Twin(N_(r"the printed matrix is left multiplication in the reordered basis, $M_4(q) = P\,\mathsf L(q)\,P^{\mathsf T}$"),
             [Step(M4(q), P * Lm(q) * P.T, "expand", N_("entry by entry"),
                   lhs_latex="M_4(q)", rhs_latex=r"P\,\mathsf L(q)\,P^{\mathsf T}")]),
        conclusion=[(_times(P.T, P), sp.eye(4)), (Q.held(M4, q), P * Rm(q) * P.T)],
        env=env(),
    )


@claim("prop-norm-multiplicative", "matrix_forms")
def _norm_multiplicative():
    return Claim(
        "prop-norm-multiplicative", "matrix_forms",
        N_("The norm is multiplicative"),
        r"\|pq\| = \|p\|\,\|q\|",
        [
            Step(Q.qnorm2(Q.qmul(p, q)), Q.qnorm2(p) * Q.qnorm2(q), "expand",
                 N_("squared norms (Euler's four-square identity)"),
                 lhs_latex=r"\|pq\|^2", rhs_latex=r"\|p\|^2\|q\|^2"),
            Step(sp.Matrix([Q.qnorm2(p) * Q.qnorm2(q), 0, 0, 0]),
                 Q.qmul(Q.qmul(p, Q.qmul(q, Q.qconj(q))), Q.qconj(p)), "expand",
                 N_(r"the same via conjugates: $pq\,\overline{pq} = p\,(q\bar q)\,\bar p$"),
                 lhs_latex=r"\|p\|^2\|q\|^2", rhs_latex=r"p\,(q\bar q)\,\bar p"),
        ],
        Twin(N_("the norm is additive"), [
            Step(Q.qnorm2(p + q), Q.qnorm2(p) + Q.qnorm2(q), "expand", N_("squared norms"),
                 lhs_latex=r"\|p+q\|^2", rhs_latex=r"\|p\|^2+\|q\|^2")]),
        conclusion=[(Q.qnorm2(Q.qmul(p, q)), Q.qnorm2(p) * Q.qnorm2(q)),
                    (sp.Matrix([Q.qnorm2(p) * Q.qnorm2(q), 0, 0, 0]),
                     Q.qmul(Q.qmul(p, Q.qmul(q, Q.qconj(q))), Q.qconj(p)))],
        env=env(),
    )


@claim("prop-inverse", "matrix_forms")
def _inverse():
    inv = L.inverse(q)
    return Claim(
        "prop-inverse", "matrix_forms",
        N_("The inverse quaternion"),
        r"q^{-1} = \frac{\bar q}{\|q\|^2}:\quad q\,q^{-1} = q^{-1}q = 1",
        [
            Step(Q.qmul(q, inv), ONE, "expand", N_(r"right inverse ($q \neq 0$)"),
                 lhs_latex=r"q\,\frac{\bar q}{\|q\|^2}", rhs_latex="1"),
            Step(Q.qmul(inv, q), ONE, "expand", N_("left inverse"),
                 lhs_latex=r"\frac{\bar q}{\|q\|^2}\,q", rhs_latex="1"),
        ],
        Twin(N_("dividing by the norm instead of its square"), [
            Step(Q.qmul(q, Q.qconj(q) / sp.sqrt(Q.qnorm2(q))), ONE, "expand", N_("right inverse"),
                 lhs_latex=r"q\,\frac{\bar q}{\|q\|}", rhs_latex="1")]),
        conclusion=[(Q.qmul(q, L.inverse(q)), ONE), (Q.qmul(L.inverse(q), q), ONE)],
        env=env(),
    )


@claim("thm-unit-group", "matrix_forms")
def _unit_group():
    hp, hq = Q.qnorm2(p) - 1, Q.qnorm2(q) - 1
    return Claim(
        "thm-unit-group", "matrix_forms",
        N_("The unit quaternions form a group"),
        r"p \in \mathbb H_1,\ q \in \mathbb H_1 \implies pq \in \mathbb H_1,\ 1 \in \mathbb H_1,\ "
        r"(pq)r = p(qr),\ q^{-1} = \bar q \in \mathbb H_1",
        [
            Step(Q.qnorm2(Q.qmul(p, q)), 1, "Groebner", N_("closed under products"),
                 hypotheses=(hp, hq), lhs_latex=r"\|pq\|^2"),
            Step(Q.held(Q.qnorm2, ONE), 1, "expand", N_("contains 1"), lhs_latex=r"\|1\|^2"),
            Step(Q.held(Q.qmul, q, Q.qconj(q)), Q.from_scalar_vector(Q.qnorm2(q), sp.zeros(3, 1)), "expand",
                 N_("$q\\bar q = \\|q\\|^2$, which is $1$ for a unit: the inverse is the conjugate"),
                 lhs_latex=r"q\bar q", rhs_latex=r"(\|q\|^2, \mathbf 0)"),
            Step(Q.qinv(q), Q.qconj(q), "Groebner", N_("for a unit, the inverse is the conjugate"),
                 hypotheses=(hq,), lhs_latex=r"q^{-1}", rhs_latex=r"\bar q"),
            Step(Q.held(Q.qnorm2, Q.qconj(q)), L.norm_squared(q), "expand",
                 N_("$\\|\\bar q\\| = \\|q\\|$, so the inverse is a unit"),
                 lhs_latex=r"\|\bar q\|^2", rhs_latex=r"\|q\|^2"),
            Step(Q.held(Q.qmul, Q.qmul(p, q), r), Q.qmul(p, Q.qmul(q, r)), "expand", N_("associative"),
                 lhs_latex="(pq)r", rhs_latex="p(qr)"),
        ],
        Twin(N_("closed under addition"), [
            Step(Q.qnorm2(p + q), 1, "Groebner", N_("closed under sums"), hypotheses=(hp, hq),
                 lhs_latex=r"\|p+q\|^2")]),
        conclusion=[(Q.qnorm2(Q.qmul(p, q)), 1, (hp, hq)), (Q.held(Q.qnorm2, ONE), 1),
                    (Q.held(Q.qmul, q, Q.qconj(q)), ONE, (hq,)), (Q.qinv(q), Q.qconj(q), (hq,)),
                    (Q.held(Q.qnorm2, Q.qconj(q)), 1, (hq,)),
                    (Q.held(Q.qmul, Q.qmul(p, q), r), Q.qmul(p, Q.qmul(q, r)))],
        env=env(),
    )


@claim("prop-polar-form", "matrix_forms")
def _polar_form():
    alpha = sp.Symbol("alpha", real=True)
    n = Q.vector3("n")
    s = q[0]
    v = Q.vec(q)
    nu = sp.Symbol("nu", positive=True)  # |v|
    mu = sp.Symbol("mu", real=True)  # 1/ν: ν ≠ 0 as the polynomial ν μ - 1 = 0
    hn = Q.dot(n, n) - 1
    hq = Q.qnorm2(q) - 1
    polar = L.polar_form(alpha, n)
    # the witnesses: α with cos α = s, sin α = ν = |v|, and n = v/ν
    witness = (sp.cos(alpha) - s, sp.sin(alpha) - nu, *(nu * n - v))
    length = nu**2 - Q.dot(v, v)  # ν = |v|
    return Claim(
        "prop-polar-form", "matrix_forms",
        N_("The polar form of a unit quaternion"),
        r"\|\mathbf n\| = 1,\ \alpha \in [0, \pi],\ \|q\| = 1 \iff q = (\cos\alpha,\ \mathbf n\sin\alpha)",
        [
            Step(Q.qnorm2(polar), 1, "trig substitution", N_("the polar form is a unit"),
                 hypotheses=(hn,), lhs_latex=r"\|(\cos\alpha, \mathbf n\sin\alpha)\|^2"),
            Step(None, None, "prose",
                 N_("for a unit $q$, $s^2 \\le 1$, so an angle $\\alpha \\in [0, \\pi]$ with $\\cos\\alpha = s$ exists, and "
                 "$\\sin\\alpha = \\sqrt{1 - s^2} = \\|\\mathbf v\\| = \\nu \\ge 0$; for "
                 "$\\mathbf v = \\mathbf 0$ any unit $\\mathbf n$ will do")),
            Step(s**2 + nu**2, 1, "Groebner",
                 N_("these are the cosine and sine of one angle: $(s, \\nu)$ is on the unit circle"),
                 hypotheses=(hq, length), lhs_latex=r"s^2 + \nu^2"),
            Step(polar, q, "trig substitution",
                 N_("with $\\cos\\alpha = s$, $\\sin\\alpha = \\nu$, $\\mathbf n = \\mathbf v/\\nu$: "
                 "the lecture's polar form is $q$"),
                 hypotheses=witness, lhs_latex=r"(\cos\alpha, \mathbf n\sin\alpha)", rhs_latex="q"),
            Step(Q.dot(n, n), 1, "Groebner", N_("$\\mathbf n = \\mathbf v/\\nu$ is a unit vector "
                 "($\\mathbf v \\ne \\mathbf 0$)"),
                 hypotheses=(length, nu * mu - 1, *(nu * n - v)),
                 lhs_latex=r"\|\mathbf n\|^2"),
        ],
        Twin(N_(r"$(\cos\alpha, \mathbf n\cos\alpha)$ is a unit"), [
            Step(Q.qnorm2(Q.from_scalar_vector(sp.cos(alpha), n * sp.cos(alpha))), 1,
                 "trig substitution", N_("norm"), hypotheses=(hn,),
                 lhs_latex=r"\|(\cos\alpha, \mathbf n\cos\alpha)\|^2")]),
        conclusion=[(Q.qnorm2(L.polar_form(alpha, n)), 1, (hn,)),
                    Conclusion(s**2 + nu**2, 1, (Q.qnorm2(q) - 1,), witness=(nu**2 - Q.dot(v, v),)),
                    Conclusion(L.polar_form(alpha, n), q,
                               witness=(sp.cos(alpha) - s, sp.sin(alpha) - nu, *(nu * n - v))),
                    Conclusion(Q.dot(n, n), 1,
                               witness=(nu**2 - Q.dot(v, v), nu * mu - 1, *(nu * n - v)))],
        env=env(**{r"\alpha": alpha, r"\mathbf n": n, r"\mathbf v": v, r"\nu": nu}),
    )
