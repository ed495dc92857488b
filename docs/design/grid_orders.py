"""docs/design.md's exhaustive grid: f/2, f/3, f/4 and f/5 asked of one grid over the paper's chain family.

    nice -n 5 python docs/design/grid_orders.py LEVELS [CELLS.json]

The cells run once (for f/2, docs/design/grid-f2.target.yaml) and the same cells' measurements are judged
against f/3, f/4 and f/5 (`design_grid(..., measured=)`), as `granchain design grid-fK.target.yaml --grid
LEVELS` would judge them one order at a time; what each prints is what that command prints. CELLS.json:
every cell's parameters and measurements, for reading the grid again.
"""

from __future__ import annotations

import json
import sys
import time

from granchain_ros.studies.design import design_grid
from granchain_ros.studies.design.report import summary_lines


def main() -> None:
    levels = int(sys.argv[1])
    first = None
    for k in (2, 3, 4, 5):
        started = time.perf_counter()

        def progress(done: int, total: int, best: float | None, k: int = k) -> None:
            if done % 512 < 64 or done == total:
                print(f"f/{k}: {done}/{total} cells", file=sys.stderr, flush=True)

        r = design_grid(f"docs/design/grid-f{k}.target.yaml", levels=levels, measured=first, progress=progress)
        first = first or r
        print(f"== f/{k} ({time.perf_counter() - started:.1f} s)")
        for line in summary_lines(r):
            print(line)
        if not r.found:
            print(f"no design meets the target: {r.binding}")
        sys.stdout.flush()
    if len(sys.argv) > 2:
        cells = [{"cell": c.number, "params": c.params, "metrics": c.metrics} for c in first.candidates]
        with open(sys.argv[2], "w") as f:
            json.dump({"levels": levels, "axes": first.axes, "cells": cells}, f)


if __name__ == "__main__":
    main()
