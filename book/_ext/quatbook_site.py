"""Site tweaks for the book's HTML build (a local Sphinx extension, loaded by ``_config.yml``).

- Every page written as a notebook offers itself for download as ``.ipynb`` (the theme's download menu):
  a clean Jupyter notebook without outputs, written by ``quatbook_notebooks`` (see there).
- No page loads ``fontawesome.js`` (1.5 MB, more than anything else on a page): pydata-sphinx-theme's
  stylesheet already draws the theme's Font Awesome icons with the web font, and the script only serves
  custom icons, which the book does not use. The theme's template imports its macros by a path that
  ``templates_path`` does not override, so the tag is removed from the written pages.
- Citations are marked up as list items: docutils gives them the DPub role ``doc-biblioentry`` inside a
  ``role="list"`` element, which axe-core reports as a critical ARIA violation (a list must hold list items).
- The footer of every page says which book it is: the package version, the commit and the build date
  (``stamp_build``), and links the index and the changelog; ``quatbook-build.json`` at the site's root
  records the same, and the repository address the build was given.
- The Czech edition (``language: cs``, built from ``locale/cs``) is complete or does not build: a paragraph,
  title or caption that the catalogues do not translate (a new or changed English sentence, or a fuzzy entry,
  which Sphinx does not use) is a warning naming the page and the line, so the strict build fails
  (``fail_on_untranslated``). An entry translated by itself (a name such as "SLERP") counts as translated.
- What a code cell prints is not in the catalogues (``OutputsAreNotTranslated``), but its figure's caption and
  its image's alt text, which the cell's metadata gives, are: the package writes it in the
  edition's language itself (the ledger's checks, the checkers' answers: ``quatbook.i18n``), so the Czech
  edition's kernels print Czech.
- The Czech edition's search (``SearchCzech``): Sphinx has no Czech search language and would stem Czech
  words with the English stemmer; Czech words are indexed unstemmed, without Czech stop words, and the
  search page's partial matching finds the declined forms ("kvaternion" finds "kvaternionu").
- Every page has a language switch to the same page in the other edition (``quatbook-language.html``): the
  English site is the root, the Czech edition lives in ``cs/``. ``language_switch`` gives the link.
- The repository buttons (edit this page, open an issue, the repository) appear only when the build is
  given the repository's address (``quatbook_repo_url``: ``make book REPO_URL=...``); without one no page
  links to a repository.
"""

from __future__ import annotations

import datetime
import json
import os
import re
import subprocess
import tomllib
from html import escape
from pathlib import Path

from quatbook_notebooks import is_notebook
from docutils import nodes
from sphinx import addnodes
from sphinx.search import SearchLanguage, languages as search_languages
from sphinx.transforms import SphinxTransform
from sphinx.util import logging

logger = logging.getLogger(__name__)


def add_notebook_download(app, pagename, templatename, context, doctree):
    """Point the theme's ``.ipynb`` download button at a notebook made from the page's source."""
    if doctree is None:
        return
    if is_notebook(Path(app.env.doc2path(pagename))):
        context["ipynb_source"] = f"{pagename}.ipynb"


def fix_citation_roles(app, pagename, templatename, context, doctree):
    body = context.get("body")
    if body and 'role="doc-biblioentry"' in body:
        context["body"] = body.replace('role="doc-biblioentry"', 'role="listitem"')


FONTAWESOME_SCRIPT = re.compile(
    r'[ \t]*<!-- So that users can add custom icons -->\n'
    r'[ \t]*<script defer src="[^"]*_static/scripts/fontawesome\.js[^"]*"></script>\n'
)


def drop_fontawesome_script(app, exception):
    if exception is not None or app.builder.name != "html":
        return
    for page in Path(app.outdir).rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        if "fontawesome.js" in text:
            page.write_text(FONTAWESOME_SCRIPT.sub("", text), encoding="utf-8")


class SearchCzech(SearchLanguage):
    """Sphinx's search for Czech text: words unstemmed, the commonest function words left out."""

    lang = "cs"
    language_name = "Czech"
    js_stemmer_rawcode = None
    js_stemmer_code = """
var Stemmer = function() {
  /* Czech words are indexed unstemmed (quatbook_site.SearchCzech) */
  this.stemWord = function(word) { return word; };
};
"""
    stopwords = set("""
a aby ale ani asi až by být co či další do i jak jako je jeho její jejich jen jenž ještě již jsme jsou
jste k ke kde kdy když která které který kterou mezi mi může na nad ne nebo než není ni o od on ona oni
ono po pod podle pokud pro proto protože před při s se si své svůj ta tak také tam tato te ten tento
tedy tím to tom tomto toto tu tuto tyto u už v ve více však z za ze že
""".split())

    def stem(self, word: str) -> str:
        return word.lower()


