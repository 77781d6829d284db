"""The kernels' disk cache follows every source compiled into them (issue 26's developer hazard:
numba checks a cached kernel only against its own file, so an edit of a helper module — e.g. the
tangent bound compiled into the box bound — left the old machine code in use)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from minlp_track.kernels import _jit, box, tangent, window


def _writable(folder: Path) -> bool:
    while not folder.exists():
        folder = folder.parent
    return os.access(folder, os.W_OK)


def test_every_kernel_is_cached_in_the_folder_of_the_sources_digest():
    folder = str(_jit.cache_dir())
    if not _writable(_jit.cache_dir()):  # numba then falls back to its own places (module docstring)
        pytest.skip(f"{folder} cannot be written here")
    for kernel in (box.box_bounds, window.evaluate_plans, tangent.tangent_bound):
        assert kernel._cache._cache_path.startswith(folder)
    assert folder.endswith(_jit.sources_digest())


def test_the_digest_changes_with_any_helper_source_or_the_constants(tmp_path):
    copies = []
    for path in _jit.KERNEL_SOURCES:
        dst = tmp_path / path.parent.name / path.name
        dst.parent.mkdir(exist_ok=True)
        shutil.copyfile(path, dst)
        copies.append(dst)
    paths = tuple(copies)
    assert _jit.sources_digest(paths) == _jit.sources_digest()
    names = [p.name for p in paths]
    for name in ("tangent.py", "kalman.py", "geometry.py", "constants.py"):
        target = paths[names.index(name)]
        original = target.read_bytes()
        target.write_bytes(original + b"\n# edited\n")
        assert _jit.sources_digest(paths) != _jit.sources_digest(), name
        target.write_bytes(original)
    assert {"box.py", "tangent.py", "window.py", "hull.py", "constants.py"} <= set(names)


def test_numba_cache_dir_moves_it(monkeypatch, tmp_path):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert _jit.cache_dir() == Path(tmp_path) / "minlp-track" / _jit.sources_digest()
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert _jit.cache_dir() == tmp_path / "xdg" / "minlp-track" / _jit.sources_digest()


def test_other_numba_users_keep_their_cache_folder():
    import numba

    before = numba.config.CACHE_DIR

    @_jit.jit
    def f(x: float) -> float:
        return x + 1.0

    assert numba.config.CACHE_DIR == before
    if _writable(_jit.cache_dir()):
        assert f._cache._cache_path.startswith(str(_jit.cache_dir()))
