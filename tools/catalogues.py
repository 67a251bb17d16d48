"""The Czech edition's translation catalogues: extract, update, check.

The English MyST pages are the source. Sphinx's gettext builder writes one template (``.pot``) per page;
sphinx-intl merges each into ``locale/cs/LC_MESSAGES/<page>.po``, where a changed English paragraph becomes
a *fuzzy* entry (its old translation kept, marked for review) and a new one an *untranslated* entry.

The package's own messages (the checkers' feedback, the ledger's text, the scenes' labels: quatbook.i18n)
have one catalogue per part, ``src/quatbook/locale/cs/LC_MESSAGES/<domain>.po`` with its compiled ``.mo``
beside it; their English is the ``_("...")`` / ``N_("...")`` / ``ngettext(...)`` strings of
``src/quatbook/<domain>/``.

Usage::

    python tools/catalogues.py update            # gettext build, then sphinx-intl update (make catalogues)
    python tools/catalogues.py check [PO ...]    # every entry translated, none fuzzy, the markup kept
    python tools/catalogues.py package-update DOMAIN    # extract the package's strings, merge into its .po
    python tools/catalogues.py package-compile DOMAIN   # check the .po, then write its .mo
    python tools/catalogues.py package-check DOMAIN     # complete, markup and fields kept, .mo up to date

``check`` (also run by the tests) fails on an entry that is untranslated or fuzzy, and on one whose
translation does not keep its English's formulas, cross-references, citations and links: the Czech page
must show exactly the formulas that were checked on the English one. It prints one line per problem,
naming the file, the line and what is wrong.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LOCALE = ROOT / "locale"
LANGUAGES = ("cs",)

#: display math first, then inline math; a backslash-escaped dollar is not a delimiter
MATH = re.compile(r"(?<!\\)\$\$.+?(?<!\\)\$\$|(?<!\\)\$.+?(?<!\\)\$", re.S)
#: MyST roles whose target must stay the same: {prf:ref}`label`, {ref}`text <label>`, {cite}`key`, ...
ROLE = re.compile(r"\{(prf:ref|ref|numref|eq|cite|cite:p|cite:t|doc|download|glue|glue:text|glue:md|"
                  r"glue:math|py:func|py:class|py:mod|func|class|mod|meth|data|attr|exc|obj|math)\}`([^`]*)`")
#: the same roles written the reStructuredText way, as the API reference's docstrings do (a page is MyST, so
#: its translation writes them the MyST way: ``:func:`slerp` `` becomes ``{func}`slerp` ``)
REST_ROLE = re.compile(r"(?<![\w`]):(?:py:)?(func|class|mod|meth|data|attr|exc|obj|math|ref|doc):`([^`]+)`")
#: a line that MyST reads as the start of a list, a heading or a quote, not as text
BLOCK_START = re.compile(r"^(\d+[.)](\s|$)|[-+*]\s|#{1,6}\s|>)")
LINK = re.compile(r"\]\(([^)\s]+)\)")
LITERAL = re.compile(r"(?<!`)``?(?!`)([^`]+?)``?(?!`)")


def _target(text: str) -> str:
    """The target of a role's content: ``text <target>`` or just ``target``."""
    match = re.search(r"<([^<>]+)>\s*$", text)
    return (match.group(1) if match else text).strip()


def markup(text: str) -> Counter:
    """What a translation must keep of ``text``: its formulas, its roles' targets and its links.

    >>> sorted(markup(r"Let $q$ be as in {prf:ref}`thm-x` ([the docs](api.md)).").elements())
    [('link', 'api.md'), ('math', '$q$'), ('prf:ref', 'thm-x')]
    >>> markup(r"{ref}`the chapter <ch-euler>`") == markup(r"{ref}`kapitola <ch-euler>`")
    True
    """
    keep: Counter = Counter()
    for piece in MATH.findall(text):
        keep["math", re.sub(r"\s+", " ", piece)] += 1
    without_math = MATH.sub(" ", text)
    for role, content in ROLE.findall(without_math) + REST_ROLE.findall(without_math):
        role = role.removeprefix("py:")
        if role.startswith("glue"):
            # {glue:text}`key`, or `page.md::key:s` from a translation (a translated paragraph is parsed apart
            # from its page, so it pastes the page's value by reference; `:s` is the format myst-nb then needs)
            content = content.split("::")[-1].removesuffix(":s")
        keep[role, _target(content) if role != "cite" else content.strip()] += 1
    for url in LINK.findall(without_math):
        keep["link", url] += 1
    return keep