class ExerciseTitlesAreTranslated(SphinxTransform):
    """Give each exercise's title ("Warm-up · fresh numbers", the directive's argument) a source, so that the
    gettext builder extracts it and the Locale transform translates it: sphinx-exercise builds the node
    without one, and Sphinx leaves a text element without a source out of the catalogues."""

    default_priority = 10

    def apply(self, **kwargs):
        from sphinx_exercise.nodes import exercise_subtitle

        for subtitle in self.document.findall(exercise_subtitle):
            holder = subtitle.parent.parent if subtitle.parent is not None else None
            if not subtitle.source:
                subtitle.source = self.document["source"]
                subtitle.line = getattr(holder, "line", None) or 1
                subtitle.rawsource = subtitle.rawsource or subtitle.astext()
            if holder is not None:
                holder["quatbook_title"] = (subtitle.rawsource, subtitle.source, subtitle.line)


def extract_exercise_titles(app, doctree, docname):
    """For the gettext builder: sphinx-exercise's post-transform rebuilds each exercise's title without a
    source, after the read-time Locale transform has translated it but before the catalogue is written; a
    paragraph carrying the title (never rendered: the gettext builder writes only catalogues) restores it."""
    if app.builder.name != "gettext":
        return
    carried = []
    for node in doctree.findall(lambda n: isinstance(n, nodes.Element) and "quatbook_title" in n.attributes):
        carried.append((node, *node["quatbook_title"]))
    for holder, text, source, line in carried:
        carrier = nodes.paragraph(text, text)
        carrier.source, carrier.line = source, line
        carrier.uid = ""  # the catalogue skips a node without one (as Sphinx does for its toctrees' captions)
        holder += carrier


class ExerciseRegistryTranslated(SphinxTransform):
    """sphinx-exercise keeps a copy of each exercise, made by the directive before Sphinx's Locale transform
    (20) translated it, and titles each solution from that copy: "Řešení k Cvičení 1.1 (Warm-up)". After the
    translation the copy is made again from the translated exercise (another edition than English only)."""

    default_priority = 30

    def apply(self, **kwargs):
        if (self.config.language or "en") == "en":
            return
        registry = getattr(self.env, "sphinx_exercise_registry", {})
        for node in self.document.findall(nodes.Element):
            label = node.get("label")
            entry = registry.get(label) if label else None
            if entry and entry.get("type") == "exercise" and entry.get("docname") == self.env.docname:
                entry["node"] = node.deepcopy()


def _ancestors_and_self(node, stop):
    while node is not None and node is not stop:
        yield node
        node = node.parent


class OutputsAreNotTranslated(SphinxTransform):
    """Mark every text of a code cell's output untranslatable, before Sphinx's Locale transform (20) and
    before the gettext builder extracts the messages."""

    default_priority = 10

    def apply(self, **kwargs):
        for container in list(self.document.findall(nodes.container)):
            if container.get("nb_element") == "cell_code_output" or "cell_output" in container["classes"]:
                for node in container.findall(nodes.TextElement):
                    # a figure's caption is the book's text (the cell's metadata, ``figure: caption:``)
                    if not any(isinstance(n, nodes.caption) for n in _ancestors_and_self(node, container)):
                        node["translatable"] = False
                if self.app.builder.name == "gettext":
                    self._carry_alt_texts(container)

    def _carry_alt_texts(self, container):
        """An image's alt text given in the cell's metadata (myst-nb's ``image: alt:``) is the book's text, to
        be translated (the Locale transform translates an image's alt when the catalogue has it); but for the
        gettext builder myst-nb keeps a cell's plain-text output instead of its image, so the alt would be
        lost with it: a paragraph beside the output carries it into the catalogue (gettext builds only)."""
        for image in container.findall(nodes.image):
            if image.get("alt"):
                carrier = nodes.paragraph(image["alt"], image["alt"])
                carrier.source, carrier.line = image.source or self.document["source"], image.line or 1
                container.parent.insert(container.parent.index(container) + 1, carrier)


#: the editions: the English one at the site's root, each other one in a folder named by its language
EDITIONS = ("en", "cs")
EDITION_NAMES = {"en": "English", "cs": "Česky"}


