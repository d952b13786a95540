"""Keep the built book free of network references: switch sphinx-thebe off.

A local Sphinx extension (registered in ``_config.yml``). Jupyter Book 1 always loads
``sphinx_thebe``, whatever ``launch_buttons.thebe`` says, and sphinx-thebe then adds to
every page a script with ``THEBE_JS_URL = "https://unpkg.com/thebe@.../index.js"`` (added
twice, so the second ``const`` throws a SyntaxError), ``sphinx-thebe.js``,
``sphinx-thebe.css`` and a ``text/x-thebe-config`` block that names a Binder repository.
The book has no Thebe button, so none of it is used.

Jupyter Book offers no setting that drops one of its default extensions: setting
``sphinx.config.extensions`` replaces the whole list (and so silently drops
``extra_extensions``, ``local_extensions`` and ``sphinxcontrib.bibtex``). This extension
instead disconnects sphinx-thebe's event handlers before they run, and takes its style
sheet out of the registry; its directive stays registered (unused), so nothing else
changes.
"""

from __future__ import annotations

from sphinx.application import Sphinx
from sphinx.config import Config
from sphinx.util import logging

__all__ = ["drop_thebe", "setup"]

LOGGER = logging.getLogger(__name__)

#: sphinx-thebe's module and the static files it adds.
THEBE_MODULE = "sphinx_thebe"
THEBE_CSS = "sphinx-thebe.css"


def drop_thebe(app: Sphinx, config: Config | None = None) -> int:
    """Disconnect sphinx-thebe's handlers and drop its style sheet.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application (after every extension's ``setup``).
    config : sphinx.config.Config, optional
        Unused (``config-inited`` passes it).

    Returns
    -------
    int
        How many handlers were disconnected (0 if sphinx-thebe is not loaded).
    """
    if THEBE_MODULE not in app.extensions:
        return 0
    removed = 0
    for listeners in list(app.events.listeners.values()):
        for listener in list(listeners):
            module = getattr(listener.handler, "__module__", "") or ""
            if module == THEBE_MODULE or module.startswith(THEBE_MODULE + "."):
                app.disconnect(listener.id)
                removed += 1
    app.registry.css_files = [
        (name, attributes) for name, attributes in app.registry.css_files if name != THEBE_CSS
    ]
    LOGGER.verbose("[pendulab_offline] sphinx-thebe switched off (%d handlers)", removed)
    return removed


def setup(app: Sphinx) -> dict:
    """Register the extension: sphinx-thebe is switched off once every extension is loaded.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application.

    Returns
    -------
    dict
        Extension metadata (parallel-safe).
    """
    # config-inited comes after every extension's setup() and before sphinx-thebe's
    # handlers (builder-inited, env-before-read-docs, doctree-resolved) would run.
    app.connect("config-inited", drop_thebe, priority=1000)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
