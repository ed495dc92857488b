"""`granchain run SCENE`: the whole rig as a ROS 2 node graph in this process."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from typing import TYPE_CHECKING

import numpy as np

from ..base.errors import FileError, OptionError, SceneError
from .common import (
    EXIT_INTERRUPTED,
    ProgressBar,
    add_compression_argument,
    add_exaggeration_argument,
    add_foxglove_arguments,
    add_scene_arguments,
    check_record_options,
    check_run_memory,
    foxglove_options,
    held_outputs,
    overrides,
    plot,
    positive_float,
    source_argument,
)

if TYPE_CHECKING:
    from ..base.outputs import Interrupts


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run the whole rig as a ROS 2 node graph")
    add_scene_arguments(p)
    p.add_argument("--duration", type=positive_float, metavar="T", help="simulated time [s] (overrides the scene's)")
    p.add_argument("--out", metavar="FILE.npz", help="write the vibrometer channels t, input, output (SI units)")
    p.add_argument("--plot", metavar="FILE.png", help="write a waveform and spectrum figure")
    p.add_argument("--verbose", action="store_true", help="show the nodes' info messages")
    p.add_argument("--record", metavar="NAME", help="record what a lab keeps (drive, vibrometer channels, spectrum, "
                   "the chain state at 1 MS/s, clock, health): NAME.mcap one file, another new name a bag folder "
                   "(rosbag2 MCAP)")  # fmt: skip
    kept = p.add_mutually_exclusive_group()
    kept.add_argument("--record-all", action="store_true", help="with --record: every topic of the graph at full rate "
                      "(the chain state at every output sample, sampled tip motion)")  # fmt: skip
    kept.add_argument("--record-topics", nargs="+", metavar="TOPIC", help="with --record: these topics (relative to "
                      "the namespace, or absolute)")  # fmt: skip
    add_compression_argument(p)
    p.add_argument("--overwrite", action="store_true", help="with --record: replace an existing file or bag")
    p.add_argument("--source", type=source_argument, metavar="file:PATH|replay:SESSION",
                   help="replace the virtual rig by a vibrometer export or a recorded session")  # fmt: skip
    p.add_argument("--sensitivity", type=positive_float, metavar="(m/s)/V", help="for --source file: a file of volts")
    p.add_argument("--instruments", metavar="lab.yaml", help="run against the real instruments in this file")
    p.add_argument("--dry-run", action="store_true", help="with --instruments: only query identities (*IDN?)")
    p.add_argument("--twin", nargs="?", const="", default=None, metavar="CALIBRATED.yaml",
                   help="add the live twin: a chain (this scene, or a calibrated one) driven by the measured input "
                   "channel, publishing twin/output/velocity and twin/residual")  # fmt: skip
    p.add_argument("--assimilate", action="store_true", help="with --twin: an ensemble Kalman filter keeps the twin "
                   "on the measured output; it also publishes twin/innovation and twin/spread, and its diagnostics "
                   "go WARN when the rig changes (docs/twin.md, Assimilation)")  # fmt: skip
    p.add_argument("--rerun", metavar="FILE.rrd", help="log waveforms, spectra and the chain for the Rerun viewer")
    p.add_argument("--rerun-spawn", action="store_true", help="open a local Rerun viewer (when installed)")
    p.add_argument("--rerun-connect", metavar="URL", help="stream to a running Rerun viewer")
    add_exaggeration_argument(p)
    add_foxglove_arguments(p)
    p.add_argument(
        "--discoverable",
        action="store_true",
        help="let other processes on this machine see the graph (default: the graph is private to this run)",
    )
    p.add_argument("--namespace", default="/", metavar="NS",
                   help="run the rig in this ROS namespace (its topics and its clock under NS)")  # fmt: skip
    p.set_defaults(func=run, ros_args=[])  # after --: --ros-args ... for every node of the graph


def run(args: argparse.Namespace) -> int:
    from ..base.outputs import Interrupts

    if args.rerun:
        from ..viz.rerun_views import check_rrd

        check_rrd(args.rerun)
    outputs = [("--out", args.out), ("--plot", args.plot), ("--rerun", args.rerun)]
    with held_outputs(outputs, images=["--plot"]), _rerun_file(args), Interrupts() as signals:
        return _run(args, signals)


@contextmanager
def _rerun_file(args: argparse.Namespace) -> Iterator[None]:
    """--rerun FILE.rrd is written to a temporary file beside it and renamed once the viewer has finished it."""
    if not args.rerun or args.dry_run:
        yield
        return
    from ..base.outputs import atomic_path

    given = args.rerun
    with atomic_path(given) as temporary:
        args.rerun = str(temporary)
        try:
            yield
        finally:
            args.rerun = given


def _run(args: argparse.Namespace, signals: Interrupts) -> int:
    from ..io.sessions.bags import reserved_recording
    from ..nodes.graph import run_graph

    checked = _checked(args)
    if isinstance(checked, int):  # a dry run, done
        return checked
    scene, lab, source, twin, foxglove = checked
    with reserved_recording(args.record, args.overwrite) if args.record else nullcontext():
        result = run_graph(
            scene,
            progress=ProgressBar(f"running {scene.name}"),
            log_level="info" if args.verbose else "warn",
            discoverable=args.discoverable,
            record=args.record,
            source=source,
            sensitivity=args.sensitivity,
            instruments=lab,
            rerun=_rerun_parameters(args),
            namespace=args.namespace,
            ros_arguments=args.ros_args,
            overwrite=args.overwrite,
            record_topics=_recorded_topics(args),
            compression=args.compression,
            twin=twin,
            foxglove=foxglove,
            twin_parameters=args.twin_parameters,
        )
    signals.saving()  # from here on a signal is counted, not acted on: what the graph produced is written first
    _summary(args, scene, result, twin)
    if args.out and len(result.t):
        result.save_npz(args.out)
        print(f"wrote {args.out} (t, input, output in SI units)")
    if args.plot and len(result.t) > 1:
        title = f"{scene.name}: vibrometer channels and output spectrum (node graph)"
        plot(result.t, result.input, result.output, args.plot, title, scene)
    if result.interrupted or signals.received:
        return EXIT_INTERRUPTED
    compared = twin is None or (result.twin_samples and result.twin_output_rms)
    return 1 if result.errors or not compared else 0  # a twin that compared nothing did not do what was asked


def _checked(args: argparse.Namespace) -> int | tuple:
    """Everything checked before the graph starts: (scene, lab, source, twin, foxglove), or a dry run's exit code."""
    from ..physics import load_scene

    scene_overrides = overrides(args.set)
    if args.duration is not None:
        scene_overrides["duration"] = args.duration
    scene = load_scene(args.scene, scene_overrides)
    if scene.measured is not None:  # the horn node publishes the record as the tip (read and checked here first)
        from ..io.records import with_measured_drive

        if args.source or args.instruments:
            flag = "--source" if args.source else "--instruments"
            raise OptionError(flag, args.source and ":".join(args.source) or args.instruments, "replaces the simulated "
                              f"rig that a measured drive (horn.drive.measured of {scene.name}) drives; give a scene "
                              "with the model drive")  # fmt: skip
        scene = with_measured_drive(scene)
    lab = None
    if args.instruments:
        from ..instruments.lab import load_lab

        lab = load_lab(args.instruments)
        if args.dry_run:
            return _check_wiring(lab)
    elif args.dry_run:
        raise OptionError("--dry-run", True, "needs --instruments lab.yaml (it queries the instruments' identities)")
    source = None
    if args.source:
        source = tuple(args.source)
        if lab is not None and lab.digitizer is not None:
            raise OptionError("--source", ":".join(source), "cannot be used with a digitizer in --instruments")
    elif scene.default_solver.method != "verlet" and not (lab is not None and lab.digitizer is not None):
        raise SceneError("solver.method", scene.default_solver.method,
                         "granchain run steps the chain node with verlet; use granchain simulate")  # fmt: skip
    check_record_options(args)
    foxglove = foxglove_options(args)
    twin = _twin_scene(args, scene, lab)
    args.twin_parameters = _twin_parameters(args, twin, source)
    from ..nodes.session import rig_arguments

    rig_arguments(args.namespace, args.ros_args)  # checked before anything starts
    if source is None:
        check_run_memory(scene)
    return scene, lab, source, twin, foxglove


