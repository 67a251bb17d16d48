"""The Czech edition's translation catalogues: extract, update, check.

The English MyST pages are the source. Sphinx's gettext builder writes one template (``.pot``) per page;
sphinx-intl merges each into ``locale/cs/LC_MESSAGES/<page>.po``, where a changed English paragraph becomes
a *fuzzy* entry (its old translation kept, marked for review) and a new one an *untranslated* entry.

Usage::

    python tools/catalogues.py update            # gettext build, then sphinx-intl update (make catalogues)
    python tools/catalogues.py check [PO ...]    # every entry translated, none fuzzy, the markup kept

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
                  r"glue:math|py:func|py:class|py:mod|func|class|mod)\}`([^`]*)`")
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
    for role, content in ROLE.findall(without_math):
        keep[role, _target(content) if role != "cite" else content.strip()] += 1
    for url in LINK.findall(without_math):
        keep["link", url] += 1
    return keep


def problems(po: Path) -> list[str]:
    """Every problem of one catalogue, as ``file:line: what``."""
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
        if not czech:
            found.append(f"{where}:{line}: untranslated: {short!r}")
            continue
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
    return subprocess.run([sys.executable, "-m", "sphinx_intl", "update", "-p", str(ROOT / "_build" / "gettext"),
                           "-l", language, "-d", str(LOCALE)], cwd=ROOT).returncode


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("update", help="extract the English messages and merge them into the catalogues")
    check = sub.add_parser("check", help="fail on an untranslated or fuzzy entry, or changed markup")
    check.add_argument("po", nargs="*", type=Path, help="catalogues to check (default: all of locale/cs)")
    args = parser.parse_args(argv)
    if args.command == "update":
        return update()
    files = [p.resolve() for p in args.po] or catalogues()
    found = [problem for po in files for problem in problems(po)]
    print("\n".join(found) if found else f"{len(files)} catalogues: every entry translated, none fuzzy.")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
