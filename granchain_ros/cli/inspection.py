"""`granchain inspect SESSION`: topics, types, counts, bytes, duration, gaps and scene of a session file."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("inspect", help="topics, types, counts, bytes, duration, gaps and scene of a session file")
    p.add_argument("session", metavar="SESSION", help="a session file (.mcap) or a bag folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..io.sessions.inspection import inspect_session

    for line in inspect_session(args.session, sizes=True).lines():
        print(line)
    return 0
