"""The checkers speak Czech: the "exercises" catalogue of the package (quatbook.i18n).

The catalogue ``src/quatbook/locale/cs/LC_MESSAGES/exercises.po`` holds every message that
``src/quatbook/exercises/`` marks with ``_()`` / ``N_()``; its ``.mo`` is compiled from it. These tests check
that it is complete and compiled, that it matches the source, that a Czech notebook gets Czech feedback
(and an English one the English of before), and that the checks reject a broken catalogue.
"""

from __future__ import annotations

import importlib.util
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from quatbook import i18n

ROOT = Path(__file__).resolve().parents[2]
PO = ROOT / "src" / "quatbook" / "locale" / "cs" / "LC_MESSAGES" / "exercises.po"
MO = PO.with_suffix(".mo")


def _load_catalogues():
    spec = importlib.util.spec_from_file_location("quatbook_tools_catalogues", ROOT / "tools" / "catalogues.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


catalogues = _load_catalogues()


def _read(po: Path):
    from babel.messages.pofile import read_po

    with po.open("rb") as handle:
        return read_po(handle)


def _write(catalog, po: Path):
    from babel.messages.pofile import write_po

    with po.open("wb") as handle:
        write_po(handle, catalog, width=110, include_lineno=False, sort_output=True)


@pytest.fixture
def language(monkeypatch):
    """``set_language`` for one test: the package's choice is restored afterwards."""
    monkeypatch.setattr(i18n, "_chosen", i18n._chosen)
    monkeypatch.delenv("QUATBOOK_LANGUAGE", raising=False)
    return i18n.set_language


# (a) complete and compiled --------------------------------------------------------------------------------


def test_catalogue_is_complete_and_keeps_formulas_and_fields():
    """No entry untranslated, fuzzy or obsolete; every $...$, reference and str.format field kept."""
    assert catalogues.problems(PO, fields_kept=True) == []
    assert len([m for m in _read(PO) if m.id]) > 400


def test_mo_is_compiled_from_the_po():
    """The committed .mo is byte for byte what babel compiles from the committed .po."""
    assert MO.read_bytes() == catalogues.mo_bytes(PO), "run: python tools/catalogues.py package-compile exercises"


#: English tokens of a formula or code that a translation may drop, by message (the Czech says it otherwise)
_REWORDED = {
    "Compute the matrix of q first; then sin β = E_31 (1-based), tan α = -E_21/E_11 and tan γ = -E_32/E_33 "
    "(use atan2).": {"(1-based)"},
    "Your function fails at gimbal lock (β = ±π/2), where only α - γ or α + γ is determined: choose γ = 0 "
    "there.": {"(β"},
    "your {label} = {got:.6g}, the exact value is {exact}": {"="},
}
_MATH_CHARS = set("=↦‖²³⁴⁸⁻¹̄√±π·×^_<>≤≥≠∮θαβγφωᵀ")


def _formula_tokens(text):
    """The words of a message that are formulas or code (``q v q̄``, ``np.pi / 2``, ``θ = 2α``): a translation
    keeps each of them as it is, as it keeps the $...$ pieces that ``problems`` checks."""
    tokens = []
    for token in re.findall(r"\S+", re.sub(r"\{[^{}]*\}", " ", text)):
        token = token.rstrip(".,;:?")
        if any(c in _MATH_CHARS for c in token) or re.search(r"[A-Za-z]\(|\d", token):
            tokens.append(token)
    return tokens


def test_plain_text_formulas_are_kept():
    lost = {}
    for message in _read(PO):
        if message.id:
            missing = {t for t in _formula_tokens(message.id) if t not in message.string}
            missing -= _REWORDED.get(message.id, set())
            if missing:
                lost[message.id] = sorted(missing)
    assert lost == {}


# (b) the catalogue matches the source -----------------------------------------------------------------------


def test_catalogue_has_exactly_the_messages_of_the_source():
    """babel's extraction of src/quatbook/exercises finds every message in the catalogue, and the catalogue
    has none that the source no longer has."""
    source = {m.id for m in catalogues.package_template("exercises") if m.id}
    catalogue = {m.id for m in _read(PO) if m.id}
    assert sorted(source - catalogue) == [], "run: python tools/catalogues.py package-update exercises"
    assert sorted(catalogue - source) == []
    assert catalogues.package_problems("exercises") == []


def test_no_message_is_translated_at_import_or_hidden_from_extraction():
    """A ``_()`` that runs when a module is imported would freeze the language of the import: every one is
    inside a function (module-level tables use ``N_`` and are translated where they are used). And a
    ``_("...")`` inside an f-string is invisible to babel's extraction, so there is none."""
    import ast

    frozen, hidden = [], []
    for path in sorted((ROOT / "src" / "quatbook" / "exercises").glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))

        def visit(node, inside):
            for child in ast.iter_child_nodes(node):
                if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    for default in child.args.defaults + [d for d in child.args.kw_defaults if d is not None]:
                        visit(ast.Expression(default), False)
                    visit(child, True)
                    continue
                if isinstance(child, ast.Call) and isinstance(child.func, ast.Name) and child.func.id == "_" \
                        and not inside:
                    frozen.append(f"{path.name}:{child.lineno}")
                if isinstance(child, ast.JoinedStr):  # babel does not extract a _("...") inside an f-string
                    hidden.extend(f"{path.name}:{n.lineno}" for n in ast.walk(child) if isinstance(n, ast.Call)
                                  and isinstance(n.func, ast.Name) and n.func.id in ("_", "N_")
                                  and n.args and isinstance(n.args[0], ast.Constant))
                visit(child, inside or isinstance(child, ast.Lambda))

        visit(tree, False)
    assert frozen == []
    assert hidden == []


