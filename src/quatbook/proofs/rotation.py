"""Chapter 4 (rotation): Rodrigues' formula and r -> q r q̄."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import Claim, Step, Twin, chain, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import Fn
from quatbook.proofs._guards import Conclusion

TRIG = "trig substitution"
r, n, v = Q.vector3("r"), Q.vector3("n"), Q.vector3("v")
v1, v2, v3 = Q.vector3("a"), Q.vector3("b"), Q.vector3("c")
s = sp.Symbol("s", real=True)
theta, alpha, phi = sp.symbols("theta alpha phi", real=True)
UNIT_N = Q.dot(n, n) - 1

B = r"\mathbf"


def rotated(sign=1):
    """The lecture's r' = r1 + (r2 cos θ + v sin θ) (lines 111-112); sign -1 turns clockwise."""
    r1, r2, vv = L.rodrigues_parts(r, n)
    if sign > 0:
        return sum(L.rodrigues_rotated_parts(r, n, theta), sp.zeros(3, 1))
    return r1 + r2 * sp.cos(theta) - vv * sp.sin(theta)


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`)."""
    r1, r2, vv = L.rodrigues_parts(r, n)
    return {r"\mathbf r": r, r"\mathbf n": n, r"\mathbf v": v, r"\mathbf v_1": v1,
            r"\mathbf v_2": v2, r"\mathbf v_3": v3, "s": s, r"\theta": theta, r"\alpha": alpha,
            r"\varphi": phi, r"\mathbf r_1": r1, r"\mathbf r_2": r2, r"\mathbf r'": rotated(),
            r"\operatorname{Rod}": Fn(L.rodrigues), **extra}


@claim("lem-triple-product", "rotation")
def _triple_product():
    return Claim(
        "lem-triple-product", "rotation",
        N_("Double cross product"),
        r"\mathbf v_1\times(\mathbf v_2\times\mathbf v_3) = (\mathbf v_1\cdot\mathbf v_3)\mathbf v_2"
        r" - (\mathbf v_1\cdot\mathbf v_2)\mathbf v_3",
        [Step(L.triple_product_lhs(v1, v2, v3), L.triple_product_rhs(v1, v2, v3), "expand",
              N_("componentwise"),
              lhs_latex=r"\mathbf v_1\times(\mathbf v_2\times\mathbf v_3)",
              rhs_latex=r"(\mathbf v_1\cdot\mathbf v_3)\mathbf v_2 - (\mathbf v_1\cdot\mathbf v_2)\mathbf v_3")],
        Twin(N_("the cross product treated as associative"),
             [Step(L.triple_product_lhs(v1, v2, v3), Q.cross(Q.cross(v1, v2), v3), "expand",
                   N_("componentwise"),
                   lhs_latex=r"\mathbf v_1\times(\mathbf v_2\times\mathbf v_3)",
                   rhs_latex=r"(\mathbf v_1\times\mathbf v_2)\times\mathbf v_3")]),
        conclusion=[(L.triple_product_lhs(v1, v2, v3), L.triple_product_rhs(v1, v2, v3))],
        env=env(**{f"{c}_{k + 1}": vec[m] for k, vec in enumerate((v1, v2, v3))
                   for m, c in enumerate("xyz")}),  # the proof's components x_1, ..., z_3
    )


