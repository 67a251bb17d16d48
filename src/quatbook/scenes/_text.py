"""The scenes' words in the language in use (:mod:`quatbook.i18n`, domain ``"scenes"``).

What a scene draws as text into its pictures (labels), its alt text, its colour key, the explorables'
control labels, plot titles and messages, and the figure's buttons are English in the source and
translated through the catalogue ``quatbook/locale/<lang>/LC_MESSAGES/scenes.po``. A builder calls
``_`` while it renders, so the picture is drawn in the language in use; the registry's alt texts and the
modules' colour keys are marked with :func:`N_` and translated where they are shown (:func:`tr`).

The files of a scene carry the language (:func:`scene_stem`): the Czech build writes
``<name>.cs.png`` beside the English ``<name>.png``, so that neither edition shows the other's labels.

Examples
--------
>>> from quatbook import i18n
>>> i18n.set_language("en")
>>> scene_stem("rodrigues"), tr(N_("axis n"))
('rodrigues', 'axis n')
>>> i18n.set_language("cs")
>>> scene_stem("rodrigues")
'rodrigues.cs'
>>> i18n.set_language("en")
"""

from __future__ import annotations

from quatbook import i18n

__all__ = ["_", "N_", "ngettext", "tr", "tr_legend", "scene_stem"]

DOMAIN = "scenes"
_ = i18n.translator(DOMAIN)


def N_(message: str) -> str:
    """Mark ``message`` for the catalogue and return it unchanged (translated where shown, by :func:`tr`)."""
    return message


def ngettext(singular: str, plural: str, n: int) -> str:
    """The form of a message for the number ``n`` (Czech has three: 1, 2-4, 5 and more)."""
    return i18n._catalogue(DOMAIN, i18n.language()).ngettext(singular, plural, n)


def tr(message: str) -> str:
    """``message`` (marked with :func:`N_`) in the language in use; an empty one stays empty."""
    return _(message) if message else (message or "")


def tr_legend(legend) -> tuple:
    """A colour key ``((label, colour), ...)`` with its labels in the language in use."""
    return tuple((tr(label), color) for label, color in legend)


def scene_stem(name: str) -> str:
    """The file stem of scene ``name`` in the language in use: ``name`` in English, ``name.<lang>`` else."""
    lang = i18n.language()
    return name if lang == "en" else f"{name}.{lang}"
