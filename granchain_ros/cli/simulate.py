"""`granchain simulate SCENE`: integrate a scene and print a one-screen summary."""

from __future__ import annotations

import argparse
import sys
import time

from .common import (
    EXIT_INTERRUPTED,
    ProgressBar,
    add_scene_arguments,
    check_simulation_memory,
    held_outputs,
    overrides,
    plot,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("simulate", help="integrate a scene and print a summary")
    add_scene_arguments(p, "built-in scene name (see `granchain scenes`) or a YAML file")
    p.add_argument("--out", metavar="FILE.npz", help="write t, u, v, force, horn_u, horn_v (SI units)")
    p.add_argument("--plot", metavar="FILE.png", help="write a waveform and spectrum figure")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..analysis.summary import summarize
    from ..base.outputs import Interrupts
    from ..io.records import with_measured_drive
    from ..physics import load_scene, simulate

    scene = with_measured_drive(load_scene(args.scene, overrides(args.set)))
    # Everything that can be refused is refused before the run: the outputs, the memory the output needs.
    with held_outputs([("--out", args.out), ("--plot", args.plot)], images=["--plot"]), Interrupts() as signals:
        solver = scene.default_solver
        check_simulation_memory(scene, solver)
        if solver.method == "auto":
            from ..analysis.accuracy import choose_solver

            choice = choose_solver(scene, solver.accuracy)
            print(choice.describe())
            solver = choice.solver
        bar = ProgressBar(f"simulating {scene.name}")

        def progress(fraction: float) -> None:
            bar(fraction)
            if fraction >= 1.0:  # the last piece is done: a signal from now on must not lose the result
                signals.saving()

        started = time.perf_counter()
        result = simulate(scene, solver, progress=progress, keep_partial=True)
        signals.saving()  # a signal from here on is counted, not acted on: what was computed is written first
        wall = time.perf_counter() - started
        if args.out and len(result.t) >= 2:
            result.save_npz(args.out)
        if result.interrupted:
            print(f"interrupted at t = {result.t[-1] * 1e6 if len(result.t) else 0:.1f} us; keeping the part computed")
        if result.error:
            print(f"granchain: simulation stopped: {result.error}", file=sys.stderr)
        for warning in result.warnings:
            print(f"warning: {warning}", file=sys.stderr)
        interrupted = result.interrupted or signals.received > 0
        if len(result.t) < 2:
            return 1 if result.error else EXIT_INTERRUPTED if interrupted else 0
        if args.out:
            print(f"wrote {args.out} (t, u, v, force, horn_u, horn_v in SI units)")
        summary = summarize(result.t, result.v, result.horn_v, scene)
        if solver.fixed_step:
            described = f"{scene.time_grid(solver).steps} steps of {solver.dt:g} s ({solver.method})"
        else:
            described = f"{solver.method}, rtol {solver.rtol:g}"
        effects = ", ".join(sorted(scene.effects)) or "none"
        print(f"scene {scene.name}: {described}, effects: {effects}; {wall:.2f} s wall")
        for line in summary.lines():
            print("  " + line)
        if args.plot:
            title = f"{scene.name}: velocities and output spectrum"
            plot(result.t, result.horn_v, result.output, args.plot, title, scene)
        interrupted = interrupted or signals.received > 0
    if result.error:
        return 1
    return EXIT_INTERRUPTED if interrupted else 0
