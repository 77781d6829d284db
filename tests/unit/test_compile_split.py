"""A discrete window never compiles the continuous (Kalman–Bucy) rule (issue 26: numba compiles
every function a kernel's source reaches, whichever branch runs; the continuous rule's helpers
added about 24 s to the first ``gap``'s compilation before the kernels were split by rule).

A fresh process with an empty kernel cache runs a discrete ``gap`` and lists every function
numba compiled in it (numba's compile events): the evaluator, the planner and the box bound are
among them, the continuous rule's helpers are not."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

#: Run in the child: record the name of every function numba compiles, run the command, print them.
CHILD = """
import json, sys
from numba.core import event

names = set()


class Names(event.Listener):
    def on_start(self, ev):
        names.add(ev.data["dispatcher"].py_func.__name__)

    def on_end(self, ev):
        pass


event.register("numba:compile", Names())
from minlp_track.cli.parser import main

code = main(sys.argv[1:])
print("COMPILED " + json.dumps(sorted(names)))
sys.exit(code)
"""

#: The continuous rule's helpers (kernels.kalman, kernels.box, kernels.window).
CONTINUOUS = {"continuous_kalman", "propagate_continuous", "propagate_continuous_batch", "riccati_flow",
              "sub_boxes", "sample_positions", "sample_scratch", "box_bounds_continuous",
              "evaluate_plans_continuous", "evaluate_with_violations_continuous",
              "objective_values_continuous", "penalised_batch_continuous",
              "nelder_mead_lockstep_continuous"}


@pytest.mark.slow
def test_a_discrete_gap_never_compiles_the_continuous_rule(tmp_path):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("NUMBA_DISABLE_JIT", None)
    done = subprocess.run([sys.executable, "-c", CHILD, "gap", "--horizon", "1", "--time-limit", "5",
                           "--node-limit", "200"], capture_output=True, text=True, env=env, cwd=tmp_path,
                          check=False, timeout=1800)
    assert done.returncode == 0, done.stderr[-3000:]
    line = next(x for x in done.stdout.splitlines() if x.startswith("COMPILED "))
    compiled = set(json.loads(line.removeprefix("COMPILED ")))
    # the run did compile the discrete paths (so the listing is not empty for another reason)
    assert {"box_bounds", "evaluate_with_violations", "nelder_mead_lockstep", "propagate_one",
            "tangent_bound"} <= compiled
    assert not compiled & CONTINUOUS, sorted(compiled & CONTINUOUS)
