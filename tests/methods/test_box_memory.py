"""What the branch and bound's docstring says about its memory is what its store holds.

The docstring once said "about 300 bytes a box"; a run with 4 million open boxes held 2.6 GB
(650 bytes a box). Measured (tracemalloc, `gap --horizon 5`'s window, 1e6 nodes): 537 bytes an
open box at rest, 689 at the peak. These checks are on counts and array sizes, never on time."""

from __future__ import annotations

from typing import Any

import pytest

from minlp_track import default_scenario
from minlp_track.exact import branch_bound as bbm
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions


@pytest.fixture
def stores(monkeypatch: pytest.MonkeyPatch) -> list[Any]:
    """Every open-box store the branch and bound makes."""
    made: list[Any] = []
    init = bbm._OpenBoxes.__init__

    def keep(self: Any, *args: Any, **kwargs: Any) -> None:
        init(self, *args, **kwargs)
        made.append(self)

    monkeypatch.setattr(bbm._OpenBoxes, "__init__", keep)
    return made


def test_a_stored_box_costs_24_d_plus_16_bytes_and_branched_rows_stay(stores):
    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=5))
    nodes = 3000
    res, _ = branch_and_bound(w, time_limit_s=1e9, gap_tol=0.0, max_nodes=nodes)
    (store,) = stores
    d = w.n_controls
    arrays = (store.lo, store.hi, store.score, store.keys, store.rows)
    assert sum(a.nbytes for a in arrays) == len(store.lo) * (24 * d + 16)
    # every branched box's row stays in the store beside its children's: about two rows per open box
    assert store.n == store.size + res.nodes
    assert store.n <= 2 * nodes + 1 and len(store.lo) < 2 * store.n + 1024
    # at rest (capacity up to twice the rows): at most 4 (24 D + 16) bytes an open box
    assert sum(a.nbytes for a in arrays) <= 4 * (24 * d + 16) * store.size
