"""`granchain view SESSION --out FILE.rrd`: a recorded session as Rerun views."""

from __future__ import annotations

import argparse

from .common import add_exaggeration_argument, held_outputs


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("view", help="turn a recorded session into Rerun views (.rrd)")
    p.add_argument("session", metavar="SESSION", help="a session file (.mcap) or a bag folder")
    p.add_argument("--out", required=True, metavar="SESSION.rrd")
    add_exaggeration_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import sys

    from ..base.outputs import atomic_path
    from ..io.sessions.reader import Skipped
    from ..nodes.visualiser import view_session

    skipped = Skipped()
    with held_outputs([("--out", args.out)]), atomic_path(args.out) as temporary:
        views = view_session(args.session, str(temporary), args.exaggeration, skipped)
    for line in skipped.lines():
        print(f"granchain: {line}", file=sys.stderr)
    shown = ", ".join(f"{entity} {count}" for entity, count in views.counts.items())
    print(f"wrote {args.out} from {args.session}: {shown}")
    return 0
