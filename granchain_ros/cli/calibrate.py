"""`granchain calibrate SOURCE --scene BASE --fit KEY ...`: fit scene keys to a record; `--drive-gain`: horn gain."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..base.errors import FileError, OptionError
from .common import add_dask_arguments, held_outputs, overrides, positive_float

if TYPE_CHECKING:
    from ..analysis.calibration.result import Calibration
    from ..io.records import Record
    from ..physics.measured import SampledDrive
    from ..physics.scene import Scene


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("calibrate", help="fit scene keys to a record of the rig (or the horn gain, --drive-gain)")
    p.add_argument("source", metavar="SOURCE", help="a session (.mcap, bag folder) or an export (CSV: time, input, "
                   "output; UFF 58, WAV, NPZ, MAT, HDF5, Parquet) with input and output channels")  # fmt: skip
    p.add_argument("--scene", metavar="BASE", help="the base scene (built-in name or YAML; default: the scene a "
                   "session stores)")  # fmt: skip
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key of the base scene")
    p.add_argument("--fit", nargs="+", metavar="KEY", help="scene keys to fit (e.g. damping precompression)")
    p.add_argument("--bounds", action="append", default=[], metavar="KEY=LOW:HIGH",
                   help="search bounds of a fitted key (default: docs/twin.md's table)")  # fmt: skip
    p.add_argument("--window", type=positive_float, metavar="SECONDS",
                   help="the longest stretch of the record compared (default: all it covers)")  # fmt: skip
    p.add_argument("--drive", choices=("measured", "model"), default="measured",
                   help="measured (default): the record's input channel drives the model; model: the tone burst, "
                   "whose horn keys can then be fitted")  # fmt: skip
    p.add_argument("--sensitivity", type=positive_float, metavar="(m/s)/V", help="a record of volts (WAV)")
    p.add_argument("--out", metavar="CALIBRATED.yaml", help="write the calibrated scene (measured drive, pinned "
                   "verlet solver, provenance in its calibration section)")  # fmt: skip
    p.add_argument("--report", metavar="DIR", help="write measured vs twin output, the residual and the misfit "
                   "landscape (PNG)")  # fmt: skip
    p.add_argument("--drive-gain", action="store_true", help="fit function_generator.horn_gain [m/V] from a session "
                   "recorded with --instruments (its commanded volts and its input channel)")  # fmt: skip
    add_dask_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..studies.cluster import check_scheduler, check_workers

    check_workers(args.workers)
    check_scheduler(args.scheduler)
    if args.workers is not None and args.scheduler:
        raise OptionError("--workers", args.workers, "goes without --scheduler (a scheduler has its own workers)")
    if args.out and not str(args.out).lower().endswith((".yaml", ".yml")):
        raise OptionError("--out", args.out, "is a scene file: give a name ending in .yaml")
    if args.drive_gain:
        for flag, given in (("--fit", args.fit), ("--out", args.out), ("--report", args.report)):
            if given:
                raise OptionError(flag, given, "does not go with --drive-gain (it fits the horn gain only)")
        return _drive_gain(args)
    if not args.fit:
        raise OptionError("--fit", None, "name the scene keys to fit, e.g. --fit damping precompression")
    # the scene is written under --out, or beside it as NAME.undetermined.yaml: both checked before the fit
    aside = undetermined_path(args.out) if args.out else None
    with held_outputs([("--out", args.out), ("--out", aside)], folders=[("--report", args.report)]):
        return _calibrate(args)


def _record_and_base(args: argparse.Namespace) -> tuple[Record, Scene]:
    from ..io.records import read_record
    from ..physics.scene import load_scene, scene_from_dict, yaml_load

    record = read_record(args.source, args.sensitivity)
    if args.scene:
        base = load_scene(args.scene, overrides(args.set))
    elif record.scene_yaml:
        base = scene_from_dict(yaml_load(record.scene_yaml)).replaced(overrides(args.set))
    else:
        raise OptionError("--scene", None, f"is needed: {args.source} stores no scene (give the base scene, e.g. "
                          "--scene paper-6)")  # fmt: skip
    return record, base


def _calibrate(args: argparse.Namespace) -> int:
    from ..analysis.calibration.data import calibration_scene, steps_per_sample
    from ..analysis.calibration.fit import calibrate
    from ..analysis.calibration.keys import parse_bounds
    from ..io.records import drive_of
    from ..physics.measured import SampledDrive, evaluable_steps

    record, base = _record_and_base(args)
    bounds = parse_bounds(args.bounds)
    if "output" not in record.channels:
        raise FileError(f"{record.path}: has no output channel (the last sphere's velocity): there is nothing to fit "
                        "the model to")  # fmt: skip
    rate = record.sample_rate
    measured = args.drive == "measured"
    if not measured and base.measured is not None:
        raise OptionError("--drive", "model", f"needs a base scene with the model drive; {base.name}'s is measured")
    prepared = _prepared(record, base)
    notes = prepared.notes if prepared is not None else []
    drive = drive_of(record) if measured else None
    if drive is not None and prepared is not None:
        drive = SampledDrive(prepared.input, drive.sample_rate, drive.start, drive.source)
    # The longest window: every data sample compared must have its model sample (and, measured, its drive).
    probe = calibration_scene(base, rate, 1.0 / rate, None)
    per_sample = steps_per_sample(probe, rate)
    most = record.samples - 1
    if drive is not None:
        most = min(most, (evaluable_steps(drive.samples, rate, probe.default_solver.dt) - 1) // per_sample)
    if most < 2:
        raise FileError(f"{record.path}: its {record.samples} samples cover no stretch to compare")
    samples = most
    if args.window is not None:
        samples = int(round(args.window * rate))
        if samples > most:
            raise OptionError("--window", args.window, f"is longer than the record covers: {most / rate:.6g} s "
                              f"({most} samples at {rate:g} Hz after the first)")  # fmt: skip
        if samples < 2:
            raise OptionError("--window", args.window, f"holds fewer than 2 samples at {rate:g} Hz")
    scene = calibration_scene(base, rate, samples / rate, drive)
    data = _data(record, prepared, samples + 1, base.drive.frequency)
    say = _status()
    global_evaluate = None
    client = cluster = None
    try:
        if args.workers or args.scheduler:
            from ..studies.cluster import open_client

            client, cluster = open_client(args.scheduler, args.workers or (os.cpu_count() or 1))
            global_evaluate = _dask_evaluator(client)
        try:
            result = calibrate(scene, args.fit, data, bounds=bounds, landscape=bool(args.report), progress=say,
                               global_evaluate=global_evaluate)  # fmt: skip
        except FileError as exc:
            raise FileError(f"{record.path}: {exc}") from None
    finally:
        if client is not None:
            from ..studies.cluster import close_client

            close_client(client, cluster)
    say(None)
    # after the fit: a record or key it refuses (too short, not a numeric key) is then its one error line alone
    print(f"record {record.path}: {record.samples} samples at {rate:g} Hz, channels {', '.join(record.channels)}; "
          f"base scene {base.name}, drive {args.drive}")  # fmt: skip
    for line in result.lines():
        print(line)
    for note in notes:
        print(f"note: {note}", file=sys.stderr)
    for warning in result.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    undetermined = result.undetermined
    if args.out:
        _write_scene(result, base, record, args, drive, most / rate)
    if args.report:
        from ..viz.twin_figures import calibration_figures

        for path in calibration_figures(result, args.report):
            print(f"wrote {path}")
    if undetermined:
        print(f"calibrate: {', '.join(undetermined)} undetermined by this record (exit 1)", file=sys.stderr)
        return 1
    return 0


def _write_scene(result: Calibration, base: Scene, record: Record, args: argparse.Namespace,
                 drive: SampledDrive | None, duration: float) -> None:  # fmt: skip
    """CALIBRATED.yaml under the name asked for, or beside it with `undetermined` in its name (`undetermined_path`)."""
    from ..base.outputs import write_atomic

    undetermined = result.undetermined
    out = undetermined_path(args.out) if undetermined else args.out
    write_atomic(out, calibrated_yaml(result, base, record, args, drive, duration))
    if undetermined:
        print(f"wrote {out}, not {args.out}: {', '.join(undetermined)} undetermined (the scene holds the "
              "model's best compromise, not a calibration)")  # fmt: skip
    else:
        print(f"wrote {args.out} (granchain simulate {args.out} reproduces the twin's output)")


def undetermined_path(out: str) -> str:
    """CALIBRATED.yaml -> CALIBRATED.undetermined.yaml: where a fit that leaves a key undetermined writes its scene."""
    path = Path(out)
    return str(path.with_name(f"{path.stem}.undetermined{path.suffix}"))


def _prepared(record: Record, base: Scene) -> Any:
    """The record's channels made lab-grade (`calibration.data.prepare`), None without an input channel."""
    from ..analysis.calibration.data import prepare
    from ..analysis.calibration.fit import refuse_unusable_channel

    if "input" not in record.channels:
        return None
    for name, x in record.channels.items():
        refuse_unusable_channel(name, x, f"{record.path}: ")
    return prepare(record.channels["output"], record.channels["input"], record.sample_rate, base.drive.frequency)


