"""Sphinx configuration of the minlp-track documentation.

Build from the repository root::

    pip install '.[docs]'
    python -m sphinx -W --keep-going -b html docs docs/_build

``docs/model.md`` and ``docs/scenario.md`` are pages of the site (through MyST); the API page
documents the package from its numpydoc docstrings.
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