def _rodrigues_chain(sign=1):
    r1, r2, vv = L.rodrigues_parts(r, n)
    rn = Q.dot(r, n)
    lines = [
        sum(L.rodrigues_rotated_parts(r, n, theta), sp.zeros(3, 1)) if sign > 0
        else r1 + r2 * sp.cos(theta) + sign * vv * sp.sin(theta),
        rn * n + (r - rn * n) * sp.cos(theta) + sign * Q.cross(n, r) * sp.sin(theta),
        L.rodrigues(r, n, theta),
    ]
    sg = "+" if sign > 0 else "-"
    tex = [
        r"\mathbf r' = \mathbf r_1 + \mathbf r_2\cos\theta " + sg + r" \mathbf v\sin\theta",
        r"(\mathbf r\cdot\mathbf n)\mathbf n + (\mathbf r - (\mathbf r\cdot\mathbf n)\mathbf n)\cos\theta "
        + sg + r" (\mathbf n\times\mathbf r)\sin\theta",
        r"(1-\cos\theta)(\mathbf r\cdot\mathbf n)\mathbf n + \mathbf r\cos\theta"
        r" + (\mathbf n\times\mathbf r)\sin\theta",
    ]
    return chain(lines, ["expand", "expand"],
                 [N_(r"$\mathbf r_1 = (\mathbf r\cdot\mathbf n)\mathbf n$, $\mathbf r_2 = \mathbf r - \mathbf r_1$, $\mathbf v = \mathbf n\times\mathbf r_2 = \mathbf n\times\mathbf r$"), N_("collect the terms")], latex=tex)


@claim("thm-rodrigues", "rotation")
def _rodrigues():
    r1, r2, vv = L.rodrigues_parts(r, n)
    rn = Q.dot(r, n)
    rot = L.rodrigues(r, n, theta)
    facts = [
        Step(Q.dot(r2, n), 0, "Groebner", N_(r"$\mathbf r_2$ is perpendicular to $\mathbf n$"), hypotheses=(UNIT_N,),
             lhs_latex=r"\mathbf r_2\cdot\mathbf n"),
        Step(vv, L.rodrigues_v_second_form(r, n), "expand", N_(r"$\mathbf v = \mathbf n\times\mathbf r_2 = \mathbf n\times\mathbf r$"),
             lhs_latex=r"\mathbf n\times\mathbf r_2", rhs_latex=r"\mathbf n\times\mathbf r"),
        Step(Q.dot(vv, n), 0, "expand", N_(r"$\mathbf v$ is perpendicular to $\mathbf n$"),
             lhs_latex=r"\mathbf v\cdot\mathbf n"),
        Step(Q.dot(vv, r2), 0, "expand", N_(r"$\mathbf v$ is perpendicular to $\mathbf r_2$"),
             lhs_latex=r"\mathbf v\cdot\mathbf r_2"),
        Step(Q.dot(vv, vv), Q.dot(r2, r2), "Groebner", N_(r"$\|\mathbf v\| = \|\mathbf r_2\|$"), hypotheses=(UNIT_N,),
             lhs_latex=r"\mathbf v\cdot\mathbf v", rhs_latex=r"\mathbf r_2\cdot\mathbf r_2"),
        Step(Q.dot(Q.cross(r2, vv), n), Q.dot(r2, r2), "Groebner",
             N_("the triple product of $(\\mathbf r_2, \\mathbf v, \\mathbf n)$ is "
             "$\\|\\mathbf r_2\\|^2$"),
             hypotheses=(UNIT_N,),
             lhs_latex=r"(\mathbf r_2\times\mathbf v)\cdot\mathbf n",
             rhs_latex=r"\mathbf r_2\cdot\mathbf r_2"),
        Step(Q.dot(r2, r2), tuple(r2), "sum of squares",
             N_("$\\mathbf r_2\\cdot\\mathbf r_2 \\ge 0$ (a sum of squares): $(\\mathbf r_2, \\mathbf v, "
             "\\mathbf n)$ is positively oriented, $\\mathbf r_2\\cos\\theta + \\mathbf v\\sin\\theta$ "
             "turns counterclockwise about $\\mathbf n$"),
             lhs_latex=r"\mathbf r_2\cdot\mathbf r_2"),
    ]
    closing = [
        Step(Q.dot(rot, rot), Q.dot(r, r), TRIG, N_(r"the result has the length of $\mathbf r$"),
             hypotheses=(UNIT_N,), lhs_latex=r"\mathbf r'\cdot\mathbf r'",
             rhs_latex=r"\mathbf r\cdot\mathbf r"),
        Step(Q.dot(rot, n), rn, TRIG, N_("and the same component along the axis"),
             hypotheses=(UNIT_N,), lhs_latex=r"\mathbf r'\cdot\mathbf n",
             rhs_latex=r"\mathbf r\cdot\mathbf n"),
    ]
    return Claim(
        "thm-rodrigues", "rotation",
        N_("Rodrigues' formula"),
        r"\|\mathbf n\| = 1 \implies \mathbf r' = (1-\cos\theta)(\mathbf r\cdot\mathbf n)\,\mathbf n"
        r" + \mathbf r\cos\theta + (\mathbf n\times\mathbf r)\sin\theta",
        facts + _rodrigues_chain(1) + closing,
        Twin(N_(r"the perpendicular part turned clockwise, $\mathbf r_2\cos\theta - \mathbf v\sin\theta$"),
             _rodrigues_chain(-1), env={r"\mathbf r'": rotated(-1)}),
        env=env(**{r"\mathbf v": L.rodrigues_parts(r, n)[2]}),
        conclusion=[
            (sum(L.rodrigues_rotated_parts(r, n, theta), sp.zeros(3, 1)), L.rodrigues(r, n, theta)),
            (Q.dot(r2, n), 0, (UNIT_N,)), (vv, L.rodrigues_v_second_form(r, n)),
            (Q.dot(vv, n), 0), (Q.dot(vv, r2), 0), (Q.dot(vv, vv), Q.dot(r2, r2), (UNIT_N,)),
            (Q.dot(Q.cross(r2, vv), n), Q.dot(r2, r2), (UNIT_N,)),
            Conclusion(Q.dot(r2, r2), tuple(r2), relation="sos"),
            (Q.dot(rot, rot), Q.dot(r, r), (UNIT_N,)), (Q.dot(rot, n), rn, (UNIT_N,)),
        ],
    )