# (c) the checkers answer in Czech, and in unchanged English --------------------------------------------------


def test_a_wrong_answer_gets_a_czech_hint(language):
    from quatbook.exercises import euler

    wrong = [[0, 0, -1], [-1, 0, 0], [0, 1, 0]]
    language("en")
    english = euler.check_matrix(wrong)
    assert str(english) == ("✘ Not yet: You multiplied the three factors in the reverse order.\n"
                            "Hint: The product is in the wrong order. Quaternion multiplication is not commutative: "
                            "q1 q2 and q2 q1 differ. Applying q1 first and then q2 is q2 q1.")
    language("cs")
    czech = euler.check_matrix(wrong)
    assert czech.mistake == english.mistake == "wrong-order"
    assert str(czech) == ("✘ Zatím ne: Vynásobili jste tři činitele v obráceném pořadí.\n"
                          "Nápověda: Součin je ve špatném pořadí. Násobení kvaternionů není komutativní: "
                          "q1 q2 a q2 q1 se liší. Nejprve q1 a potom q2 je q2 q1.")
    assert "<strong>✘ Zatím ne:</strong>" in czech._repr_html_() and "<em>Nápověda:</em>" in czech._repr_html_()


def test_malformed_unanswered_and_correct_in_czech(language):
    from quatbook.exercises import rotation

    language("cs")
    assert str(rotation.check_rotate_vector(...)) == (
        "… Zatím bez odpovědi: nahraďte ... v buňce výše svou odpovědí a spusťte ji znovu.")
    assert str(rotation.check_rotate_vector("abc")).startswith(
        "⚠ Tuto odpověď nelze zkontrolovat: Očekáváno: vektor (x, y, z); zadán řetězec 'abc'.")
    assert str(rotation.check_rotate_vector([1, 2])) == (
        "⚠ Tuto odpověď nelze zkontrolovat: Očekáváno: vektor (x, y, z) tvaru (3,); zadán tvar (2,).")
    assert str(rotation.check_rotate_vector({"x": 1})).endswith("zadáno: slovník.")
    language("en")
    assert str(rotation.check_rotate_vector([1, 2])) == (
        "⚠ Cannot check this answer: Expected a vector (x, y, z) with shape (3,), got shape (2,).")


def test_the_refutation_and_proof_kinds_answer_in_czech(language):
    from quatbook.exercises import algebra

    language("cs")
    refuted = algebra.check_commute(([1, 0, 0, 0], [2, 0, 0, 0]))
    assert refuted.message == "Pro vaše data jsou obě strany rovny [2., 0., 0., 0.]: tvrzení tam platí, takže to " \
                              "není protipříklad."
    assert refuted.hint.startswith("Tvrzení náhodou platí, když jsou vektorové části p a q rovnoběžné")
    # the derivation is decided in a time-limited child process, which speaks the language too
    jump = algebra.check_norm_proof([r"q\,\bar q", r"\|q\|^2"])
    assert jump.message.startswith("Vaše odvození vede od začátku k cíli jediným krokem.")
    assert "nejmenší počet řádků je 4" in jump.message
    assert algebra.check_commute(([0, 1, 0, 0], [0, 0, 1, 0])).message.startswith("Protipříklad: ")
    language("en")
    assert algebra.check_norm_proof([r"q\,\bar q", r"\|q\|^2"]).message.startswith(
        "Your derivation goes from the start to the goal in a single step.")


def test_a_students_function_is_told_in_czech(language):
    from quatbook.exercises._feedback import StudentError, call_student

    language("cs")
    with pytest.raises(StudentError) as raised:
        call_student(lambda x: 1 / x, 0.0)
    assert str(raised.value) == ("Vaše funkce skončila pro vstup 0 chybou ZeroDivisionError (float division by "
                                 "zero).")


def test_rounded_numbers_in_czech(language):
    from quatbook.exercises._feedback import near_miss

    language("cs")
    e = np.array([np.sqrt(3) / 2, 0, 0.5, 0])
    assert near_miss(np.array([0.87, 0, 0.5, 0]), e, 1e-3, "wxyz") == (
        "Blízko, ale ne přesně: w je u vás 0.87, přesná hodnota je √3/2 ≈ 0.866025.")


