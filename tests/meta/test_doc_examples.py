"""The documentation's examples run, and its generated parts are current.

Every ```` ```python ```` block of ``README.md`` and ``docs/*.md`` is executed: the blocks of one
file in order, in one namespace (later blocks build on earlier ones), in one temporary working
folder per file. A block whose first line is ``# requires: PACKAGE[, PACKAGE]`` is skipped when a
package is not installed. A block that is not meant to run is marked as another language
(``text``, ``bash``); every fence must name one, so no example escapes by accident.

The command reference of ``docs/cli.md`` is generated from the parser by ``docs/cli_reference.py``
and committed; it must equal the generator's output.
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOC_FILES = (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")))
FENCE = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
REQUIRES = re.compile(r"^#\s*requires:\s*(?P<names>.+)$")


@dataclass(frozen=True)
class Block:
    """One fenced code block of a Markdown file."""

    path: Path
    line: int  # 1-based line of the block's first code line
    language: str
    code: str

    @property
    def requires(self) -> tuple[str, ...]:
        first = self.code.lstrip().splitlines()[0] if self.code.strip() else ""
        m = REQUIRES.match(first)
        return tuple(n.strip() for n in m["names"].split(",")) if m else ()

    @property
    def label(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def fenced_blocks(path: Path) -> list[Block]:
    """The fenced code blocks of ``path`` in order (CommonMark fences; a fence closes at the
    first fence line of the same character at least as long, with nothing after it)."""
    lines = path.read_text(encoding="utf-8").splitlines()
    out: list[Block] = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m is None:
            i += 1
            continue
        fence, info = m["fence"], m["info"].strip()
        body: list[str] = []
        j = i + 1
        while j < len(lines):
            close = FENCE.match(lines[j])
            if (close and close["fence"][0] == fence[0] and len(close["fence"]) >= len(fence)
                    and not close["info"].strip()):
                break
            body.append(lines[j])
            j += 1
        out.append(Block(path, i + 2, info.split()[0] if info else "", "\n".join(body) + "\n"))
        i = j + 1
    return out


PYTHON_BLOCKS = [b for p in DOC_FILES for b in fenced_blocks(p) if b.language == "python"]


@dataclass
class _FileRun:
    """What the blocks of one file have run so far: their namespace and working folder."""

    folder: Path
    namespace: dict[str, Any] = field(default_factory=lambda: {"__name__": "__doc_example__"})
    done: int = 0
    failed: str | None = None


_RUNS: dict[Path, _FileRun] = {}


def _missing(block: Block) -> list[str]:
    return [name for name in block.requires if importlib.util.find_spec(name) is None]


def _execute(block: Block, run: _FileRun) -> None:
    # pad with blank lines so that a traceback names the Markdown file's own line numbers
    source = "\n" * (block.line - 1) + block.code
    exec(compile(source, str(block.path), "exec"), run.namespace)


@pytest.mark.parametrize("block", PYTHON_BLOCKS, ids=[b.label for b in PYTHON_BLOCKS])
def test_python_block_runs(block: Block, tmp_path_factory: pytest.TempPathFactory,
                           monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MPLBACKEND", "Agg")
    same_file = [b for b in PYTHON_BLOCKS if b.path == block.path]
    index = same_file.index(block)
    run = _RUNS.setdefault(block.path, _FileRun(tmp_path_factory.mktemp(block.path.stem)))
    monkeypatch.chdir(run.folder)
    for earlier in same_file[run.done:index]:  # a block selected alone still gets its predecessors
        if run.failed is None and not _missing(earlier):
            try:
                _execute(earlier, run)
            except Exception as exc:
                run.failed = f"{earlier.label} raised {type(exc).__name__}: {exc}"
        run.done += 1
    if run.failed is not None:
        pytest.fail(f"an earlier block failed, so this one cannot run: {run.failed}")
    missing = _missing(block)
    if missing:
        run.done = max(run.done, index + 1)
        pytest.skip(f"{block.label} needs {', '.join(missing)} (not installed)")
    if run.done > index:  # already run (as a predecessor of a block selected before it)
        return
    run.done = index + 1
    try:
        _execute(block, run)
    except Exception as exc:
        run.failed = f"{block.label} raised {type(exc).__name__}: {exc}"
        raise


def test_the_readme_and_the_pages_have_python_examples() -> None:
    """The extraction finds the blocks it should (a parser that found none would pass vacuously)."""
    files = {b.path.name for b in PYTHON_BLOCKS}
    assert "README.md" in files
    assert "getting-started.md" in files
    readme = [b for b in PYTHON_BLOCKS if b.path.name == "README.md"]
    assert any("import minlp_track as mt" in b.code for b in readme)


@pytest.mark.parametrize("path", DOC_FILES, ids=[str(p.relative_to(ROOT)) for p in DOC_FILES])
def test_every_code_block_names_its_language(path: Path) -> None:
    """A block without a language would be neither run nor marked as not runnable."""
    unnamed = [b.label for b in fenced_blocks(path) if not b.language]
    assert not unnamed, f"fenced blocks without a language (```python, ```bash, ```text): {unnamed}"


def test_readme_test_command_is_the_one_ci_runs() -> None:
    """The quick start's second command and `.ci/run` stay identical."""
    command = "pip install '.[test]' && python -m pytest -q"
    readme = [b.code.strip() for b in fenced_blocks(ROOT / "README.md") if b.language == "bash"]
    assert command in readme
    assert "pip install . && minlp-track gap --horizon 5" in readme
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert command in [line.strip() for line in ci if not line.lstrip().startswith("#")]


