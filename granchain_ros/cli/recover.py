"""`granchain recover IN OUT`: salvage every complete chunk of a damaged session file."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("recover", help="salvage every complete chunk of a damaged session file")
    p.add_argument("source", metavar="IN", help="a session file, or a bag folder holding one MCAP file")
    p.add_argument("target", metavar="OUT", help="OUT.mcap one file, another new name a bag folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..io.sessions.recovery import recover

    for line in recover(args.source, args.target).lines():
        print(line)
    return 0
