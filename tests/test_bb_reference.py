"""The branch and bound reproduces the node-limited bounds recorded before the compiled kernels.

``tests/data/bb_reference.json`` was written by ``python -m benchmarks.bb_reference --record`` with
the numpy implementation (commit 4179522): for each window of the gap benchmark, the bound and
incumbent at a node limit with ``gap_tol = 0``. Rewriting the box bound, the evaluator or the
search must reproduce them to 1e-9 relative (issue 11).
"""

from __future__ import annotations

import pytest

from benchmarks.bb_reference import check_entry, load

ENTRIES = load()


@pytest.mark.parametrize("entry", ENTRIES, ids=[f"U{e['uavs']}-H{e['horizon']}-N{e['node_limit']}"
                                                for e in ENTRIES])
def test_node_limited_bound_unchanged(entry: dict) -> None:
    rel_bound, rel_obj = check_entry(entry)
    assert rel_bound <= 1e-9
    assert rel_obj <= 1e-9