def _conjugation_lines():
    q = Q.from_scalar_vector(s, v)
    R = Q.pure(r)
    vr, vv = Q.dot(v, r), Q.dot(v, v)
    L0 = Q.qmul(Q.qmul(q, R), Q.qinv(q))
    L1 = Q.held(Q.qmul, Q.qmul(q, R), Q.qconj(q))  # the right product not yet carried out
    L2 = Q.qmul(Q.from_scalar_vector(-vr, Q.cross(v, r) + s * r), Q.qconj(q))
    L3 = Q.from_scalar_vector(0, (s**2 - vv) * r + 2 * vr * v + 2 * s * Q.cross(v, r))
    nr = Q.dot(n, r)
    L4 = Q.from_scalar_vector(0, (sp.cos(alpha) ** 2 - sp.sin(alpha) ** 2) * r
                              + 2 * sp.sin(alpha) ** 2 * nr * n
                              + 2 * sp.cos(alpha) * sp.sin(alpha) * Q.cross(n, r))
    L5 = L.conjugation_result(alpha, n, r)
    L6 = Q.held(lambda theta: Q.pure(L.rodrigues(r, n, theta)), 2 * alpha)  # r' at theta = 2 alpha
    tex = [
        r"(s,\mathbf v)(0,\mathbf r)(s,\mathbf v)^{-1}",
        r"(s,\mathbf v)(0,\mathbf r)(s,-\mathbf v)",
        r"(-\mathbf v\cdot\mathbf r,\ \mathbf v\times\mathbf r + s\mathbf r)(s,-\mathbf v)",
        r"\bigl(0,\ (s^2-\mathbf v\cdot\mathbf v)\mathbf r + 2(\mathbf v\cdot\mathbf r)\mathbf v"
        r" + 2s(\mathbf v\times\mathbf r)\bigr)",
        r"\bigl(0,\ (\cos^2\alpha-\sin^2\alpha)\mathbf r + 2\sin^2\alpha(\mathbf n\cdot\mathbf r)\mathbf n"
        r" + 2\cos\alpha\sin\alpha(\mathbf n\times\mathbf r)\bigr)",
        r"\bigl(0,\ (1-\cos2\alpha)(\mathbf r\cdot\mathbf n)\mathbf n + \mathbf r\cos2\alpha"
        r" + (\mathbf n\times\mathbf r)\sin2\alpha\bigr)",
        r"\bigl(0,\ \mathbf r'\big|_{\theta = 2\alpha}\bigr)",
    ]
    return [L0, L1, L2, L3, L4, L5, L6], tex


