"""The branch and bound reproduces the node-limited bounds recorded before the compiled kernels.

``tests/data/bb_reference.json`` was written by ``python -m benchmarks.bb_reference --record`` with
the numpy implementation (commit 4179522): for each window of the gap benchmark, the bound and
incumbent at a node limit with ``gap_tol = 0``. Rewriting the box bound, the evaluator or the
search must reproduce them to 1e-9 relative (issue 11). The local search inside boxes, which came
later, is off for that comparison and checked on its own.
"""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.bb_reference import check_entry, load, solve
from minlp_track.problem.window import window_from_dict

ENTRIES = load()


@pytest.mark.parametrize("entry", ENTRIES, ids=[f"U{e['uavs']}-H{e['horizon']}-N{e['node_limit']}"
                                                for e in ENTRIES])
def test_node_limited_bound_unchanged(entry: dict) -> None:
    rel_bound, rel_obj = check_entry(entry)
    assert rel_bound <= 1e-9
    assert rel_obj <= 1e-9


@pytest.mark.parametrize("entry", ENTRIES[::3], ids=[f"U{e['uavs']}-H{e['horizon']}-N{e['node_limit']}"
                                                     for e in ENTRIES[::3]])
def test_local_search_keeps_the_bound_and_never_loses_the_incumbent(entry: dict) -> None:
    """With the local search the same node budget ends at an incumbent at least as good as the
    recorded one, and at a bound the recorded incumbent does not contradict."""
    w = window_from_dict(entry["window"], "bb_reference.json")
    bound, obj, _ = solve(w, np.asarray(entry["warm_start"]), int(entry["node_limit"]), local_search=True)
    assert obj <= entry["objective"] * (1 + 1e-12)
    assert bound <= entry["objective"] * (1 + 1e-12)
