"""`granchain ingest FILE`: publish a vibrometer export as measured waveform blocks."""

from __future__ import annotations

import argparse

from .common import (
    EXIT_INTERRUPTED,
    add_compression_argument,
    add_foxglove_arguments,
    check_record_options,
    foxglove_options,
    positive_float,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ingest", help="publish a vibrometer export as measured waveform blocks")
    p.add_argument("file", metavar="FILE", help="CSV, UFF 58, WAV, NPZ, MAT, HDF5 (.h5) or Parquet")
    p.add_argument("--channel", choices=["input", "output"], help="what a one-channel file is")
    p.add_argument("--sensitivity", type=positive_float, metavar="(m/s)/V",
                   help="vibrometer sensitivity (files of volts)")  # fmt: skip
    p.add_argument("--record", metavar="NAME", help="record the published blocks (in this process): NAME.mcap one "
                   "file, another new name a bag folder")  # fmt: skip
    add_compression_argument(p)
    add_foxglove_arguments(p)
    p.add_argument("--overwrite", action="store_true", help="with --record: replace an existing file or bag")
    p.add_argument(
        "--discoverable",
        action="store_true",
        help="let nodes in other processes on this machine hear it (default: private to this command)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from contextlib import nullcontext

    from rclpy.parameter import Parameter

    from ..io.sessions.bags import reserved_recording
    from ..nodes.session import play_source
    from ..nodes.sources import FileSourceNode

    check_record_options(args)
    foxglove = foxglove_options(args)

    params = [Parameter("path", value=args.file), Parameter("sensitivity", value=float(args.sensitivity or 0.0)),
              Parameter("channel", value=args.channel or "")]  # fmt: skip
    with reserved_recording(args.record, args.overwrite) if args.record else nullcontext():
        source, recorder, interrupted = play_source(
            lambda ctx: FileSourceNode(context=ctx, parameter_overrides=params), record=args.record,
            overwrite=args.overwrite, discoverable=args.discoverable, compression=args.compression,
            foxglove=foxglove,
        )  # fmt: skip
    e = source.export
    print(f"published {e.samples} samples at {e.sample_rate:g} Hz on {', '.join(e.channels)} from {args.file}")
    if recorder is not None:
        print(f"recorded to {args.record}")
    if not args.discoverable and recorder is None:
        print("  (private to this command: give --discoverable so that nodes in other processes hear it)")
    return EXIT_INTERRUPTED if interrupted else 0
