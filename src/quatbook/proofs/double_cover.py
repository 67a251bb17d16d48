"""Chapter 5 (double_cover): unit quaternions cover SO(3) twice; the Hopf map."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import Claim, Step, Twin, chain, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import Fn, quaternion_fn
from quatbook.proofs._guards import Conclusion

TRIG = "trig substitution"
p, q, q1, q2, q0 = (Q.quaternion(name) for name in ("p", "q", "q1", "q2", "q0"))
u = Q.quaternion("u")
r = Q.vector3("r")
alpha, beta, gamma, t = sp.symbols("alpha beta gamma t", real=True)
ONE = sp.Matrix([1, 0, 0, 0])
I_ = sp.Matrix([0, 1, 0, 0])
J_ = sp.Matrix([0, 0, 1, 0])
R = Q.rotation_matrix


def unit(x):
    return Q.qnorm2(x) - 1


def _R(*args):
    """R(q) of a quaternion (the Euler matrix of three angles is E(α, β, γ), not R)."""
    return quaternion_fn(R).f(*args)


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`)."""
    w, x, y, z = q
    return {"p": p, "q": q, "q_1": q1, "q_2": q2, "q_0": q0, "u": u, r"\mathbf p": p,
            r"\mathbf r": r, "s": w, "w": w, "x": x, "y": y, "z": z, "t": t, r"\alpha": alpha,
            r"\beta": beta, r"\gamma": gamma, "I": sp.eye(3), "R": Fn(_R), "E": Fn(L.euler_matrix),
            "h": quaternion_fn(Q.hopf), r"\mathbf e_1": sp.Matrix([1, 0, 0]), **extra}


@claim("thm-euler-composition", "double_cover")
def _euler_composition():
    lhs, rhs = L.euler_composition(q1, q2, p)
    q21 = Q.qmul(q2, q1)
    # the middle line with its last product held (the steps carry it out)
    middle = Q.held(Q.qmul, Q.qmul(q21, p), Q.qmul(Q.qinv(q1), Q.qinv(q2)))
    q12 = Q.qmul(q1, q2)
    wrong = Q.qmul(Q.qmul(q12, p), Q.qinv(q12))
    tex = [r"q_2\,(q_1\,\mathbf p\,q_1^{-1})\,q_2^{-1}", r"(q_2 q_1)\,\mathbf p\,(q_1^{-1}q_2^{-1})",
           r"(q_2 q_1)\,\mathbf p\,(q_2 q_1)^{-1}"]
    return Claim(
        "thm-euler-composition", "double_cover",
        N_("Euler's theorem on composition"),
        r"q_2\,(q_1\,\mathbf p\,q_1^{-1})\,q_2^{-1} = (q_2 q_1)\,\mathbf p\,(q_2 q_1)^{-1}",
        [
            Step(Q.qinv(q21), Q.qmul(Q.qinv(q1), Q.qinv(q2)), "expand",
                 N_("the inverse of a product reverses the order"),
                 lhs_latex=r"(q_2q_1)^{-1}", rhs_latex=r"q_1^{-1}q_2^{-1}"),
            *chain([lhs, middle, rhs], "expand", [N_("associativity"), N_("the inverse of the product")],
                   latex=tex),
        ],
        Twin(N_(r"the product in the wrong order, $q_1 q_2$"),
             [Step(lhs, wrong, "expand", N_("composition"), lhs_latex=tex[0],
                   rhs_latex=r"(q_1 q_2)\,\mathbf p\,(q_1 q_2)^{-1}")]),
        env=env(),
        conclusion=[(Q.qinv(Q.qmul(q2, q1)), Q.qmul(Q.qinv(q1), Q.qinv(q2))),
                    L.euler_composition(q1, q2, p)],
    )


