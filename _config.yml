# Jupyter Book 1 configuration (jupyter-book>=1.0.4,<2). Build: jupyter-book build .
title: "dualarm: VSC coordinated control of two arms"
author: the dualarm authors
copyright: "2026, the dualarm authors"
logo: ""

# Only the chapters listed in _toc.yml are built; the rest of the tree is excluded explicitly
# too, so that Sphinx does not even walk it (a .venv/ holds thousands of .md files).
only_build_toc_files: true
exclude_patterns:
  - _build
  - _vendor
  - .venv
  - venv
  - .git
  - .ci
  - .jupyter
  - .pytest_cache
  - .hypothesis
  - .ruff_cache
  - "**/.ipynb_checkpoints"
  - "**.egg-info"
  - node_modules
  - src
  - tests
  - tools
  - benchmarks
  - docs
  - README.md
  - CONTRIBUTING.md
  # in _vendor/ (the static folder) but for the browser tests only, not for the book
  - axe-core

execute:
  # From jupyter-cache (_build/.jupyter_cache), keyed on everything a chapter's outputs depend
  # on: its code cells, the library modules it imports, the installed packages and the DUALARM_*
  # switches (tools/chapter_cache.py). A prose edit executes nothing, a library edit executes
  # the chapters that import the edited module; the chapters to execute run two at a time.
  execute_notebooks: cache
  # Per cell, seconds: long enough for a cell that compiles the kernels on a busy machine
  # (with an empty compile cache and the two cores shared, 09_simulation and 11_baselines each
  # spent over 600 s in their first simulating cell), short enough to stop a hung kernel. A
  # failing or timed-out cell is a warning (the traceback lands in _build/html/reports/),
  # which `-W` turns into a failed build.
  timeout: 1800
  raise_on_error: false
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - substitution

bibtex_bibfiles:
  - references.bib

html:
  favicon: book/images/favicon.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  extra_footer: "Reproduces B. Yao, W. B. Gao, S. P. Chan and M. Cheng (1992). Works offline."

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  # tools/vendor_assets.py: a Sphinx extension that vendors MathJax, RequireJS, the ipywidgets
  # manager and the viser client into _vendor/ before the build (no-op when current).
  local_extensions:
    vendor_assets: tools/
    # tools/paper_eqnums.py: an equation labelled eq-13 is numbered (13), the paper's number.
    paper_eqnums: tools/
    # tools/nbclient_wakeup.py: a cell must not stall until its timeout on a missed wake-up.
    nbclient_wakeup: tools/
    # tools/student_edition.py: DUALARM_EDITION=student builds the book without solutions.
    student_edition: tools/
    # tools/quiet_progress.py: DUALARM_PROGRESS=0 for the kernels, so no progress bar in a page.
    quiet_progress: tools/
    # tools/api_autodoc.py: autodoc documents numba kernels as their Python function, and
    # resolves the docstrings' short names (:func:`simulate`) to the documented objects.
    api_autodoc: tools/
    # tools/chapter_cache.py: the cache key of a chapter's execution, and the chapters that
    # need executing run two at a time.
    chapter_cache: tools/
    # tools/book_pages.py: the pages' own stylesheet and script (narrow screens, contrast,
    # accessible names, formulas in search results).
    book_pages: tools/
    # tools/downloads.py: every chapter as a notebook (.ipynb) and the whole source as a zip,
    # written into the HTML book (no network); {dualarm-downloads} lists them on the start page.
    downloads: tools/
    # tools/sidebar_toc.py: the navigation sidebar from the pages' titles, without first
    # copying every page's whole table of contents (the same sidebar, made faster).
    sidebar_toc: tools/
  config:
    # Jupyter Book's default list, minus sphinx_thebe (it injects its configuration twice,
    # a console error) and intersphinx (it would fetch inventories from the network), plus
    # sphinxcontrib.bibtex and the vendoring extension.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      - sphinx_comments
      - sphinxcontrib.bibtex
      # numbered {exercise} and collapsible {solution} blocks (sphinx-exercise)
      - sphinx_exercise
      - vendor_assets
      - paper_eqnums
      - nbclient_wakeup
      - student_edition
      - quiet_progress
      # Theorem, property, assumption, remark and proof blocks (prf:theorem, prf:proof, ...).
      - sphinx_proof
      # The API reference (book/api/): autodoc with numpydoc docstrings, and source links.
      - sphinx.ext.autodoc
      - sphinx.ext.napoleon
      - sphinx.ext.viewcode
      - api_autodoc
      - chapter_cache
      - book_pages
      - downloads
      - sidebar_toc
    # The paper's numbers are in the titles (":nonumber:" on every block), so the title reads
    # "Property 5 (...)" rather than "Property (5 ...)"; see CONTRIBUTING.md.
    proof_title_format: "%t"
    bibtex_reference_style: author_year
    # Not `_static/` at the root: Jupyter Book would inject every .js/.css in it into every
    # page. Everything below lands in _build/html/_static/.
    html_static_path: [_vendor]
    mathjax_path: mathjax/es5/tex-chtml.js
    # In this order: RequireJS, the setup (tools/vendor_assets.py), the manager.
    # Markdown outputs (the API reference) are parsed as MyST, so their labels can be linked.
    nb_render_markdown_format: myst
    nb_ipywidgets_js:
      requirejs/require.js: {}
      widgets-setup.js: {}
      html-manager/dist/embed-amd.js:
        # Where the manager would fetch widget modules it does not bundle: a local path, so
        # that a missing module is a visible 404 on 127.0.0.1, never a request to the network.
        data-jupyter-widgets-cdn: "_static/widgets-cdn-disabled/"
    # tools/vendor_assets.py: greys out and disables the widgets that need a kernel.
    html_js_files: [static-book.js]
    # No module index: the API reference has a page per module, and the index's collapse icons
    # are images without alt text.
    html_domain_indices: false
    html_context:
      default_mode: light
    html_theme_options:
      # One search box per page: the sidebar's (and, on a narrow screen, the header's search
      # button); not a second field in the top bar.
      navbar_persistent: []
      use_download_button: true
      use_fullscreen_button: true
      home_page_in_toc: true
    numfig: true
    # "Figure 9.1" for the book's own figures, so that they are never confused with the
    # paper's "Fig. 3" ... "Fig. 8" that the text cites.
    numfig_format:
      figure: "Figure %s"
      table: "Table %s"
      code-block: "Listing %s"
      section: "Section %s"
    # Equation numbers come from tools/paper_eqnums.py (the paper's), not from the toc.
    math_numfig: false
    math_eqref_format: "({number})"
    suppress_warnings: ["myst.domains"]
    # API reference: numpydoc only, members in source order, no type hints (the Parameters
    # sections give the types; hints would be unresolvable references under -n). Parameter
    # and attribute types stay text: numpy, sympy, matplotlib have no inventory offline.
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    autodoc_member_order: bysource
    autodoc_typehints: "none"
    add_module_names: false
