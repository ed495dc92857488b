"""`granchain bench {throughput,pipeline,accuracy,effects,stress,sweep}`: ratios measured side by side.

Each writes Markdown to the terminal; with `--markdown FILE` it also rewrites its own block of
FILE (`<!-- begin: granchain bench KIND -->` ... `<!-- end: ... -->`), stamped with the
command, the machine and the date, so the tables in docs/ are regenerated, never edited.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from .common import held_outputs, positive_float, positive_int


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (ratios measured side by side)")
    kinds = p.add_subparsers(
        dest="bench", required=True, metavar="{throughput,pipeline,accuracy,effects,stress,sweep,calibrate}"
    )

    q = kinds.add_parser("throughput", help="ns per sphere-step of the chain kernel against a plain scalar loop")
    q.add_argument("--sizes", type=positive_int, nargs="+", default=[10, 100, 200, 1000], help="chain lengths")
    _common(q, repeats=5)
    q.set_defaults(func=_run(lambda a, emit: _bench().throughput(sizes=a.sizes, repeats=a.repeats, emit=emit)))

    q = kinds.add_parser("pipeline", help="granchain run (the node graph) against granchain simulate, and --rerun")
    q.add_argument("scene", nargs="?", default="paper-6", help="scene (default paper-6)")
    q.add_argument("--duration", type=positive_float, metavar="T", help="simulated time [s]")
    _common(q, repeats=3)
    q.set_defaults(func=_run(lambda a, emit: _bench().pipeline(a.scene, a.repeats, a.duration, emit=emit)))

    q = kinds.add_parser("accuracy", help="work-precision of every integrator against the reference")
    q.add_argument("scene", help="scene (built-in name or YAML file)")
    q.add_argument("--duration", type=positive_float, metavar="T", help="simulated time [s] (default: the scene's)")
    q.add_argument("--methods", nargs="+", help="integrators (default: all)")
    q.add_argument("--out", default=".", metavar="DIR", help="folder for the work-precision figure")
    _common(q, repeats=3)
    q.set_defaults(func=_run(lambda a, emit: _bench().accuracy(a.scene, methods=a.methods, out_dir=a.out,
                                                              repeats=a.repeats, window=a.duration, emit=emit),
                             block=lambda a: f"granchain bench accuracy {a.scene}"))  # fmt: skip

    q = kinds.add_parser("effects", help="ns per step of the Verlet kernel for each effect set")
    q.add_argument("scene", nargs="?", default="paper-6", help="scene (default paper-6)")
    _common(q, repeats=5)
    q.set_defaults(func=_run(lambda a, emit: _bench().effects(a.scene, repeats=a.repeats, emit=emit)))

    q = kinds.add_parser("stress", help="the stress suite's hard cases for every integrator")
    q.add_argument("--hard", action="store_true", help="include the long cases")
    q.add_argument("--markdown", metavar="FILE.md", help="also write the table into FILE's block")
    q.set_defaults(func=_run(_stress))

    q = kinds.add_parser("calibrate", help="granchain calibrate on a synthetic 6-sphere session; the measured "
                         "drive's accuracy")  # fmt: skip
    _common(q, repeats=1)
    q.set_defaults(func=_run(lambda a, emit: _bench().calibrate_benchmark(repeats=a.repeats, emit=emit)))

    q = kinds.add_parser("sweep", help="scenes per second: the batch kernel against one scene at a time")
    q.add_argument("scene", nargs="?", default="paper-6", help="scene (default paper-6)")
    _common(q, repeats=3)
    q.set_defaults(func=_run(lambda a, emit: _bench().sweep_throughput(a.scene, repeats=a.repeats, emit=emit)))


def _common(p: argparse.ArgumentParser, repeats: int) -> None:
    p.add_argument("--repeats", type=positive_int, default=repeats, help="timed repeats (the minimum is reported)")
    p.add_argument("--markdown", metavar="FILE.md", help="also write the table into FILE's block")


def _bench():  # noqa: ANN202 - the module, imported when a benchmark runs
    from ..studies import bench

    return bench


def _stress(args: argparse.Namespace, emit: Callable[[str], None]) -> None:
    from ..studies.stress import table

    table(hard=args.hard, emit=emit)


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
