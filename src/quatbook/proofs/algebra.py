"""Chapter 2 (algebra): Hamilton's relations, the product, conjugate and norm."""

from __future__ import annotations

import sympy as sp

from quatbook.proofs import lecture as L
from quatbook.proofs import symbolic as Q
from quatbook.proofs._core import Claim, Step, Twin, Word, claim
from quatbook.proofs._text import N_
from quatbook.proofs._guards import Conclusion

p, q = Q.quaternion("p"), Q.quaternion("q")
E = {"1": sp.Integer(1), "i": sp.Symbol(r"\mathbf{i}"), "j": sp.Symbol(r"\mathbf{j}"),
     "k": sp.Symbol(r"\mathbf{k}")}
UNIT_Q = {u: Q.unit_vector(Word(1, u if u != "1" else "")) for u in Q.UNITS}


def env(**extra):
    """The names of this chapter's formulas (for :mod:`quatbook.proofs.notation`)."""
    names = {"p": p, "q": q, "q_1": p, "q_2": q, "u": Q.quaternion("u"),
             r"\mathbf v_p": Q.vec(p), r"\mathbf v_q": Q.vec(q), "s_p": p[0], "s_q": q[0],
             r"\mathbf v_1": Q.vec(p), r"\mathbf v_2": Q.vec(q)}
    for k, name in enumerate("sxyz"):
        names[f"{name}_1"], names[f"{name}_2"], names[name] = p[k], q[k], q[k]
    return {**names, **extra}


COMPONENTS_TEX = (r"(s_1s_2 - x_1x_2 - y_1y_2 - z_1z_2) + (s_1x_2 + s_2x_1 + y_1z_2 - y_2z_1)\mathbf{i}"
                  r" + (s_1y_2 + s_2y_1 + x_2z_1 - x_1z_2)\mathbf{j} + (s_1z_2 + s_2z_1 + x_1y_2 - x_2y_1)\mathbf{k}")


def _word_value(word: Word):
    return word.sign * E[word.letters or "1"]


def _held_word(word: Word):
    """A derived word's value, a negative sign times its letter kept unevaluated (shown ``-j``)."""
    if word.sign < 0 and word.letters:
        return sp.UnevaluatedExpr(-E[word.letters])
    return _word_value(word)


def _printed_value(entry: str):
    sign = -1 if entry.startswith("-") else 1
    return sign * E[entry.lstrip("-")]


def table_matrix(values):
    """The table as a 4x4 matrix over the symbols 1, i, j, k (row * column)."""
    return sp.Matrix(4, 4, [values(a, b) for a in Q.UNITS for b in Q.UNITS])


def _derivation_steps(words, known):
    """One rewriting step per link of the chain ``words``, allowed to use ``known``."""
    return [
        Step(a, b, "rewriting", "", rules=tuple(known))
        for a, b in zip(words, words[1:])
    ]


@claim("thm-multiplication-table", "algebra")
def _multiplication_table():
    known = list(Q.HAMILTON_RELATIONS)
    steps = []
    for name in Q.DERIVATION_ORDER:
        words = Q.TABLE_DERIVATIONS[name]
        steps += _derivation_steps(words, known)
        known.append((Word(1, name), words[-1]))
    # the derived words, a sign times a letter kept unevaluated (-1 times j, shown as -j): the step
    # compares them with the printed table
    derived = table_matrix(lambda a, b: _held_word(Q.TABLE[a, b]))
    printed = table_matrix(lambda a, b: _printed_value(L.PRINTED_TABLE[a, b]))
    steps.append(Step(derived, printed, "expand", N_("the derived table (left) is the printed one")))
    wrong_known = list(Q.HAMILTON_RELATIONS) + [(Word(1, "ij"), Word(1, "k")),
                                                 (Word(1, "jk"), Word(1, "i"))]
    return Claim(
        "thm-multiplication-table", "algebra",
        N_("The multiplication table"),
        r"\mathbf{i}^2=\mathbf{j}^2=\mathbf{k}^2=\mathbf{i}\mathbf{j}\mathbf{k}=-1 \implies "
        r"\mathbf{i}\mathbf{j}=\mathbf{k},\ \mathbf{j}\mathbf{k}=\mathbf{i},\ "
        r"\mathbf{k}\mathbf{i}=\mathbf{j},\ \mathbf{j}\mathbf{i}=-\mathbf{k},\ "
        r"\mathbf{k}\mathbf{j}=-\mathbf{i},\ \mathbf{i}\mathbf{k}=-\mathbf{j};\ 1\cdot u = u\cdot 1 = u",
        steps,
        Twin(N_(r"$\mathbf j\mathbf i = \mathbf k$, losing the sign of $\mathbf j^2 = -1$"),
             [Step(Word(1, "ji"), Word(1, "jjk"), "rewriting", N_(r"$\mathbf i = \mathbf j\mathbf k$"), rules=tuple(wrong_known)),
              Step(Word(1, "jjk"), Word(1, "k"), "rewriting", N_(r"$\mathbf j^2 = -1$ (sign lost)"),
                   rules=tuple(wrong_known))]),
        # the statement: the six products, and the table they fill is the printed one
        conclusion=[(Word(1, "ij"), Word(1, "k")), (Word(1, "jk"), Word(1, "i")),
                    (Word(1, "ki"), Word(1, "j")), (Word(1, "ji"), Word(-1, "k")),
                    (Word(1, "kj"), Word(-1, "i")), (Word(1, "ik"), Word(-1, "j")),
                    (derived, printed)],
        env=env(),
    )


