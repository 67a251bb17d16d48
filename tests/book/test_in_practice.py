"""The two appendices written as text: the glossary and "Quaternions in practice".

The glossary is a Sphinx ``{glossary}`` whose entries are pairs of term lines (English, then Czech in
italics) and a definition that names the chapter introducing the term; a Czech-to-English table follows it.
The table is typed next to the glossary, so these tests check that the two agree, that the table is sorted
by Czech rules (ch after h; č, ř, š, ž as letters of their own), and that the lecture's terms are all there.

"Quaternions in practice" claims that every pitfall is asserted by a cell: each section must run an
assertion, and a cell that catches warnings must record them (not silence them).
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GLOSSARY = ROOT / "book" / "glossary.md"
IN_PRACTICE = ROOT / "book" / "in_practice.md"
CHAPTER_LABELS = {"ch-euler", "ch-algebra", "ch-matrix-forms", "ch-rotation", "ch-double-cover",
                  "ch-interpolation"}

#: Czech terms of the lecture (in their dictionary form) that the glossary must define.
LECTURE_TERMS = [
    "Eulerovy úhly", "souřadný systém", "pořadí rotací", "inverzní problém", "singularita (gimbal lock)",
    "komplexní čísla", "kvaternion", "sčítání", "násobení kvaternionů", "nekomutativní",
    "skalární kvaternion", "ryzí kvaternion", "opačný kvaternion", "jednotkový prvek",
    "konjugovaný kvaternion", "norma kvaternionu", "maticový zápis", "inverzní kvaternion",
    "jednotkový kvaternion", "grupa", "goniometrický tvar", "rotace", "osa rotace",
    "proti směru hodinových ručiček", "Rodriguesova formule", "projekce", "kolmý",
    "nejednotkový kvaternion", "Eulerova věta", "složení rotací", "homomorfismus", "dvojité nakrytí",
    "Hopfova fibrace", "fíbr", "poloha", "lineární interpolace", "sférická lineární interpolace",
    "úhel mezi kvaterniony", "rovnoměrná parametrizace", "kruhový oblouk", "posunutí",
    "lomená sférická čára", "sférický spline", "animace", "sférická křivka",
]

# Czech alphabetical order: letters with a háček (and ch) are letters of their own; the other accents
# (á, é, ě, í, ó, ú, ů, ý, ď, ň, ť) only break ties.
_CZECH_LETTERS = ["a", "b", "c", "č", "d", "e", "f", "g", "h", "ch", "i", "j", "k", "l", "m", "n", "o",
                  "p", "q", "r", "ř", "s", "š", "t", "u", "v", "w", "x", "y", "z", "ž"]
_RANK = {letter: rank for rank, letter in enumerate(_CZECH_LETTERS, start=1)}
_OWN_LETTERS = {"č", "ř", "š", "ž"}


def _base(char: str) -> str:
    if char in _OWN_LETTERS:
        return char
    return unicodedata.normalize("NFD", char)[0]


def czech_key(text: str) -> tuple:
    """Sort key for Czech words: primary by letters (space first), secondary by accents."""
    text = text.lower()
    primary, i = [], 0
    while i < len(text):
        if text.startswith("ch", i):
            primary.append(_RANK["ch"])
            i += 2
            continue
        base = _base(text[i])
        primary.append(_RANK.get(base, 0) if base.isalpha() else 0)
        i += 1
    return tuple(primary), tuple(_base(c) != c for c in text)


def test_czech_key_orders_like_a_czech_dictionary():
    words = ["cena", "čas", "hrad", "chata", "ihned", "norma kvaternionu", "normalizovaná", "rád",
             "řeka", "sál", "šum", "zima", "žába"]
    assert sorted(words, key=czech_key) == words
    assert czech_key("úhel") < czech_key("vektor") and czech_key("sčítání") < czech_key("sférický")


def glossary_entries() -> list[tuple[str, str, str]]:
    """(English term, Czech term, definition) for each entry of the {glossary} block."""
    text = GLOSSARY.read_text(encoding="utf-8")
    block = re.search(r"```\{glossary\}\n(.*?)\n```", text, re.S)
    assert block, "book/glossary.md has no {glossary} block"
    entries = []
    for chunk in re.split(r"\n\s*\n", block.group(1).strip()):
        lines = chunk.splitlines()
        terms = [line for line in lines if line and not line.startswith(" ")]
        definition = " ".join(line.strip() for line in lines if line.startswith(" "))
        assert len(terms) == 2, f"expected an English and a Czech term line, got {terms}"
        english, czech = terms
        assert czech.startswith("*") and czech.endswith("*"), f"Czech term not in italics: {czech!r}"
        entries.append((english, czech.strip("*"), definition))
    return entries


def czech_table() -> list[tuple[str, str]]:
    text = GLOSSARY.read_text(encoding="utf-8").split("## Czech to English", 1)[1]
    rows = re.findall(r"^\| \{term\}`([^`]+)` \| ([^|]+?) \|$", text, re.M)
    assert rows, "no rows in the Czech to English table"
    return rows


def test_glossary_entries_have_a_definition_and_a_chapter():
    for english, czech, definition in glossary_entries():
        labels = set(re.findall(r"Introduced in \{ref\}`([^`]+)`", definition))
        assert labels and labels <= CHAPTER_LABELS, f"{english}: chapter reference {labels}"
        assert 40 < len(definition) < 400, f"{english}: a definition of one or two sentences"


def test_glossary_terms_are_unique_and_in_english_order():
    entries = glossary_entries()
    terms = [t.lower() for english, czech, _ in entries for t in (english, czech)]
    assert len(terms) == len(set(terms)), "a term occurs twice (Sphinx would warn)"
    english = [e.lower() for e, _, _ in entries]
    assert english == sorted(english)


def test_czech_table_lists_exactly_the_glossary_pairs():
    pairs = {(czech, english) for english, czech, _ in glossary_entries()}
    rows = czech_table()
    assert len(rows) == len(set(rows))
    assert set(rows) == pairs


def test_czech_table_is_sorted_by_czech_term():
    czech = [c for c, _ in czech_table()]
    assert czech == sorted(czech, key=czech_key)


@pytest.mark.parametrize("term", LECTURE_TERMS)
def test_glossary_defines_lecture_term(term):
    assert term in {czech for _, czech, _ in glossary_entries()}


def in_practice_sections() -> dict[str, list[str]]:
    """Section title -> code cells of that section of in_practice.md."""
    sections: dict[str, list[str]] = {}
    title = "(top)"
    for part in re.split(r"(^## .*$)", IN_PRACTICE.read_text(encoding="utf-8"), flags=re.M):
        if part.startswith("## "):
            title = part[3:].strip()
            continue
        sections.setdefault(title, []).extend(re.findall(r"```\{code-cell\} ipython3\n(.*?)```", part, re.S))
    return sections


def test_in_practice_every_pitfall_section_asserts():
    for title, cells in in_practice_sections().items():
        if title in {"(top)", "Summary"}:
            continue
        assert any(re.search(r"^\s*(assert |raise AssertionError)", c, re.M) for c in cells), title


def test_in_practice_records_the_warnings_it_catches():
    text = IN_PRACTICE.read_text(encoding="utf-8")
    assert "simplefilter(\"ignore\")" not in text and "filterwarnings(\"ignore\"" not in text
    assert text.count("catch_warnings(") == text.count("catch_warnings(record=True)")


def test_in_practice_prints_the_version_of_every_library():
    text = IN_PRACTICE.read_text(encoding="utf-8")
    versions = re.search(r"for dist in \[(.*?)\]", text, re.S).group(1)
    for dist in ["scipy", "sympy", "numpy-quaternion", "pyquaternion", "quaternionic", "numba"]:
        assert f'"{dist}"' in versions, dist
    assert "importlib.metadata.version(dist)" in text