#: a ``str.format`` field of a package message (``{name}``, ``{angle:.3g}``, ``{value!r}``) or a TeX group:
#: either way the translation must keep it as it is
FIELD = re.compile(r"(?<!\{)\{[^{}]*\}(?!\})")


def fields(text: str) -> Counter:
    """The braced pieces of ``text`` that a translation of a package message must keep.

    >>> sorted(fields("Step {step} of {count} has the residual {residual!r}.").elements())
    ['{count}', '{residual!r}', '{step}']
    >>> fields("Krok {step} z {count}") == fields("Step {step} of {count}")
    True
    """
    return Counter(FIELD.findall(text))


def problems(po: Path, fields_kept: bool = False) -> list[str]:
    """Every problem of one catalogue, as ``file:line: what``.

    ``fields_kept`` (the package's catalogues) also asks every translation to keep its English's
    ``str.format`` fields, which the code fills in by name.
    """
    from babel.messages.pofile import read_po

    with po.open("rb") as handle:
        catalog = read_po(handle)
    where = po.relative_to(ROOT) if po.is_relative_to(ROOT) else po
    found = []
    for message in catalog:
        if not message.id:
            continue
        line = message.lineno or 0
        english = message.id if isinstance(message.id, str) else message.id[0]
        czech = message.string if isinstance(message.string, str) else (message.string or [""])[0]
        short = english if len(english) < 60 else english[:57] + "..."
        if len(re.findall(r"(?<!\\)\$", english)) % 2:
            found.append(f"{where}:{line}: the English has an unpaired $: its page splits a formula (a line "
                         f"inside it that starts with '+ ' or '- ' becomes a list item): {short!r}")
        if not czech:
            found.append(f"{where}:{line}: untranslated: {short!r}")
            continue
        # (an English title "1. Scalar first" comes from a heading, and its translation is parsed as a
        # paragraph, so a numbered line always needs its escape)
        block = next((l for l in czech.splitlines() if BLOCK_START.match(l)), None)
        if block is not None and (re.match(r"\d+[.)]", block)
                                  or not any(BLOCK_START.match(l) for l in english.splitlines())):
            found.append(f"{where}:{line}: a line of the translation starts a list, heading or quote in MyST "
                         f"(escape it, e.g. '16\\. října'): {block[:40]!r}")
        if message.fuzzy:
            found.append(f"{where}:{line}: fuzzy (the English changed; update the translation, then remove "
                         f"the fuzzy flag): {short!r}")
        want, got = markup(english), markup(czech)
        if want != got:
            lost = sorted((want - got).elements())
            added = sorted((got - want).elements())
            detail = "; ".join(filter(None, [f"missing {lost}" if lost else "",
                                             f"not in the English {added}" if added else ""]))
            found.append(f"{where}:{line}: the translation changes the formulas, references or links: "
                         f"{detail} (in {short!r})")
        if fields_kept:
            plural = [message.id] if isinstance(message.id, str) else list(message.id)
            forms = [message.string] if isinstance(message.string, str) else list(message.string)
            want = fields(plural[-1])
            for form in forms:
                if form and fields(form) != want:
                    lost = sorted((want - fields(form)).elements())
                    added = sorted((fields(form) - want).elements())
                    detail = "; ".join(filter(None, [f"missing {lost}" if lost else "",
                                                     f"not in the English {added}" if added else ""]))
                    found.append(f"{where}:{line}: the translation changes the fields the code fills in: "
                                 f"{detail} (in {short!r})")
                    break
    for message in catalog.obsolete.values():
        found.append(f"{where}:{message.lineno or 0}: obsolete entry (its English is gone): delete it")
    return found


