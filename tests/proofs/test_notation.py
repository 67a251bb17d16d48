"""The notation parser (quatbook.proofs.notation) and the parse-back of the ledger's TeX."""

import re

import pytest
import sympy as sp

from quatbook.proofs import _core, get_claim, labels
from quatbook.proofs import symbolic as Q
from quatbook.proofs.notation import (
    ASSUME,
    Fn,
    NotationError,
    _compare_side,
    book_formula_problems,
    check_relation,
    parse,
    parse_back,
    parse_relations,
    statement_relations,
)

P, QQ = Q.quaternion("p"), Q.quaternion("q")
R3, N3 = Q.vector3("r"), Q.vector3("n")
ALPHA, THETA, T = sp.symbols("alpha theta t", real=True)
ENV = {"p": P, "q": QQ, r"\mathbf r": R3, r"\mathbf n": N3, r"\alpha": ALPHA, r"\theta": THETA,
       "t": T, "s": QQ[0], r"\mathbf v": Q.vec(QQ), "M": sp.Matrix([[1, 2], [3, 4]]),
       "R": Fn(Q.rotation_matrix), "x_1": sp.Symbol("x_1"), r"\mathbf v_1": Q.vector3("a")}


# ---------------------------------------------------------------------------- the parser


def test_parse_bold_vectors_cross_and_dot():
    assert parse(r"\mathbf n\times\mathbf r", ENV) == Q.cross(N3, R3)
    assert parse(r"\mathbf{n}\times\mathbf{r}", ENV) == Q.cross(N3, R3)
    assert parse(r"\mathbf r\cdot\mathbf n", ENV) == Q.dot(R3, N3)
    assert parse(r"(\mathbf r\cdot\mathbf n)\,\mathbf n", ENV) == Q.dot(R3, N3) * N3


def test_parse_subscripts():
    assert parse(r"\mathbf v_1", ENV) == Q.vector3("a")
    assert parse(r"x_{1}^2", ENV) == sp.Symbol("x_1") ** 2


def test_parse_units_and_juxtaposition_is_hamilton_product():
    assert parse(r"\mathbf i\mathbf j", ENV) == Q.qmul(Q.unit_vector(_core.Word(1, "i")),
                                                      Q.unit_vector(_core.Word(1, "j")))
    assert parse(r"\mathbf{ij}", ENV) == sp.Matrix([0, 0, 0, 1])
    assert parse(r"\mathbf{ji}", ENV) == sp.Matrix([0, 0, 0, -1])
    assert parse("pq", ENV) == Q.qmul(P, QQ)
    assert parse("qp", ENV) != parse("pq", ENV)


def test_parse_vector_next_to_quaternion_is_pure():
    assert parse(r"q\,\mathbf r\,\bar q", ENV) == Q.qmul(Q.qmul(QQ, Q.pure(R3)), Q.qconj(QQ))


def test_parse_conjugate_norm_inverse_transpose():
    assert parse(r"\overline{pq}", ENV) == Q.qconj(Q.qmul(P, QQ))
    assert parse(r"\bar q\,\bar p", ENV) == Q.qmul(Q.qconj(QQ), Q.qconj(P))
    assert parse(r"\|q\|^2", ENV) == Q.qnorm2(QQ)
    assert parse(r"\lVert q\rVert^2", ENV) == Q.qnorm2(QQ)
    assert parse(r"\Bigl\|q\Bigr\|^2", ENV) == Q.qnorm2(QQ)
    assert parse(r"|\mathbf r|^2", ENV) == Q.dot(R3, R3)
    assert parse(r"\|p\|\,\|q\|", ENV) == sp.sqrt(Q.qnorm2(P)) * sp.sqrt(Q.qnorm2(QQ))
    assert parse("q^{-1}", ENV) == Q.qinv(QQ)
    assert parse(r"M^{\mathsf T}", ENV) == sp.Matrix([[1, 3], [2, 4]])


def test_parse_fractions_roots_and_powers():
    assert parse(r"\frac{\bar q}{\|q\|^2}", ENV) == Q.qinv(QQ)
    assert parse(r"\tfrac12", ENV) == sp.Rational(1, 2)
    assert parse(r"\tfrac{1}{\sqrt 2}", ENV) == 1 / sp.sqrt(2)
    assert parse(r"\sqrt2", ENV) == sp.sqrt(2)
    assert parse(r"\frac\alpha2", ENV) == ALPHA / 2


