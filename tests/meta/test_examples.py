"""The runnable examples in the docstrings run and print what they say."""

from __future__ import annotations

import doctest
import importlib

import pytest

#: Modules whose docstrings hold examples, and the functions that must have one.
EXAMPLES = {
    "minlp_track.problem.objective": ["evaluate"],
    "minlp_track.planning.nelder_mead": ["NelderMeadPlanner.plan"],
    "minlp_track.exact.branch_bound": ["branch_and_bound"],
}


@pytest.mark.parametrize("module_name", sorted(EXAMPLES))
def test_docstring_examples_run(module_name):
    module = importlib.import_module(module_name)
    finder = doctest.DocTestFinder()
    tests = {t.name.split(".", len(module_name.split(".")))[-1]: t for t in finder.find(module) if t.examples}
    for name in EXAMPLES[module_name]:
        assert name in tests, f"{module_name}.{name} has no runnable example"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for t in tests.values():
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.failed == 0 and result.attempted > 0