@claim("thm-covering-homomorphism", "double_cover")
def _covering_homomorphism():
    return Claim(
        "thm-covering-homomorphism", "double_cover",
        N_("The covering homomorphism"),
        r"\|q\| = 1 \implies R(q)^{\mathsf T}R(q) = I,\ \det R(q) = 1,\ R(\bar q) = R(q)^{-1} = R(q)^{\mathsf T};\ "
        r"R(q_2 q_1) = R(q_2)\,R(q_1),\ R(1) = I,\ "
        r"\operatorname{vec}(q\,\mathbf r\,\bar q) = R(q)\,\mathbf r",
        [
            Step(Q.rotate(q, r), R(q) * r, "expand", N_(r"$R(q)$ is the matrix of $\mathbf r \mapsto q\,\mathbf r\,\bar q$"),
                 lhs_latex=r"\operatorname{vec}(q\,\mathbf r\,\bar q)", rhs_latex=r"R(q)\,\mathbf r"),
            Step(R(Q.qmul(q2, q1)), R(q2) * R(q1), "expand",
                 N_(r"$(q_2 q_1)\,\mathbf r\,\overline{q_2 q_1} = q_2\,(q_1\,\mathbf r\,\bar q_1)\,\bar q_2$"),
                 lhs_latex="R(q_2 q_1)", rhs_latex=r"R(q_2)\,R(q_1)"),
            Step(Q.held(R, Q.qconj(q)), R(q).T, "expand", N_("conjugating $q$ transposes each entry's place"),
                 lhs_latex=r"R(\bar q)", rhs_latex=r"R(q)^{\mathsf T}"),
            Step(R(q).inv(), R(q).T, "Groebner",
                 N_("an orthogonal matrix: its inverse is its transpose"), hypotheses=(unit(q),),
                 lhs_latex=r"R(q)^{-1}", rhs_latex=r"R(q)^{\mathsf T}"),
            Step(R(q).T * R(q), sp.eye(3), "Groebner", N_("orthogonal"), hypotheses=(unit(q),),
                 lhs_latex=r"R(q)^{\mathsf T}R(q)"),
            Step(R(q).det(), 1, "Groebner", N_("proper"), hypotheses=(unit(q),),
                 lhs_latex=r"\det R(q)"),
        ],
        Twin(N_(r"the order reversed: $R(q_2 q_1) = R(q_1)R(q_2)$"),
             [Step(R(Q.qmul(q2, q1)), R(q1) * R(q2), "expand", N_("homomorphism"),
                   lhs_latex="R(q_2 q_1)", rhs_latex=r"R(q_1)\,R(q_2)")]),
        env=env(),
        conclusion=[(Q.rotate(q, r), R(q) * r), (R(Q.qmul(q2, q1)), R(q2) * R(q1)),
                    (Q.held(R, Q.qconj(q)), R(q).T), (R(q).inv(), R(q).T, (unit(q),)),
                    (R(q).T * R(q), sp.eye(3), (unit(q),)), (R(q).det(), 1, (unit(q),))],
    )


@claim("prop-antipodal-same-rotation", "double_cover")
def _antipodal():
    return Claim(
        "prop-antipodal-same-rotation", "double_cover",
        N_("Antipodal quaternions give the same rotation"),
        r"(-q)\,\mathbf r\,\overline{(-q)} = q\,\mathbf r\,\bar q,\quad R(-q) = R(q)",
        [
            Step(Q.held(Q.rotate, -q, r), Q.rotate(q, r), "expand", N_("the two signs cancel"),
                 lhs_latex=r"(-q)\,\mathbf r\,\overline{(-q)}", rhs_latex=r"q\,\mathbf r\,\bar q"),
            Step(Q.held(R, -q), R(q), "expand", N_("entrywise"), lhs_latex="R(-q)", rhs_latex="R(q)"),
        ],
        Twin(N_(r"the conjugate instead of the negative: $R(\bar q) = R(q)$"),
             [Step(R(Q.qconj(q)), R(q), "expand", N_("entrywise"), lhs_latex=r"R(\bar q)",
                   rhs_latex="R(q)")]),
        env=env(),
        conclusion=[(Q.held(Q.rotate, -q, r), Q.rotate(q, r)), (Q.held(R, -q), R(q))],
    )


def _kernel_ideal(x):
    return tuple(e for e in (R(x) - sp.eye(3)) if e != 0) + (unit(x),)