def test_parse_trig_arguments():
    assert parse(r"\sin t\theta", ENV) == sp.sin(T * THETA)
    assert parse(r"\sin(1-t)\theta", ENV) == sp.sin((1 - T) * THETA)
    assert parse(r"\cos^2\alpha", ENV) == sp.cos(ALPHA) ** 2
    assert parse(r"\cos2\alpha", ENV) == sp.cos(2 * ALPHA)
    assert parse(r"2\cos\alpha\sin\alpha(\mathbf n\times\mathbf r)", ENV) == (
        2 * sp.cos(ALPHA) * sp.sin(ALPHA) * Q.cross(N3, R3))
    assert parse(r"\cos t\, q", ENV) == sp.cos(T) * QQ


def test_parse_pairs_tuples_matrices_and_delimiters():
    assert parse(r"(s, \mathbf v)", ENV) == QQ
    assert parse(r"\bigl(0,\ \mathbf r\bigr)", ENV) == Q.pure(R3)
    assert parse(r"\left(1, 2, 3\right)", ENV) == sp.Matrix([1, 2, 3])
    assert parse(r"\begin{pmatrix} 1 & t \\ 0 & 1 \end{pmatrix}", ENV) == sp.Matrix([[1, T], [0, 1]])
    assert parse(r"R(q)\,\mathbf r", ENV) == Q.rotation_matrix(QQ) * R3


def test_parse_evaluation_bar():
    assert parse(r"(t^2 + 1)\big|_{t=2}", ENV) == 5


def test_parse_relations_chain_pm_and_ideal():
    values, ops, ideal = parse_relations(r"q\bar q = \|q\|^2", ENV)
    assert ops == ["="]
    values, ops, _ = parse_relations(r"q = \pm 1", ENV)
    assert values[1] == (1, -1)
    _, _, ideal = parse_relations(r"0 \pmod{\langle \|q\|^2 - 1,\ s\rangle}", ENV)
    assert ideal == (Q.qnorm2(QQ) - 1, QQ[0])


@pytest.mark.parametrize("tex, message", [
    (r"q\,\mathbf x", r"unknown symbol '\\mathbf x' at position 3 of 'q\\,\\mathbf x'"),
    (r"\mathbf r + q_7", r"unknown symbol 'q_7' at position 12"),
    (r"\mathbf r\times q", r"cannot take the cross product of a vector and a quaternion at position 9"),
    (r"s + \mathbf r", r"cannot add a scalar and a vector at position 2"),
    (r"\text{Rodrigues}", r"prose \(\\text\) inside a formula at position 0"),
    (r"(s, \mathbf v", r"expected '\)', got the end"),
    (r"\sqrt{\mathbf r}", r"expected a scalar under the root, got a vector"),
])
def test_parse_errors_name_the_tex_and_the_position(tex, message):
    with pytest.raises(NotationError, match=message):
        parse(tex, ENV)


def test_parse_does_not_eval():
    with pytest.raises(NotationError, match="unknown symbol"):
        parse(r"\operatorname{__import__}(1)", ENV)


# --------------------------------------------------------------------------- statements


def test_statement_premises_become_hypotheses():
    rels = statement_relations(r"\|\mathbf n\| = 1 \implies (\mathbf n\cdot\mathbf n)\mathbf r = \mathbf r", ENV)
    conclusion = [r for r in rels if r.role == "conclusion"][0]
    assert conclusion.hypotheses == (Q.dot(N3, N3) - 1,)
    assert check_relation(conclusion) is None


def test_statement_solution_is_checked_by_its_converse():
    (rel,) = [r for r in statement_relations(r"\|q\| = 1 \iff q = \pm 1", ENV) if r.role == "conclusion"]
    assert rel.op == "solve" and check_relation(rel) is None
    (bad,) = [r for r in statement_relations(r"\|q\| = 1 \iff q = \pm 2", ENV) if r.role == "conclusion"]
    assert "fails at" in check_relation(bad)


def test_statement_objects_of_every_claim():
    for label in labels():
        claim = get_claim(label)
        objects = claim.statement_objects()
        assert objects, label
        for lhs, rhs, method, hypotheses in objects:
            assert isinstance(hypotheses, tuple)


# ------------------------------------------------------------------------------ the ledger


def test_every_displayed_formula_of_the_ledger_parses_back():
    # the ledger's own parse-back of each claim (ClaimResult.notation: parse_back, run by the check and kept in
    # the ledger's cache with it); a mismatch fails it, as the next test shows
    problems = [p for label in labels() for p in _core.run(label).notation]
    assert problems == []


def test_a_mismatch_fails_the_claim_and_show(monkeypatch):
    import dataclasses

    from quatbook import proofs

    claim = get_claim("thm-rodrigues")
    wrong = dataclasses.replace(claim, statement=claim.statement.replace(
        r"\mathbf n\times\mathbf r", r"\mathbf r\times\mathbf n"))
    (why,) = parse_back(wrong)
    assert why.startswith("thm-rodrigues, statement, formula")
    monkeypatch.setattr(_core, "build", lambda label: wrong)
    _core.run.cache_clear()
    try:
        result = _core.run("thm-rodrigues")
        assert not result.verified and result.status == "FAILED"
        with pytest.raises(proofs.ClaimFailed, match="displayed formula is not the checked object"):
            proofs.show("thm-rodrigues")
    finally:
        _core.run.cache_clear()