def _summary(args: argparse.Namespace, scene: object, result: object, twin: object) -> None:
    """The run's summary lines: peaks, lowest line and locking order, period, gaps, recording, the twin, errors."""
    from ..analysis.spectrum import locking_order

    print(
        f"scene {scene.name}: node graph ran {result.t[-1] * 1e6 if len(result.t) else 0:.1f} us of simulated time "
        f"in {result.wall_time:.2f} s wall{' (interrupted)' if result.interrupted else ''}"
    )
    if len(result.t) and len(result.input):
        print(f"  peak velocity, input (horn tip)   {np.max(np.abs(result.input)):.4f} m/s")
    if len(result.t):
        print(f"  peak velocity, output (sphere {scene.spheres}) {np.max(result.output):.4f} m/s")
    s = result.spectrum
    if s is not None:
        k = locking_order(s.lowest_line, scene.drive.frequency)
        print(
            f"  lowest spectral line             {s.lowest_line / 1e3:.2f} kHz "
            f"({f'f/{k}' if k else 'not locked to f/k'})"
        )
        print(f"  impulse-train period             {s.impulse_period * 1e6:.2f} us")
    print(f"  sequence gaps                    {', '.join(f'{c} {g}' for c, g in result.gaps.items())}")
    if any(result.missing_samples.values()):
        print("  samples missing (NaN)            "
              f"{', '.join(f'{c} {n}' for c, n in result.missing_samples.items())}")  # fmt: skip
    if args.record:
        from ..io.sessions.inspection import inspect_session

        recorded = inspect_session(args.record)
        counts = sum(c for _, c in recorded.topics.values())
        print(f"  recorded                         {counts} messages on {len(recorded.topics)} topics to "
              f"{args.record}, gaps {sum(recorded.gaps.values())}")  # fmt: skip
    if twin is not None:
        _twin_summary(args, twin, result)
    for name, message in result.errors.items():
        print(f"  error from {name}: {message}")