@claim("thm-covering-kernel", "double_cover")
def _covering_kernel():
    w, x, y, z = q
    hyp = _kernel_ideal(q)
    gens = r"\langle R(q) - I,\ \|q\|^2-1\rangle"
    return Claim(
        "thm-covering-kernel", "double_cover",
        N_("The kernel"),
        r"\|q\| = 1,\ R(q) = I \iff q = \pm 1",
        [
            Step(Q.held(R, ONE), sp.eye(3), "expand", N_(r"$1$ is in the kernel"), lhs_latex="R(1)"),
            Step(Q.held(R, -ONE), sp.eye(3), "expand", N_(r"and so is $-1$"), lhs_latex="R(-1)"),
            Step(x**2 + y**2 + z**2, 0, "Groebner",
                 N_("a sum of squares in the ideal"), hypotheses=hyp,
                 rhs_latex=r"0 \pmod{" + gens + "}"),
            Step(x**2 + y**2 + z**2, (x, y, z), "sum of squares", N_("so over $\\mathbb R$, $x = y = z = 0$")),
            Step((w - 1) * (w + 1), 0, "Groebner", N_(r"then $w = \pm 1$"), hypotheses=hyp + (x, y, z),
                 rhs_latex=r"0 \pmod{" + gens[:-7] + r",\ x, y, z\rangle}"),
        ],
        Twin(N_(r"the kernel is $\{1\}$ alone: $w - 1$ in the ideal"),
             [Step(w - 1, 0, "Groebner", N_(r"$w = 1$"), hypotheses=hyp + (x, y, z),
                   rhs_latex=r"0 \pmod{" + gens[:-7] + r",\ x, y, z\rangle}")]),
        env=env(),
        conclusion=[(Q.held(R, ONE), sp.eye(3)), (Q.held(R, -ONE), sp.eye(3)), (x**2 + y**2 + z**2, 0, hyp),
                    Conclusion(x**2 + y**2 + z**2, (x, y, z), relation="sos"),
                    ((w - 1) * (w + 1), 0, hyp + (x, y, z))],
    )


@claim("cor-two-to-one", "double_cover")
def _two_to_one():
    pq_ = Q.qmul(p, Q.qconj(q))
    return Claim(
        "cor-two-to-one", "double_cover",
        N_("Two-to-one"),
        r"\|p\| = 1,\ \|q\| = 1,\ R(p) = R(q) \iff p = \pm q",
        [
            Step(Q.held(R, Q.qconj(q)), R(q).T, "expand", N_("the conjugate gives the transposed matrix"),
                 lhs_latex=r"R(\bar q)", rhs_latex=r"R(q)^{\mathsf T}"),
            Step(R(pq_), R(p) * R(q).T, "expand", N_("homomorphism"),
                 lhs_latex=r"R(p\bar q)", rhs_latex=r"R(p)R(q)^{\mathsf T}"),
            Step(R(q) * R(q).T, sp.eye(3), "Groebner",
                 N_(r"so $R(p) = R(q)$ gives $R(p\bar q) = I$, and $p\bar q = \pm 1$ by the kernel theorem"),
                 hypotheses=(unit(q),), lhs_latex=r"R(q)R(q)^{\mathsf T}"),
            Step(Q.qmul(pq_, q), p, "Groebner", N_(r"then $p = (p\bar q)\,q = \pm q$"),
                 hypotheses=(unit(q),), lhs_latex=r"(p\bar q)\,q", rhs_latex="p"),
        ],
        Twin(N_(r"the transpose forgotten: $R(p\bar q) = R(p)R(q)$"),
             [Step(R(pq_), R(p) * R(q), "expand", N_("homomorphism"),
                   lhs_latex=r"R(p\bar q)", rhs_latex=r"R(p)R(q)")]),
        env=env(),
        conclusion=[(Q.held(R, Q.qconj(q)), R(q).T), (R(pq_), R(p) * R(q).T),
                    (R(q) * R(q).T, sp.eye(3), (unit(q),)), (Q.qmul(pq_, q), p, (unit(q),))],
    )


def euler_factor_quaternions(alpha, beta, gamma):
    """Unit quaternions whose R(q) are the three printed factors of E(α, β, γ)."""
    qa = sp.Matrix([sp.cos(alpha / 2), 0, 0, -sp.sin(alpha / 2)])
    qb = sp.Matrix([sp.cos(beta / 2), 0, -sp.sin(beta / 2), 0])
    qc = sp.Matrix([sp.cos(gamma / 2), -sp.sin(gamma / 2), 0, 0])
    return qa, qb, qc


