"""Writing files so that nothing half-written is ever left on disk."""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path


def _temporary_prefix(target: Path) -> str:
    """How :func:`atomic_path`'s temporary files beside ``target`` begin (``mkstemp`` adds 8
    random characters and the suffix)."""
    return f".{target.name}."


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path``, on error it is removed.

    The temporary name keeps the final suffix, so writers that choose a format by suffix
    (matplotlib's ``savefig``) behave as for the real name.
    """
    target = Path(path)
    if target.parent and not target.parent.exists():
        raise FileNotFoundError(f"{target}: directory {target.parent} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=_temporary_prefix(target), suffix=target.suffix, dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600; the result should look like open()'s
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


@contextlib.contextmanager
def atomic_files(directory: str | Path) -> Iterator[Path]:
    """Yield a temporary directory inside ``directory``; on success every file written there is
    moved into ``directory`` (each move atomic), on error the temporary directory is removed.

    For writers that produce companion files named after their output (Pyomo's ``.nl`` writer
    adds ``.row`` and ``.col``), which a single temporary file name would mislabel.
    """
    import shutil

    target = Path(directory)
    tmp = Path(tempfile.mkdtemp(prefix=".partial-", dir=target))
    try:
        yield tmp
        for f in sorted(tmp.iterdir()):
            os.replace(f, target / f.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def stale_temporaries(path: str | Path) -> list[Path]:
    """The temporary files :func:`atomic_path` leaves beside ``path`` when its process is killed
    mid-write (``.<name>.<8 random characters><suffix>``)."""
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        return []
    pattern = re.compile(re.escape(_temporary_prefix(target)) + r"[A-Za-z0-9_]{8}" + re.escape(target.suffix)
                         + "$")
    return sorted(p for p in folder.iterdir() if p.is_file() and pattern.match(p.name))


def remove_stale_temporaries(path: str | Path) -> list[Path]:
    """Remove :func:`stale_temporaries` of ``path`` (call it before a job that owns ``path``
    starts writing it); returns what was removed."""
    removed = []
    for p in stale_temporaries(path):
        with contextlib.suppress(FileNotFoundError):
            p.unlink()
            removed.append(p)
    return removed
