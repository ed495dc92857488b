"""`granchain twin SOURCE --scene C.yaml [--assimilate]`: the twin replayed offline on a record of the rig."""

from __future__ import annotations

import argparse
import os
import time
from typing import TYPE_CHECKING

import numpy as np

from ..base.errors import FileError, OptionError, SceneError
from .common import held_outputs, overrides, positive_int

if TYPE_CHECKING:
    from ..analysis.assimilation import AssimilationSettings, EnsembleTwin, TwinSamples
    from ..physics.scene import Scene

#: The largest seed (the twin node's `seed` parameter has the same range).
MAX_SEED = 2**63 - 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("twin", help="replay the twin (open loop, or assimilating the output) on a record of the rig")
    p.add_argument("source", metavar="SOURCE", help="a session (.mcap, bag folder) or an export with input and output "
                   "channels (as granchain calibrate reads it)")  # fmt: skip
    p.add_argument("--scene", required=True, metavar="C.yaml", help="the twin's scene (a calibrated scene, verlet)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key of the scene")
    p.add_argument("--assimilate", action="store_true", help="an ensemble Kalman filter keeps the twin on the "
                   "record's output (docs/twin.md, Assimilation); default: driven by the input alone")  # fmt: skip
    p.add_argument("--members", type=positive_int, help="with --assimilate: ensemble members (4 .. 1024; default 32)")
    p.add_argument("--block", type=positive_int, help="with --assimilate: output samples per update (1 .. 1000; "
                   "default 5)")  # fmt: skip
    p.add_argument("--seed", type=int, help=f"with --assimilate: seed of the members' drive noise (0 .. {MAX_SEED}; "
                   "default 0)")  # fmt: skip
    p.add_argument("--out", metavar="FILE.npz", help="write t, measured, forecast, residual, innovation, spread")
    p.set_defaults(func=run)


def settings_from(args: argparse.Namespace) -> AssimilationSettings:
    """The ensemble's settings from the command line, each checked (one line naming the option); an ensemble option
    without --assimilate is refused (the open-loop twin has no ensemble: it would be ignored)."""
    from ..analysis.assimilation import AssimilationSettings

    given = {name: getattr(args, name) for name in ("members", "block", "seed")}
    for name, value in given.items():
        if value is not None and not args.assimilate:
            raise OptionError(f"--{name}", value, "goes with --assimilate (the open-loop twin has no ensemble)")
    members, block, seed = (32 if given["members"] is None else given["members"], 5 if given["block"] is None
                            else given["block"], 0 if given["seed"] is None else given["seed"])  # fmt: skip
    if not 4 <= members <= 1024:
        raise OptionError("--members", members, "4 .. 1024")
    if not 1 <= block <= 1000:
        raise OptionError("--block", block, "1 .. 1000 output samples")
    if not 0 <= seed <= MAX_SEED:
        raise OptionError("--seed", seed, f"a whole number 0 .. {MAX_SEED}")
    return AssimilationSettings(members=members, block=block, seed=seed, assimilate=args.assimilate)


def run(args: argparse.Namespace) -> int:
    if args.out and not str(args.out).endswith(".npz"):
        raise OptionError("--out", args.out, "is an NPZ file: give a name ending in .npz")
    if args.out and os.path.realpath(args.out) == os.path.realpath(args.source):  # an NPZ export as the source
        raise OptionError("--out", args.out, "is the record being read (SOURCE): give the output another name")
    settings = settings_from(args)
    with held_outputs([("--out", args.out)]):
        return _replay(args, settings)


def _replay(args: argparse.Namespace, settings: AssimilationSettings) -> int:
    from ..io.records import read_record
    from ..physics.scene import load_scene

    record = read_record(args.source)
    for channel in ("input", "output"):
        if channel not in record.channels:
            raise FileError(f"{record.path}: has no {channel} channel; the twin needs both (input drives it, output "
                            "is compared)")  # fmt: skip
    scene = load_scene(args.scene, overrides(args.set))
    started = time.perf_counter()
    samples, twin = replay(scene, record.sample_rate, record.channels["input"], record.channels["output"], settings)
    wall = time.perf_counter() - started
    for line in replay_lines(scene, samples, twin, record.sample_rate, wall, args.source):
        print(line)
    if args.out:
        from ..base.outputs import atomic_output

        t = (samples.first + np.arange(len(samples.forecast))) / record.sample_rate
        measured = record.channels["output"][samples.first : samples.first + len(t)]
        with atomic_output(args.out, "wb") as f:
            np.savez(f, t=t, measured=measured, forecast=samples.forecast, residual=samples.residual,
                     innovation=samples.innovation, spread=samples.spread)  # fmt: skip
        print(f"wrote {args.out} (t, measured, forecast, residual, innovation, spread in SI units)")
    return 0


