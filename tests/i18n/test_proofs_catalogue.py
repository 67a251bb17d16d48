"""The theorem ledger in Czech: the catalogue ``quatbook/locale/cs/LC_MESSAGES/proofs.po`` (domain "proofs").

The ledger keeps its English text and checks the math of a reason on it (quatbook.proofs.reasons); the
text is translated where it is shown (quatbook.proofs._text.tr). So a Czech reason must keep exactly the
``$...$`` pieces of its English, byte for byte: then what the Czech page shows is what was checked.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import re
import shutil
from pathlib import Path

import pytest
from babel.messages.pofile import read_po, write_po

from quatbook import i18n, proofs
from quatbook.proofs import _render
from quatbook.proofs._text import Message, tr

ROOT = Path(__file__).resolve().parents[2]
PO = ROOT / "src" / "quatbook" / "locale" / "cs" / "LC_MESSAGES" / "proofs.po"
_spec = importlib.util.spec_from_file_location("catalogues", ROOT / "tools" / "catalogues.py")
catalogues = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(catalogues)

#: one inline formula of a reason (``\$`` is a dollar sign, not a delimiter)
MATH = re.compile(r"(?<!\\)\$.+?(?<!\\)\$", re.S)


@pytest.fixture
def czech():
    i18n.set_language("cs")
    try:
        yield
    finally:
        i18n._chosen = None


def _messages():
    with PO.open("rb") as handle:
        return [m for m in read_po(handle) if m.id]


def _forms(message):
    return [message.string] if isinstance(message.id, str) else list(message.string)


def _english(message):
    return message.id if isinstance(message.id, str) else message.id[-1]


# ------------------------------------------------------------------ (a), (b): the catalogue itself


def test_catalogue_is_complete_in_sync_with_the_source_and_compiled():
    """Every entry translated, none fuzzy or obsolete, formulas and fields kept; every ``_``/``N_``/``ngettext``
    string of src/quatbook/proofs/ in it and none that the source lost (babel's extraction); the ``.mo``
    is the ``.po`` compiled (in memory, with babel)."""
    assert catalogues.package_problems("proofs") == []
    assert PO.with_suffix(".mo").read_bytes() == catalogues.mo_bytes(PO)


def test_extraction_finds_exactly_the_catalogue():
    want = {m.id if isinstance(m.id, str) else m.id[0] for m in catalogues.package_template("proofs") if m.id}
    have = {m.id if isinstance(m.id, str) else m.id[0] for m in _messages()}
    assert want - have == set(), "in the source, not in the catalogue"
    assert have - want == set(), "in the catalogue, no longer in the source"
    assert len(have) > 300  # titles, reasons, twins, limits, table words


def test_czech_keeps_every_formula_byte_for_byte():
    """Not only the same formulas up to spacing (tools/catalogues.markup): the very same characters, so
    that the ledger's check of a reason's math (proofs.reasons) holds for the Czech text as it is."""
    for message in _messages():
        want = sorted(MATH.findall(_english(message)))
        for form in _forms(message):
            assert sorted(MATH.findall(form)) == want, (message.id, form)
            assert form.count("$") % 2 == 0 and len(_render.reason_parts(form)) >= 1


def test_every_text_the_ledger_shows_is_in_the_catalogue():
    """Every claim's title, reasons (claim and twin), twin description, limits and prose arguments are
    messages of the catalogue: nothing the ledger shows stays English (the errata page: below)."""
    have = {m.id for m in _messages() if isinstance(m.id, str)}
    shown = []
    for label in proofs.labels():
        c = proofs.get_claim(label)
        shown += [c.title, c.twin.description, c.limits, c.twin.where or ""]
        shown += [s.reason for s in c.steps + c.twin.steps]
        shown += [why for _, why in c.argued]
    missing = sorted({t for t in shown if t and t not in have})
    assert missing == []


# ---------------------------------------------------------------------- (c): what a reader sees


def test_a_czech_reason_passes_the_ledgers_own_check_of_its_math():
    from quatbook.proofs.reasons import reason_problems

    with PO.open("rb") as handle:
        czech = {m.id: m.string for m in read_po(handle) if m.id and isinstance(m.id, str)}
    for label in ("thm-conjugation-rotation", "prop-polar-form"):
        c = proofs.get_claim(label)
        steps = [dataclasses.replace(s, reason=czech[s.reason]) if s.reason else s for s in c.steps]
        translated = dataclasses.replace(c, steps=steps)
        assert [s.reason for s in translated.steps] != [s.reason for s in c.steps]
        assert reason_problems(translated) == reason_problems(c) == []


def test_a_ledger_table_in_czech_and_in_english_unchanged(czech):
    i18n._chosen = None
    english = proofs.show("prop-noncommutative")._repr_html_(), proofs.show_twin("prop-noncommutative")._repr_html_()
    english_latex = proofs.show("prop-noncommutative")._repr_latex_()
    i18n.set_language("cs")
    shown = proofs.show("prop-noncommutative")
    html = shown._repr_html_()
    assert "Strojová kontrola: Násobení kvaternionů není komutativní" in html
    for heading in ("Krok", "Vzorec", "Kontrola a zdůvodnění"):
        assert f">{heading}</th>" in html
    assert "Machine check" not in html and ">Step</th>" not in html
    assert "Strojová kontrola: " in shown._repr_latex_()
    twin = proofs.show_twin("prop-noncommutative")._repr_html_()
    assert "Negativní dvojník tvrzení" in twin and "Zamítnuto" in twin
    # the reason of every row is the catalogue's Czech, its formulas unchanged
    c = proofs.get_claim("prop-noncommutative")
    for s in c.steps:
        if s.reason and re.search(r"[a-z]{3}", MATH.sub("", s.reason)):
            assert _render._prose_html(tr(s.reason)) in html and tr(s.reason) != s.reason
    i18n.set_language("en")
    assert (proofs.show("prop-noncommutative")._repr_html_(),
            proofs.show_twin("prop-noncommutative")._repr_html_()) == english
    assert proofs.show("prop-noncommutative")._repr_latex_() == english_latex


def test_the_errata_page_in_czech(czech):
    html = proofs.show_errata()._repr_html_()
    assert "5 vzorců přednášky, které v otištěné podobě neplatí" in html
    assert "<dt>otištěno</dt>" in html and "<dt>opraveno</dt>" in html
    assert "slajd „Kvaterniony - definice“" in html
    assert " [roznásobení]" in html or " [goniometrická substituce]" in html  # a twin's reason and method
    for e in proofs.errata():  # its places and checks are catalogue messages (a check: reason and method)
        assert tr(e["where"]) != e["where"] and tr(e["check"]) != e["check"]
        assert isinstance(e["check"], Message) or e["check"] in {m.id for m in _messages()}


def test_czech_plural_forms(czech):
    from quatbook.proofs._text import ngettext

    forms = [ngettext("{n} step", "{n} steps", n).format(n=n) for n in (1, 3, 5)]
    assert forms == ["1 krok", "3 kroky", "5 kroků"]


def test_a_failed_claim_is_reported_in_czech(czech, monkeypatch):
    import sympy as sp

    from quatbook.proofs import _core

    x = sp.Symbol("x")

    def builder():
        return _core.Claim("thm-test-i18n", "algebra", "t", "x = x", [_core.Step(x**2, x * (x + 1), reason="r")],
                           _core.Twin("w", [_core.Step(x, x + 1)]))

    monkeypatch.setitem(_core._BUILDERS, "thm-test-i18n", ("algebra", builder))
    with pytest.raises(proofs.ClaimFailed, match=r"^Tvrzení 'thm-test-i18n'"):
        proofs.show("thm-test-i18n")


# -------------------------------------------------------------- (d): the check can fail


def _copy(tmp_path) -> Path:
    copy = tmp_path / "proofs.po"
    shutil.copy(PO, copy)
    return copy


def _edit(po: Path, edit) -> None:
    with po.open("rb") as handle:
        catalog = read_po(handle)
    edit(catalog)
    with po.open("wb") as handle:
        write_po(handle, catalog, width=110, include_lineno=False)


def _first_reason(catalog):
    return next(m for m in catalog if m.id and isinstance(m.id, str) and MATH.search(m.id)
                and re.search(r"[a-z]{4}", MATH.sub("", m.id)))


def test_an_emptied_entry_is_rejected(tmp_path):
    po = _copy(tmp_path)
    assert catalogues.problems(po, fields_kept=True) == []

    def empty(catalog):
        _first_reason(catalog).string = ""

    _edit(po, empty)
    found = catalogues.problems(po, fields_kept=True)
    assert len(found) == 1 and "untranslated" in found[0]
    assert catalogues.mo_bytes(po) != PO.with_suffix(".mo").read_bytes()  # and the .mo is stale


def test_a_fuzzy_entry_is_rejected(tmp_path):
    po = _copy(tmp_path)

    def fuzzy(catalog):
        _first_reason(catalog).flags.add("fuzzy")

    _edit(po, fuzzy)
    found = catalogues.problems(po, fields_kept=True)
    assert len(found) == 1 and "fuzzy" in found[0]


def test_a_changed_formula_or_field_is_rejected(tmp_path):
    po = _copy(tmp_path)

    def change(catalog):
        m = _first_reason(catalog)
        m.string = MATH.sub(lambda f: f.group(0)[:-1] + " + 1$", m.string, count=1)
        field = next(m for m in catalog if m.id == "Machine check: {title}")
        field.string = "Strojová kontrola: {nazev}"

    _edit(po, change)
    found = catalogues.problems(po, fields_kept=True)
    assert any("formulas" in f for f in found) and any("fields" in f for f in found)
    # and the byte-for-byte test above would reject the changed formula too
    with po.open("rb") as handle:
        bad = [m for m in read_po(handle) if m.id and isinstance(m.id, str)
               and sorted(MATH.findall(m.id)) != sorted(MATH.findall(m.string))]
    assert len(bad) == 1


def test_a_formula_that_does_not_parse_is_explained_in_czech(czech):
    """The notation's errors reach a student through the proof exercises ("Line 2 cannot be read: ...")."""
    import sympy as sp

    from quatbook.proofs.notation import NotationError, parse

    env = {"x": sp.Symbol("x")}
    with pytest.raises(NotationError, match=r"^neznámý symbol '\\mathbf y' na pozici 4 v 'x \+ \\mathbf y'; "
                                            r"jména v prostředí tohoto vzorce jsou "):
        parse(r"x + \mathbf y", env)
    with pytest.raises(NotationError, match=r"^nelze sečíst: skalár a vektor na pozici"):
        parse(r"x + \mathbf 0", env)
    i18n.set_language("en")
    with pytest.raises(NotationError, match=r"^unknown symbol '\\mathbf y' at position 4 of 'x \+ \\mathbf y'; "
                                            r"the names of this formula's environment are "):
        parse(r"x + \mathbf y", env)


def test_a_residual_in_words_is_translated_after_the_ledgers_disk_cache(czech):
    """The ledger keeps checked claims on disk (pickled, shared by both editions): a residual in words
    (a Message) comes back with its template and fields, so each edition shows it in its own language."""
    import pickle

    from quatbook.proofs._text import N_

    residual = Message(N_("no single relation rewrites {lhs} into {rhs}"), lhs="jjk", rhs="k")
    back = pickle.loads(pickle.dumps(residual))
    assert back == residual == "no single relation rewrites jjk into k"
    assert tr(back) == "žádný jednotlivý vztah nepřepíše jjk na k"


def unlisted_statement_prose(claims) -> list[str]:
    """The ``\\text{...}`` prose of the claims' statements that is not marked for the catalogue."""
    return [f"{c.label}: {text}" for c in claims if isinstance(c.statement, str)
            for text in _render._TEXT.findall(c.statement) if text not in _render.STATEMENT_PROSE]


def test_the_prose_inside_every_statement_is_marked_and_shown_in_czech(czech):
    claims = [proofs.get_claim(label) for label in proofs.labels()]
    assert unlisted_statement_prose(claims) == []
    with_prose = [c for c in claims if _render._TEXT.search(c.statement)]
    assert with_prose
    for c in with_prose:
        shown = _render._statement_tex(c)
        assert all(text not in shown for text in _render.STATEMENT_PROSE), (c.label, shown)
        assert _render._TEXT.sub("", shown) == _render._TEXT.sub("", c.statement)  # the formulas as checked
    # its twin: a statement with prose nobody marked is named
    odd = dataclasses.replace(claims[0], statement=claims[0].statement + r"\ \text{(for all angles)}")
    assert unlisted_statement_prose([odd]) == [f"{odd.label}: (for all angles)"]
