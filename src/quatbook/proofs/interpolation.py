"""Chapter 6 (interpolation): LERP, normalised LERP and SLERP (formula (3))."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs.rotation import n as axis, r as vec_r
from quatbook.proofs._core import Claim, Step, Twin, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import ASSUME, Fn, quaternion_fn
from quatbook.proofs._guards import Conclusion

TRIG = "trig substitution"
q0, q1 = Q.quaternion("q0"), Q.quaternion("q1")
theta, phi, t = sp.symbols("theta phi t", real=True)
C, S = sp.cos(theta), sp.sin(theta)
#: q0, q1 unit with q0 . q1 = cos θ (θ the angle between them in R^4)
KEYS = (Q.qnorm2(q0) - 1, Q.qnorm2(q1) - 1, Q.dot(q0, q1) - C)
R = Q.rotation_matrix


KEYS_TEX = r"\|q_0\| = 1,\ \|q_1\| = 1,\ q_0\cdot q_1 = \cos\theta"
SLERP_TEX = r"\frac{\sin(1-t)\theta}{\sin\theta}q_0 + \frac{\sin t\theta}{\sin\theta}q_1"


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`).

    ``t`` is ``φ/θ``: the trigonometric procedures need angles linear in the symbols, so SLERP
    at ``t`` is written with the angle ``φ = tθ``.
    """
    return {"q_0": q0, "q_1": q1, r"\theta": theta, r"\varphi": phi, "t": phi / theta,
            "q_t": slerp_at(phi), r"\frac{d}{dt}": lambda x: theta * sp.diff(x, phi),
            "R": quaternion_fn(R), r"\operatorname{Rod}": Fn(L.rodrigues), r"\mathbf r": vec_r,
            r"\mathbf n": axis, **extra}


def slerp_at(phi_):
    """The lecture's SLERP (3) at the parameter where tθ = ``phi_``."""
    return L.slerp(q0, q1, theta, t).xreplace({t: phi_ / theta})


@claim("prop-slerp-unit", "interpolation")
def _slerp_unit():
    qt = slerp_at(phi)
    return Claim(
        "prop-slerp-unit", "interpolation",
        N_("SLERP stays on the sphere"),
        KEYS_TEX + r",\ q_t = " + SLERP_TEX + r" \implies \|q_t\| = 1",
        [Step(Q.qnorm2(qt), 1, TRIG, N_(r"with $\varphi = t\theta$; $q_0$, $q_1$ unit, $q_0\cdot q_1 = \cos\theta$"), hypotheses=KEYS,
              lhs_latex=r"\|q_t\|^2")],
        Twin(N_("LERP stays on the unit sphere"),
             [Step(Q.qnorm2(L.lerp(q0, q1, t)), 1, TRIG, N_(r"$q_0$, $q_1$ unit, $q_0\cdot q_1 = \cos\theta$"),
                   hypotheses=KEYS, lhs_latex=r"\|(1-t)q_0 + tq_1\|^2")], env={"t": t}),
        conclusion=[(Q.qnorm2(slerp_at(phi)), 1, KEYS)],
        env=env(a=theta - phi, b=phi),  # the proof's a = (1 - t)θ, b = tθ
    )


@claim("prop-slerp-endpoints", "interpolation")
def _slerp_endpoints():
    swapped = (sp.sin(t * theta) / S * q0 + sp.sin((1 - t) * theta) / S * q1).subs(t, 0)
    # q_t at t = 0 and t = 1, the substitution held (the step carries it out)
    at0, at1 = (Q.held(lambda tt: L.slerp(q0, q1, theta, tt), t0) for t0 in (0, 1))
    return Claim(
        "prop-slerp-endpoints", "interpolation",
        N_("SLERP hits both keys"),
        r"\sin\theta \neq 0,\ q_t = " + SLERP_TEX + r" \implies q_t\big|_{t=0} = q_0,\ q_t\big|_{t=1} = q_1",
        [
            Step(at0 - q0, sp.zeros(4, 1), TRIG,
                 N_("$t = 0$: the weights are $1$ and $0$"), lhs_latex=r"q_t\big|_{t=0} - q_0", rhs_latex="0"),
            Step(at1 - q1, sp.zeros(4, 1), TRIG,
                 N_("$t = 1$: the weights are $0$ and $1$"), lhs_latex=r"q_t\big|_{t=1} - q_1", rhs_latex="0"),
        ],
        Twin(N_("the two weights swapped"),
             [Step(swapped, q0, TRIG, N_(r"$t = 0$"), lhs_latex=r"q_t\big|_{t=0}", rhs_latex="q_0")],
             env={"q_t": sp.sin(t * theta) / S * q0 + sp.sin((1 - t) * theta) / S * q1}),
        conclusion=[(at0 - q0, sp.zeros(4, 1)), (at1 - q1, sp.zeros(4, 1))],
        env=env(t=t, q_t=L.slerp(q0, q1, theta, t)),
    )


