"""``census --integration kalman-bucy``: the loop and the certified windows under the rule, every
stored number re-checked by the evaluator under it; the census file of the discrete rule keeps
the spec it had (it resumes)."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from minlp_track.cli import main
from minlp_track.problem.objective import evaluate, no_information_objective
from minlp_track.problem.window import window_from_dict
from minlp_track.studies.census import CensusSpec, census_spec_from_json, open_census

TINY = ["--uavs", "1-2", "--runs", "1", "--steps", "4", "--every", "3", "--horizon", "2",
        "--node-limit", "200", "--starts", "2", "--evaluations", "100", "--compare", "aimed"]


def test_a_kalman_bucy_census_is_of_that_rule_every_number_rechecked(tmp_path, capsys):
    out = tmp_path / "kb.nc"
    assert main(["census", *TINY, "--integration", "kalman-bucy", "--subintervals", "2",
                 "--out", str(out)]) == 0
    assert "Every window under the Kalman-Bucy rule (2 sub-intervals per step)" in capsys.readouterr().out
    ds = open_census(out)
    spec = census_spec_from_json(ds.attrs["census_spec"])
    assert (spec.integration, spec.integration_subintervals) == ("kalman-bucy", 2)
    done = np.argwhere(ds["done"].values == 1)
    assert len(done) == 6  # steps 0 and 3, one run of 1 and of 2 UAVs: 1 + 2 windows each
    differs = 0
    for at in map(tuple, done):
        w = window_from_dict(json.loads(str(ds["window_json"].values[at])), "w")
        assert (w.integration, w.integration_subintervals) == ("kalman-bucy", 2)
        n_u, h = w.n_uavs, w.horizon_steps
        bound = float(ds["bound"].values[at])
        assert float(ds["no_information"].values[at]) == no_information_objective(w)
        objectives = []
        for p in range(ds.sizes["planner"]):
            plan = ds["plan_controls"].values[(*at, p)][:n_u, :h]
            ev = evaluate(w, plan)
            f = float(ds["objective"].values[(*at, p)])
            assert f == float(ev.objective[0])
            assert bool(ds["feasible"].values[(*at, p)]) == bool(ev.feasible[0])
            if ev.feasible[0]:
                objectives.append(f)
                assert bound <= f * (1 + 1e-9)  # a bound of the rule: below every plan it values
                assert float(ds["gap"].values[(*at, p)]) == pytest.approx((f - bound) / abs(f), rel=1e-12)
            discrete = float(evaluate(replace(w, integration="discrete"), plan).objective[0])
            differs += not math.isclose(discrete, f, rel_tol=1e-9)
        bnb = ds["bnb_controls"].values[at][:n_u, :h]
        if np.isfinite(bnb).all():
            assert float(ds["bnb_objective"].values[at]) == float(evaluate(w, bnb).objective[0])
        assert objectives and bound <= min(objectives)
    assert differs  # the numbers are the rule's: the discrete rule values these plans otherwise


def test_without_the_option_the_spec_is_the_one_of_before(tmp_path):
    spec = CensusSpec((1,), 1, 4, 3, (2,), node_limit=200)
    assert "integration" not in json.loads(spec.to_json())  # a file written before keeps resuming
    assert census_spec_from_json(spec.to_json()) == spec
    kb = replace(spec, integration="kalman-bucy", integration_subintervals=2)
    assert census_spec_from_json(kb.to_json()) == kb
    with pytest.raises(ValueError, match="integration_subintervals = 3: read only by the kalman-bucy rule"):
        replace(spec, integration_subintervals=3)
    with pytest.raises(ValueError, match="integration = 'rk4': must be one of discrete, kalman-bucy"):
        replace(spec, integration="rk4")


def test_subintervals_without_the_rule_is_refused(tmp_path, capsys):
    assert main(["census", *TINY, "--subintervals", "2", "--out", str(tmp_path / "x.nc")]) == 2
    err = capsys.readouterr().err
    assert "--subintervals 2: read only by --integration kalman-bucy" in err
    assert not (tmp_path / "x.nc").exists()
