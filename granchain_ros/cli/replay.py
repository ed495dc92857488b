"""`granchain replay SESSION`: republish a recorded session (a file or a bag folder) with its timing and clock."""

from __future__ import annotations

import argparse
import sys
from contextlib import nullcontext

from .common import (
    EXIT_INTERRUPTED,
    add_compression_argument,
    add_foxglove_arguments,
    check_record_options,
    foxglove_options,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("replay", help="republish a recorded session with its timing and clock")
    p.add_argument("session", metavar="SESSION", help="a session file (.mcap) or a bag folder")
    p.add_argument("--rate", type=float, default=1.0, help="speed factor (0: as fast as readers take it)")
    p.add_argument("--topics", nargs="+", help="topics to replay (default: all), as recorded or relative to the "
                   "session's namespace")  # fmt: skip
    p.add_argument("--loop", action="store_true", help="start again at the end")
    p.add_argument("--record", metavar="NAME", help="record what is replayed (in this process): NAME.mcap one file, "
                   "another new name a bag folder")  # fmt: skip
    add_compression_argument(p)
    add_foxglove_arguments(p)
    p.add_argument("--overwrite", action="store_true", help="with --record: replace an existing file or bag")
    p.add_argument("--namespace", default="/", metavar="NS",
                   help="republish the session's topics under this namespace (and its clock as NS/clock)")  # fmt: skip
    p.add_argument(
        "--discoverable",
        action="store_true",
        help="let nodes in other processes on this machine hear it (default: private to this command)",
    )
    p.set_defaults(func=run, ros_args=[])  # after --: --ros-args ... for the replay node


def run(args: argparse.Namespace) -> int:
    from rclpy.parameter import Parameter

    from ..io.sessions.bags import reserved_recording
    from ..io.sessions.inspection import inspect_session
    from ..nodes.session import play_source, rig_arguments
    from ..nodes.sources import ReplayNode

    check_record_options(args)
    foxglove = foxglove_options(args)
    rig_arguments(args.namespace, args.ros_args)  # checked before anything starts
    stored = inspect_session(args.session, strict=False)
    params = [Parameter("path", value=args.session), Parameter("rate", value=float(args.rate)),
              Parameter("loop", value=bool(args.loop))]  # fmt: skip
    with reserved_recording(args.record, args.overwrite) if args.record else nullcontext():
        source, recorder, interrupted = play_source(
            lambda ctx: ReplayNode(topics=args.topics, log_skipped=False, context=ctx, parameter_overrides=params),
            record=args.record, scene_yaml=stored.scene, namespace=args.namespace, ros_arguments=args.ros_args,
            overwrite=args.overwrite, discoverable=args.discoverable, compression=args.compression,
            foxglove=foxglove,
        )  # fmt: skip
    for line in source.skipped.lines():
        print(f"granchain: {line}", file=sys.stderr)
    where = f" under {args.namespace}" if args.namespace != "/" else ""
    print(f"replayed {source.published} messages on {len(source.topics)} topics from {args.session}{where}"
          f"{' (interrupted)' if interrupted else ''}")  # fmt: skip
    if recorder is not None:
        print(f"recorded {sum(t.count for t in recorder.writer.topics.values())} messages to {args.record}")
    if not args.discoverable and recorder is None:
        print("  (private to this command: give --discoverable so that nodes in other processes hear it)")
    return EXIT_INTERRUPTED if interrupted else 0
