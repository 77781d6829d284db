"""Sphinx configuration of the minlp-track documentation.

Build from the repository root::

    pip install '.[docs]'
    python -m sphinx -W --keep-going -b html docs docs/_build

The Markdown pages are pages of the site (through MyST); the API page documents the package from
its numpydoc docstrings. The command reference in ``docs/cli.md`` is generated from the parser by
``docs/cli_reference.py`` and committed; the build warns (an error under ``-W``) while it is stale.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # document the checkout, installed or not

project = "minlp-track"
author = "the minlp-track authors"
release = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "myst_parser",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store"]
nitpicky = False

# numpydoc-style docstrings; attributes as fields of their class (no duplicate descriptions of
# dataclass fields)
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_ivar = True
napoleon_use_rtype = False

autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "signature"

# MyST: anchors for the Markdown pages' headings (links such as model.md#...)
myst_heading_anchors = 3

html_theme = "alabaster"
html_title = "minlp-track"


def _check_cli_reference(app: object) -> None:
    """Warn when the committed command reference differs from the parser (``-W``: the build fails)."""
    from sphinx.util import logging

    sys.path.insert(0, str(ROOT / "docs"))
    try:
        import cli_reference
    finally:
        sys.path.remove(str(ROOT / "docs"))
    page = cli_reference.PAGE.read_text(encoding="utf-8")
    if cli_reference.updated_page(page) != page:
        logging.getLogger(__name__).warning(
            "docs/cli.md: the command reference is stale; run python docs/cli_reference.py")


def setup(app: object) -> None:
    app.connect("builder-inited", _check_cli_reference)  # type: ignore[attr-defined]
