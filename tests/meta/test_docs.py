"""The documentation stands alone: the Sphinx site builds without a warning, and no shipped file
points outside the repository."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# what the repository's docs must never refer to: notes and sources that are not in it
FORBIDDEN = ("DESIGN.md", "shared/seeds")
SCANNED = ("docs", "README.md", "models", "solvers", "minlp_track")
SKIPPED_DIRS = {"_build", "__pycache__"}


def _scanned_files() -> list[Path]:
    out = []
    for name in SCANNED:
        top = ROOT / name
        if top.is_file():
            out.append(top)
            continue
        for p in sorted(top.rglob("*")):
            if p.is_file() and not SKIPPED_DIRS.intersection(p.relative_to(top).parts):
                out.append(p)
    return out


def test_no_file_refers_to_notes_outside_the_repository():
    files = _scanned_files()
    assert any(p.name == "model.md" for p in files)  # the scan does look where it should
    hits = []
    for p in files:
        text = p.read_bytes().decode("utf-8", errors="replace")
        for lineno, line in enumerate(text.splitlines(), 1):
            hits += [f"{p.relative_to(ROOT)}:{lineno}: {word!r}" for word in FORBIDDEN if word in line]
    assert not hits, "references to files outside the repository:\n" + "\n".join(hits)


@pytest.mark.slow
def test_sphinx_site_builds_without_warnings(tmp_path):
    pytest.importorskip("sphinx")
    pytest.importorskip("myst_parser")
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html",
           "-d", str(tmp_path / "doctrees"), "docs", str(tmp_path / "html")]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, (f"{' '.join(cmd)} exited with {proc.returncode}\n"
                                  f"--- stdout ---\n{proc.stdout}\n--- stderr ---\n{proc.stderr}")
    assert (tmp_path / "html" / "api.html").is_file()
    assert (tmp_path / "html" / "model.html").is_file()
