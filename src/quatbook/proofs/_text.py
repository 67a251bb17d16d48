"""The ledger's words in the language in use (:mod:`quatbook.i18n`, domain ``"proofs"``).

The claims keep their English text (titles, reasons, twin descriptions, limits): the ledger checks
the math of a reason on it (:mod:`quatbook.proofs.reasons`). Each such literal is marked with
:func:`N_` where it is written, so that it is extracted into the catalogue, and translated by
:func:`tr` where it is shown (:mod:`quatbook.proofs._render`); a Czech reason keeps exactly the
``$...$`` pieces of its English (a test checks it), so what is shown is what was checked.

Examples
--------
>>> from quatbook import i18n
>>> i18n.set_language("en")
>>> tr(N_("Gimbal lock"))
'Gimbal lock'
>>> tr("")
''
"""

from __future__ import annotations

from quatbook import i18n
from quatbook.i18n import translator

__all__ = ["_", "N_", "ngettext", "tr", "Message", "method_name", "kind_name"]

DOMAIN = "proofs"
_ = translator(DOMAIN)


def ngettext(singular: str, plural: str, n: int) -> str:
    """The form of a message for the number ``n`` (Czech has three: 1, 2-4, 5 and more).

    >>> i18n.set_language("en")
    >>> ngettext("{n} step", "{n} steps", 2).format(n=2)
    '2 steps'
    """
    from quatbook.i18n import _catalogue, language

    return _catalogue(DOMAIN, language()).ngettext(singular, plural, n)


class Message(str):
    """An English text made from a template marked for the catalogue and its fields, translated whole.

    It is the English text (a ``str``), so the ledger checks and compares it as before; :func:`tr`
    translates the template and fills in the fields, each field that is itself a :class:`Message`
    (or a marked literal wrapped in one) translated too, any other field as it is.

    >>> m = Message(N_("{reason} [{method}]"), reason=Message("associativity"), method="expand")
    >>> m, tr(m)
    ('associativity [expand]', 'associativity [expand]')
    """

    def __new__(cls, template: str, **fields):
        self = super().__new__(cls, template.format(**fields) if fields else template)
        self.template = template
        self.fields = fields
        return self


def N_(message: str) -> str:
    """Mark ``message`` for the catalogue and return it unchanged (translated where shown, by :func:`tr`)."""
    return message


def tr(message) -> str:
    """``message`` (marked with :func:`N_`, or a computed English text) in the language in use.

    An empty message stays empty (gettext would answer it with the catalogue's header); a text the
    catalogue does not have is shown as it is.
    """
    if not message:
        return message or ""
    if isinstance(message, Message):
        if not message.fields:
            return _(message.template)
        fields = {k: tr(v) if isinstance(v, Message) else v for k, v in message.fields.items()}
        return _(message.template).format(**fields)
    return _(message)


#: the decision procedures and the kinds of check, as the tables and badges name them
_NAMES = {
    "expand": N_("expand"),
    "trig substitution": N_("trig substitution"),
    "Groebner": N_("Groebner"),
    "trigsimp": N_("trigsimp"),
    "nonzero": N_("nonzero"),
    "rewriting": N_("rewriting"),
    "inequality": N_("inequality"),
    "sum of squares": N_("sum of squares"),
    "prose": N_("prose"),
    "matrix entrywise": N_("matrix entrywise"),
    "polynomial identity": N_("polynomial identity"),
    "identity under stated hypotheses": N_("identity under stated hypotheses"),
    "trig identity": N_("trig identity"),
    "decided inequality": N_("decided inequality"),
    "argued in prose": N_("argued in prose"),
}


def method_name(method: str) -> str:
    """A decision procedure's name (:data:`quatbook.proofs.METHODS`) in the language in use.

    >>> i18n.set_language("en")
    >>> method_name("trig substitution")
    'trig substitution'
    """
    return tr(_NAMES.get(method, method))


def kind_name(kind: str) -> str:
    """A kind of check (a badge's, :data:`quatbook.proofs._render.KINDS`; several joined by " + ")."""
    return " + ".join(tr(_NAMES.get(k, k)) for k in kind.split(" + "))