def _twin_summary(args: argparse.Namespace, twin: object, result: object) -> None:
    """The twin's lines: its residual rms against the output's; over the whole record, the calibration's fitted
    window and per 50 us segment against the output's noise floor; the change flag (assimilating)."""
    residual, output = result.twin_residual_rms, result.twin_output_rms
    if not (result.twin_samples and output):
        print(f"  twin residual                    none compared (twin {twin.name}): the twin took no sample of "
              "the output; its [ERROR] line, if any, says why")  # fmt: skip
        return
    kind = "forecast residual" if args.assimilate else "residual"
    print(f"  twin {kind} rms{' ' * (27 - len(kind))}{residual:.4g} m/s = {residual / output:.3g} x the output rms "
          f"{output:.4g} m/s ({result.twin_samples} samples; twin {twin.name}"
          f"{', assimilating' if args.assimilate else ''})")  # fmt: skip
    if result.twin_residual is not None and len(result.twin_residual) and result.twin_rate:
        from ..analysis.assimilation import residual_summary
        from ..analysis.calibration.data import noise_floor

        window = (twin.raw.get("calibration") or {}).get("window")  # the calibration's fitted window
        floor = noise_floor(result.output, result.twin_rate)  # this record's
        summary = residual_summary(result.twin_residual, result.twin_rate, floor, window)
        for line in summary.lines(f"twin {kind}"):
            print("  " + line.strip())
    if args.assimilate:
        change = result.twin_change_at
        print("  twin change flag                 " + (f"raised at {change * 1e6:.1f} us (diagnostics WARN: the rig "
              "no longer behaves as the twin's scene)" if change is not None else "not raised"))  # fmt: skip


def _recorded_topics(args: argparse.Namespace) -> list[str]:
    """The recorder's topics: --record-topics, every topic of the graph (--record-all), or [] (what a lab keeps)."""
    if args.record_topics:
        return list(args.record_topics)
    if args.record_all:
        from ..nodes.recorder import GRAPH_TOPICS

        return list(GRAPH_TOPICS)
    return []


