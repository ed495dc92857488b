"""The `granchain` command: one module per subcommand, each with its arguments next to its handler."""

from __future__ import annotations

import sys
from collections.abc import Sequence

from . import (
    bench,
    calibrate,
    design,
    export,
    figures,
    graph,
    ingest,
    inspection,
    launch,
    recover,
    replay,
    report,
    run,
    scenes,
    simulate,
    sweep,
    twin,
    view,
)
from .common import EXIT_BAD_INPUT, EXIT_INTERRUPTED, OneLineParser, apply_dask_arguments

#: The subcommands, in the order `granchain --help` lists them.
SUBCOMMANDS = (scenes, simulate, run, launch, graph, sweep, report, view, figures, replay, ingest,
               inspection, recover, export, calibrate, twin, design, bench)  # fmt: skip


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="granchain", description="Digital twin of an ultrasonic granular-chain rig.")
    sub = parser.add_subparsers(dest="command", required=True)
    for module in SUBCOMMANDS:
        module.register(sub)
    return parser


def parse_arguments(argv: Sequence[str] | None = None) -> object:
    """The parsed command line; what follows a `--` are ROS arguments (`--ros-args ...`) for the commands that
    start nodes (`args.ros_args`), refused with one line by the others."""
    from ..base.errors import OptionError

    argv = list(sys.argv[1:] if argv is None else argv)
    ros_args: list[str] = []
    if "--" in argv:
        cut = argv.index("--")
        argv, ros_args = argv[:cut], argv[cut + 1 :]
    args = build_parser().parse_args(argv)
    if ros_args:
        if not hasattr(args, "ros_args"):
            raise OptionError(f"granchain {args.command}: takes no ROS arguments after --")
        if ros_args[0] != "--ros-args":
            raise OptionError("--", " ".join(ros_args), "after -- come ROS arguments: --ros-args -p name:=value ...")
        args.ros_args = ros_args
    return args


def main(argv: Sequence[str] | None = None) -> int:
    """Run one subcommand; bad input is one line and exit 2, a fault exit 1, Ctrl-C exit 130."""
    import os

    code = _main(argv, argv is None)
    if argv is None:  # the program itself: its outputs are written
        sys.stdout.flush()
        sys.stderr.flush()
        if code == EXIT_INTERRUPTED:
            # Interrupted, and what it computed is saved: leave now. Python's teardown resets the signal
            # handlers, so a second signal during it (SIGTERM to the process group after a SIGINT) would
            # kill the process instead of letting it exit 130.
            os._exit(code)
        _exit_on_signal()
    return code


def _main(argv: Sequence[str] | None, program: bool = False) -> int:
    from ..base.env import set_environment_defaults
    from ..base.errors import InputError, SimulationError
    from ..base.outputs import Interrupts
    from ..instruments.visa import InstrumentError

    set_environment_defaults()
    if program:  # from here on a signal outside the command's own handling exits 130 (what it wrote is flushed)
        _exit_on_signal()
    try:
        with Interrupts():  # SIGTERM stops a command as Ctrl-C does (the commands save what they computed)
            args = parse_arguments(argv)
            apply_dask_arguments(args)
            return args.func(args)
    except InputError as exc:
        print(f"granchain: {exc.line()}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except SimulationError as exc:
        print(f"granchain: simulation stopped: {exc}", file=sys.stderr)
        return 1
    except InstrumentError as exc:
        print(f"granchain: instrument fault: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:  # a folder or file given on the command line that cannot be written or read
        print(f"granchain: {exc.filename or 'file'}: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt as exc:
        print(f"granchain: interrupted{f': {exc}' if str(exc) else ''}", file=sys.stderr)
        return EXIT_INTERRUPTED


def _exit_on_signal() -> None:
    """A signal while Python tears down after a finished command exits 130 (not a traceback)."""
    import os
    import signal
    import threading

    def leave(signum: int, frame: object) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(EXIT_INTERRUPTED)

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, leave)