@claim("prop-product-components", "algebra")
def _product_components():
    lhs = sum((p[a] * q[b] * E[Q.UNITS[a]] * E[Q.UNITS[b]] for a in range(4) for b in range(4)),
              sp.S.Zero)
    by_table = Q.held(Q.qmul, p, q)  # the product applied to p, q (evaluated by the step)
    return Claim(
        "prop-product-components", "algebra",
        N_("The product in components"),
        r"q_1 = s_1 + x_1\mathbf i + y_1\mathbf j + z_1\mathbf k,\ "
        r"q_2 = s_2 + x_2\mathbf i + y_2\mathbf j + z_2\mathbf k \implies q_1 q_2 = " + COMPONENTS_TEX,
        [
            Step(by_table, L.product_components(p, q), "expand",
                 N_(r"expand the 16 products of the units $1, \mathbf i, \mathbf j, \mathbf k$ by the table and collect"),
                 lhs_latex=r"(s_1 + x_1\mathbf i + y_1\mathbf j + z_1\mathbf k)"
                           r"(s_2 + x_2\mathbf i + y_2\mathbf j + z_2\mathbf k)",
                 rhs_latex=COMPONENTS_TEX),
        ],
        Twin(N_(r"the printed components with the factors' order swapped ($q_2 q_1$)"),
             [Step(by_table, L.product_components(q, p), "expand", N_("collect"),
                   lhs_latex="q_1 q_2", rhs_latex=COMPONENTS_TEX.replace("_1", "_0").replace(
                       "_2", "_1").replace("_0", "_2"))]),
        conclusion=[(by_table, L.product_components(p, q))],
        env=env(),
    )


@claim("prop-product-scalar-vector", "algebra")
def _product_scalar_vector():
    pq_sv = L.product_scalar_vector(p, q)
    wrong = Q.from_scalar_vector(pq_sv[0], Q.vec(pq_sv) - 2 * Q.cross(Q.vec(p), Q.vec(q)))
    return Claim(
        "prop-product-scalar-vector", "algebra",
        N_("The product in scalar–vector form"),
        r"q_1 = (s_1, \mathbf v_1),\ q_2 = (s_2, \mathbf v_2) \implies q_1 q_2 = \bigl(s_1 s_2 - "
        r"\mathbf v_1\cdot\mathbf v_2,\ \mathbf v_1\times\mathbf v_2 + s_1\mathbf v_2 + s_2\mathbf v_1\bigr)",
        [
            Step(Q.held(L.product_components, p, q), pq_sv, "expand",
                 N_("write out dot and cross products componentwise"), lhs_latex=COMPONENTS_TEX,
                 rhs_latex=r"\bigl(s_1 s_2 - \mathbf v_1\cdot\mathbf v_2,\ "
                           r"\mathbf v_1\times\mathbf v_2 + s_1\mathbf v_2 + s_2\mathbf v_1\bigr)"),
        ],
        Twin(N_(r"the cross product with the wrong sign, $\mathbf v_2\times\mathbf v_1$"),
             [Step(L.product_components(p, q), wrong, "expand", N_("componentwise"),
                   lhs_latex=COMPONENTS_TEX,
                   rhs_latex=r"\bigl(s_1 s_2 - \mathbf v_1\cdot\mathbf v_2,\ "
                             r"\mathbf v_2\times\mathbf v_1 + s_1\mathbf v_2 + s_2\mathbf v_1\bigr)")]),
        conclusion=[(Q.held(L.product_components, p, q), L.product_scalar_vector(p, q))],
        env=env(),
    )