@claim("thm-conjugation-rotation", "rotation")
def _conjugation_rotation():
    lines, tex = _conjugation_lines()
    unit = s**2 + Q.dot(v, v) - 1
    sub = tuple(zip([s, *v], [sp.cos(alpha), *(n * sp.sin(alpha))]))
    steps = [
        Step(lines[0], lines[1], "Groebner", N_("for a unit quaternion the inverse is the conjugate"),
             hypotheses=(unit,), lhs_latex=tex[0], rhs_latex=tex[1]),
        Step(lines[1], lines[2], "expand", N_("left product in scalar-vector form"),
             lhs_latex=tex[1], rhs_latex=tex[2]),
        Step(lines[2], lines[3], "expand", N_(r"right product; the double cross product for $\mathbf v\times(\mathbf v\times\mathbf r)$"),
             lhs_latex=tex[2], rhs_latex=tex[3]),
        Step(lines[3], lines[4], TRIG, N_(r"substitute $s = \cos\alpha$, $\mathbf v = \mathbf n\sin\alpha$ ($\|\mathbf n\| = 1$)"), subs=sub,
             hypotheses=(UNIT_N,),
             lhs_latex=tex[3], rhs_latex=tex[4]),
        Step(lines[4], lines[5], TRIG, N_("double angles"), lhs_latex=tex[4], rhs_latex=tex[5]),
        Step(lines[5], lines[6], "expand", N_(r"Rodrigues' formula with $\theta = 2\alpha$"),
             lhs_latex=tex[5], rhs_latex=tex[6]),
    ]
    printed = L.conjugation_line_printed(s, v, r)
    printed_tex = (r"\bigl(0,\ (s^2-\mathbf v\cdot\mathbf v + 2(\mathbf v\cdot\mathbf r)\mathbf v"
                   r" + 2s(\mathbf v\times\mathbf r)\bigr)")
    # what was checked: the printed line read as numpy would (the number added to each component)
    read_tex = (r"\bigl(0,\ (s^2-\mathbf v\cdot\mathbf v)(1, 1, 1) + 2(\mathbf v\cdot\mathbf r)\mathbf v"
                r" + 2s(\mathbf v\times\mathbf r)\bigr)")
    twin_steps = steps[:2] + [
        Step(lines[2], printed, "expand", N_("the line as printed (number added to each component)"),
             lhs_latex=tex[2], rhs_latex=read_tex)]
    return Claim(
        "thm-conjugation-rotation", "rotation",
        N_("Unit quaternions rotate"),
        r"q = (\cos\alpha, \mathbf n\sin\alpha),\ \|\mathbf n\| = 1 \implies "
        r"q\,\mathbf r\,\bar q = \bigl(0,\ (1-\cos2\alpha)(\mathbf r\cdot\mathbf n)\mathbf n"
        r" + \mathbf r\cos2\alpha + (\mathbf n\times\mathbf r)\sin2\alpha\bigr)",
        steps,
        Twin(N_(r"the lecture's middle line, without the factor $\mathbf r$ after $s^2 - \mathbf v\cdot\mathbf v$"), twin_steps,
             source="lecture",
             where=N_(r"slide 'Rotace ve 3D' (line 121), the derivation of $q\,\mathbf r\,\bar q$"),
             printed=r"(s,\mathbf v)(0,\mathbf r)(s,\mathbf v)^{-1} = " + printed_tex,
             corrected=r"\|(s,\mathbf v)\| = 1 \implies (s,\mathbf v)(0,\mathbf r)(s,\mathbf v)^{-1} = " + tex[3]),
        conclusion=[(lines[0].xreplace(dict(sub)), lines[6], (UNIT_N,))],
        env=env(q=Q.from_scalar_vector(s, v)),  # the proof writes q = (s, v)
    )