def _mutants(tex):
    """One-character-class wrong edits: a sign, the operands of x, sin <-> cos."""
    out = []
    for m in re.finditer(r"(?<![{_^(,=])\+|(?<=[ )}a-z0-9])-(?=[ \\a-z(0-9])", tex):
        out.append(("sign", tex[:m.start()] + ("-" if m.group() == "+" else "+") + tex[m.end():]))
        break
    m = re.search(r"(\\mathbf\s*\{?[a-z]\}?(?:_\d)?)\s*\\times\s*(\\mathbf\s*\{?[a-z]\}?(?:_\d)?)", tex)
    if m and m.group(1) != m.group(2):
        out.append(("cross", tex[:m.start()] + m.group(2) + r"\times" + m.group(1) + tex[m.end():]))
    m = re.search(r"\\(sin|cos)(?![a-z])", tex)
    if m:
        other = "cos" if m.group(1) == "sin" else "sin"
        out.append(("trig", tex[:m.start()] + "\\" + other + tex[m.end():]))
    return out


#: mutants proven equivalent to the original (the edit does not change the object), with the reason
EQUIVALENT = {
    # h(q0 (cos t - i sin t)) = h(q0): the fibre is the same circle run backwards, so the displayed
    # left side still denotes the checked object h(q0 (cos t + i sin t)) = h(q0)
    ("prop-hopf-fiber-circle", 1, "lhs", r"h(q_0(\cos t - \mathbf i\sin t))"),
}


#: statement mutants proven equivalent, with the reason
EQUIVALENT_STATEMENTS = {
    # q0 (cos t - i sin t) runs over the same great circle: the fibre is the same set
    ("prop-hopf-fiber-circle", r"q = q_0\,(\cos t - \mathbf i\sin t)"),
    # cos(pi + theta) = -cos(theta) = cos(pi - theta)
    ("prop-shortest-arc", r"\operatorname{scal}(-q_1\bar q_0) = \cos(\pi + \theta)"),
}


def _statement_rejects(claim, tex):
    import dataclasses

    return bool(parse_back(dataclasses.replace(claim, steps=[], twin=dataclasses.replace(
        claim.twin, steps=[]), statement=tex)))


def test_wrong_edits_of_statements_are_rejected():
    survivors, total = [], 0
    for label in labels():
        claim = get_claim(label)
        for kind, mutant in _mutants(claim.statement):
            total += 1
            if any(label == lab and part in mutant for lab, part in EQUIVALENT_STATEMENTS):
                continue
            if not _statement_rejects(claim, mutant):
                survivors.append((label, kind, mutant))
    assert total >= 30
    assert survivors == []


@pytest.mark.parametrize("label", [
    "thm-rodrigues", "thm-conjugation-rotation", "prop-product-scalar-vector", "prop-norm-conjugate",
    "lem-triple-product", "prop-nlerp-same-path", "thm-slerp-uniform", "prop-hopf-fiber-circle",
    "thm-complex-matrix-form", "prop-x-to-y", "thm-covering-onto", "prop-shortest-arc",
])
def test_wrong_edits_of_step_formulas_are_rejected(label):
    claim = get_claim(label)
    env = dict(claim.env)
    assume = tuple(env.pop(ASSUME, ()))
    survivors, total = [], 0
    for k, step in enumerate(claim.steps, 1):
        for side, tex, obj in (("lhs", step.lhs_latex, step.lhs), ("rhs", step.rhs_latex, step.rhs)):
            if tex is None or obj is None or isinstance(obj, (str, tuple)):
                continue
            assert _compare_side(tex, obj, step, env, assume) is None
            for kind, mutant in _mutants(tex):
                total += 1
                if (_compare_side(mutant, obj, step, env, assume) is None
                        and (label, k, side, mutant) not in EQUIVALENT):
                    survivors.append((k, side, kind, mutant))
    assert total > 0
    assert survivors == []


# ------------------------------------------------------------------------------ the book


def test_book_formula_matches_the_statement():
    claim = get_claim("thm-rodrigues")
    good = (r"\mathbf r' = (1-\cos\theta)(\mathbf r\cdot\mathbf n)\,\mathbf n + \mathbf r\cos\theta"
            r" + (\mathbf n\times\mathbf r)\sin\theta .")
    assert book_formula_problems(good, claim) == []
    for wrong in (good.replace("(1-", "(1+"), good.replace(r"\mathbf n\times\mathbf r", r"\mathbf r\times\mathbf n"),
                  good.replace(r"\sin\theta", r"\cos\theta")):
        (why,) = book_formula_problems(wrong, claim)
        assert why.startswith("thm-rodrigues: the formula")