@claim("thm-slerp-uniform", "interpolation")
def _slerp_uniform():
    qt = slerp_at(phi)
    dq = sp.diff(L.slerp(q0, q1, theta, t), t).xreplace({t: phi / theta})
    no_div = (sp.sin(theta - phi) * q0 + sp.sin(phi) * q1)
    return Claim(
        "thm-slerp-uniform", "interpolation",
        N_("SLERP is uniform"),
        KEYS_TEX + r",\ q_t = " + SLERP_TEX + r" \implies q_0\cdot q_t = \cos t\theta,\ "
        r"q_1\cdot q_t = \cos(1-t)\theta,\ \Bigl\|\frac{dq_t}{dt}\Bigr\|^2 = \theta^2",
        [
            Step(Q.dot(q0, qt), sp.cos(phi), TRIG,
                 N_(r"with $\|q_t\| = 1$: the angle from $q_0$ is $\varphi = t\theta$"), hypotheses=KEYS,
                 lhs_latex=r"q_0\cdot q_t", rhs_latex=r"\cos t\theta"),
            Step(Q.dot(q1, qt), sp.cos(theta - phi), TRIG, N_(r"and the angle to $q_1$ is $(1 - t)\theta$"),
                 hypotheses=KEYS, lhs_latex=r"q_1\cdot q_t", rhs_latex=r"\cos(1-t)\theta"),
            Step(Q.qnorm2(dq), theta**2, TRIG, N_(r"constant speed $\theta$"), hypotheses=KEYS,
                 lhs_latex=r"\Bigl\|\frac{dq_t}{dt}\Bigr\|^2", rhs_latex=r"\theta^2"),
        ],
        Twin(N_(r"the weights not divided by $\sin\theta$"),
             [Step(Q.dot(q0, no_div), sp.cos(phi), TRIG, N_(r"angle from $q_0$"), hypotheses=KEYS,
                   lhs_latex=r"q_0\cdot(\sin(1-t)\theta\, q_0 + \sin t\theta\, q_1)",
                   rhs_latex=r"\cos t\theta")]),
        conclusion=[(Q.dot(q0, slerp_at(phi)), sp.cos(phi), KEYS),
                    (Q.dot(q1, slerp_at(phi)), sp.cos(theta - phi), KEYS), (Q.qnorm2(dq), theta**2, KEYS)],
        env=env(u=(q1 - C * q0) / S),  # the proof's unit u ⟂ q_0 in the plane of q_0, q_1
    )