@claim("thm-covering-onto", "double_cover")
def _covering_onto():
    A, Bm, C = L.euler_factors(alpha, beta, gamma)
    qa, qb, qc = euler_factor_quaternions(alpha, beta, gamma)
    one, m12, m13, a, b, c, d = sp.symbols("n_11 n_12 n_13 a b c d", real=True)
    N = sp.Matrix([[1, m12, m13], [0, a, b], [0, c, d]])
    so3 = tuple(e for e in (N.T * N - sp.eye(3)) if e != 0) + (N.det() - 1,)
    AB = A * Bm
    first_column = Q.held(lambda X: X[:, 0], AB)  # A(alpha)B(beta) e_1, the column held
    e3 = Q.vector3("e")
    gens = r"\langle N^{\mathsf T}N - I,\ \det N - 1\rangle"
    wrong_qa = sp.Matrix([sp.cos(alpha), 0, 0, -sp.sin(alpha)])
    column = sp.Matrix([sp.cos(alpha) * sp.cos(beta), -sp.sin(alpha) * sp.cos(beta), sp.sin(beta)])
    rho = sp.Symbol("rho", real=True)
    angles = (sp.cos(beta) - rho, sp.sin(beta) - e3[2], rho * sp.cos(alpha) - e3[0],
              rho * sp.sin(alpha) + e3[1])
    lower = (a - d) ** 2 + (b + c) ** 2
    return Claim(
        "thm-covering-onto", "double_cover",
        N_("Every rotation comes from a quaternion"),
        r"M = E(\alpha,\beta,\gamma),\ q = q_\alpha q_\beta q_\gamma,\ "
        r"q_\alpha = \cos\tfrac\alpha2 - \mathbf k\sin\tfrac\alpha2,\ q_\beta = \cos\tfrac\beta2 - \mathbf j\sin\tfrac\beta2,\ "
        r"q_\gamma = \cos\tfrac\gamma2 - \mathbf i\sin\tfrac\gamma2 \implies R(q) = M,\ \|q\| = 1"
        r"\ \text{(every rotation matrix is of this form for some angles)}",
        [
            Step(R(qa), A, TRIG, N_(r"first factor: half-angle $-\alpha/2$ about $\mathbf e_z$"),
                 lhs_latex=r"R(\cos\tfrac\alpha2 - \mathbf k\sin\tfrac\alpha2)"),
            Step(R(qb), Bm, TRIG, N_(r"second factor: $-\beta/2$ about $\mathbf e_y$"),
                 lhs_latex=r"R(\cos\tfrac\beta2 - \mathbf j\sin\tfrac\beta2)"),
            Step(R(qc), C, TRIG, N_(r"third factor: $-\gamma/2$ about $\mathbf e_x$"),
                 lhs_latex=r"R(\cos\tfrac\gamma2 - \mathbf i\sin\tfrac\gamma2)"),
            Step(R(Q.qmul(Q.qmul(qa, qb), qc)), L.euler_matrix(alpha, beta, gamma), TRIG,
                 N_(r"by the homomorphism, $E(\alpha, \beta, \gamma) = R(q_\alpha q_\beta q_\gamma)$"),
                 lhs_latex=r"R(q_\alpha q_\beta q_\gamma)", rhs_latex=r"E(\alpha,\beta,\gamma)"),
            Step(Q.qnorm2(Q.qmul(Q.qmul(qa, qb), qc)), 1, TRIG,
                 N_("each factor is a unit quaternion, and the norm is multiplicative"),
                 lhs_latex=r"\|q_\alpha q_\beta q_\gamma\|^2"),
            Step(first_column, column, TRIG, N_("the first column of $A(\\alpha)B(\\beta)$"),
                 lhs_latex=r"A(\alpha)B(\beta)\,\mathbf e_1"),
            Step(None, None, "prose",
                 N_("for a unit vector $\\mathbf e = M\\mathbf e_1$ there are angles with $\\sin\\beta = e_3$, "
                 "$\\cos\\beta = \\rho = \\sqrt{e_1^2 + e_2^2} \\ge 0$ (as $\\rho^2 + e_3^2 = 1$), and "
                 "$\\rho\\cos\\alpha = e_1$, $\\rho\\sin\\alpha = -e_2$ ($\\alpha = "
                 "\\operatorname{atan2}(-e_2, e_1)$)")),
            Step(rho**2 + e3[2] ** 2, 1, "Groebner",
                 N_("$\\rho$ and $e_3$ are the cosine and sine of one angle $\\beta$"),
                 hypotheses=(Q.dot(e3, e3) - 1, rho**2 - e3[0] ** 2 - e3[1] ** 2),
                 lhs_latex=r"\rho^2 + e_3^2"),
            Step(column, e3, TRIG, N_("with these angles $A(\\alpha)B(\\beta)\\mathbf e_1 = M\\mathbf e_1$: "
                 "the columns run over the whole unit sphere"), hypotheses=angles,
                 lhs_latex=r"(\cos\alpha\cos\beta, -\sin\alpha\cos\beta, \sin\beta)",
                 rhs_latex=r"\mathbf e"),
            Step(AB.T * AB, sp.eye(3), TRIG, N_(r"$A(\alpha)B(\beta)$ is orthogonal, so $N = (AB)^{\mathsf T} M$ fixes $\mathbf e_1$"),
                 lhs_latex=r"(AB)^{\mathsf T}AB"),
            Step(m12**2 + m13**2, 0, "Groebner", N_("N in SO(3) fixing e_1"),
                 hypotheses=so3, rhs_latex=r"0 \pmod{" + gens + "}"),
            Step(m12**2 + m13**2, (m12, m13), "sum of squares",
                 N_("over $\\mathbb R$: its first row is $\\mathbf e_1$")),
            Step(lower, 0, "Groebner", N_("its lower block"),
                 hypotheses=so3 + (m12, m13), rhs_latex=r"0 \pmod{" + gens + r"}"),
            Step(lower, (a - d, b + c), "sum of squares",
                 N_("over $\\mathbb R$ the lower block is $\\begin{pmatrix} a & b \\\\ -b & a\\end{pmatrix}$")),
            Step(a**2 + b**2, 1, "Groebner", N_("with $a^2 + b^2 = 1$"),
                 hypotheses=so3 + (m12, m13), rhs_latex=r"1 \pmod{" + gens + r"}"),
            Step(None, None, "prose", N_("so $a = \\cos\\gamma$, $b = \\sin\\gamma$ for some $\\gamma$: "
                 "$N = C(\\gamma)$ and $M = A(\\alpha)B(\\beta)C(\\gamma)$")),
        ],
        Twin(N_(r"the half angle forgotten: $R(\cos\alpha - \mathbf k\sin\alpha)$ for the first factor"),
             [Step(R(wrong_qa), A, TRIG, N_("first factor"),
                   lhs_latex=r"R(\cos\alpha - \mathbf k\sin\alpha)")]),
        env=env(M=L.euler_matrix(alpha, beta, gamma), N=N, q=Q.qmul(Q.qmul(qa, qb), qc), a=a, b=b, c=c,
                d=d, **{"n_{12}": m12, "n_{13}": m13, r"\mathbf e": e3, r"\rho": rho, "e_1": e3[0], "e_2": e3[1], "e_3": e3[2], r"q_\alpha": qa,
                r"q_\beta": qb, r"q_\gamma": qc, "A": Fn(lambda a: L.euler_factors(a, beta, gamma)[0], A),
                "B": Fn(lambda b: L.euler_factors(alpha, b, gamma)[1], Bm),
                "C": Fn(lambda c: L.euler_factors(alpha, beta, c)[2], C)}),
        conclusion=[(R(qa), A), (R(qb), Bm), (R(qc), C),
                    (R(Q.qmul(Q.qmul(qa, qb), qc)), L.euler_matrix(alpha, beta, gamma)),
                    (Q.qnorm2(Q.qmul(Q.qmul(qa, qb), qc)), 1),
                    Conclusion(rho**2 + e3[2] ** 2, 1, (Q.dot(e3, e3) - 1,),
                               witness=(rho**2 - e3[0] ** 2 - e3[1] ** 2,)),
                    Conclusion(first_column, e3, witness=(
                        sp.cos(beta) - rho, sp.sin(beta) - e3[2], rho * sp.cos(alpha) - e3[0],
                        rho * sp.sin(alpha) + e3[1])),
                    (AB.T * AB, sp.eye(3)), (m12**2 + m13**2, 0, so3),
                    Conclusion(m12**2 + m13**2, (m12, m13), relation="sos"),
                    (lower, 0, so3 + (m12, m13)), Conclusion(lower, (a - d, b + c), relation="sos"),
                    (a**2 + b**2, 1, so3 + (m12, m13))],
    )