def test_book_aligned_block_and_conditions():
    claim = get_claim("prop-product-components")
    tex = (r"\begin{aligned} q_1 q_2 = {} & (s_1s_2 - x_1x_2 - y_1y_2 - z_1z_2) + (s_1x_2 + s_2x_1 + y_1z_2 "
           r"- y_2z_1)\,\mathbf i \\ & + (s_1y_2 + s_2y_1 + x_2z_1 - x_1z_2)\,\mathbf j + (s_1z_2 + s_2z_1 + "
           r"x_1y_2 - x_2y_1)\,\mathbf k. \end{aligned}")
    assert book_formula_problems(tex, claim) == []
    assert book_formula_problems(tex.replace("x_1y_2 - x_2y_1", "x_2y_1 - x_1y_2"), claim)
    assert book_formula_problems("t = 0", get_claim("prop-slerp-endpoints")) == []  # a condition


def _book_statement_formulas():
    """(label, tex) of every formula with a relation in a book statement of a ledger claim."""
    from pathlib import Path

    from quatbook.proofs.notation import has_relation

    known = set(labels())
    out = []
    for path in sorted((Path(__file__).resolve().parents[2] / "book").glob("*.md")):
        text = path.read_text()
        pattern = r"(`{3,4})\{prf:(theorem|proposition|lemma|corollary)\}[^\n]*\n:label: (\S+)\n(.*?)\n\1\n"
        for m in re.finditer(pattern, text, re.S):
            label, body = m.group(3), m.group(4)
            if label not in known:
                continue
            body = re.sub(r"```\{math\}\n(:label:[^\n]*\n)?(.*?)```", lambda k: "$$" + k.group(2) + "$$",
                          body, flags=re.S)
            for mm in re.finditer(r"\$\$(.*?)\$\$|\$(.*?)\$", body, re.S):
                tex = (mm.group(1) or mm.group(2) or "").strip()
                if has_relation(tex):
                    out.append((label, tex))
    return out


#: book mutants equivalent at the level of one formula: the edit yields the statement's other alternative
EQUIVALENT_BOOK = {("thm-covering-kernel", "q = +1"), ("cor-two-to-one", "p = +q")}


def test_book_statements_are_many_and_so_are_their_wrong_edits():
    formulas = _book_statement_formulas()
    assert len(formulas) >= 70
    assert sum(len(_mutants(tex)) for _, tex in formulas) >= 30


# one test per claim, so that pytest-xdist spreads the claims over its workers
@pytest.mark.parametrize("label", sorted({label for label, _ in _book_statement_formulas()}))
def test_book_statements_are_the_ledgers_and_wrong_edits_are_rejected(label):
    formulas = [tex for lab, tex in _book_statement_formulas() if lab == label]
    claim = get_claim(label)
    for tex in formulas:
        assert book_formula_problems(tex, claim) == [], tex
    survivors = []
    for tex in formulas:
        for kind, mutant in _mutants(tex):
            if (label, mutant) not in EQUIVALENT_BOOK and not book_formula_problems(mutant, claim):
                survivors.append((label, kind, mutant))
    assert survivors == []


# ------------------------------------------------- statements are conclusions; proof displays


def test_every_statement_formula_is_a_conclusion_or_listed():
    from quatbook.proofs.notation import statement_kinds

    for label in labels():
        kinds = statement_kinds(get_claim(label))
        assert kinds["problems"] == [], kinds["problems"]


def test_a_statement_formula_without_its_conclusion_is_rejected():
    import dataclasses

    from quatbook.proofs.notation import conclusion_problems, statement_relations

    claim = get_claim("thm-covering-homomorphism")
    kept = [c for c in claim.conclusion if not (hasattr(c.lhs, "shape") and c.lhs.shape == (3, 3)
                                                and c.hypotheses == () and "q1_w" in str(c.lhs))]
    assert len(kept) == len(claim.conclusion) - 1
    cut = dataclasses.replace(claim, conclusion=kept)
    problems = conclusion_problems(cut, statement_relations(cut.statement, cut.env))
    assert any("R(q_2 q_1)" in p for p in problems), problems


def test_a_proof_display_with_a_sign_flip_is_rejected():
    from quatbook.proofs.notation import display_problems

    claim = get_claim("prop-slerp-unit")
    good = r"\lVert q_t\rVert^2\sin^2\theta = \sin^2 a + \sin^2 b + 2\sin a\sin b\cos(a + b)."
    assert display_problems(good, claim) == []
    bad = good.replace("+ 2", "- 2")
    assert "is false" in display_problems(bad, claim)[0]
    assert "does not parse" in display_problems(r"\sin^2 w = 1", claim)[0]
