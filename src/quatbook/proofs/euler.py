"""Chapter 1 (euler): the lecture's Euler-angle matrix, written E(α, β, γ) in the book (the slide's R(α, β, γ)).

The letter R is kept for the rotation R(q) of a quaternion (Ch 5); the names of ``env()`` follow the book.
"""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs._core import Claim, Step, Twin, claim
from quatbook.proofs._text import N_
from quatbook.proofs.notation import Fn
from quatbook.proofs._guards import Conclusion

alpha, beta, gamma, t = sp.symbols("alpha beta gamma t", real=True)
TRIG = "trig substitution"


def lock_matrix(phi, sign=1):
    """``E(α, ±π/2, γ)`` written as a function of one angle ``phi`` (sign = ±1)."""
    s, c = sp.sin(phi), sp.cos(phi)
    return sp.Matrix([[0, s, -sign * c], [0, c, sign * s], [sign, 0, 0]])


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`)."""
    J = jacobian()
    return {r"\alpha": alpha, r"\beta": beta, r"\gamma": gamma, "t": t, "I": sp.eye(3),
            "E": Fn(L.euler_matrix, bare=L.euler_matrix(alpha, beta, gamma)),
            "J": J, r"J_{\alpha\beta}": J[:, :2], **extra}


def jacobian(alpha=alpha, beta=beta, gamma=gamma):
    """The 9x3 Jacobian of (α, β, γ) -> the entries of E(α, β, γ), row by row."""
    R = L.euler_matrix(alpha, beta, gamma)
    return sp.Matrix([list(R.diff(x)) for x in (alpha, beta, gamma)]).T


@claim("prop-euler-matrix-rotation", "euler")
def _euler_matrix_rotation():
    R = L.euler_matrix(alpha, beta, gamma)
    A, B, C = L.euler_factors(alpha, beta, gamma)
    wrong_B = sp.Matrix(B)
    wrong_B[2, 0] = -wrong_B[2, 0]
    Rw = A * wrong_B * C
    return Claim(
        "prop-euler-matrix-rotation", "euler",
        N_("The lecture's matrix is a rotation"),
        r"E(\alpha,\beta,\gamma)^{\mathsf T} E(\alpha,\beta,\gamma) = I,\quad \det E(\alpha,\beta,\gamma) = 1",
        [
            Step(R.T * R, sp.eye(3), TRIG, N_(r"$E^{\mathsf T} E = I$ entry by entry"),
                 lhs_latex=r"E^{\mathsf T}E"),
            Step(R.det(), 1, TRIG, N_(r"$\det E = 1$"), lhs_latex=r"\det E"),
        ],
        Twin(N_(r"a sign slip in the middle factor: entry $(3,1)$ printed as $-\sin\beta$"),
             [Step(Rw.T * Rw, sp.eye(3), TRIG, N_(r"$E^{\mathsf T} E = I$"), lhs_latex=r"E^{\mathsf T}E"),
              Step(Rw.det(), 1, TRIG, N_(r"$\det E = 1$"), lhs_latex=r"\det E")],
             env={"E": Rw}),
        env=env(),
        conclusion=[(R.T * R, sp.eye(3)), (R.det(), 1)],
    )


@claim("thm-gimbal-lock", "euler")
def _gimbal_lock():
    up = L.euler_matrix(alpha, sp.pi / 2, gamma)
    down = L.euler_matrix(alpha, -sp.pi / 2, gamma)
    return Claim(
        "thm-gimbal-lock", "euler",
        N_("Gimbal lock"),
        r"E(\alpha, \tfrac{\pi}{2}, \gamma) = \begin{pmatrix} 0 & \sin(\alpha+\gamma) & -\cos(\alpha+\gamma)"
        r" \\ 0 & \cos(\alpha+\gamma) & \sin(\alpha+\gamma) \\ 1 & 0 & 0 \end{pmatrix},\quad "
        r"E(\alpha, -\tfrac{\pi}{2}, \gamma) = \begin{pmatrix} 0 & \sin(\alpha-\gamma) & \cos(\alpha-\gamma)"
        r" \\ 0 & \cos(\alpha-\gamma) & -\sin(\alpha-\gamma) \\ -1 & 0 & 0 \end{pmatrix}",
        [
            Step(up, lock_matrix(alpha + gamma, 1), TRIG, N_(r"$\beta = \pi/2$: only $\alpha + \gamma$ occurs"),
                 lhs_latex=r"E(\alpha, \tfrac{\pi}{2}, \gamma)"),
            Step(L.euler_matrix(alpha + t, sp.pi / 2, gamma - t), up, TRIG,
                 N_(r"so $(\alpha + t, \gamma - t)$ gives the same matrix for every $t$"),
                 lhs_latex=r"E(\alpha + t, \tfrac{\pi}{2}, \gamma - t)",
                 rhs_latex=r"E(\alpha, \tfrac{\pi}{2}, \gamma)"),
            Step(down, lock_matrix(alpha - gamma, -1), TRIG, N_(r"$\beta = -\pi/2$: only $\alpha - \gamma$ occurs"),
                 lhs_latex=r"E(\alpha, -\tfrac{\pi}{2}, \gamma)"),
            Step(L.euler_matrix(alpha + t, -sp.pi / 2, gamma + t), down, TRIG,
                 N_(r"so $(\alpha + t, \gamma + t)$ gives the same matrix for every $t$"),
                 lhs_latex=r"E(\alpha + t, -\tfrac{\pi}{2}, \gamma + t)",
                 rhs_latex=r"E(\alpha, -\tfrac{\pi}{2}, \gamma)"),
        ],
        Twin(N_(r"the signs swapped: $\alpha - \gamma$ at $\beta = \pi/2$"),
             [Step(up, lock_matrix(alpha - gamma, 1), TRIG, N_(r"$\beta = \pi/2$"),
                   lhs_latex=r"E(\alpha, \tfrac{\pi}{2}, \gamma)")]),
        env=env(),
        conclusion=[(up, lock_matrix(alpha + gamma, 1)), (down, lock_matrix(alpha - gamma, -1)),
                    (L.euler_matrix(alpha + t, sp.pi / 2, gamma - t), up),
                    (L.euler_matrix(alpha + t, -sp.pi / 2, gamma + t), down)],
    )


def omegas():
    """The proof's angular velocities: ``ω_θ`` with ``E^T ∂_θ E u = ω_θ × u`` (the vector of the
    skew-symmetric matrix ``E^T ∂_θ E``), for θ = α, β, γ."""
    R = L.euler_matrix(alpha, beta, gamma)
    out = {}
    for name, angle in ((r"\boldsymbol\omega_\alpha", alpha), (r"\boldsymbol\omega_\beta", beta),
                        (r"\boldsymbol\omega_\gamma", gamma)):
        W = R.T * sp.diff(R, angle)
        out[name] = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
    return out


@claim("thm-euler-jacobian-rank", "euler")
def _jacobian_rank():
    J = jacobian()
    gram = J.T * J
    sb = sp.sin(beta)
    expected = sp.Matrix([[2, 0, 2 * sb], [0, 2, 0], [2 * sb, 0, 2]])
    J0 = J.subs(beta, sp.pi / 2)
    gram2 = (J0[:, :2].T * J0[:, :2]).det()
    return Claim(
        "thm-euler-jacobian-rank", "euler",
        N_("The Jacobian of the Euler-angle map loses rank exactly at gimbal lock"),
        r"\det(J^{\mathsf T}J) = 8\cos^2\beta;\ \cos\beta = 0 \iff \det(J^{\mathsf T}J) = 0\ \text{(rank below 3)};\ "
        r"\cos\beta\big|_{\beta=\pi/2} = 0,\ "
        r"\det(J_{\alpha\beta}^{\mathsf T}J_{\alpha\beta})\big|_{\beta=\pi/2} \neq 0\ \text{(rank 2)}",
        [
            Step(gram, expected, TRIG, N_("Gram matrix of the three partial derivatives"),
                 lhs_latex=r"J^{\mathsf T}J"),
            Step(gram.det(), 8 * sp.cos(beta) ** 2, TRIG,
                 N_(r"rank $J < 3$ iff $\det(J^{\mathsf T} J) = 0$ (Cauchy–Binet), that is iff $\cos\beta = 0$"),
                 lhs_latex=r"\det J^{\mathsf T}J"),
            Step(gram2, 0, "nonzero", N_(r"at $\beta = \pi/2$ the $\alpha$- and $\beta$-columns stay independent: rank 2"),
                 lhs_latex=r"\det (J_{\alpha\beta}^{\mathsf T} J_{\alpha\beta})\big|_{\beta=\pi/2}"),
        ],
        Twin(N_(r"the rank drops where $\sin\beta = 0$"),
             [Step(gram.det(), 8 * sp.sin(beta) ** 2, TRIG, N_(r"$\det(J^{\mathsf T} J)$"),
                   lhs_latex=r"\det J^{\mathsf T}J")]),
        env=env(**omegas()),
        conclusion=[(gram, expected), (gram.det(), 8 * sp.cos(beta) ** 2),
                    Conclusion(gram2, 0, relation="!=")],
    )