@claim("prop-nlerp-same-path", "interpolation")
def _nlerp_same_path():
    N = sp.Symbol("N", positive=True)  # ‖(1-t) q0 + t q1‖
    Ninv = sp.Symbol("M", real=True)  # 1/N: N ≠ 0 as the polynomial N M - 1 = 0
    lt = L.lerp(q0, q1, t)
    n2 = (1 - t) ** 2 + t**2 + 2 * t * (1 - t) * C
    cos_phi, sin_phi = 1 - t + t * C, t * S  # N cos φ and N sin φ
    norm = (N**2 - n2, N * Ninv - 1)
    defs = norm + (sp.cos(phi) * N - cos_phi, sp.sin(phi) * N - sin_phi)  # the witness φ(t)
    speed = S / n2
    phi_t = sp.atan2(t * S, 1 - t + t * C)
    gain = speed.subs(t, sp.Rational(1, 2)) - speed.subs(t, 0)
    inside = sp.Interval.open(0, sp.pi)
    return Claim(
        "prop-nlerp-same-path", "interpolation",
        N_("NLERP traces the same arc, not uniformly"),
        KEYS_TEX + r",\ N = \|(1-t)q_0 + tq_1\|,\ N^2 = (1-t)^2 + t^2 + 2t(1-t)\cos\theta,\ "
        r"N\cos\varphi = 1 - t + t\cos\theta,\ N\sin\varphi = t\sin\theta,\ \tau(t) = \varphi/\theta"
        r" \implies \frac{(1-t)q_0 + tq_1}{\|(1-t)q_0 + tq_1\|} = q_{\tau(t)}"
        r" = \frac{\sin(\theta-\varphi)}{\sin\theta}q_0 + \frac{\sin\varphi}{\sin\theta}q_1;\ "
        r"\tau(t) = \frac1\theta\,\operatorname{atan2}\bigl(t\sin\theta,\ 1 - t + t\cos\theta\bigr),\ "
        r"\tau(0) = 0,\ \varphi'(t) = \frac{\sin\theta}{(1-t)^2 + t^2 + 2t(1-t)\cos\theta},\ "
        r"\tau(t) \neq t",
        [
            Step(Q.qnorm2(lt), n2, TRIG, N_("the squared norm $N^2$ of the LERP point"), hypotheses=KEYS,
                 lhs_latex=r"\|(1-t)q_0 + tq_1\|^2", rhs_latex=r"(1-t)^2 + t^2 + 2t(1-t)\cos\theta"),
            Step((cos_phi**2 + sin_phi**2) / N**2, 1, TRIG,
                 N_("the point $\\bigl((1 - t + t\\cos\\theta)/N,\\ t\\sin\\theta/N\\bigr)$ is on the unit circle"),
                 hypotheses=norm,
                 lhs_latex=r"\frac{(1 - t + t\cos\theta)^2 + (t\sin\theta)^2}{N^2}"),
            Step(None, None, "prose",
                 N_("so it is $(\\cos\\varphi, \\sin\\varphi)$ for an angle $\\varphi(t)$, in $[0, \\theta]$ "
                 "as both coordinates are $\\ge 0$ for $t \\in [0, 1]$, $0 < \\theta < \\pi$")),
            Step(lt / N, slerp_at(phi), TRIG,
                 N_("with $N\\cos\\varphi = 1 - t + t\\cos\\theta$, $N\\sin\\varphi = t\\sin\\theta$: "
                 "the normalised LERP point is SLERP (3) at the parameter $\\varphi/\\theta$"),
                 hypotheses=defs, lhs_latex=r"\frac{(1-t)q_0 + tq_1}{N}",
                 rhs_latex=r"\frac{\sin(\theta-\varphi)}{\sin\theta}q_0 + \frac{\sin\varphi}{\sin\theta}q_1"),
            Step(sp.diff(phi_t, t), speed, TRIG, N_("the angular speed of normalised LERP"),
                 lhs_latex=r"\varphi'(t)",
                 rhs_latex=r"\frac{\sin\theta}{(1-t)^2 + t^2 + 2t(1-t)\cos\theta}"),
            Step(gain, ">0", "inequality", N_("faster in the middle than at the ends, for every "
                 "$0 < \\theta < \\pi$"), domain=inside,
                 lhs_latex=r"\varphi'(\tfrac12) - \varphi'(0)"),
        ],
        Twin(N_(r"normalised LERP is uniform: $\varphi'(t) = \theta$"),
             [Step(sp.diff(phi_t, t), theta, TRIG, N_("angular speed"),
                   lhs_latex=r"\varphi'(t)", rhs_latex=r"\theta")]),
        conclusion=[(Q.qnorm2(L.lerp(q0, q1, t)), n2, KEYS),
                    (((1 - t + t * C) ** 2 + (t * S) ** 2) / N**2, 1, (N**2 - n2, N * Ninv - 1)),
                    Conclusion(L.lerp(q0, q1, t) / N, slerp_at(phi), witness=(
                        N**2 - n2, N * Ninv - 1, sp.cos(phi) * N - (1 - t + t * C),
                        sp.sin(phi) * N - t * S)),
                    (sp.diff(phi_t, t), speed),
                    Conclusion(S / ((1 - sp.Rational(1, 2)) ** 2 + sp.Rational(1, 4)
                                    + 2 * sp.Rational(1, 4) * C) - S, None, relation=">0",
                               domain=sp.Interval.open(0, sp.pi))],
        env=env(t=t, N=N, u=(q1 - C * q0) / S, **{r"\varphi'": Fn(lambda x: sp.diff(phi_t, t).subs(t, x)),
                             r"\tau": Fn(lambda x: phi_t.subs(t, x) / theta),
                             r"\|(1-t)q_0 + tq_1\|": N, r"q_{\tau(t)}": slerp_at(phi),
                             ASSUME: (N**2 - Q.qnorm2(lt),)}),  # N is the norm of the LERP point
        argued=((r"\tau(t) \neq t",
                 N_(r"if $\tau(t) = t$, then $\varphi = t\theta$ and $\varphi'$ would be constant; the decided "
                 r"inequality $\varphi'(\tfrac12) > \varphi'(0)$ says it is not")),),
    )


