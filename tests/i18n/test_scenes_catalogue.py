"""The scenes in Czech: the catalogue ``quatbook/locale/cs/LC_MESSAGES/scenes.po`` (domain "scenes").

Labels drawn into the pictures, alt texts, colour keys, the explorables' controls, plots and messages, and
the figure's buttons; a Czech build writes its own files (``<name>.cs.png``), so that an edition never shows
the other's labels.
"""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import pytest
from babel.messages.pofile import read_po, write_po

from quatbook import i18n

pytest.importorskip("pyvista")

from quatbook.scenes import SCENES, SceneOutput, get_scene, write_scene  # noqa: E402
from quatbook.scenes._render import new_plotter  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
PO = ROOT / "src" / "quatbook" / "locale" / "cs" / "LC_MESSAGES" / "scenes.po"
_spec = importlib.util.spec_from_file_location("catalogues", ROOT / "tools" / "catalogues.py")
catalogues = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(catalogues)


@pytest.fixture
def language():
    def use(lang):
        i18n.set_language(lang)

    try:
        yield use
    finally:
        i18n._chosen = None


def _messages():
    with PO.open("rb") as handle:
        return {m.id if isinstance(m.id, str) else m.id[0]: m.string for m in read_po(handle) if m.id}


def test_catalogue_is_complete_in_sync_with_the_source_and_compiled():
    assert catalogues.package_problems("scenes") == []
    assert PO.with_suffix(".mo").read_bytes() == catalogues.mo_bytes(PO)
    want = {m.id if isinstance(m.id, str) else m.id[0] for m in catalogues.package_template("scenes") if m.id}
    assert want == set(_messages()) and len(want) > 150


def test_every_alt_text_and_colour_key_is_in_the_catalogue():
    have = _messages()
    for scene in SCENES.values():
        assert scene.alt in have, scene.name
        for label, _colour in scene.legend:
            assert label in have, (scene.name, label)


def test_a_figure_in_czech_and_in_english_unchanged(language):
    scene = get_scene("rodrigues")
    language("en")
    english = SceneOutput(scene, {}, "../_static/scenes/").html()
    language("cs")
    czech = SceneOutput(scene, {}, "../_static/scenes/").html()
    assert f'alt="{_messages()[scene.alt]}"' in czech and scene.alt not in czech
    assert ">Otočit ve 3D</button>" in czech and "Celé okno" in czech and "Interaktivní 3D pohled: " in czech
    assert 'src="../_static/scenes/rodrigues.cs.png"' in czech
    assert "player.cs.html?scene=rodrigues.cs.scene.json.gz" in czech
    assert 'data-scene="rodrigues"' in czech
    assert "osa n</span>" in czech  # the colour key
    language("en")
    assert SceneOutput(scene, {}, "../_static/scenes/").html() == english
    assert 'src="../_static/scenes/rodrigues.png"' in english and "Rotate in 3D" in english


@pytest.mark.parametrize("name", [n for n, s in SCENES.items() if s.kind == "explorable"])
def test_an_explorable_speaks_czech(language, name):
    """Its message and control labels (written into its states) are Czech; its figure carries the
    player's words; in English the same, unchanged."""
    scene = get_scene(name)
    language("en")
    ex = scene.builder()
    english = ex.state_at()["message"], [p.label for p in ex.parameters]
    english_html = SceneOutput(scene, {}, "x/").html()
    language("cs")
    ex = scene.builder()
    message, labels = ex.state_at()["message"], [p.label for p in ex.parameters]
    assert message and message != english[0]
    assert [a for a, b in zip(labels, english[1]) if a == b] == [p for p in labels if len(p) <= 1]
    html = SceneOutput(scene, {}, "x/").html()
    assert "Prozkoumat: změnit " in html and "data-ui=" in html and "Přehrát" in html
    assert f"x/{name}.cs.states.json.gz" in html
    language("en")
    assert SceneOutput(scene, {}, "x/").html() == english_html and "data-ui=" not in english_html
    assert "Explore: change " in english_html


def test_a_pictures_labels_are_drawn_in_czech(language):
    from quatbook.scenes.double_cover import build_double_cover_full_turn

    language("cs")
    labels = [text for _point, text, *_ in build_double_cover_full_turn()._quatbook_labels]
    assert "osa n: směrem k vám" in labels and "axis n: towards you" not in labels
    language("en")
    labels = [text for _point, text, *_ in build_double_cover_full_turn()._quatbook_labels]
    assert "axis n: towards you" in labels


def test_each_language_writes_its_own_files(language, tmp_path):
    """The Czech picture does not overwrite the English one: what caches a scene (its files, kept between
    builds) is keyed on the language."""
    language("en")
    english = write_scene("double-cover-full-turn", tmp_path)
    language("cs")
    czech = write_scene("double-cover-full-turn", tmp_path)
    assert english["png"].name == "double-cover-full-turn.png"
    assert czech["png"].name == "double-cover-full-turn.cs.png"
    assert czech["scene"].name == "double-cover-full-turn.cs.scene.json.gz"
    assert english["png"].exists() and english["png"].read_bytes() != czech["png"].read_bytes()
    # the player page too: its language, title and error messages
    assert english["viewer"].name == "player.html" and czech["viewer"].name == "player.cs.html"
    page = czech["viewer"].read_text(encoding="utf-8")
    assert '<html lang="cs">' in page and "<title>Interaktivní 3D pohled</title>" in page
    assert '<html lang="en">' in english["viewer"].read_text(encoding="utf-8")


def test_the_player_page_is_translated_only_as_it_is(language):
    from quatbook.scenes.explorable import player_page

    language("cs")
    with pytest.raises(ValueError, match="Expected player.html to contain '<title>Interactive 3D view</title>'"):
        player_page('<html lang="en"><title>3D</title>')


def test_an_emptied_or_fuzzy_entry_is_rejected(tmp_path):
    for how in ("empty", "fuzzy"):
        po = tmp_path / f"{how}.po"
        shutil.copy(PO, po)
        with po.open("rb") as handle:
            catalog = read_po(handle)
        message = next(m for m in catalog if m.id == "axis n: towards you")
        if how == "empty":
            message.string = ""
        else:
            message.flags.add("fuzzy")
        with po.open("wb") as handle:
            write_po(handle, catalog, width=110, include_lineno=False)
        found = catalogues.problems(po, fields_kept=True)
        assert len(found) == 1 and ("untranslated" if how == "empty" else "fuzzy") in found[0]