def language_switch(language: str, pagename: str) -> list[dict[str, str]]:
    """The links from page ``pagename`` of edition ``language`` to the same page in the other editions.

    Each link is relative to the page (``href``), with the edition's own name for it (``name``).

    >>> language_switch("en", "book/euler")
    [{'language': 'cs', 'name': 'Česky', 'href': '../cs/book/euler.html'}]
    >>> language_switch("cs", "genindex")
    [{'language': 'en', 'name': 'English', 'href': '../genindex.html'}]
    """
    if language not in EDITIONS:
        raise ValueError(f"Expected language to be one of {EDITIONS}, got {language!r}.")
    depth = pagename.count("/") + (0 if language == "en" else 1)
    to_site = "../" * depth
    links = []
    for other in EDITIONS:
        if other == language:
            continue
        folder = "" if other == "en" else f"{other}/"
        links.append({"language": other, "name": EDITION_NAMES[other], "href": f"{to_site}{folder}{pagename}.html"})
    return links


def add_language_switch(app, pagename, templatename, context, doctree):
    context["quatbook_language_switch"] = language_switch(app.config.language or "en", pagename)


CHOOSER = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title} · {title_cs}</title>
<link rel="icon" href="_static/favicon.svg" type="image/svg+xml">
<link rel="alternate" hreflang="en" href="{root}.html">
<link rel="alternate" hreflang="cs" href="cs/{root}.html">
<style>
  body {{ font-family: system-ui, sans-serif; margin: 0; color: #222; background: #fff; }}
  main {{ max-width: 40rem; margin: 0 auto; padding: 3rem 1.25rem; }}
  h1 {{ font-size: 1.6rem; margin: 0 0 0.25rem; }}
  p.cs-title {{ font-size: 1.25rem; margin: 0 0 2rem; color: #333; }}
  ul {{ list-style: none; padding: 0; display: flex; flex-wrap: wrap; gap: 1rem; }}
  a.edition {{ display: block; min-width: 15rem; padding: 1rem 1.25rem; border: 2px solid #0a58ca;
              border-radius: 0.5rem; color: #0a3d8f; text-decoration: none; }}
  a.edition:hover, a.edition:focus {{ background: #eef4ff; }}
  a.edition strong {{ display: block; font-size: 1.15rem; }}
</style>
</head>
<body>
<main>
<h1>{title}</h1>
<p class="cs-title" lang="cs">{title_cs}</p>
<ul>
<li><a class="edition" href="{root}.html" hreflang="en"><strong>English</strong>
  The book in English</a></li>
<li lang="cs"><a class="edition" href="cs/{root}.html" hreflang="cs"><strong>Česky</strong>
  Kniha v češtině</a></li>
</ul>
</main>
</body>
</html>
"""

#: the book's title in the Czech edition (the lecture's own)
TITLE_CS = "Rotace ve 3D a kvaterniony"


def write_edition_chooser(app, exception):
    """The site's root page (the English build's ``index.html``): the reader chooses an edition."""
    if exception is not None or app.builder.name != "html" or (app.config.language or "en") != "en":
        return
    root = app.config.root_doc
    page = CHOOSER.format(title=escape(app.config.html_title or app.config.project), title_cs=TITLE_CS, root=root)
    Path(app.outdir, "index.html").write_text(page, encoding="utf-8")


def _catalogue(app, docname) -> dict[str, str]:
    """The translated entries of ``docname``'s catalogue in the edition being built: {English: translation}."""
    cache = app.env.__dict__.setdefault("_quatbook_catalogues", {})
    if docname not in cache:
        from babel.messages.pofile import read_po

        entries = {}
        for locale_dir in app.config.locale_dirs:
            po = Path(app.srcdir, locale_dir, app.config.language, "LC_MESSAGES", f"{docname}.po")
            if po.is_file():
                with po.open("rb") as handle:
                    entries |= {m.id: m.string for m in read_po(handle) if m.id and m.string and not m.fuzzy}
        cache[docname] = entries
    return cache[docname]


def translate_toc_captions(app, doctree):
    """The captions of the table of contents ("Chapters", "Appendices") in the edition's language:
    sphinx-external-toc inserts the toctrees after Sphinx's Locale transform has run, so they come out in
    English. Before the environment collects them (priority 400 < 500), each caption is looked up in its
    page's catalogue, where the gettext builder put it."""
    if (app.config.language or "en") == "en":
        return
    entries = _catalogue(app, app.env.docname)
    for toctree in doctree.findall(addnodes.toctree):
        caption = toctree.get("caption")
        if caption and entries.get(caption):
            toctree["caption"] = entries[caption]


def _identical_entries(app, docname) -> set[str]:
    """The msgids of ``docname``'s catalogue whose translation is the English itself (names, formulas)."""
    cache = app.env.__dict__.setdefault("_quatbook_identical", {})
    if docname not in cache:
        from babel.messages.pofile import read_po

        found = set()
        for locale_dir in app.config.locale_dirs:
            po = Path(app.srcdir, locale_dir, app.config.language, "LC_MESSAGES", f"{docname}.po")
            if po.is_file():
                with po.open("rb") as handle:
                    found |= {m.id for m in read_po(handle) if m.id and m.string == m.id and not m.fuzzy}
        cache[docname] = found
    return cache[docname]


def _sphinx_words() -> set[str]:
    """What Sphinx and the extensions write in the edition's language themselves ("Parametry", "Vrací" of the
    API reference's field lists): not English left untranslated."""
    from sphinx.locale import translators

    words = set()
    for translator in translators.values():
        while translator is not None:  # a catalogue and the ones it falls back to (Sphinx's, the project's)
            words |= {text for text in getattr(translator, "_catalog", {}).values() if isinstance(text, str)}
            translator = getattr(translator, "_fallback", None)
    return words


def fail_on_untranslated(app, doctree, docname):
    """A warning for every node of a translated edition that its catalogue left in English."""
    if (app.config.language or "en") == "en" or not app.config.translation_progress_classes:
        return
    if app.builder.name != "html":
        # the HTML build checks each page; the LaTeX builder resolves the whole book as one doctree (named
        # after the root page), whose texts the root page's catalogue cannot tell apart
        return
    from sphinx.util.nodes import extract_messages

    # a text that is already a translation (an image's alt text, which Sphinx translates without marking it)
    identical = _identical_entries(app, docname) | _sphinx_words() | set(_catalogue(app, docname).values())
    for node, message in extract_messages(doctree):
        if "untranslated" in node.get("classes", []) and message not in identical:
            short = message if len(message) < 70 else message[:67] + "..."
            logger.warning(f"not translated into {app.config.language!r} (a new or changed English text, or a "
                           f"fuzzy entry: run `make catalogues` and translate it): {short!r}", location=node)


def set_repository_buttons(app, config):
    """Edit-this-page, open-an-issue and repository buttons when a repository address is given, else none."""
    theme = config.html_theme_options
    url = config.quatbook_repo_url.rstrip("/")
    theme["repository_url"] = url
    for button in ("use_edit_page_button", "use_issues_button", "use_repository_button"):
        theme[button] = bool(url)


def build_info(root: Path, now: datetime.datetime | None = None) -> dict[str, str]:
    """The book's version (pyproject.toml), its commit (``git``; empty outside a clone) and the build date.

    The date is SOURCE_DATE_EPOCH's when that is set (a reproducible build), else today's (UTC).

    >>> info = build_info(Path("/nonexistent"), datetime.datetime(2026, 12, 15, tzinfo=datetime.timezone.utc))
    >>> info["version"], info["commit"], info["date"]
    ('', '', '2026-12-15')
    """
    pyproject = root / "pyproject.toml"
    version = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]["version"] if pyproject.is_file() else ""
    commit, modified = "", False
    if (root / ".git").exists():
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True)
        if head.returncode == 0:
            commit = head.stdout.strip()
            diff = subprocess.run(["git", "-C", str(root), "diff", "--quiet", "HEAD", "--"], capture_output=True)
            modified = diff.returncode != 0
    if now is None:
        epoch = os.environ.get("SOURCE_DATE_EPOCH")
        now = (datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch
               else datetime.datetime.now(datetime.timezone.utc))
    return {"version": version, "commit": commit, "modified": "yes" if modified else "", "date": now.strftime("%Y-%m-%d")}


#: the footer's words in each edition
BUILD_WORDS = {
    "en": {"Version": "Version", "commit": "commit", "with local changes": "with local changes", "built": "built",
           "Index": "Index", "Changelog": "Changelog"},
    "cs": {"Version": "Verze", "commit": "commit", "with local changes": "s místními změnami", "built": "sestaveno",
           "Index": "Rejstřík", "Changelog": "Přehled změn"},
}


def build_line(info: dict[str, str], repo_url: str, to_root: str, language: str = "en") -> str:
    """The footer's line: ``Version 0.1.0 · commit 1a2b3c4 · built 2026-12-15 · Index · Changelog``.

    The commit links to the repository (``repo_url``) unless the tree had local changes; ``to_root`` is the
    page's relative path to the site's root.

    >>> build_line({"version": "0.1.0", "commit": "1a2b3c4d5e", "modified": "", "date": "2026-12-15"}, "", "../")
    ... # doctest: +NORMALIZE_WHITESPACE
    'Version 0.1.0 · commit <code data-commit="1a2b3c4d5e">1a2b3c4</code> · built
     <time datetime="2026-12-15">2026-12-15</time> · <a href="../genindex.html">Index</a>
     · <a href="../book/changelog.html">Changelog</a>'
    """
    words = BUILD_WORDS[language]
    parts = [f"{words['Version']} {escape(info['version'])}"] if info["version"] else []
    if info["commit"]:
        short = escape(info["commit"][:7])
        code = f'<code data-commit="{escape(info["commit"])}">{short}</code>'
        if repo_url and not info["modified"]:
            code = f'<a href="{escape(repo_url)}/commit/{escape(info["commit"])}">{code}</a>'
        parts.append(f"{words['commit']} {code}" + (f" {words['with local changes']}" if info["modified"] else ""))
    parts.append(f'{words["built"]} <time datetime="{info["date"]}">{info["date"]}</time>')
    parts.append(f'<a href="{to_root}genindex.html">{words["Index"]}</a>')
    parts.append(f'<a href="{to_root}book/changelog.html">{words["Changelog"]}</a>')
    return " · ".join(parts)


BUILD_LINE = re.compile(r'<p class="quatbook-build">.*?</p>', re.S)


def stamp_build(app, exception):
    """Write the build line into the footer of every page (also those an incremental build left alone)."""
    if exception is not None or app.builder.name != "html":
        return
    info = build_info(Path(app.confdir))
    outdir = Path(app.outdir)
    record = dict(info, repo_url=app.config.quatbook_repo_url.rstrip("/"))
    (outdir / "quatbook-build.json").write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    for page in outdir.rglob("*.html"):
        rel = page.relative_to(outdir)
        if rel.parts[0] in ("_static", "_sources", "_images", *EDITIONS):
            continue  # (another edition's pages are stamped by its own build)
        text = page.read_text(encoding="utf-8")
        if 'class="quatbook-build"' not in text:
            continue
        to_root = "../" * (len(rel.parts) - 1)
        line = build_line(info, app.config.quatbook_repo_url.rstrip("/"), to_root, app.config.language or "en")
        page.write_text(BUILD_LINE.sub(f'<p class="quatbook-build">{line}</p>', text), encoding="utf-8")


#: sphinx-design's assets, which Jupyter Book adds to every page; no page of the book uses its directives
DESIGN_ASSETS = ("sphinx-design.min.css", "design-tabs.js")
_DESIGN_CLASS = re.compile(r'class="[^"]*\bsd-')


def drop_unused_design_assets(app, pagename, templatename, context, doctree):
    """Leave sphinx-design's stylesheet (55 KB) and script out of a page that uses none of its classes."""
    if _DESIGN_CLASS.search(context.get("body") or ""):
        return

    def used(asset):
        return not str(getattr(asset, "filename", asset)).endswith(DESIGN_ASSETS)

    for key in ("css_files", "script_files"):
        if key in context:
            context[key] = [asset for asset in context[key] if used(asset)]


def setup(app):
    app.setup_extension("quatbook_notebooks")
    app.add_config_value("quatbook_repo_url", "", "html")
    app.connect("config-inited", set_repository_buttons)
    search_languages.setdefault("cs", SearchCzech)
    app.add_transform(OutputsAreNotTranslated)
    app.add_transform(ExerciseTitlesAreTranslated)
    app.add_transform(ExerciseRegistryTranslated)
    app.connect("doctree-resolved", extract_exercise_titles)
    app.connect("doctree-read", translate_toc_captions, priority=400)
    app.connect("html-page-context", add_language_switch)
    app.connect("doctree-resolved", fail_on_untranslated)
    app.connect("build-finished", stamp_build)
    app.connect("build-finished", write_edition_chooser, priority=400)  # before sphinx-external-toc's redirect
    app.connect("html-page-context", add_notebook_download, priority=400)
    app.connect("html-page-context", fix_citation_roles, priority=900)
    app.connect("build-finished", drop_fontawesome_script)
    app.connect("html-page-context", drop_unused_design_assets)
    return {"parallel_read_safe": True, "parallel_write_safe": False}
