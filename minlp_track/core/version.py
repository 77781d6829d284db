"""The package's version, in one place: ``minlp_track.__version__`` and ``minlp-track --version``
read it (pyproject.toml states the same number for the distribution)."""

__version__ = "0.1.0"