@claim("prop-nonunit-rotation", "rotation")
def _nonunit_rotation():
    p = Q.quaternion("p")
    nu = sp.Symbol("nu", positive=True)  # ‖p‖
    R = Q.pure(r)
    hyp = (nu**2 - Q.qnorm2(p),)
    lines = L.formula_2_chain(p, r, nu)
    q = p / nu
    good = Q.held(lambda a: Q.qmul(Q.qmul(a, R), Q.qconj(a)), q)  # q r q-bar at q = p/||p||
    printed_q = L.formula_2_q(p, nu)
    bad = Q.qmul(Q.qmul(printed_q, R), Q.qconj(printed_q))
    tex = [r"p\,\mathbf r\,p^{-1}", r"p\,\mathbf r\,\frac{\bar p}{\|p\|^2}",
           r"\frac{p}{\|p\|}\,\mathbf r\,\frac{\bar p}{\|p\|}"]
    steps = [
        Step(lines[0], lines[1], "Groebner", N_(r"$p^{-1} = \bar p/\|p\|^2$"), hypotheses=hyp,
             lhs_latex=tex[0], rhs_latex=tex[1]),
        Step(lines[1], lines[2], "expand", N_("split the real factor"),
             lhs_latex=tex[1], rhs_latex=tex[2]),
        Step(lines[2], good, "expand", N_(r"with $q = p/\|p\|$, $\bar q = \bar p/\|p\|$"),
             lhs_latex=tex[2], rhs_latex=r"q\,\mathbf r\,\bar q"),
        Step(Q.qnorm2(q), Q.qnorm2(p) / nu**2, "expand",
             N_("$\\|q\\|^2 = \\|p\\|^2/\\|p\\|^2$: $q$ is a unit quaternion"),
             lhs_latex=r"\|q\|^2", rhs_latex=r"\frac{p\bar p}{\|p\|^2}"),
    ]
    return Claim(
        "prop-nonunit-rotation", "rotation",
        N_("Rotation by a non-unit quaternion"),
        r"\|p\|^2 = p\bar p,\ q = \frac{p}{\|p\|} \implies p\,\mathbf r\,p^{-1} = p\,\mathbf r\,"
        r"\frac{\bar p}{\|p\|^2} = \frac{p}{\|p\|}\,\mathbf r\,\frac{\bar p}{\|p\|} = q\,\mathbf r\,\bar q,\ "
        r"\|q\| = 1",
        steps,
        Twin(N_(r"the lecture's $q = \bar p/\|p\|$ after formula (2)"),
             steps[:2] + [Step(lines[2], bad, "expand", N_(r"with $q = \bar p/\|p\|$ as printed"),
                               lhs_latex=tex[2], rhs_latex=r"q\,\mathbf r\,\bar q")],
             env={"q": printed_q},
             source="lecture",
             where=N_("slide '3D rotace pomocí kvaternionů', formula (2) (lines 101 and 161)"),
             printed=r"p\mathbf r p^{-1} = \dots = q\mathbf r\bar q,\ \text{kde } q = \frac{\bar p}{\|p\|}",
             corrected=r"q = \frac{p}{\|p\|}"),
        conclusion=[(lines[0], good, hyp), (Q.qnorm2(p / nu), 1, hyp)],
        env=env(p=p, q=q, **{r"\|p\|": nu}),
    )


def x_to_y_family(phi):
    """The unit quaternions taking e_x to e_y: (cos φ, sin φ, sin φ, cos φ)/√2."""
    c, sn = sp.cos(phi), sp.sin(phi)
    return sp.Matrix([c, sn, sn, c]) / sp.sqrt(2)


