"""`granchain figures SCENE|SESSION --out DIR`: static PNG figures of a scene (simulated) or a session."""

from __future__ import annotations

import argparse

from .common import check_simulation_memory, held_outputs, overrides


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("figures", help="static PNG figures of a scene (simulated) or a session")
    p.add_argument("source", metavar="SCENE|SESSION", help="a scene, a session file (.mcap) or a bag folder")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a scene key")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import os

    from ..viz.figures import scene_data, write_figures

    with held_outputs(folders=[("--out", args.out)]):
        if args.source.endswith(".mcap") or os.path.isdir(args.source):  # a session file or a bag folder
            import sys

            from ..io.sessions.reader import Skipped
            from ..nodes.visualiser import session_data

            skipped = Skipped()
            data = session_data(args.source, skipped)
            for line in skipped.lines():
                print(f"granchain: {line}", file=sys.stderr)
        else:
            from ..physics import load_scene

            scene = load_scene(args.source, overrides(args.set))
            check_simulation_memory(scene)
            data = scene_data(scene)
        for path in write_figures(data, args.out):
            print(f"wrote {path}")
    return 0