def catalogues(language: str = "cs") -> list[Path]:
    return sorted((LOCALE / language / "LC_MESSAGES").rglob("*.po"))


def update(language: str = "cs") -> int:
    """Write the templates with Sphinx's gettext builder and merge them into the catalogues."""
    build = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--builder", "gettext"],
                           cwd=ROOT)
    if build.returncode:
        return build.returncode
    merged = subprocess.run([sys.executable, "-m", "sphinx_intl", "update", "-p", str(ROOT / "_build" / "gettext"),
                             "-l", language, "-d", str(LOCALE)], cwd=ROOT)
    if merged.returncode:
        return merged.returncode
    drop_obsolete(language)
    return 0


def drop_obsolete(language: str = "cs") -> None:
    """Delete the entries whose English is gone (sphinx-intl keeps them commented out): git keeps them."""
    from babel.messages.pofile import read_po, write_po

    for po in catalogues(language):
        with po.open("rb") as handle:
            catalog = read_po(handle)
        if catalog.obsolete:
            catalog.obsolete.clear()
            with po.open("wb") as handle:
                write_po(handle, catalog, width=76)


PACKAGE = ROOT / "src" / "quatbook"
PACKAGE_LOCALE = PACKAGE / "locale"
#: what marks a package message for translation (quatbook.i18n): ``_`` translates, ``N_`` only marks
#: a string translated later, ``ngettext(singular, plural, n)`` chooses the plural form
PACKAGE_KEYWORDS = {"_": None, "N_": None, "ngettext": (1, 2)}


def package_catalogue(domain: str, language: str = "cs") -> Path:
    """The ``.po`` of one part of the package (quatbook.i18n.DOMAINS)."""
    domains = ("exercises", "proofs", "scenes")
    if domain not in domains:
        raise ValueError(f"Expected domain to be one of {', '.join(map(repr, domains))}, got {domain!r}.")
    return PACKAGE_LOCALE / language / "LC_MESSAGES" / f"{domain}.po"


def package_template(domain: str):
    """The English messages of ``src/quatbook/<domain>/`` as a babel Catalog (the template)."""
    from babel.messages.catalog import Catalog
    from babel.messages.extract import extract_from_dir

    source = PACKAGE / domain
    template = Catalog(project="quatbook", domain=domain, charset="utf-8")
    for filename, lineno, message, comments, context in extract_from_dir(
            source, method_map=[("**.py", "python")], keywords=PACKAGE_KEYWORDS,
            comment_tags=("Translators:",), strip_comment_tags=True):
        template.add(message, None, [(f"{domain}/{filename}", lineno)], auto_comments=comments,
                     context=context)
    return template


def _read(po: Path):
    from babel.messages.pofile import read_po

    with po.open("rb") as handle:
        return read_po(handle)


def _po_bytes(catalog) -> bytes:
    from io import BytesIO

    from babel.messages.pofile import write_po

    out = BytesIO()
    # no line numbers: an edit above a message does not rewrite the catalogue
    write_po(out, catalog, width=110, include_lineno=False, sort_output=True)
    return out.getvalue()


def mo_bytes(po: Path) -> bytes:
    """The ``.mo`` compiled from ``po`` in memory (what ``package-compile`` writes; the tests compare)."""
    from io import BytesIO

    from babel.messages.mofile import write_mo

    out = BytesIO()
    write_mo(out, _read(po), use_fuzzy=False)
    return out.getvalue()


