"""`granchain report {paper,regime-map} --out DIR` (and `granchain regime-map`, the same as `report regime-map`)."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager

from .common import add_dask_arguments, held_outputs, rows_bar


def _add_common(q: argparse.ArgumentParser) -> None:
    q.add_argument("--out", required=True, metavar="DIR")
    q.add_argument(
        "--quick",
        action="store_true",
        help="a small regime map (N = 3, 6, 10 x 6 amplitudes) and the first two effect sets, for tests; "
        "the shipped report uses the full map (N = 2..12 x 48 amplitudes) and every effect set",
    )
    add_dask_arguments(q)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="reports: the paper reproduction (paper) or the regime map (regime-map)")
    reports = p.add_subparsers(dest="report", required=True, metavar="{paper,regime-map}")
    q = reports.add_parser("paper", help="reproduce the paper's analyses: Markdown + PNG, with the regime map")
    _add_common(q)
    q.set_defaults(func=paper)
    for q in (reports.add_parser("regime-map", help="which chains lock into impulse trains, and at what drive "
                                 "(two sweeps: a 20-cycle burst and a 60-cycle drive)"),
              # The older spelling of `granchain report regime-map`.
              sub.add_parser("regime-map", help="the same as `granchain report regime-map`")):  # fmt: skip
        _add_common(q)
        q.add_argument("--markdown", metavar="FILE.md", help="also write the table into FILE's block "
                       "(<!-- begin: granchain report regime-map -->)")  # fmt: skip
        q.set_defaults(func=regime_map)


@contextmanager
def _checked(args: argparse.Namespace) -> Iterator[None]:
    """Refuse bad --workers, --scheduler or --out before the report starts; hold the folder's lock meanwhile."""
    from ..studies.cluster import check_scheduler, check_workers

    check_workers(args.workers)
    check_scheduler(args.scheduler)
    with held_outputs(folders=[("--out", args.out)]):
        yield


def paper(args: argparse.Namespace) -> int:
    from ..studies.report.effect_sets import EFFECT_SETS, quick_effect_sets
    from ..studies.report.regime import FULL_GRID, SMALL_GRID
    from ..studies.report.robustness import CHECKS, FAST_CHECKS
    from ..studies.report.writer import paper_report

    with _checked(args):
        path = paper_report(args.out, workers=args.workers, scheduler=args.scheduler, progress=rows_bar("regime map"),
                            grid=SMALL_GRID if args.quick else FULL_GRID,
                            effect_sets=quick_effect_sets() if args.quick else EFFECT_SETS,
                            status=rows_bar("the paper's drive"),
                            checks=FAST_CHECKS if args.quick else CHECKS)  # fmt: skip
    print(f"wrote {path} and its figures")
    return 0


def regime_map(args: argparse.Namespace) -> int:
    from ..studies.report.markdown import regime_summary, regime_table
    from ..studies.report.regime import FULL_GRID, SMALL_GRID
    from ..studies.report.writer import regime_map

    with _checked(args):
        result = regime_map(args.out, workers=args.workers, scheduler=args.scheduler, progress=rows_bar("regime map"),
                            grid=SMALL_GRID if args.quick else FULL_GRID)  # fmt: skip
    table = regime_table(result)
    print(table)
    print(regime_summary(result))
    for path in result.files:
        print(f"wrote {path}")
    if args.markdown:
        from .markdown import write_block

        name = "granchain report regime-map"
        print(f"wrote {write_block(args.markdown, name, table + chr(10) + chr(10) + regime_summary(result))} ({name})")
    return 0
