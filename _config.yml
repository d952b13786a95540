# Jupyter Book 1 configuration (the book's root is the repository root).
title: "pendulab: a servo-pendulum and a cart-pole, recomputed"
author: "pendulab contributors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "pendulab/*", "data/*", "node_modules/*", ".ci/*", "README.md", "**.ipynb_checkpoints"]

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
  use_download_button: false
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
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Markdown outputs (the published-vs-reproduced tables) are parsed as MyST: numbered, captioned tables.
    nb_render_markdown_format: myst
    numfig: true
    math_numfig: true
    numfig_secnum_depth: 1
    bibtex_reference_style: author_year
    html_static_path: ["_build/.assets"]
    mathjax_path: "mathjax/tex-svg.js"
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