@claim("prop-hopf-sphere", "double_cover")
def _hopf_sphere():
    h = Q.hopf(q)
    hh = Q.held(Q.qmul, Q.qmul(q, I_), Q.qconj(q))  # q i q-bar, its last product held
    qiq = Q.qmul(Q.qmul(q, I_), q)
    return Claim(
        "prop-hopf-sphere", "double_cover",
        N_("The Hopf map lands on the sphere"),
        r"q = (s, (x, y, z)),\ \|q\| = 1 \implies h(q) = q\mathbf i\bar q = \bigl(0,\ (s^2 + x^2 - y^2 - z^2,"
        r"\ 2(xy + sz),\ 2(xz - sy))\bigr),\ \|h(q)\| = 1",
        [
            Step(hh[0], 0, "expand", N_("pure"), lhs_latex=r"\operatorname{scal}(q\mathbf i\bar q)"),
            Step(Q.vec(hh), R(q)[:, 0], "expand", N_(r"it is $R(q)\,\mathbf e_1$"),
                 lhs_latex=r"\operatorname{vec}(q\mathbf i\bar q)", rhs_latex=r"R(q)\mathbf e_1"),
            Step(Q.qnorm2(h), 1, "Groebner", N_("on the unit sphere"), hypotheses=(unit(q),),
                 lhs_latex=r"\|q\mathbf i\bar q\|^2"),
        ],
        Twin(N_(r"$q\mathbf i q$ (conjugate forgotten) is pure"),
             [Step(qiq[0], 0, "expand", N_("pure"), lhs_latex=r"\operatorname{scal}(q\mathbf i q)")]),
        env=env(),
        conclusion=[(hh[0], 0), (Q.vec(hh), R(q)[:, 0]), (Q.qnorm2(h), 1, (unit(q),))],
    )


