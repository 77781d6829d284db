# pre-commit hooks that need no network: they run the ruff installed with `pip install -e '.[test]'`
# (settings in pyproject.toml). Install once with `pre-commit install`.
# The code base is not ruff-formatted, so only the linter runs (no `ruff format --check`).
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: python -m ruff check --force-exclude
        language: system
        types_or: [python, pyi]