def _twin_scene(args: argparse.Namespace, scene: object, lab: object) -> object:
    """The twin's scene for --twin [CALIBRATED.yaml] (None without --twin); refused with one line when the input
    channel it needs cannot come: a lab file whose digitizer does not record it."""
    if args.twin is None:
        if args.assimilate:
            raise OptionError("--assimilate", True, "goes with --twin [CALIBRATED.yaml] (it is how the twin runs)")
        return None
    from ..physics import load_scene

    digitizer = getattr(lab, "digitizer", None)
    if digitizer is not None and "input" not in digitizer.channels:
        raise OptionError("--twin", args.twin or True, f"needs the input channel (the horn tip), and the digitizer of "
                          f"{args.instruments} does not record it: configure digitizer.channels.input "
                          "(docs/lab.example.yaml)")  # fmt: skip
    twin = load_scene(args.twin) if args.twin else scene
    if twin.default_solver.method != "verlet":
        raise SceneError("solver.method", twin.default_solver.method, "the twin steps with verlet")
    return twin


def _twin_parameters(args: argparse.Namespace, twin: object, source: tuple | None) -> dict | None:
    """The twin node's parameters ({"assimilate": True} with --assimilate); with a file source, its record checked
    first as `granchain twin` checks it (a rate the twin cannot sample is one line, not a run that compares
    nothing), and a record shorter than the node's noise-floor estimate (its first NOISE_SAMPLES samples of each
    channel) gets its floors from the whole record, as `granchain twin` takes them (-p twin:output_noise wins)."""
    parameters = {"assimilate": True} if args.assimilate else None
    if twin is None or source is None or source[0] != "file":
        return parameters
    from ..io.records import read_record
    from ..nodes.twin import NOISE_SAMPLES

    record = read_record(source[1], args.sensitivity)
    rate, output_rate = record.sample_rate, twin.output_rate
    ratio = output_rate / rate
    if not args.assimilate and (abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1):
        every = (twin.raw.get("output") or {}).get("every", 1)
        raise SceneError("output.every", every, f"must make the twin's output rate ({output_rate:g} Hz) a whole "
                         f"multiple of {source[1]}'s rate ({rate:g} Hz)")  # fmt: skip
    if args.assimilate:
        from ..analysis.calibration.data import noise_floor
        from .twin import check_twin_rate

        check_twin_rate(twin, rate)
        shortest = min(len(record.channels.get(c, ())) for c in ("input", "output"))
        if shortest < NOISE_SAMPLES:
            floors = {f"{c}_noise": noise_floor(record.channels.get(c, np.zeros(0)), rate) for c in ("output", "input")}
            if not all(np.isfinite(v) and v > 0 for v in floors.values()):
                raise FileError(f"{source[1]}: the noise floor of its {shortest} samples cannot be estimated (a flat "
                                "or too short channel): the assimilating twin needs it")  # fmt: skip
            parameters.update({k: float(v) for k, v in floors.items()})
    return parameters


def _rerun_parameters(args: argparse.Namespace) -> dict | None:
    """The visualiser's parameters from --rerun FILE.rrd, --rerun-spawn, --rerun-connect URL (None: no viewer)."""
    if not (args.rerun or args.rerun_spawn or args.rerun_connect):
        return None
    return {"rrd": args.rerun or "", "spawn": bool(args.rerun_spawn), "connect": args.rerun_connect or "",
            "exaggeration": float(args.exaggeration)}  # fmt: skip


def _check_wiring(lab: object) -> int:
    """--dry-run: ask each real instrument for its identity (*IDN? only; nothing is set or fired)."""
    from ..instruments.rig import query_identities

    rows = query_identities(lab)
    for kind, address, answer, backend in rows:
        print(f"  {kind:<19} {address:<42} {backend:<18} {answer}")
    if not rows:
        print("  no real instruments in this lab file (all simulated)")
    return 1 if any(row.answer.startswith("FAULT") for row in rows) else 0