@claim("prop-hopf-fiber-circle", "double_cover")
def _hopf_fiber():
    eit = sp.Matrix([sp.cos(t), sp.sin(t), 0, 0])
    ejt = sp.Matrix([sp.cos(t), 0, sp.sin(t), 0])
    fibre = Q.qmul(q0, eit)
    fibre_h = Q.held(Q.qmul, q0, eit)  # the product held: the step carries it out
    q0i = Q.qmul(q0, I_)
    a, b, c, d = u
    u_ideal = tuple(e for e in (Q.hopf(u) - I_) if e != 0) + (unit(u),)
    return Claim(
        "prop-hopf-fiber-circle", "double_cover",
        N_("The fibres are great circles"),
        r"\|q_0\| = 1,\ \mathbf p = h(q_0),\ \|q\| = 1,\ h(q) = \mathbf p \iff q = q_0\,(\cos t + \mathbf i\sin t)",
        [
            Step(Q.hopf(fibre), Q.hopf(q0), TRIG, N_("the circle lies in the fibre"),
                 lhs_latex=r"h(q_0(\cos t + \mathbf i\sin t))", rhs_latex=r"h(q_0)"),
            Step(fibre_h, q0 * sp.cos(t) + q0i * sp.sin(t), "expand",
                 N_(r"it is $\cos t\, q_0 + \sin t\, q_0\mathbf i$"), lhs_latex=r"q_0(\cos t + \mathbf i\sin t)",
                 rhs_latex=r"\cos t\, q_0 + \sin t\, q_0\mathbf i"),
            Step(Q.held(Q.dot, q0, q0i), 0, "expand", N_(r"$q_0$ and $q_0\mathbf i$ are orthogonal"),
                 lhs_latex=r"q_0\cdot q_0\mathbf i"),
            Step(Q.held(Q.qnorm2, q0i), Q.qnorm2(q0), "expand",
                 N_("and $\\|q_0\\mathbf i\\| = \\|q_0\\| = 1$: both are units, a great circle"),
                 lhs_latex=r"\|q_0\mathbf i\|^2", rhs_latex=r"\|q_0\|^2"),
            Step(Q.held(Q.hopf, Q.qmul(Q.qconj(q0), q)),
                 Q.qmul(Q.qmul(Q.qconj(q0), Q.hopf(q)), q0), "expand",
                 N_(r"for $q$ in the fibre put $u = \bar q_0 q$: $h(u) = \bar q_0\, h(q)\, q_0$"),
                 lhs_latex=r"h(\bar q_0 q)", rhs_latex=r"\bar q_0\,h(q)\,q_0"),
            Step(Q.qmul(Q.qmul(Q.qconj(q0), Q.hopf(q0)), q0), I_, "Groebner",
                 N_(r"$= \bar q_0\, h(q_0)\, q_0 = \mathbf i$"), hypotheses=(unit(q0),),
                 lhs_latex=r"\bar q_0\,h(q_0)\,q_0", rhs_latex=r"\mathbf i"),
            Step(c**2 + d**2, 0, "Groebner",
                 N_("for a unit $u$ with $u\\mathbf i\\bar u = \\mathbf i$"),
                 hypotheses=u_ideal,
                 rhs_latex=r"0 \pmod{\langle u\mathbf i\bar u - \mathbf i,\ \|u\|^2 - 1\rangle}"),
            Step(c**2 + d**2, (c, d), "sum of squares",
                 N_("so over $\\mathbb R$, $c = d = 0$: $u = a + b\\mathbf i$ with $a^2 + b^2 = 1$")),
            Step(None, None, "prose", N_("a point $(a, b)$ of the unit circle is $(\\cos t, \\sin t)$ for "
                 "some $t$: $u = \\cos t + \\mathbf i\\sin t$")),
            Step(Q.qmul(q0, Q.qmul(Q.qconj(q0), q)), q, "Groebner", N_(r"and $q = q_0 u$"),
                 hypotheses=(unit(q0),), lhs_latex=r"q_0(\bar q_0 q)", rhs_latex="q"),
        ],
        Twin(N_(r"the fibre taken as $q_0(\cos t + \mathbf j\sin t)$"),
             [Step(Q.hopf(Q.qmul(q0, ejt)), Q.hopf(q0), TRIG, N_("in the fibre"),
                   lhs_latex=r"h(q_0(\cos t + \mathbf j\sin t))", rhs_latex=r"h(q_0)")]),
        env=env(a=a, b=b, c=c, d=d, **{r"\mathbf p": Q.hopf(q0)}),  # the proof's u = a + bi + cj + dk
        conclusion=[(Q.hopf(fibre), Q.hopf(q0)), (fibre_h, q0 * sp.cos(t) + q0i * sp.sin(t)),
                    (Q.held(Q.dot, q0, q0i), 0), (Q.held(Q.qnorm2, q0i), 1, (unit(q0),)),
                    (Q.held(Q.hopf, Q.qmul(Q.qconj(q0), q)), Q.qmul(Q.qmul(Q.qconj(q0), Q.hopf(q)), q0)),
                    (Q.qmul(Q.qmul(Q.qconj(q0), Q.hopf(q0)), q0), I_, (unit(q0),)),
                    (c**2 + d**2, 0, u_ideal), Conclusion(c**2 + d**2, (c, d), relation="sos"),
                    (Q.qmul(q0, Q.qmul(Q.qconj(q0), q)), q, (unit(q0),))],
        argued=((r"q = q_0\,(\cos t + \mathbf i\sin t)",
                 N_(r"$\Leftarrow$ is checked by substitution; $\Rightarrow$: the chains give $q = q_0 u$ with "
                 r"$u = a + b\mathbf i$, $a^2 + b^2 = 1$, and the angle $t$ with $(a, b) = (\cos t, \sin t)$ "
                 r"is the prose step")),),
    )
