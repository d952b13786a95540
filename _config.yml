# Jupyter Book 1 configuration (the book's root is the repository root).
title: "pendulab: a servo-pendulum and a cart-pole, recomputed"
author: "pendulab contributors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "pendulab/*", "data/*", "node_modules/*", ".ci/*", "README.md", "book/_ext/*", "**.ipynb_checkpoints"]

execute:
  execute_notebooks: force
  timeout: 120
  allow_errors: false
  exclude_patterns: []

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  # Jupyter Book 1 does not pass this key to the theme; html_theme_options below does.
  use_download_button: true
  use_multitoc_numbering: true

launch_buttons:
  notebook_interface: none
  binderhub_url: ""
  colab_url: ""
  thebe: false

latex:
  latex_documents:
    targetname: pendulab.tex

sphinx:
  # Exercises and their collapsible solutions: {exercise} and {solution} directives (issue 11).
  extra_extensions:
    - sphinx_exercise
  # Merge sphinx.config into Jupyter Book's defaults (html_theme_options keeps its other keys).
  recursive_update: true
  # book/_ext/pendulab_bibstyle.py: the author-year bibliography style "pendulab".
  local_extensions:
    pendulab_bibstyle: book/_ext
    # book/_ext/pendulab_offline.py: switches sphinx-thebe off (its unpkg.com script ref, issue 11).
    pendulab_offline: book/_ext
  config:
    # Each page's download button gives its source: the chapter notebook, with its outputs.
    html_theme_options:
      use_download_button: true
      # One search field (the sidebar's; the article header's icon on narrow screens):
      # pydata-sphinx-theme 0.17 adds another to a header bar unless this is set (issue 11).
      navbar_persistent: []
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Markdown outputs (the published-vs-reproduced tables) are parsed as MyST: numbered, captioned tables.
    nb_render_markdown_format: myst
    numfig: true
    math_numfig: true
    numfig_secnum_depth: 1
    # Non-breaking spaces: "Fig. 5.1" and "Table 5.1" never break across lines.
    numfig_format:
      figure: "Fig.\u00a0%s"
      table: "Table\u00a0%s"
      code-block: "Listing\u00a0%s"
      section: "Section\u00a0%s"
    bibtex_reference_style: author_year
    bibtex_default_style: pendulab
    html_static_path: ["_build/.assets", "book/_static"]
    html_css_files: ["pendulab.css"]
    mathjax_path: "mathjax/tex-svg.js"
    # Offline search: a summary would fetch() each result page, which browsers refuse on file://.
    html_show_search_summary: false
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
