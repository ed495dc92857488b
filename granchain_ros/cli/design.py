"""`granchain design TARGET.yaml`: the chain and drive that emit a wanted impulse train, with its margin."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .common import EXIT_INTERRUPTED, ProgressBar, add_dask_arguments, held_outputs, positive_int


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("design", help="find the chain and drive that meet a target impulse train (Optuna + batch)",
                       description="Search the space of TARGET.yaml for a chain and drive that emit the target "
                       "train, measure its margin, verify it with dop853 and write it as a scene.")  # fmt: skip
    p.add_argument("target", metavar="TARGET.yaml")
    p.add_argument("--budget", type=positive_int, help="candidate scenes in all (default 200)")
    p.add_argument("--seed", type=int, help="seed of the samplers (each round's is derived from it; default 0)")
    p.add_argument("--grid", type=_whole, metavar="N", help="no search: evaluate every cell of a regular grid over "
                   "the search space (every sphere count and set member, N levels of each range, log-spaced where "
                   "the search samples on a log scale), then the meeting cells' full contacts, margin and "
                   "verification as a search's; --budget, --seed, --study, --study-name and --sampler do not "
                   "apply")  # fmt: skip
    p.add_argument("--study", metavar="URL", help="Optuna storage (default sqlite:///DESIGN.db beside --out); "
                   "a study already there is resumed")  # fmt: skip
    p.add_argument("--study-name", metavar="NAME", help="the study's name (default: derived from the target)")
    p.add_argument("--round", type=positive_int, metavar="N", help="candidates per round (one batch call; "
                   "default: the target's round, else 64)")  # fmt: skip
    p.add_argument("--sampler", choices=("tpe", "nsga2"), help="TPE (default) or NSGA-II "
                   "(violation and peak as two objectives)")  # fmt: skip
    p.add_argument("--scene", metavar="SCENE", help="base scene (built-in or a calibrated YAML); replaces the "
                   "target's scene")  # fmt: skip
    p.add_argument("--lab", metavar="LAB.yaml", help="the lab's instruments: print the generator's drive line")
    p.add_argument("--out", default="DESIGN.yaml", metavar="DESIGN.yaml", help="the design as a scene (default "
                   "DESIGN.yaml); the closest candidate goes to DESIGN.closest.yaml when none meets")  # fmt: skip
    p.add_argument("--report", metavar="DIR", help="figures: trade-off front, margin map, waveform and spectrum")
    add_dask_arguments(p)
    p.set_defaults(func=run)


def _whole(text: str) -> int:
    """An argparse type: a whole number (its range is the API's to check: `grid.check_levels`)."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None


#: The search's flags a grid has no use for, and their defaults.
SEARCH_ONLY = {"budget": 200, "seed": 0, "study": None, "study_name": None, "sampler": "tpe"}


def _closest_path(out: str) -> str:
    path = Path(out)
    return str(path.with_name(path.stem + ".closest" + (path.suffix or ".yaml")))


def run(args: argparse.Namespace) -> int:
    from ..base.errors import OptionError
    from ..base.outputs import Interrupts, write_atomic
    from ..studies.cluster import check_scheduler, check_workers
    from ..studies.design import design, design_grid, load_target
    from ..studies.design.grid import check_levels
    from ..studies.design.report import lab_line, summary_lines

    check_workers(args.workers)
    check_scheduler(args.scheduler)
    if args.grid is not None:
        check_levels(args.grid)
        for name in SEARCH_ONLY:
            if getattr(args, name) is not None:
                flag = "--" + name.replace("_", "-")
                raise OptionError(f"{flag} = {getattr(args, name)}: a search's flag; --grid evaluates every cell "
                                  "and keeps no study (leave it out)")  # fmt: skip
    for name, default in SEARCH_ONLY.items():
        if getattr(args, name) is None:
            setattr(args, name, default)
    target = load_target(args.target, args.scene)
    lab = None
    if args.lab:
        from ..instruments.lab import load_lab

        lab = load_lab(args.lab)
    closest = _closest_path(args.out)
    study = args.study or "sqlite:///" + str(Path(args.out).with_suffix(".db"))
    what, unit = ("design grid", "cells") if args.grid is not None else ("design", "candidates")
    bar = ProgressBar(what, delay=0.0)

    def progress(done: int, total: int, best: float | None) -> None:
        shown = "none yet" if best is None else f"{best:.3g} m/s"
        bar.label = f"{what} {done}/{total} {unit}, best {shown}"
        bar(done / total if total else 1.0)

    outputs = [("--out", args.out), ("--out", closest)]
    with held_outputs(outputs, folders=[("--report", args.report)]), Interrupts(raising=False) as signals:
        common = dict(round_size=args.round, workers=args.workers, scheduler=args.scheduler, progress=progress,
                      keep_going=lambda: signals.received == 0)  # fmt: skip
        if args.grid is not None:
            result = design_grid(target, levels=args.grid, **common)
        else:
            result = design(target, budget=args.budget, seed=args.seed, study=study, study_name=args.study_name,
                            sampler=args.sampler, **common)  # fmt: skip
        signals.saving()
        if result.interrupted or signals.received:
            if args.grid is not None:
                print(f"design grid interrupted after {result.evaluated} of {result.cells} cells; nothing written "
                      "(a grid keeps no study: run the same command again to evaluate it whole)",
                      file=sys.stderr)  # fmt: skip
            else:
                print(f"design interrupted after {len(result.candidates)} of {args.budget} candidates; the study "
                      f"is kept in {result.study_url} ({result.study_name}): run the same command again to resume",
                      file=sys.stderr)  # fmt: skip
            return EXIT_INTERRUPTED
        for line in summary_lines(result):
            print(line)
        if result.found:
            write_atomic(args.out, result.design_yaml())
            print(f"wrote {args.out}")
            print(lab_line(result.scene, lab))
        elif result.closest_scene is not None:
            write_atomic(closest, result.closest_scene.to_yaml())
            print(f"wrote the closest candidate to {closest} (it does not meet the target)")
        if args.report:
            from ..viz.design_figures import design_figures

            for path in design_figures(result, args.report):
                print(f"wrote {path}")
    if not result.found:
        print(f"granchain: no design meets the target: {result.binding}", file=sys.stderr)
        return 1
    return 0
