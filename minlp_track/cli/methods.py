"""``minlp-track methods``: the registry of methods — each one's name, what it does, whether it
can run here (with the reason or the install hint) and its version (:mod:`minlp_track.methods`).
Nothing is solved; no solver is imported (a Gurobi licence file is checked by Gurobi itself)."""

from __future__ import annotations

import argparse

from .options import Commands

#: The capability flags as the table's words, in its order.
_WORDS = (("FLIES_LOOP", "loop"), ("PLAN", "plan"), ("LOCAL_VALUE", "local value"),
          ("CERTIFIED_BOUND", "certified bound"), ("WARM_START", "warm start"), ("NODE_LIMIT", "node limit"))


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("methods", help="the methods gap, export and --planner take: what each does, whether "
                                       "it can run here, its version")
    p.add_argument("--verbose", action="store_true", help="also each method's one-line summary")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..methods import registry
    from ..methods.registry import Capability

    rows = [("method", "does", "availability", "version")]
    notes = []
    for spec in registry.specs():
        does = ", ".join(word for flag, word in _WORDS if spec.has(Capability[flag]))
        found = spec.availability()
        rows.append((spec.name, does, str(found.state), spec.version()))
        if found.reason:
            notes.append(f"  {spec.name}: {found}")
        if args.verbose:
            notes.append(f"  {spec.name}: {spec.summary}")
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip())
    if notes:
        print("\nnotes:")
        print("\n".join(notes))
    return 0
