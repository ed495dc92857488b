"""`granchain bench twin`: the assimilating twin over a 300 us record against the open-loop twin and `simulate`."""

from __future__ import annotations

import os
import time

import numpy as np

from ...physics import load_scene, simulate
from .common import Emit

#: The assimilating twin's goal on this 2-core machine (issue 23): a 300 us record processed in 30 s.
TWIN_GOAL = 30.0  # s


def twin_benchmark(repeats: int = 1, members: int = 32, block: int = 5, emit: Emit = print) -> dict:
    """The twin replayed over a synthetic 5-sphere session, open loop and assimilating; wall times and residuals.

    The session: paper-6 with 5 spheres, damping 0.38 N s/m, precompression 8.5 mN, horn Q = 30
    (the issue's clean session), simulated for 300 us; both channels at 10 MHz with 1 mm/s rms of
    white noise. The twin: the same keys, driven by the noisy input channel. "open loop": one
    member, no update (what `granchain run --twin` computes); "assimilating": the ensemble Kalman
    filter (`analysis.assimilation`); "simulate": one `simulate` of the measured-drive scene.
    """
    from ...analysis.assimilation import AssimilationSettings, assimilate
    from ...analysis.calibration.data import calibration_scene, noise_floor
    from ...physics.measured import SampledDrive

    rate, duration, noise = 10.0e6, 300e-6, 1.0e-3
    keys = {"chain.spheres": 5, "damping": 0.38, "precompression": 0.0085, "horn.q_factor": 30.0}
    truth = load_scene("paper-6", {**keys, "duration": duration + 5 / rate})
    run = simulate(truth)
    k = int(round(truth.output_rate / rate))
    rng = np.random.default_rng(23)
    tip = run.horn_v[::k] + noise * rng.standard_normal(len(run.horn_v[::k]))
    out = run.output[::k] + noise * rng.standard_normal(len(run.output[::k]))
    samples = int(round(duration * rate)) - 2
    base = load_scene("paper-6", keys)
    drive = SampledDrive(tip, rate, source="synthetic.csv")
    scene = calibration_scene(base, rate, samples / rate, drive)
    floors = noise_floor(out, rate), noise_floor(tip, rate)
    rows = []
    for label, settings in (("open loop (1 member, no update)", AssimilationSettings(assimilate=False, block=block)),
                            (f"assimilating ({members} members, update every {block} samples)",
                             AssimilationSettings(members=members, block=block))):  # fmt: skip
        walls, result = [], None
        for _ in range(repeats):
            started = time.perf_counter()
            result, _ = assimilate(scene, rate, tip, out, *floors, settings)
            walls.append(time.perf_counter() - started)
        ratio = float(np.sqrt(np.mean(result.residual**2))) / floors[0]
        rows.append((label, min(walls), ratio))
    started = time.perf_counter()
    simulate(scene)
    one = time.perf_counter() - started
    emit(f"A 300 us record of paper-6 with 5 spheres (damping 0.38 N s/m, precompression 8.5 mN, Q = 30), both "
         f"channels at 10 MHz with 1 mm/s rms noise, the twin on the same keys; {os.cpu_count()} cores; residual on "
         "the forecast (before the update that uses the sample) against the estimated noise floor.")  # fmt: skip
    emit("")
    emit("| twin | wall time | x the open-loop twin | wall / record's duration | residual / noise floor | goal |")
    emit("|---|---|---|---|---|---|")
    for label, wall, ratio in rows:
        goal = (f"<= {TWIN_GOAL:.0f} s ({'met' if wall <= TWIN_GOAL else 'missed'})" if "assimilating" in label
                else "")  # fmt: skip
        emit(f"| {label} | {wall:.2f} s | {wall / rows[0][1]:.1f} | {wall / duration:.3g} | {ratio:.2f} | {goal} |")
    emit(f"| one `simulate` of the scene (for scale) | {one:.2f} s | {one / rows[0][1]:.2f} | {one / duration:.3g} "
         "| | |")  # fmt: skip
    return {"open_loop": rows[0][1], "assimilating": rows[1][1], "ratio": rows[1][2], "simulate": one}