def replay(scene: Scene, rate: float, input_channel: np.ndarray, output_channel: np.ndarray,
           settings: AssimilationSettings) -> tuple[TwinSamples, EnsembleTwin]:  # fmt: skip
    """The twin of `scene` over a record at `rate` [Hz] (both channels from the twin's t = 0), noise floors estimated
    from the record; refused with one line when the scene cannot take it."""
    from ..analysis.assimilation import assimilate
    from ..analysis.calibration.data import noise_floor
    from ..physics.measured import LOOKAHEAD

    check_twin_rate(scene, rate)
    samples = min(len(input_channel) - LOOKAHEAD - 1, len(output_channel) - 1)
    if samples < settings.block + 1:
        need = f"{settings.block + 1} of the output (--block {settings.block} and one)" if settings.assimilate else \
            f"{settings.block + 1} of the output"  # fmt: skip
        raise FileError(f"the record's {len(output_channel)} samples are too few for the twin: it needs {need} and "
                        f"{LOOKAHEAD + 1} more of the input")  # fmt: skip
    duration = min(scene.duration, samples / rate)
    noise_out = noise_floor(output_channel, rate)
    noise_in = noise_floor(input_channel, rate)
    if not (noise_out > 0 and np.isfinite(noise_out)) or (settings.assimilate and not np.isfinite(noise_in)):
        raise FileError(f"the record's noise floor cannot be estimated (output {noise_out:g}, input {noise_in:g} m/s):"
                        " a flat or too short channel")  # fmt: skip
    out, twin = assimilate(scene, rate, input_channel, output_channel, noise_out, noise_in, settings, duration)
    return out, twin


def check_twin_rate(scene: Scene, rate: float) -> None:
    """SceneError unless the assimilating twin of `scene` can follow a record at `rate` [Hz]: verlet, a whole
    number of steps between two samples."""
    if scene.default_solver.method != "verlet":
        raise SceneError("solver.method", scene.default_solver.method, "the twin steps with verlet")
    per_sample = 1.0 / (rate * scene.default_solver.dt)
    if abs(per_sample - round(per_sample)) > 1e-6 * per_sample or round(per_sample) < 1:
        raise SceneError("solver.dt", scene.default_solver.dt, f"a whole number of steps between two samples at "
                         f"{rate:g} Hz (a scene from granchain calibrate has one)")  # fmt: skip


def replay_lines(scene: Scene, samples: TwinSamples, twin: EnsembleTwin, rate: float, wall: float,
                 source: object) -> list[str]:  # fmt: skip
    """What `granchain twin` prints: the residual (whole, fitted window, per 50 us), the change flag, the cost."""
    from ..analysis.assimilation import residual_summary

    window = (scene.raw.get("calibration") or {}).get("window")
    s = twin.settings
    kind = (f"assimilating (ensemble Kalman filter, {s.members} members, update every {s.block} samples)"
            if s.assimilate else "open loop (driven by the input channel alone)")  # fmt: skip
    summary = residual_summary(samples.residual, rate, twin.output_noise, window)
    lines = [f"twin {scene.name} on {source}: {kind}", *summary.lines("forecast residual" if s.assimilate else
                                                                        "residual")]  # fmt: skip
    if s.assimilate:
        lines.append(f"  ensemble spread of the output, mean {float(np.mean(samples.spread)):.3g} m/s; normalised "
                     f"innovation rms {float(np.sqrt(np.mean(samples.innovation**2))):.3g}")  # fmt: skip
    if s.assimilate and twin.flagged_at is not None:
        lines.append(f"  change flag: raised at {twin.flagged_at / rate * 1e6:.1f} us (the rig no longer behaves as "
                     "the scene)")  # fmt: skip
    elif s.assimilate:
        lines.append("  change flag: not raised")
    simulated = len(samples.residual) / rate
    lines.append(f"  {simulated * 1e6:.1f} us of record in {wall:.2f} s wall ({wall / simulated:.3g} x the record's "
                 "duration)")  # fmt: skip
    return lines