def _data(record: Record, prepared: Any, n: int, frequency: float) -> Any:
    """What the fit compares with: the first `n` samples, the input corrected, the noise as `prepare` found it."""
    from ..analysis.calibration.data import Data

    if prepared is None:
        return Data(record.channels["output"][:n], record.sample_rate, frequency=frequency)
    return Data(record.channels["output"][:n], record.sample_rate, input=prepared.input[:n],
                output_model=prepared.output_model, input_model=prepared.input_model,
                input_level=prepared.input_level, frequency=frequency)  # fmt: skip


def _dask_evaluator(client: Any) -> Any:
    """The global stage's evaluator on Dask: the points in one task per worker, each a batch-kernel call."""
    from ..analysis.calibration.model import local_evaluator

    workers = max(1, len(client.scheduler_info().get("workers", {})))

    def evaluate(scenes: list) -> list:
        size = max(1, -(-len(scenes) // workers))
        chunks = [scenes[i : i + size] for i in range(0, len(scenes), size)]
        outputs = client.gather(client.map(local_evaluator, chunks, pure=False))
        return [out for chunk in outputs for out in chunk]

    return evaluate


def _status() -> Any:
    """A one-line status on stderr (a terminal only); None clears it."""
    shown = [0]

    def say(text: str | None) -> None:
        if not sys.stderr.isatty():
            return
        line = "" if text is None else f"calibrating: {text}"
        sys.stderr.write("\r" + line.ljust(shown[0]) + ("\r" if text is None else ""))
        sys.stderr.flush()
        shown[0] = len(line)

    return say


def calibrated_yaml(result: Calibration, base: Scene, record: Record, args: argparse.Namespace,
                    drive: SampledDrive | None, duration: float) -> str:  # fmt: skip
    """CALIBRATED.yaml: the base scene with the fitted values, the record's drive, a pinned verlet solver and the
    whole record's duration, with the fit's provenance in its `calibration` section (which scenes read and keep)."""
    import copy
    import datetime

    from .. import __version__
    from ..analysis.calibration.data import calibration_scene, steps_per_sample
    from ..base.yaml_input import dump_yaml
    from ..io.records import record_digest

    scene = result.scene
    rate = result.rate
    per_sample = steps_per_sample(scene, rate)
    base_every = base.time_grid(base.default_solver).every if base.default_solver.method == "verlet" else None
    every = base_every if base_every and per_sample % base_every == 0 else per_sample
    values = {k.name: k.value for k in result.keys}
    final = calibration_scene(base.replaced(values), rate, duration, drive, every)
    data = copy.deepcopy(dict(final.raw))
    data.pop("calibration", None)
    if drive is not None:
        out_folder = Path(args.out).resolve().parent
        data["horn"]["drive"]["measured"] = os.path.relpath(Path(record.path).resolve(), out_folder)
    data["name"] = f"{base.name}-calibrated"
    data["description"] = (f"{base.name} calibrated to {Path(record.path).name} by granchain calibrate: "
                           f"{', '.join(values)} fitted on {result.window * 1e6:.1f} us")  # fmt: skip
    data["calibration"] = {
        "source": str(Path(record.path).resolve()),
        "sha256": record_digest(record.path),
        "base_scene": args.scene or "(the session's stored scene)",
        "overrides": list(args.set),
        "drive": args.drive,
        "window": result.window,
        "fitted": {
            k.name: {
                "value": k.value,
                "sigma": k.sigma,
                "sigma_jacobian": k.sigma_jacobian,
                "sigma_input_noise": k.sigma_input,
                "start": k.start,
                "bounds": [k.low, k.high],
                "undetermined": k.undetermined,
                **({"reason": k.reason} if k.reason else {}),
            }
            for k in result.keys
        },  # fmt: skip
        "correlation": [[round(float(c), 6) for c in row] for row in result.correlation],
        "residual_rms": {
            "before": result.residual_before,
            "after": result.residual_after,
            "noise_floor": result.noise_floor,
        },  # fmt: skip
        **_lab_provenance(result),
        "evaluations": result.evaluations,
        "wall_time": round(result.wall_time, 3),
        "warnings": list(result.warnings),
        "granchain_version": __version__,
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
    }
    header = (f"# Calibrated by `granchain calibrate {Path(args.source).name}` ({time.strftime('%Y-%m-%d')}); "
              "the calibration section is provenance: scenes read it and keep it.\n")  # fmt: skip
    return header + dump_yaml(data)


def _lab_provenance(result: Calibration) -> dict:
    """The calibration section's noise-floor method, each channel's offset and drift, and the misfit test."""
    out: dict = {
        "noise_floor_method": result.noise_method,
        "levels": {
            level.channel: {"offset": level.offset, "offset_sigma": level.offset_sigma, "drift": level.drift,
                            "drift_sigma": level.drift_sigma, "method": level.method}
            for level in result.levels
        },
    }  # fmt: skip
    if result.misfit is not None:
        m = result.misfit
        out["misfit_test"] = {
            "ljung_box_q": m.q,
            "p": m.p,
            "level": m.level,
            "level_p": m.level_p,
            "threshold": m.threshold,
            "flagged": m.flagged,
            "looks_like": list(m.looks_like),
        }
    return out


def _drive_gain(args: argparse.Namespace) -> int:
    import yaml

    from ..analysis.calibration.drive_gain import fit_drive_gain
    from ..io.records import INSTRUMENTS_METADATA

    record, base = _record_and_base(args)
    info = record.metadata.get(INSTRUMENTS_METADATA)
    if not record.session or info is None:
        raise FileError(f"{record.path}: holds no {INSTRUMENTS_METADATA} record (the generator settings sent): "
                        "--drive-gain needs a session recorded with granchain run --instruments --record")  # fmt: skip
    if "input" not in record.channels:
        raise FileError(f"{record.path}: has no input channel (the horn tip's velocity): the lab file's digitizer "
                        "must record it (digitizer.channels.input)")  # fmt: skip
    try:
        bursts = yaml.safe_load(info.get("bursts", "")) or []
        if not isinstance(bursts, list) or not all(isinstance(b, dict) for b in bursts):
            raise ValueError("not a list of bursts")
        for b in bursts:
            if "vpp" not in b:
                raise FileError(f"{record.path}: its generator was the model (the lab file has no function_generator "
                                "section): no volts were sent, so there is no gain to fit")  # fmt: skip
            for key in ("trigger_time", "frequency", "cycles", "vpp"):
                float(b[key])
    except (yaml.YAMLError, ValueError, KeyError, TypeError) as exc:
        raise FileError(f"{record.path}: its {INSTRUMENTS_METADATA} record is damaged ({exc})") from None
    if not bursts:
        raise FileError(f"{record.path}: its {INSTRUMENTS_METADATA} record lists no burst sent")
    gain = fit_drive_gain(base, record.times, record.channels["input"], bursts)
    sent = ", ".join(f"{float(b['vpp']):.4g} Vpp" for b in bursts)
    print(f"session {record.path}: lab file {info.get('lab_path', '?')}, {len(bursts)} burst(s) sent ({sent}); "
          f"horn of {base.name}")  # fmt: skip
    for line in gain.lines(str(record.path)):
        print(line)
    return 0
