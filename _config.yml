# Jupyter Book 1.x configuration: a strict build that executes every chapter and fetches nothing.
title: "Rotations in 3D and Quaternions"
author: "The quatbook authors, after the lecture of Zbyněk Šír (MÚ UK)"
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - .venv
  - node_modules
  - src
  - tests
  - benchmarks
  - README.md
  - LICENSE*
  - tools
  - .pytest_cache
  - .hypothesis
  - "_build"
  - "**/.ipynb_checkpoints"

execute:
  execute_notebooks: cache      # `make test` under CI=true removes _build first: CI builds clean
  timeout: 600
  allow_errors: false
  raise_on_error: true          # a failing cell fails the build
  stderr_output: error          # anything written to stderr by a cell is a build error

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution
  myst_heading_anchors: 3

bibtex_bibfiles:
  - book/references.bib

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  thebe: false

# The repository's address is given at build time (make book REPO_URL=https://github.com/OWNER/REPO): it turns
# on the edit-this-page, open-an-issue and repository buttons (book/_ext/quatbook_site.py) and is what the
# launch buttons open. Without it no page links to a repository.
repository:
  url: ""
  path_to_book: ""
  branch: main

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  favicon: book/_static/favicon.svg  # the site's own icon: without one every browser asks /favicon.ico and gets a 404
  extra_footer: "Text CC BY-SA 4.0, code MIT. Every theorem in this book is checked by sympy on every build."

# The PDF editions (make pdf: tools/build_book.py --builder latex, then latexmk). XeLaTeX, not pdfLaTeX: the
# pages and their outputs hold characters that pdfLaTeX's font encodings do not (the checkers' marks, arrows,
# Greek letters in code output) beside the Czech edition's; XeLaTeX takes them from OpenType fonts, and
# polyglossia hyphenates Czech. The class, fonts and preamble: book/_ext/quatbook_latex.py, book/_latex/.
latex:
  latex_engine: xelatex
  use_jupyterbook_latex: true   # its transforms: the parts "Chapters" and "Appendices", the code cells
  latex_documents:
    targetname: quatbook.tex

sphinx:
  recursive_update: true
  local_extensions:
    quatbook_site: book/_ext
    quatbook_latex: book/_ext    # the PDF editions (LaTeX builder only)
  config:
    # The full list, so that what Jupyter Book would add but cannot work offline stays out:
    # sphinx_thebe (loads Thebe from a CDN) and sphinx.ext.intersphinx.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_external_toc
      - sphinx_comments
      - sphinx_design
      - sphinx_book_theme
      - sphinxcontrib.bibtex
      - sphinx_proof
      - sphinx_exercise
      - quatbook.exercises.sphinxext   # the student edition: solutions removed, not collapsed
      - quatbook.proofs.sphinxext      # theorem statements on the page are the ledger's (checked)
      - sphinx.ext.autodoc
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
      - quatbook_site
      - quatbook_latex                 # the PDF editions
    html_static_path: ["book/_static"]
    templates_path: ["book/_templates"]
    html_sidebars:
      # sphinx-book-theme's sidebar, then a link to the index (genindex, built but in no toctree)
      "**": [navbar-logo.html, icon-links.html, search-button-field.html, sbt-sidebar-nav.html,
             quatbook-sidebar-links.html, quatbook-pdf-links.html]
    html_css_files: ["quatbook.css"]
    html_context:
      default_mode: light     # pydata-sphinx-theme logs a console error without it
    html_theme_options:
      # No top navbar: pydata-sphinx-theme 0.17.1 renders one with its own (hidden) sidebar toggle, and its
      # script, like sphinx-book-theme's collapse handler, binds only the first `.primary-toggle` of the page,
      # so the visible toggle of the article header did nothing: the menu did not open on a phone and the
      # sidebar did not collapse on a desktop (pydata-sphinx-theme#2451, sphinx-book-theme#935). Search
      # stays in the article header and the sidebar.
      navbar_start: []
      navbar_center: []
      navbar_end: []
      navbar_persistent: []
      # the theme's buttons (download, full screen, search), then the switch to the same page in the other
      # edition (English at the root, Czech in cs/), seen on a phone as on a desktop
      article_header_end: [article-header-buttons.html, quatbook-language.html]
      # sphinx-book-theme's footer, then the book's version, commit and build date, the index and the changelog
      footer_content_items: [author.html, copyright.html, last-updated.html, extra-footer.html,
                             quatbook-build.html]
    mathjax_path: "mathjax/tex-chtml.js"
    html_show_sourcelink: true
    nb_merge_streams: true
    nb_execution_show_tb: true
    suppress_warnings: []
    bibtex_reference_style: author_year
    autodoc_typehints: none
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
