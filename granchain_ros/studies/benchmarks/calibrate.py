"""`granchain bench calibrate`: `granchain calibrate` on a synthetic 6-sphere session; the measured drive's accuracy."""

from __future__ import annotations

import os
import time

import numpy as np

from ...physics import load_scene, simulate
from ...physics.scene import Scene
from .common import Emit, min_time

#: The calibration's goal on this 2-core machine (issue 14): a 6-sphere, 300 us session, two keys.
CALIBRATE_GOAL = 30.0  # s


def _measured_scene(scene: Scene, velocity: np.ndarray, rate: float) -> Scene:
    """`scene` driven by the tip velocity `velocity` [m/s] sampled at `rate` [Hz] (`Scene.driven_by`)."""
    from ...physics.measured import SampledDrive

    return scene.driven_by(SampledDrive(velocity, rate, source="synthetic.csv"))


def calibrate_benchmark(repeats: int = 1, emit: Emit = print) -> dict:
    """`granchain calibrate`'s work on a synthetic session, and what the measured drive costs in accuracy.

    The session: paper-6 (6 spheres, resonant horn) simulated for 300 us from damping 0.40 N s/m
    and precompression 0.018 N (away from the paper's 0.32 and 0.012), both channels sampled at
    10 MHz with 1 mm/s rms of white noise; the two keys fitted from the paper's values. Then the
    accuracy of the measured drive: the closed-form burst against the same burst sampled at
    10 MHz, without and with 1 mm/s rms noise, as the relative L2 of the output.
    """
    from ...analysis.calibration.data import Data, calibration_scene
    from ...analysis.calibration.fit import calibrate

    rate, duration, noise = 10.0e6, 300e-6, 1.0e-3
    truth = {"damping": 0.40, "precompression": 0.018}
    base = load_scene("paper-6")
    true_scene = base.replaced({**truth, "duration": duration + 5 / rate})
    run = simulate(true_scene)
    k = int(round(true_scene.output_rate / rate))
    rng = np.random.default_rng(14)
    tip = run.horn_v[::k] + noise * rng.standard_normal(len(run.horn_v[::k]))
    out = run.output[::k] + noise * rng.standard_normal(len(run.output[::k]))
    samples = int(round(duration * rate))
    short = base.replaced({"duration": duration})
    scene = calibration_scene(short, rate, samples / rate, _measured_scene(short, tip, rate).sampled_drive)
    data = Data(out[: samples + 1], rate, input=tip[: samples + 1])
    walls, result = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        result = calibrate(scene, list(truth), data)
        walls.append(time.perf_counter() - started)
    one = min_time(lambda: simulate(result.scene), 3)
    wall = min(walls)
    per = wall / result.evaluations
    emit(f"paper-6, 6 spheres, {duration * 1e6:.0f} us at {rate / 1e6:g} MHz, {noise * 1e3:g} mm/s rms noise on "
         f"both channels, keys {', '.join(truth)} fitted from the paper's values; "
         f"{os.cpu_count()} cores.")  # fmt: skip
    emit("")
    emit("| key | true | fitted | 1 sigma | error / sigma |")
    emit("|---|---|---|---|---|")
    for key in result.keys:
        emit(f"| {key.name} | {truth[key.name]:g} | {key.value:.5g} | {key.sigma:.2g} | "
             f"{(key.value - truth[key.name]) / key.sigma:+.2f} |")  # fmt: skip
    emit("")
    emit("| evaluations | wall time | goal | per evaluation | one `simulate` of the window | ratio |")
    emit("|---|---|---|---|---|---|")
    met = "met" if wall <= CALIBRATE_GOAL else "missed"
    emit(f"| {result.evaluations} | {wall:.1f} s | <= {CALIBRATE_GOAL:.0f} s ({met}) | {per * 1e3:.1f} ms "
         f"| {one * 1e3:.1f} ms | {per / one:.3f} |")  # fmt: skip
    emit("")
    emit(f"Residual rms after the fit {result.residual_after * 1e3:.3f} mm/s against the estimated noise floor "
         f"{result.noise_floor * 1e3:.3f} mm/s ({result.residual_after / result.noise_floor:.2f} x).")  # fmt: skip
    # what the measured drive costs: closed form against sampled, same scene
    reference = simulate(base.replaced({"duration": duration})).output
    t = np.arange(samples + 5) / rate
    closed = base.horn().tip_motion(t)[1]
    rows = []
    noisy = closed + noise * np.random.default_rng(0).standard_normal(len(t))
    for label, velocity in (("sampled at 10 MHz", closed), ("sampled at 10 MHz + 1 mm/s rms noise", noisy)):
        twin = simulate(_measured_scene(base.replaced({"duration": duration}), velocity, rate)).output
        rows.append((label, float(np.linalg.norm(twin - reference) / np.linalg.norm(reference))))
    emit("")
    emit("The measured drive's cost in accuracy (paper-6, 300 us): the output driven by the burst sampled at "
         "10 MHz against the closed-form burst, relative L2.")  # fmt: skip
    emit("")
    emit("| drive | relative L2 of the output |")
    emit("|---|---|")
    for label, l2 in rows:
        emit(f"| {label} | {l2:.2e} |")
    return {"evaluations": result.evaluations, "wall": wall, "per_evaluation": per, "simulate": one,
            "accuracy": dict(rows)}  # fmt: skip
