"""The language the package speaks to a reader: English, or Czech for the Czech edition.

The exercise checkers' feedback, the theorem ledger's text (titles, reasons, table headings) and the
scenes' labels and alt texts are written in English in the source and translated through gettext
catalogues shipped in the package, one per part: ``quatbook/locale/<lang>/LC_MESSAGES/<domain>.po`` with
its compiled ``.mo`` beside it (the domains are :data:`DOMAINS`).

The language is chosen by :func:`set_language` (the Czech notebooks call ``set_language("cs")`` in their
first cell), or else by the environment variable ``QUATBOOK_LANGUAGE`` (the Czech book build sets it for
its kernels); English otherwise.

Examples
--------
>>> from quatbook import i18n
>>> i18n.set_language("en")
>>> i18n.language()
'en'
>>> i18n.set_language("de")
Traceback (most recent call last):
...
ValueError: Expected language to be one of 'en', 'cs', got 'de'.
"""

from __future__ import annotations

import gettext as _gettext
import os
from functools import lru_cache
from pathlib import Path

__all__ = ["LANGUAGES", "DOMAINS", "LOCALE_DIR", "set_language", "language", "translator", "N_"]

#: the languages the package speaks; English is the source
LANGUAGES = ("en", "cs")
#: one catalogue per part of the package
DOMAINS = ("exercises", "proofs", "scenes")
LOCALE_DIR = Path(__file__).with_name("locale")

_chosen: str | None = None


def set_language(lang: str) -> None:
    """Speak ``lang`` ('en' or 'cs') from now on, whatever ``QUATBOOK_LANGUAGE`` says."""
    global _chosen
    if lang not in LANGUAGES:
        raise ValueError(f"Expected language to be one of {', '.join(map(repr, LANGUAGES))}, got {lang!r}.")
    _chosen = lang


def language() -> str:
    """The language in use: the one set by :func:`set_language`, else ``QUATBOOK_LANGUAGE``, else 'en'."""
    if _chosen is not None:
        return _chosen
    env = os.environ.get("QUATBOOK_LANGUAGE", "en").strip() or "en"
    if env not in LANGUAGES:
        raise ValueError(f"Expected the environment variable QUATBOOK_LANGUAGE to be one of "
                         f"{', '.join(map(repr, LANGUAGES))}, got {env!r}.")
    return env


@lru_cache(maxsize=None)
def _catalogue(domain: str, lang: str) -> _gettext.NullTranslations:
    if lang == "en":
        return _gettext.NullTranslations()
    # a missing catalogue is an error, not a silent fall-back to English
    return _gettext.translation(domain, localedir=LOCALE_DIR, languages=[lang])


def N_(message: str) -> str:
    """Mark ``message`` for the catalogue without translating it (yet): for a module-level table of
    messages, which the code translates with ``_`` where it uses one.

    >>> N_("Correct")
    'Correct'
    """
    return message


def translator(domain: str, lang: str | None = None):
    """The ``_`` of one part of the package: ``_(message)`` is ``message`` in the language in use.

    The language is looked up on every call, so that ``set_language`` takes effect at once; ``lang`` fixes
    it instead (a Sphinx extension speaks the language of the edition it builds, ``app.config.language``).

    >>> _ = translator("exercises")
    >>> _("Correct.") == "Correct." if language() == "en" else True
    True
    """
    if domain not in DOMAINS:
        raise ValueError(f"Expected domain to be one of {', '.join(map(repr, DOMAINS))}, got {domain!r}.")
    if lang is not None and lang not in LANGUAGES:
        raise ValueError(f"Expected lang to be one of {', '.join(map(repr, LANGUAGES))} or None, got {lang!r}.")

    def _(message: str) -> str:
        return _catalogue(domain, lang or language()).gettext(message)

    _.domain = domain
    return _