@claim("prop-noncommutative", "algebra")
def _noncommutative():
    i, j = UNIT_Q["i"], UNIT_Q["j"]
    return Claim(
        "prop-noncommutative", "algebra",
        N_("Quaternion multiplication is not commutative"),
        r"p = (s_p, \mathbf v_p),\ q = (s_q, \mathbf v_q) \implies pq - qp = (0,\ 2\,\mathbf v_p\times\mathbf v_q);"
        r"\quad \mathbf{ij} = \mathbf k \neq -\mathbf k = \mathbf{ji}",
        [
            Step(Q.held(lambda a, b: Q.qmul(a, b) - Q.qmul(b, a), p, q),
                 Q.pure(2 * Q.cross(Q.vec(p), Q.vec(q))), "expand",
                 N_("the commutator is twice the cross product"), lhs_latex="pq - qp"),
            Step(Q.qmul(i, j), Q.qmul(j, i), "nonzero", N_(r"$\mathbf i\mathbf j = \mathbf k$ but $\mathbf j\mathbf i = -\mathbf k$"),
                 lhs_latex=r"\mathbf{i}\mathbf{j}", rhs_latex=r"\mathbf{j}\mathbf{i}"),
        ],
        Twin(N_(r"$pq = qp$"),
             [Step(Q.qmul(p, q), Q.qmul(q, p), "expand", N_("commutativity"),
                   lhs_latex="pq", rhs_latex="qp")]),
        conclusion=[(Q.held(lambda a, b: Q.qmul(a, b) - Q.qmul(b, a), p, q),
                     Q.pure(2 * Q.cross(Q.vec(p), Q.vec(q)))),
                    Conclusion(Q.qmul(i, j), Q.qmul(j, i), relation="!=")],
        env=env(),
    )


@claim("prop-conjugate-product", "algebra")
def _conjugate_product():
    return Claim(
        "prop-conjugate-product", "algebra",
        N_("The conjugate of a product"),
        r"\overline{pq} = \bar q\,\bar p",
        [Step(Q.held(Q.qconj, Q.qmul(p, q)), Q.qmul(Q.qconj(q), Q.qconj(p)), "expand", N_("componentwise"),
              lhs_latex=r"\overline{pq}", rhs_latex=r"\bar q\,\bar p")],
        Twin(N_(r"the same order: $\overline{pq} = \bar p\,\bar q$"),
             [Step(Q.qconj(Q.qmul(p, q)), Q.qmul(Q.qconj(p), Q.qconj(q)), "expand",
                   N_("componentwise"), lhs_latex=r"\overline{pq}", rhs_latex=r"\bar p\,\bar q")]),
        conclusion=[(Q.held(Q.qconj, Q.qmul(p, q)), Q.qmul(Q.qconj(q), Q.qconj(p)))],
        env=env(),
    )


@claim("prop-norm-conjugate", "algebra")
def _norm_conjugate():
    n2 = L.norm_squared(q)
    return Claim(
        "prop-norm-conjugate", "algebra",
        N_("The norm through the conjugate"),
        r"q = (s, (x, y, z)) \implies q\bar q = \bar q q = \|q\|^2 = s^2 + x^2 + y^2 + z^2,\ "
        r"\|q\| = \sqrt{q\bar q}",
        [
            Step(Q.held(Q.qmul, q, L.conjugate(q)), sp.Matrix([n2, 0, 0, 0]), "expand", N_("componentwise"),
                 lhs_latex=r"q\bar q", rhs_latex="s^2 + x^2 + y^2 + z^2"),
            Step(Q.held(Q.qmul, L.conjugate(q), q), sp.Matrix([n2, 0, 0, 0]), "expand", N_("componentwise"),
                 lhs_latex=r"\bar q q", rhs_latex="s^2 + x^2 + y^2 + z^2"),
        ],
        Twin(N_(r"$q\,q = \|q\|^2$ (conjugate forgotten)"),
             [Step(Q.qmul(q, q), sp.Matrix([n2, 0, 0, 0]), "expand", N_("componentwise"),
                   lhs_latex="qq", rhs_latex="s^2 + x^2 + y^2 + z^2")]),
        conclusion=[(Q.held(Q.qmul, q, L.conjugate(q)), sp.Matrix([L.norm_squared(q), 0, 0, 0])),
                    (Q.held(Q.qmul, L.conjugate(q), q), sp.Matrix([L.norm_squared(q), 0, 0, 0]))],
        env=env(),
    )