@claim("prop-shortest-arc", "interpolation")
def _shortest_arc():
    rel = Q.held(Q.qmul, q1, Q.qconj(q0))  # the products held: the steps carry them out
    rel_neg = Q.held(Q.qmul, -q1, Q.qconj(q0))
    R_neg = Q.held(R, -q1)
    return Claim(
        "prop-shortest-arc", "interpolation",
        N_("The short arc"),
        r"q_0\cdot q_1 = \cos\theta \implies R(-q_1) = R(q_1),\ \operatorname{scal}(q_1\bar q_0) = \cos\theta,\ "
        r"\operatorname{scal}(-q_1\bar q_0) = \cos(\pi - \theta);\ "
        r"q_0\cdot q_1\ge 0 \iff \theta\le\pi/2,\ 2\theta\le\pi\le 2\pi - 2\theta;\ "
        r"q_0\cdot q_1 < 0 \iff \theta > \pi/2,\ 2(\pi-\theta) < \pi < 2\theta",
        [
            Step(R_neg, R(q1), "expand", N_("the same final orientation"),
                 lhs_latex="R(-q_1)", rhs_latex="R(q_1)"),
            Step(rel[0], Q.dot(q0, q1), "expand",
                 N_(r"SLERP from $q_0$ to $q_1$ applies the rotation $q_1\bar q_0$, whose scalar part is $q_0\cdot q_1 = \cos\theta$: angle $2\theta$"),
                 lhs_latex=r"\operatorname{scal}(q_1\bar q_0)", rhs_latex=r"q_0\cdot q_1"),
            Step(rel_neg[0], -Q.dot(q0, q1), "expand",
                 N_("with $-q_1$ the scalar part is $-\\cos\\theta = \\cos(\\pi - \\theta)$: the angle is "
                 "$2(\\pi - \\theta)$"),
                 lhs_latex=r"\operatorname{scal}(-q_1\bar q_0)", rhs_latex=r"-q_0\cdot q_1"),
            Step(sp.pi / 2 - (sp.pi - theta), ">0", "inequality",
                 N_("for the angle $\\theta \\in [0, \\pi]$ between $q_0$ and $q_1$: where $\\cos\\theta < 0$, "
                 "$\\pi - \\theta < \\pi/2$, so $2(\\pi - \\theta) < \\pi$"),
                 hypotheses=(sp.cos(theta) < 0,), domain=sp.Interval(0, sp.pi),
                 lhs_latex=r"\tfrac\pi2 - (\pi - \theta)"),
            Step(L.rodrigues(vec_r, axis, 2 * theta), L.rodrigues(vec_r, -axis, 2 * sp.pi - 2 * theta),
                 TRIG, N_(r"the rotation by $2\theta$ about $\mathbf n$ is the rotation by $2\pi - 2\theta$ about $-\mathbf n$"),
                 lhs_latex=r"\operatorname{Rod}(\mathbf r, \mathbf n, 2\theta)",
                 rhs_latex=r"\operatorname{Rod}(\mathbf r, -\mathbf n, 2\pi - 2\theta)"),
        ],
        Twin(N_(r"$-q_1$ gives the inverse rotation, $R(-q_1) = R(q_1)^{\mathsf T}$"),
             [Step(R(-q1), R(q1).T, "expand", N_("entrywise"), lhs_latex="R(-q_1)",
                   rhs_latex=r"R(q_1)^{\mathsf T}")]),
        conclusion=[(R_neg, R(q1)), (rel[0], Q.dot(q0, q1)),
                    (rel_neg[0], sp.cos(sp.pi - theta), (Q.dot(q0, q1) - C,)),
                    Conclusion(sp.pi / 2 - (sp.pi - theta), None, (sp.cos(theta) < 0,), relation=">0",
                               domain=sp.Interval(0, sp.pi)),
                    (L.rodrigues(vec_r, axis, 2 * theta), L.rodrigues(vec_r, -axis, 2 * sp.pi - 2 * theta))],
        env=env(),
    )