@claim("prop-x-to-y", "rotation")
def _x_to_y():
    q = Q.quaternion("q")
    w, x, y, z = q
    J = sp.Matrix([0, 0, 1, 0])
    eqs = [e for e in (Q.hopf(q) - J) if e != 0] + [Q.qnorm2(q) - 1]
    fam = x_to_y_family(phi)
    wrong = sp.Matrix([sp.cos(phi), sp.sin(phi), -sp.sin(phi), sp.cos(phi)]) / sp.sqrt(2)
    gens = r"\langle q\mathbf i\bar q - \mathbf j,\ \|q\|^2 - 1\rangle"
    squares = (w - z) ** 2 + (x - y) ** 2
    angle = (sp.cos(phi) - sp.sqrt(2) * w, sp.sin(phi) - sp.sqrt(2) * x)  # the witness φ
    return Claim(
        "prop-x-to-y", "rotation",
        N_("All unit quaternions taking $\\mathbf e_x$ to $\\mathbf e_y$"),
        r"q = (s, (x, y, z)),\ \|q\| = 1,\ q\,\mathbf i\,\bar q = \mathbf j \iff x = y,\ z = s;\ "
        r"\|q\| = 1,\ q\,\mathbf i\,\bar q = \mathbf j \iff q = q_\varphi = \tfrac{1}{\sqrt 2}\,\bigl(\cos\varphi,"
        r"\ (\sin\varphi,\ \sin\varphi,\ \cos\varphi)\bigr)",
        [
            Step(Q.qnorm2(fam), 1, TRIG, N_("every member is a unit"), lhs_latex=r"\|q_\varphi\|^2"),
            Step(Q.hopf(fam), J, TRIG, N_(r"and takes $\mathbf i$ to $\mathbf j$"), lhs_latex=r"q_\varphi\mathbf i\bar q_\varphi",
                 rhs_latex=r"\mathbf j"),
            Step(squares, 0, "Groebner", N_("completeness: this sum of squares lies in the ideal"),
                 hypotheses=tuple(eqs), rhs_latex="0 \\pmod{" + gens + "}"),
            Step(squares, (w - z, x - y), "sum of squares", N_("so over $\\mathbb R$, $w = z$ and $x = y$")),
            Step(2 * w**2 + 2 * x**2, 1, "Groebner",
                 N_("then $(\\sqrt2 w, \\sqrt2 x)$ lies on the unit circle"),
                 hypotheses=tuple(eqs) + (w - z, x - y),
                 rhs_latex="1 \\pmod{" + gens[:-7] + r",\ w - z,\ x - y\rangle}"),
            Step(None, None, "prose", N_("every point of the unit circle is $(\\cos\\varphi, "
                 "\\sin\\varphi)$ for some angle $\\varphi$ (its $\\operatorname{atan2}$)")),
            Step(fam, q, TRIG, N_("with $\\cos\\varphi = \\sqrt2 w$, $\\sin\\varphi = \\sqrt2 x$: "
                 "$q$ is the member $\\varphi$"), hypotheses=(w - z, x - y) + angle,
                 lhs_latex=r"q_\varphi", rhs_latex="q"),
        ],
        Twin(N_(r"a sign slip in the family: $(\cos\varphi, \sin\varphi, -\sin\varphi, \cos\varphi)/\sqrt2$"),
             [Step(Q.hopf(wrong), J, TRIG, N_(r"takes $\mathbf i$ to $\mathbf j$"), lhs_latex=r"q_\varphi\mathbf i\bar q_\varphi",
                   rhs_latex=r"\mathbf j")], env={r"q_\varphi": wrong}),
        conclusion=[(Q.qnorm2(x_to_y_family(phi)), 1), (Q.hopf(x_to_y_family(phi)), J),
                    ((w - z) ** 2 + (x - y) ** 2, 0, tuple(eqs)),
                    Conclusion((w - z) ** 2 + (x - y) ** 2, (w - z, x - y), relation="sos"),
                    (2 * w**2 + 2 * x**2, 1, tuple(eqs) + (w - z, x - y)),
                    Conclusion(x_to_y_family(phi), q, (w - z, x - y),
                               witness=(sp.cos(phi) - sp.sqrt(2) * w, sp.sin(phi) - sp.sqrt(2) * x))],
        env=env(q=q, s=w, w=w, x=x, y=y, z=z, **{r"q_\varphi": fam}),
    )