def test_readme_stays_short_and_lists_every_command() -> None:
    """The README is read in two minutes (at most 150 lines), and its command table has a row for
    every subcommand of the parser, so a new command cannot stay unannounced."""
    from minlp_track.cli import build_parser

    readme = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(readme) <= 150, f"README.md has {len(readme)} lines; move detail to a docs page"
    parser = build_parser()
    subs = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    rows = {m[1] for line in readme if (m := re.match(r"^\| `minlp-track (\S+)` \|", line))}
    assert rows == set(subs.choices), f"README command table {sorted(rows)} != {sorted(subs.choices)}"


def _documented_commands() -> list[tuple[str, list[str]]]:
    """Every ``minlp-track ...`` command line of the bash blocks, as ``(label, argv)``; lines with
    shell variables or an elided ``...`` are left out."""
    out = []
    for path in DOC_FILES:
        for block in fenced_blocks(path):
            if block.language != "bash":
                continue
            for k, line in enumerate(block.code.replace("\\\n", " ").splitlines()):
                words = shlex.split(line, comments=True)
                segments: list[list[str]] = [[]]
                for w in words:
                    if w in ("&&", "||", ";", "|", "do", "done"):
                        segments.append([])
                    else:
                        segments[-1].append(w.rstrip(";"))
                for seg in segments:
                    if seg[:1] == ["minlp-track"] and not any("$" in w or w == "..." for w in seg):
                        out.append((f"{block.label}+{k}", seg[1:]))
    return out


DOCUMENTED_COMMANDS = _documented_commands()


@pytest.mark.parametrize("argv", [a for _, a in DOCUMENTED_COMMANDS],
                         ids=[label for label, _ in DOCUMENTED_COMMANDS])
def test_documented_command_lines_parse(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    """Every command line the README and the pages show is accepted by the parser (an option
    renamed or removed fails here, not in a reader's terminal)."""
    from minlp_track.cli import build_parser

    try:
        build_parser().parse_args(argv)
    except SystemExit as exc:
        pytest.fail(f"minlp-track {shlex.join(argv)}: refused ({exc.code}): {capsys.readouterr().err}")


def test_documented_commands_are_found() -> None:
    commands = {argv[0] for _, argv in DOCUMENTED_COMMANDS if argv}
    assert {"gap", "simulate", "census", "experiment", "window", "plot", "export"} <= commands


def _cli_reference() -> ModuleType:
    spec = importlib.util.spec_from_file_location("cli_reference", ROOT / "docs" / "cli_reference.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cli_reference_is_current() -> None:
    ref = _cli_reference()
    page = ref.PAGE.read_text(encoding="utf-8")
    _, committed, _ = ref.split_page(page)
    assert committed == ref.render(), ("docs/cli.md's command reference differs from the parser: "
                                       "run python docs/cli_reference.py and commit docs/cli.md")


def test_cli_reference_names_every_command_and_option() -> None:
    from minlp_track.cli import build_parser

    text = _cli_reference().render()
    parser = build_parser()
    subs = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, sub in subs.choices.items():
        assert f"### `minlp-track {name}`" in text
        section = text.split(f"### `minlp-track {name}`", 1)[1].split("\n### ", 1)[0]
        for action in sub._actions:
            for option in action.option_strings:
                if option not in ("-h", "--help"):
                    assert f"`{option}" in section, f"{name}: {option} missing from the reference"


def test_cli_reference_renders_choices_defaults_and_required() -> None:
    """The rendering of one made-up parser, every kind of argument."""
    parser = argparse.ArgumentParser(prog="tool", description="A tool.")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run", help="run it")
    p.add_argument("source", metavar="FILE")
    p.add_argument("--mode", choices=("fast", "exact"), default="fast", help="how (default %(default)s)")
    p.add_argument("--count", type=int, default=3, help="how many | at most")
    p.add_argument("--out", required=True, metavar="DIR", help="where <out> goes")
    p.add_argument("--quiet", action="store_true", help="say nothing")
    text = _cli_reference().render(parser)
    assert "tool run FILE --out DIR [options]" in text
    assert "| `--mode MODE` | one of `fast`, `exact` | fast | how (default fast) |" in text
    assert "| `--count COUNT` | integer | 3 | how many \\| at most |" in text
    assert "| `--out DIR` (required) | text |  | where \\<out\\> goes |" in text
    assert "| `--quiet` | flag |  | say nothing |" in text
