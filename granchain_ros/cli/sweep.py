"""`granchain sweep SWEEP.yaml`: many scenes on Dask, one Parquet row per scene."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..base.errors import OptionError
from .common import EXIT_INTERRUPTED, add_dask_arguments, rows_bar


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sweep", help="run a sweep of scenes on Dask, results in Parquet")
    p.add_argument("sweep", metavar="SWEEP.yaml")
    p.add_argument("--out", metavar="RESULTS.parquet", help="default: SWEEP.parquet beside the sweep file")
    add_dask_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..studies.cluster import check_scheduler, check_workers
    from ..studies.sweep import load_sweep, run_sweep

    check_workers(args.workers)
    check_scheduler(args.scheduler)
    sweep = load_sweep(args.sweep)
    if args.out is not None and not args.out.strip():  # `--out ''`: not the default name, silently
        raise OptionError("--out", args.out, "is empty; give the results file, or leave --out out for SWEEP.parquet")
    out = args.out or str(Path(args.sweep).with_suffix(".parquet"))
    report = run_sweep(sweep, out, scheduler=args.scheduler, workers=args.workers,
                       progress=rows_bar(f"sweep {Path(args.sweep).name}"))  # fmt: skip
    print(f"sweep {args.sweep}: {len(sweep.rows)} rows, {report.skipped} already done, {report.ran} run "
          f"({report.failed} failed) in {report.wall_time:.1f} s -> {out}")  # fmt: skip
    for row in report.rows:
        if row["status"] != "ok":
            print(f"  failed {row['row_id']}: {row['error']}")
    if report.interrupted:
        return EXIT_INTERRUPTED
    return 1 if report.failed else 0