def package_update(domain: str, language: str = "cs") -> int:
    """Merge the source's English messages into the domain's catalogue: a new message is untranslated,
    a changed one fuzzy (its old translation kept for review), a removed one obsolete (``check`` fails on
    all three)."""
    from babel.messages.catalog import Catalog

    po = package_catalogue(domain, language)
    template = package_template(domain)
    if po.exists():
        catalog = _read(po)
        template.creation_date = catalog.creation_date
        catalog.update(template, update_creation_date=False)
    else:
        catalog = Catalog(locale=language, domain=domain, project="quatbook", charset="utf-8",
                          creation_date=template.creation_date)
        catalog.update(template, update_creation_date=False)
        po.parent.mkdir(parents=True, exist_ok=True)
    catalog.fuzzy = False
    catalog.header_comment = (f"# The {language} translation of quatbook's {domain} messages (quatbook.i18n).\n"
                              f"# Written by tools/catalogues.py package-update {domain}: translate here, then\n"
                              f"# run package-compile {domain} and commit the .po and the .mo together.")
    catalog.last_translator = "quatbook"
    catalog.language_team = "Czech"
    catalog.msgid_bugs_address = ""
    po.write_bytes(_po_bytes(catalog))
    untranslated = sum(1 for m in catalog if m.id and not m.string)
    fuzzy = sum(1 for m in catalog if m.id and m.fuzzy)
    print(f"{po.relative_to(ROOT)}: {sum(1 for m in catalog if m.id)} messages, {untranslated} untranslated, "
          f"{fuzzy} fuzzy, {len(catalog.obsolete)} obsolete")
    return 0


def package_problems(domain: str, language: str = "cs") -> list[str]:
    """What is wrong with one domain's catalogue: ``problems`` (with the fields kept), a message of the
    source missing from it or one it has that the source no longer has, and a ``.mo`` not compiled from it."""
    po = package_catalogue(domain, language)
    where = po.relative_to(ROOT)
    if not po.exists():
        return [f"{where}: missing (run: python tools/catalogues.py package-update {domain})"]
    found = problems(po, fields_kept=True)
    have = {(m.id if isinstance(m.id, str) else m.id[0], m.context) for m in _read(po) if m.id}
    want = {(m.id if isinstance(m.id, str) else m.id[0], m.context) for m in package_template(domain) if m.id}
    found += [f"{where}: not in the catalogue (run package-update): {msg!r}" for msg, _ in sorted(want - have)]
    found += [f"{where}: no longer in the source (run package-update): {msg!r}" for msg, _ in sorted(have - want)]
    mo = po.with_suffix(".mo")
    if not mo.exists() or mo.read_bytes() != mo_bytes(po):
        found.append(f"{mo.relative_to(ROOT)}: not compiled from {po.name} (run package-compile {domain})")
    return found


def package_compile(domain: str, language: str = "cs") -> int:
    """Write the domain's ``.mo`` from its ``.po`` (a fuzzy entry is left out, so it reads as English)."""
    po = package_catalogue(domain, language)
    found = problems(po, fields_kept=True)
    po.with_suffix(".mo").write_bytes(mo_bytes(po))
    print("\n".join(found) if found else f"{po.with_suffix('.mo').relative_to(ROOT)}: compiled, "
          f"every entry translated, none fuzzy.")
    return 1 if found else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("update", help="extract the English messages and merge them into the catalogues")
    check = sub.add_parser("check", help="fail on an untranslated or fuzzy entry, or changed markup")
    check.add_argument("po", nargs="*", type=Path, help="catalogues to check (default: all of locale/cs)")
    for name, what in [("package-update", "extract a part of the package's messages into its catalogue"),
                       ("package-compile", "write the .mo of a part of the package from its .po"),
                       ("package-check", "fail on a package catalogue that is incomplete or not compiled")]:
        sub.add_parser(name, help=what).add_argument("domain", choices=("exercises", "proofs", "scenes"))
    args = parser.parse_args(argv)
    if args.command == "update":
        return update()
    if args.command == "package-update":
        return package_update(args.domain)
    if args.command == "package-compile":
        return package_compile(args.domain)
    if args.command == "package-check":
        found = package_problems(args.domain)
        print("\n".join(found) if found else f"{args.domain}: complete, fields kept, .mo up to date.")
        return 1 if found else 0
    files = [p.resolve() for p in args.po] or catalogues()
    found = [problem for po in files for problem in problems(po)]
    print("\n".join(found) if found else f"{len(files)} catalogues: every entry translated, none fuzzy.")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
