"""The pictures, checked on their matplotlib objects (not pixels): legends, γ labels off the
buildings, end markers, UAV names in the animations, and the experiment figures' honest n."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
import xarray as xr
from matplotlib.text import Text

from minlp_track.loop.simulation import LoopOptions, simulate
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.plots import loop as plots
from minlp_track.studies import experiment as exp
from minlp_track.world.dynamics import initial_uav_states
from minlp_track.world.geometry import points_in_polygon
from minlp_track.world.scenario import default_scenario_text, load_scenario

LARGE = exp.LARGE_DET_M4
ONE_BUILDING = Path(__file__).resolve().parents[2] / "models" / "scenarios" / "one_building.toml"


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def run(scenario):
    return simulate(scenario, 2, 3, 0, NelderMeadPlanner(starts=1, max_evaluations=20), LoopOptions())


def _legend_labels(ax) -> list[str]:
    legend = ax.get_legend()
    assert legend is not None, "no legend"
    return [t.get_text() for t in legend.get_texts()]


def _label_points(ax, text: Text) -> np.ndarray:
    """Points filling the (rotated) box of a text, in data units: its corners, edges and inside."""
    probe = ax.text(0.0, 0.0, text.get_text(), fontsize=text.get_fontsize())
    ext = probe.get_window_extent()
    probe.remove()
    (x0, y0), (x1, y1) = ax.transData.inverted().transform([(0.0, 0.0), (ext.width, ext.height)])
    w, h = abs(x1 - x0), abs(y1 - y0)
    a = np.radians(text.get_rotation())
    u, v = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
    s, t = np.meshgrid(np.linspace(-0.5, 0.5, 11), np.linspace(-0.5, 0.5, 5))
    return np.asarray(text.get_position()) + (s.ravel()[:, None] * w) * u + (t.ravel()[:, None] * h) * v


def _on_a_building(ax, text: Text, buildings) -> list[str]:
    pts = _label_points(ax, text)
    return [b.name for b in buildings if points_in_polygon(pts, b.footprint_m).any()]


def _gamma_labels(ax) -> list[Text]:
    return [t for t in ax.texts if t.get_gid() == plots.GAMMA_LABEL_GID]


# ---- the scenario map ------------------------------------------------------------------------


def test_scenario_map_has_a_legend_naming_every_kind_of_thing(scenario):
    fig = plots._scenario_figure(scenario, initial_uav_states(scenario, len(scenario.uavs)))
    ax = fig.axes[0]
    labels = _legend_labels(ax)
    expected = ["building", "γ contour [1/m²]", "importance mean μ",
                *(f"{t.name} route" for t in scenario.targets),
                "target start (arrow: direction)", "UAV start (arrow: heading)"]
    assert labels == expected
    stars = [line for line in ax.get_lines() if line.get_marker() == "*"]
    assert len(stars) == 1
    np.testing.assert_allclose(stars[0].get_xydata(), scenario.importance.means_m)


def test_scenario_map_without_uav_starts_has_no_uav_entry(scenario):
    labels = _legend_labels(plots._scenario_figure(scenario).axes[0])
    assert "UAV start (arrow: heading)" not in labels and "building" in labels


@pytest.mark.parametrize("which", ["default", "one_building"])
def test_gamma_labels_cover_no_building_and_stay_in_the_map(scenario, which):
    sc = scenario if which == "default" else load_scenario(ONE_BUILDING)
    fig = plots._scenario_figure(sc, initial_uav_states(sc, len(sc.uavs)) if which == "default" else None)
    fig.canvas.draw()
    ax = fig.axes[0]
    labels = _gamma_labels(ax)
    assert len(labels) >= 6, [t.get_text() for t in labels]
    (x0, y0), (x1, y1) = sc.world.extent_m
    for t in labels:
        assert _on_a_building(ax, t, sc.buildings) == [], (t.get_text(), t.get_position())
        pts = _label_points(ax, t)
        assert np.all((pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1))
    # each label sits on its own contour: its text is one of the contour levels
    levels = {f"{v:.1e}" for v in next(c for c in ax.collections if hasattr(c, "levels")).levels}
    assert {t.get_text() for t in labels} <= levels


def test_the_building_check_catches_a_label_on_a_building(scenario):
    """The control: the check above flags a label put on a building (what ``clabel`` did)."""
    fig = plots._scenario_figure(scenario)
    ax = fig.axes[0]
    b = scenario.buildings[1]
    t = ax.text(*np.mean(b.footprint_m, axis=0), "7.0e-06", fontsize=6.5, rotation=20)
    assert _on_a_building(ax, t, scenario.buildings) == [b.name]
    edge = ax.text(b.footprint_m[0][0] - 5, b.footprint_m[0][1] + 20, "7.0e-06", fontsize=6.5)
    assert _on_a_building(ax, edge, scenario.buildings) == [b.name]  # only its right end is inside


def test_draw_scenario_on_given_axes_returns_the_legend_handles(scenario):
    _, ax = plt.subplots(figsize=(6, 6))
    handles = plots.draw_scenario(scenario, ax)
    assert [h.get_label() for h in handles][:3] == ["building", "γ contour [1/m²]", "importance mean μ"]
    assert all(_on_a_building(ax, t, scenario.buildings) == [] for t in _gamma_labels(ax))


def test_save_scenario_plot_writes_the_file(scenario, tmp_path):
    out = plots.save_scenario_plot(scenario, tmp_path / "s.png", initial_uav_states(scenario, 5))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ---- one run ---------------------------------------------------------------------------------


def test_run_map_has_a_legend_and_marks_where_each_path_ends(scenario, run):
    fig = plots._run_figure(scenario, run)
    ax = fig.axes[0]
    assert _legend_labels(ax) == ["UAV path", "UAV start", "UAV end (name)",
                                  "target path (colour per target)", "target start (name)", "target end",
                                  "building"]
    by_gid = {line.get_gid(): line for line in ax.get_lines() if line.get_gid()}
    for u, name in enumerate(run.uav_names):
        end, start = by_gid[f"uav-end:{name}"], by_gid[f"uav-start:{name}"]
        np.testing.assert_allclose(end.get_xydata()[0], run.uav_xy_m[u, -1])
        np.testing.assert_allclose(start.get_xydata()[0], run.uav_xy_m[u, 0])
        assert end.get_marker() == "s" and start.get_marker() == "^"
    for j, name in enumerate(run.target_names):
        end = by_gid[f"target-end:{name}"]
        np.testing.assert_allclose(end.get_xydata()[0], run.target_xy_m[j, -1])
        assert end.get_marker() == "X"
    names_at_ends = {t.get_text() for t in ax.texts}
    assert set(run.uav_names) <= names_at_ends


def _readable(movie) -> None:
    """Fonts of at least 8 pt on a figure saved at >= 600 px: no tiny text in the GIF."""
    w, h = movie.fig.get_size_inches() * movie.fig.dpi
    assert min(w, h) >= 600
    ax = movie.fig.axes[0]
    sizes = [t.get_fontsize() for t in ax.texts] + [ax.title.get_fontsize(), ax.xaxis.label.get_fontsize()]
    sizes += [t.get_fontsize() for t in ax.get_legend().get_texts()]
    sizes += [lab.get_fontsize() for lab in ax.get_xticklabels()]
    assert min(sizes) >= 8.0, sorted(sizes)[:5]
    assert ax.title.get_fontsize() >= 13


def _names_in_frame(artists, names, xy) -> None:
    texts = {a.get_text(): a for a in artists if isinstance(a, Text)}
    for u, name in enumerate(names):
        assert name in texts, f"{name} not among the frame's texts {sorted(texts)}"
        t = texts[name]
        assert t.get_fontsize() >= plots.GIF_FONT_PT
        assert np.hypot(*(np.asarray(t.get_position()) - xy[u])) < 30.0  # next to its marker


def test_run_animation_names_each_uav_next_to_its_marker(scenario, run):
    movie = plots._run_movie(scenario, run)
    _names_in_frame(movie.frame(0), run.uav_names, run.uav_xy_m[:, 0])
    _names_in_frame(movie.frame(movie.frames - 1), run.uav_names, run.uav_xy_m[:, -1])  # they follow
    _readable(movie)


def test_run_plot_and_animation_files(scenario, run, tmp_path):
    assert plots.save_run_plot(scenario, run, tmp_path / "r.png").read_bytes()[:4] == b"\x89PNG"
    gif = plots.save_run_animation(scenario, run, tmp_path / "r.gif")
    assert gif.read_bytes()[:4] == b"GIF8"
    from PIL import Image

    with Image.open(gif) as im:
        assert im.n_frames == run.uav_xy_m.shape[1] and min(im.size) >= 600


# ---- the experiment ---------------------------------------------------------------------------


def _crafted(scenario) -> xr.Dataset:
    """Four UAV counts, three runs, five steps; n differs per UAV count (see the test)."""
    spec = exp.ExperimentSpec(uav_counts=(1, 2, 3, 4), runs=3, steps=4, seed=0)
    ds = exp._empty_dataset(scenario, default_scenario_text(), spec)
    md = ds["min_det"].values  # (uavs, run, target, step), all NaN
    nan = np.nan
    md[0, 0, 0] = [nan, 900.0, 800.0, 700.0, 600.0]  # 1 UAV, T1: run 0 from step 1,
    md[0, 2, 0] = [nan, nan, 80.0, 70.0, 60.0]  # run 2 from step 2, run 1 never
    md[1, 0, 0] = [50.0, 40.0, 30.0, 20.0, 10.0]  # 2 UAVs: runs 0 and 1 hold T1,
    md[1, 1, 0] = [500.0, 400.0, 300.0, 200.0, LARGE]  # run 1 loses it at step 4,
    md[1, 2, 0] = [1.0, 1.0, 1.0, 1.0, 1.0]  # run 2 failed: not done, must not count
    ds["done"].values[...] = [[1, 1, 1], [1, 1, 0], [1, 1, 1], [0, 0, 0]]  # 3 UAVs never detect; 4: no run
    k = np.arange(5)
    ds["target_xy_m"].values[...] = np.stack([100 + 20 * k, 300 + 0 * k], axis=-1)[None]
    for c, n in enumerate(spec.uav_counts):
        ds["uav_xy_m"].values[c, :, :n] = np.stack([200 + 30 * np.arange(n)[:, None] + 10 * k,
                                                    150 + 0 * k + 100 * np.arange(n)[:, None]], axis=-1)
    ds["measured"].values[:, :, :, 0, 1] = 1
    return ds


def test_experiment_figure_states_the_true_n_per_uav_count(scenario):
    ds = _crafted(scenario)
    fig = plots._experiment_figure(ds, "T1")
    ax, bx = fig.axes
    assert _legend_labels(ax) == ["1 UAV (n = 1–2 of 3)", "2 UAVs (n = 1–2 of 2)", "3 UAVs: never detected",
                                  "4 UAVs: no finished run"]
    title = ax.get_title()
    assert "median" in title and "n = runs holding a track at the step" in title and "mean over" not in title
    assert ax.get_yscale() == "log"
    medians = [line for line in ax.get_lines() if line.get_xydata().size]
    np.testing.assert_allclose(medians[0].get_ydata(), [np.nan, 900.0, 440.0, 385.0, 330.0])  # NaN: no track
    np.testing.assert_allclose(medians[1].get_ydata(), [275.0, 220.0, 165.0, 110.0, 10.0])  # lost not in it
    lost = bx.get_lines()  # 1 and 2 UAVs (3 never detected, 4 never ran)
    assert len(lost) == 2
    np.testing.assert_allclose(lost[0].get_ydata(), [0, 0, 0, 0, 0])
    np.testing.assert_allclose(lost[1].get_ydata(), [0, 0, 0, 0, 50.0])
    assert "lost" in bx.get_title() and f"{LARGE:.3g}" in bx.get_title()


def test_all_targets_figure_counts_run_target_pairs(scenario):
    fig = plots._experiment_figure(_crafted(scenario), None)
    ax = fig.axes[0]
    assert _legend_labels(ax) == ["1 UAV (n = 1–2 of 18)", "2 UAVs (n = 1–2 of 12)", "3 UAVs: never detected",
                                  "4 UAVs: no finished run"]
    assert "(run, target) pairs" in ax.get_title() and "× 6 targets" in ax.get_title()
    np.testing.assert_allclose(fig.axes[1].get_lines()[1].get_ydata(), [0, 0, 0, 0, 100 / 12])


def test_experiment_animation_names_each_uav(scenario):
    ds = _crafted(scenario)
    movie = plots._experiment_movie(ds, case=2, run=0)
    _names_in_frame(movie.frame(0), ["U1", "U2", "U3"], ds["uav_xy_m"].values[2, 0, :3, 0])
    _readable(movie)


def test_names_of_uavs_close_together_do_not_overlap(scenario):
    ds = _crafted(scenario)
    xy = np.array([[400.0, 700.0], [410.0, 705.0], [395.0, 690.0], [860.0, 830.0]])  # last: top-right corner
    ds["uav_xy_m"].values[3, 0, :4] = xy[:, None, :]
    movie = plots._experiment_movie(ds, case=3, run=0)
    artists = movie.frame(0)
    movie.fig.canvas.draw()
    texts = [a for a in artists if isinstance(a, Text) and a.get_text() in {"U1", "U2", "U3", "U4"}]
    boxes = [t.get_window_extent() for t in texts]
    assert len(boxes) == 4
    for i in range(4):
        for j in range(i):
            assert not boxes[i].overlaps(boxes[j]), (texts[i].get_text(), texts[j].get_text())
    axes_box = movie.fig.axes[0].get_window_extent()
    assert all(axes_box.contains(b.x0, b.y0) and axes_box.contains(b.x1, b.y1) for b in boxes)  # not clipped


@pytest.mark.slow
def test_save_experiment_figures_writes_every_file(scenario, tmp_path):
    ds = _crafted(scenario)
    ds["error"] = ds["error"].astype(str)
    ds.to_netcdf(tmp_path / "r.nc", engine="scipy")
    (tmp_path / "figs").mkdir()
    written = plots.save_experiment_figures(tmp_path / "r.nc", tmp_path / "figs")
    assert [p.name for p in written] == ["fig2_scenario.png", *(f"fig{3 + j}_T{j + 1}.png" for j in range(6)),
                                         "fig9_all_targets.png", "run_animation.gif"]
    assert all(p.stat().st_size > 0 for p in written)


def _expected_labels(ds, target: str | None) -> list[str]:
    """The legend, computed here from the file: n counts values that are neither NaN nor lost."""
    md = ds["min_det"].values
    if target is not None:
        md = md[:, :, [list(ds["target"].values).index(target)]]
    out = []
    for c, n in enumerate(ds["uavs"].values):
        v = md[c][ds["done"].values[c].astype(bool)]  # (runs, targets, steps)
        held = (np.isfinite(v) & (v < LARGE)).sum(axis=(0, 1))
        name = f"{n} UAV" + ("s" if n > 1 else "")
        if not np.isfinite(v).any():
            out.append(f"{name}: never detected")
            continue
        lo, hi = held[held > 0].min(), held.max()
        out.append(f"{name} (n = {lo if lo == hi else f'{lo}–{hi}'} of {v.shape[0] * v.shape[1]})")
    return out


def test_a_real_tiny_experiment_states_its_n(scenario, tmp_path):
    spec = exp.ExperimentSpec(uav_counts=(1, 2), runs=2, steps=3, seed=1, starts=2, evaluations=40)
    ds = exp.run_experiment(scenario, default_scenario_text(), spec, tmp_path / "r.nc")
    for target in [*map(str, ds["target"].values), None]:
        fig = plots._experiment_figure(ds, target)
        assert _legend_labels(fig.axes[0]) == _expected_labels(ds, target), target
        plt.close(fig)
