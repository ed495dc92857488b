"""`granchain bench {compile,throughput,pipeline,accuracy,effects,stress,calibrate,twin,sweep,design}`: ratios measured
side by side.

Each writes Markdown to the terminal; with `--markdown FILE` it also rewrites its own block of
FILE (`<!-- begin: granchain bench KIND -->` ... `<!-- end: ... -->`), stamped with the
command, the machine and the date, so the tables in docs/ are regenerated, never edited.
Each benchmark is a module of studies/benchmarks/ and one entry of `BENCHMARKS` below.
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .common import held_outputs, positive_float, positive_int

Emit = Callable[[str], None]


def _module(name: str) -> Any:  # noqa: ANN401 - the benchmark's module, imported when it runs (numba and all)
    return importlib.import_module(f"granchain_ros.studies.benchmarks.{name}")


def _scene(default: str | None = "paper-6") -> Callable[[argparse.ArgumentParser], None]:
    """The scene argument: optional with `default`, required when None."""

    def add(q: argparse.ArgumentParser) -> None:
        if default is None:
            q.add_argument("scene", help="scene (built-in name or YAML file)")
        else:
            q.add_argument("scene", nargs="?", default=default, help=f"scene (default {default})")

    return add


def _throughput_arguments(q: argparse.ArgumentParser) -> None:
    q.add_argument("--sizes", type=positive_int, nargs="+", default=[10, 100, 200, 1000], help="chain lengths")


def _pipeline_arguments(q: argparse.ArgumentParser) -> None:
    _scene()(q)
    q.add_argument("--duration", type=positive_float, metavar="T", help="simulated time [s]")


def _accuracy_arguments(q: argparse.ArgumentParser) -> None:
    _scene(None)(q)
    q.add_argument("--duration", type=positive_float, metavar="T", help="simulated time [s] (default: the scene's)")
    q.add_argument("--methods", nargs="+", help="integrators (default: all)")
    q.add_argument("--out", default=".", metavar="DIR", help="folder for the work-precision figure")


def _compile_arguments(q: argparse.ArgumentParser) -> None:
    _scene()(q)
    q.add_argument("--duration", type=positive_float, default=20e-6, metavar="T", help="simulated time [s]")
    q.add_argument("--methods", nargs="+", help="integrators (default: verlet rk4 dopri5 dop853 scipy_dop853)")


def _stress_arguments(q: argparse.ArgumentParser) -> None:
    q.add_argument("--hard", action="store_true", help="include the long cases")


def _design_arguments(q: argparse.ArgumentParser) -> None:
    q.add_argument("--budget", type=positive_int, default=2000, help="candidate scenes (default 2000, the goal's)")
    q.add_argument("--workers", type=positive_int, help="also time it on a Dask LocalCluster of N workers")


@dataclass(frozen=True)
class Benchmark:
    """One `granchain bench NAME`: its help, its own arguments, and what it runs (`measure(args, emit)`)."""

    name: str
    help: str
    arguments: Callable[[argparse.ArgumentParser], None] | None
    repeats: int | None  # the --repeats default; None: the benchmark takes no --repeats
    measure: Callable[[argparse.Namespace, Emit], object]
    block: Callable[[argparse.Namespace], str] | None = None  # its --markdown block (default: granchain bench NAME)


#: The benchmarks, in the order `granchain bench --help` lists them. A new one: a module of
#: studies/benchmarks/ and one entry here.
BENCHMARKS: tuple[Benchmark, ...] = (
    Benchmark("compile", "numba's compile time: each method's first call on a fresh cache against the cached call",
              _compile_arguments, 3,
              lambda a, emit: _module("compile").compile_times(a.scene, a.duration, **_methods(a), repeats=a.repeats,
                                                               emit=emit)),  # fmt: skip
    Benchmark("throughput", "ns per sphere-step of the chain kernel against a plain scalar loop",
              _throughput_arguments, 5,
              lambda a, emit: _module("throughput").throughput(sizes=a.sizes, repeats=a.repeats, emit=emit)),
    Benchmark("pipeline", "granchain run (the node graph) against granchain simulate, --rerun and --foxglove",
              _pipeline_arguments, 3,
              lambda a, emit: _module("pipeline").pipeline(a.scene, a.repeats, a.duration, emit=emit)),
    Benchmark("accuracy", "work-precision of every integrator against the reference", _accuracy_arguments, 3,
              lambda a, emit: _module("accuracy").accuracy(a.scene, methods=a.methods, out_dir=a.out,
                                                           repeats=a.repeats, window=a.duration, emit=emit),
              block=lambda a: f"granchain bench accuracy {a.scene}"),
    Benchmark("effects", "ns per step of the Verlet kernel for each effect set", _scene(), 5,
              lambda a, emit: _module("effects").effects(a.scene, repeats=a.repeats, emit=emit)),
    Benchmark("stress", "the stress suite's hard cases for every integrator", _stress_arguments, None,
              lambda a, emit: _module("stress").stress(hard=a.hard, emit=emit)),
    Benchmark("calibrate", "granchain calibrate on a synthetic 6-sphere session; the measured drive's accuracy",
              None, 1, lambda a, emit: _module("calibrate").calibrate_benchmark(repeats=a.repeats, emit=emit)),
    Benchmark("twin", "the assimilating twin over a 300 us record against the open-loop twin (goal 30 s)", None, 1,
              lambda a, emit: _module("twin").twin_benchmark(repeats=a.repeats, emit=emit)),
    Benchmark("sweep", "scenes per second: the batch kernel against one scene at a time", _scene(), 3,
              lambda a, emit: _module("sweep").sweep_throughput(a.scene, repeats=a.repeats, emit=emit)),
    Benchmark("design", "a whole granchain design (search, margin, verification) against its 60 s goal",
              _design_arguments, None,
              lambda a, emit: _module("design").design_benchmark(budget=a.budget, workers=a.workers, emit=emit)),
)  # fmt: skip


def _methods(args: argparse.Namespace) -> dict:
    """The --methods given, checked against the registry (none: the benchmark's default)."""
    if not args.methods:
        return {}
    from ..base.errors import OptionError
    from ..physics.methods import METHODS

    for method in args.methods:
        if method not in METHODS:
            raise OptionError("--methods", method, f"must be one of {', '.join(METHODS)}")
    return {"methods": tuple(args.methods)}


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (ratios measured side by side)")
    kinds = p.add_subparsers(dest="bench", required=True, metavar="{" + ",".join(b.name for b in BENCHMARKS) + "}")
    for b in BENCHMARKS:
        q = kinds.add_parser(b.name, help=b.help)
        if b.arguments:
            b.arguments(q)
        if b.repeats is not None:
            q.add_argument("--repeats", type=positive_int, default=b.repeats,
                           help="timed repeats (the minimum is reported)")  # fmt: skip
        q.add_argument("--markdown", metavar="FILE.md", help="also write the table into FILE's block")
        q.set_defaults(func=_run(b.measure, b.block))


def _run(
    measure: Callable[[argparse.Namespace, Callable[[str], None]], object],
    block: Callable[[argparse.Namespace], str] | None = None,
) -> Callable[[argparse.Namespace], int]:
    """A handler: run `measure`, printing its Markdown lines; with --markdown also write them into the file's block
    (checked and locked before the benchmark starts)."""

    def handler(args: argparse.Namespace) -> int:
        lines: list[str] = []

        def emit(line: str) -> None:
            print(line, flush=True)
            lines.append(line)

        if args.markdown and not str(args.markdown).endswith(".md"):
            from ..base.errors import OptionError

            raise OptionError("--markdown", args.markdown, "must be a Markdown file ending in .md")
        with held_outputs([("--markdown", args.markdown)], folders=[("--out", getattr(args, "out", None))]):
            measure(args, emit)
            if args.markdown:
                from .markdown import write_block

                name = block(args) if block else f"granchain bench {args.bench}"
                print(f"wrote {write_block(args.markdown, name, chr(10).join(lines))} ({name})")
        return 0

    return handler
