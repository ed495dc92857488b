"""What the subcommands share: the one-line argument parser, progress bars, overrides, common options."""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple, NoReturn

from ..base.errors import OptionError

if TYPE_CHECKING:
    import numpy as np

    from ..physics.scene import Scene

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a bad option is an `OptionError`: one line `granchain: option error: ...`, exit 2."""

    def error(self, message: str) -> NoReturn:
        raise OptionError(f"{self.prog}: {message} (see {self.prog} --help)")


class ProgressBar:
    """A progress bar on stderr that appears only once a run has taken more than `delay` seconds."""

    def __init__(self, label: str, delay: float = 1.0, width: int = 30) -> None:
        self.label = label
        self.delay = delay
        self.width = width
        self.start = time.perf_counter()
        self.shown = False
        self.tty = sys.stderr.isatty()
        self.last_quarter = -1

    def __call__(self, fraction: float) -> None:
        elapsed = time.perf_counter() - self.start
        if elapsed < self.delay and fraction < 1.0:
            return
        if elapsed < self.delay and not self.shown:
            return
        self.shown = True
        if not self.tty:  # a log file gets a line per quarter, not a redrawn bar
            quarter = int(4 * fraction)
            if quarter == self.last_quarter:
                return
            self.last_quarter = quarter
        filled = int(round(self.width * fraction))
        eta = elapsed / fraction - elapsed if fraction > 0 else float("nan")
        bar = "#" * filled + "-" * (self.width - filled)
        start = "\r" if self.tty else ""
        end = "\n" if fraction >= 1.0 or not self.tty else ""
        # One write: a signal handled between a line and its newline put the interrupted message on the bar's line.
        text = f"{self.label} [{bar}] {100 * fraction:5.1f}%  {elapsed:6.1f} s, {eta:5.1f} s left"
        sys.stderr.write(f"{start}{text}{end}")
        sys.stderr.flush()


def rows_bar(label: str) -> Callable[[int, int], None]:
    """A progress callback (rows done, rows in all) drawing a ProgressBar from the start."""
    bar = ProgressBar(label, delay=0.0)
    return lambda done, total: bar(done / total if total else 1.0)


@contextmanager
def held_outputs(
    files: Sequence[tuple[str, str | None]] = (),
    folders: Sequence[tuple[str, str | None]] = (),
    images: Sequence[str] = (),
) -> Iterator[None]:
    """Check every output a command was given, before any work, and hold its lock until the block ends.

    `files` and `folders` are (flag, path) pairs (a None path: not given); the flags in `images`
    name figures, whose ending must be one matplotlib writes. Each refusal is one line: a file
    `outputs.check_output` refuses, an output folder `outputs.check_folder` refuses, one path
    given for two outputs, a second granchain process writing the same output.
    """
    from ..base.outputs import check_folder, check_output, hold_folder, hold_output

    claimed: dict[str, str] = {}
    given = [(flag, path, False) for flag, path in files if path is not None]
    given += [(flag, path, True) for flag, path in folders if path is not None]
    for flag, path, _folder in given:
        if not str(path).strip():  # `--out ''` (an unset shell variable): it would write nothing, silently
            raise OptionError(flag, path, "is empty; give the name of the output")
    for flag, path, folder in given:
        target = check_folder(path) if folder else check_output(path)
        if flag in images:
            check_image(flag, path)
        key = os.path.abspath(target)
        if key in claimed:
            raise OptionError(flag, path, f"is also given to {claimed[key]}; give each output its own name")
        claimed[key] = flag
    with ExitStack() as stack:
        for _flag, path, folder in given:
            stack.enter_context(hold_folder(path) if folder else hold_output(path))
        yield


def check_image(flag: str, path: str) -> None:
    """Refuse a figure name whose ending matplotlib cannot write (one line naming the flag and the endings)."""
    from ..viz.figures import image_formats

    formats = image_formats()
    ending = Path(path).suffix[1:].lower()
    if ending not in formats:
        said = f"ends in .{ending}" if ending else "has no ending"
        raise OptionError(flag, path, f"{said}, which matplotlib cannot write; give a name ending in "
                          f"{', '.join('.' + f for f in formats)}")  # fmt: skip


def check_simulation_memory(scene: Scene, solver: object | None = None) -> None:
    """Refuse (before it starts) a simulation whose output would not fit the memory budget (`limits`)."""
    from ..base.limits import check_memory, simulation_bytes

    solver = solver or scene.default_solver
    if getattr(solver, "method", "auto") == "auto":  # the output grid does not depend on the method chosen
        samples = int(scene.duration / scene.output_interval * (1 + 1e-12)) + 1
    else:
        samples = scene.time_grid(solver).samples
    if samples < 2:  # only t = 0: the run would compute and write nothing
        from ..base.errors import SceneError

        every = scene.raw.get("output", {}).get("every", 1)
        raise SceneError("output.every", every, f"keeps no sample after t = 0 in a duration of {scene.duration:g} s "
                         f"(one sample every {scene.output_interval:g} s); give a smaller output.every or a longer "
                         "duration")  # fmt: skip
    values = 3 * scene.spheres + 4
    check_memory(simulation_bytes(samples, scene.spheres), f"{scene.name}: {samples} output samples of {values} "
                 "values (t, u, v, force, horn_u, horn_v)", "shorten duration or keep fewer samples (a larger "
                 "output.every)")  # fmt: skip


def check_run_memory(scene: Scene) -> None:
    """Refuse (before the graph starts) a `granchain run` whose vibrometer channels would not fit the memory budget:
    the run keeps both channels, and the spectrum node one, for the whole run (the chain's state is streamed)."""
    from ..base.limits import check_memory
    from ..nodes.rig import vibrometer_samples

    samples, rate = vibrometer_samples(scene)
    check_memory(2 * 3 * 8 * samples, f"{scene.name}: {samples} vibrometer samples per channel ({rate:g} Hz)",
                 "shorten duration or lower vibrometer.sample_rate")  # fmt: skip


def overrides(pairs: Sequence[str]) -> dict:
    """`--set KEY=VALUE` pairs as a dict of dotted scene keys."""
    from ..physics.scene import parse_override

    return dict(parse_override(p) for p in pairs)


def add_scene_arguments(p: argparse.ArgumentParser, scene_help: str = "built-in scene name or a YAML file") -> None:
    p.add_argument("scene", help=scene_help)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a scene key")


def add_dask_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scheduler", metavar="tcp://HOST:8786", help="an existing Dask scheduler (default: local)")
    p.add_argument("--workers", type=positive_int, help="local worker processes (default: one per core)")
    p.add_argument("--dashboard", metavar="[127.0.0.1:]PORT",
                   help="serve the local cluster's Dask dashboard on 127.0.0.1:PORT (0: a free port) and print its "
                   "address (default: no dashboard)")  # fmt: skip


def apply_dask_arguments(args: argparse.Namespace) -> None:
    """--dashboard checked (loopback, a free port; not with --scheduler) and set for the local cluster."""
    if not hasattr(args, "dashboard"):
        return
    from ..studies.cluster import check_dashboard, use_dashboard

    if args.dashboard is not None and getattr(args, "scheduler", None):
        raise OptionError("--dashboard", args.dashboard, "goes with the local cluster; a --scheduler serves its own")
    use_dashboard(check_dashboard(args.dashboard))


def add_compression_argument(p: argparse.ArgumentParser) -> None:
    from ..io import COMPRESSIONS

    p.add_argument("--compression", choices=COMPRESSIONS, default="none",
                   help="with --record: compress each chunk of the recording (default none)")  # fmt: skip


def check_record_options(args: argparse.Namespace) -> None:
    """The options that only go with --record (--overwrite, --compression, --record-all, --record-topics) need it;
    an empty --record (an unset shell variable) is refused rather than recording nothing."""
    if args.record is not None and not args.record.strip():
        raise OptionError("--record", args.record, "is empty; give the name of the recording")
    if args.record:
        return
    given = [("--overwrite", args.overwrite, "it replaces an existing recording"),
             ("--compression", getattr(args, "compression", "none") != "none", "it compresses the recording"),
             ("--record-all", getattr(args, "record_all", False), "it says what is recorded"),
             ("--record-topics", bool(getattr(args, "record_topics", None)), "it says what is recorded")]  # fmt: skip
    for option, value, what in given:
        if value:
            raise OptionError(option, getattr(args, option[2:].replace("-", "_")), f"goes with --record NAME ({what})")


def add_exaggeration_argument(p: argparse.ArgumentParser) -> None:
    from ..viz.rerun_views import DEFAULT_EXAGGERATION

    p.add_argument("--exaggeration", type=positive_float, default=DEFAULT_EXAGGERATION,
                   help="displacement factor in the 3-D chain view")  # fmt: skip


def positive_int(text: str) -> int:
    """An argparse type: a whole number >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: must be a whole number >= 1")
    return value


def positive_float(text: str) -> float:
    """An argparse type: a finite number > 0."""
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number > 0")
    return value


class Source(NamedTuple):
    """What `--source` names instead of the virtual rig: a vibrometer export or a recorded session."""

    kind: str  # "file" or "replay"
    path: str


def source_argument(text: str) -> Source:
    """An argparse type for `--source`: file:PATH or replay:SESSION.mcap."""
    kind, _, path = text.partition(":")
    if kind not in ("file", "replay") or not path:
        raise argparse.ArgumentTypeError(
            f"{text!r}: must be file:PATH (a vibrometer export) or replay:SESSION.mcap (a recorded session)"
        )
    return Source(kind, path)


def plot(t: np.ndarray, input_v: np.ndarray, output_v: np.ndarray, path: str, title: str, scene: Scene) -> None:
    """Write the waveform-and-spectrum figure and say so."""
    from ..viz.figures import waveform_and_spectrum

    written = waveform_and_spectrum(t, input_v, output_v, path, title=title, drive_frequency=scene.drive.frequency)
    print(f"wrote {written}")


def add_foxglove_arguments(p: argparse.ArgumentParser) -> None:
    """--foxglove [HOST:]PORT and --foxglove-wait (run, replay, ingest; nodes/foxglove.py)."""
    p.add_argument("--foxglove", nargs="?", const="127.0.0.1:8765", metavar="[HOST:]PORT",
                   help="serve the graph's topics live to Foxglove (foxglove-sdk WebSocket server; default "
                   "127.0.0.1:8765; another host only when given)")  # fmt: skip
    p.add_argument("--foxglove-wait", action="store_true",
                   help="with --foxglove: hold the burst until a Foxglove client has subscribed")  # fmt: skip


def foxglove_options(args: argparse.Namespace) -> dict | None:
    """The bridge's options from --foxglove/--foxglove-wait (None without --foxglove); bad values are one line."""
    if getattr(args, "foxglove", None) is None:
        if getattr(args, "foxglove_wait", False):
            raise OptionError("--foxglove-wait", True, "needs --foxglove [HOST:]PORT")
        return None
    from ..nodes.foxglove import parse_address

    host, port = parse_address(args.foxglove)
    return {"host": host, "port": port, "wait": bool(args.foxglove_wait),
            "announce": lambda line: print(line, file=sys.stderr, flush=True)}  # fmt: skip