def test_the_environment_variable_chooses_czech(monkeypatch):
    from quatbook.exercises import Feedback

    monkeypatch.setattr(i18n, "_chosen", None)
    monkeypatch.setenv("QUATBOOK_LANGUAGE", "cs")
    assert str(Feedback.correct_answer("ex-demo")) == "✔ Správně: Vaše odpověď je správná."
    monkeypatch.setenv("QUATBOOK_LANGUAGE", "en")
    assert str(Feedback.correct_answer("ex-demo")) == "✔ Correct: Your answer is correct."


def test_the_hint_summary_speaks_the_editions_language():
    from types import SimpleNamespace

    from quatbook.exercises.sphinxext import hint_summary

    assert hint_summary(2, SimpleNamespace(language="cs")) == "Nápověda 2"
    assert hint_summary(2, SimpleNamespace(language="en")) == "Hint 2"
    assert hint_summary(1, SimpleNamespace(language=None)) == "Hint 1"


# (d) the same checks reject a broken catalogue ----------------------------------------------------------------


def _broken_copy(tmp_path, change):
    po = tmp_path / "exercises.po"
    shutil.copy(PO, po)
    catalog = _read(po)
    message = next(m for m in catalog if m.id == "Expected {what} with shape {shape}, got shape {got}.")
    change(message)
    _write(catalog, po)
    return po


@pytest.mark.parametrize("change, problem", [
    (lambda m: setattr(m, "string", ""), "untranslated"),
    (lambda m: m.flags.add("fuzzy"), "fuzzy"),
    (lambda m: setattr(m, "string", "Očekáváno: {what} tvaru {tvar}; zadán tvar {got}."), "fields the code fills in"),
    (lambda m: setattr(m, "string", m.string + " Viz $q$."), "formulas, references or links"),
], ids=["emptied", "fuzzy", "field-renamed", "formula-added"])
def test_a_broken_entry_is_rejected(tmp_path, change, problem):
    po = _broken_copy(tmp_path, change)
    found = catalogues.problems(po, fields_kept=True)
    assert len(found) == 1 and problem in found[0], found
    # and the committed .mo is not what the broken catalogue compiles to
    assert catalogues.mo_bytes(po) != MO.read_bytes()


def test_a_catalogue_out_of_step_with_the_source_is_rejected(tmp_path, monkeypatch):
    po = tmp_path / "exercises.po"
    catalog = _read(PO)
    del catalog["Your answer is correct."]
    catalog.add("A message the source no longer has.", "Zpráva, kterou zdroj už nemá.")
    _write(catalog, po)
    monkeypatch.setattr(catalogues, "package_catalogue", lambda domain, language="cs": po)
    monkeypatch.setattr(catalogues, "ROOT", tmp_path)
    found = catalogues.package_problems("exercises")
    assert "exercises.po: not in the catalogue (run package-update): 'Your answer is correct.'" in found
    assert "exercises.po: no longer in the source (run package-update): 'A message the source no longer has.'" \
        in found
    assert any("not compiled from exercises.po" in line for line in found)


def test_a_czech_word_answers_the_left_or_right_question(language):
    """The Czech edition's students may answer in their words ("zleva", "násobení zprava")."""
    from quatbook.exercises.matrix_forms import check_printed_matrix, printed_multiplication

    czech = {"left": "zleva", "right": "zprava"}
    other = {"left": "right", "right": "left"}[printed_multiplication()]
    language("cs")
    assert check_printed_matrix(czech[printed_multiplication()]).correct
    assert check_printed_matrix("násobení " + czech[printed_multiplication()]).correct
    assert check_printed_matrix(czech[other]).message == (
        f"M_4 nepředstavuje násobení {czech[other]}.")
    assert check_printed_matrix("nahoru").message.startswith('Očekáván řetězec "left" (zleva) nebo "right" (zprava)')


def test_a_changed_english_message_becomes_fuzzy(tmp_path, monkeypatch):
    """How a changed English sentence flows to Czech: package-update puts an old translation beside the new
    English, marked fuzzy, and the checks fail until a translator updates it and removes the flag."""
    po = tmp_path / "exercises.po"
    shutil.copy(PO, po)
    old, new = "This is the componentwise product.", "This is the product component by component."
    real_template = catalogues.package_template

    def template(domain):
        catalog = real_template(domain)
        message = catalog[old]
        del catalog[old]
        catalog.add(new, locations=message.locations)
        return catalog

    monkeypatch.setattr(catalogues, "package_catalogue", lambda domain, language="cs": po)
    monkeypatch.setattr(catalogues, "package_template", template)
    monkeypatch.setattr(catalogues, "ROOT", tmp_path)
    assert catalogues.package_update("exercises") == 0
    catalog = _read(po)
    # babel proposes the translation of the closest old English, for review; the old English is obsolete
    assert catalog[new].fuzzy and catalog[new].string
    assert old in catalog.obsolete
    assert any("fuzzy" in line and new[:40] in line for line in catalogues.problems(po, fields_kept=True))
