"""Resource limits checked before work starts: a memory budget for outputs held in memory, a row limit for sweeps.

Base layer: imports only `granchain_ros.base.errors`. docs/robustness.md states the defaults.

- The memory budget is a share of this machine's physical memory (read with ``os.sysconf``),
  50% by default; ``GRANCHAIN_MEMORY_BUDGET`` changes it, as a percentage (``80%``) or a size
  (``8GB``, ``512MiB``, ``2e9``: bytes). A run whose output (held in memory until it is written)
  would take more is refused up front with the bytes it needs and what to change.
- A sweep may have at most 100000 rows by default; ``GRANCHAIN_SWEEP_MAX_ROWS`` changes it.
"""

from __future__ import annotations

import math
import os
import re

from .errors import InputError, OptionError, SceneError

MEMORY_VARIABLE = "GRANCHAIN_MEMORY_BUDGET"
DEFAULT_MEMORY_BUDGET = "50%"
ROWS_VARIABLE = "GRANCHAIN_SWEEP_MAX_ROWS"
DEFAULT_SWEEP_MAX_ROWS = 100_000

_UNITS = {"": 1, "b": 1, "k": 1e3, "kb": 1e3, "m": 1e6, "mb": 1e6, "g": 1e9, "gb": 1e9, "t": 1e12, "tb": 1e12,
          "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40}  # fmt: skip
_SIZE = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][+-]?[0-9]+)?)\s*([a-zA-Z]*)\s*$")


def physical_memory() -> int:
    """Bytes of physical memory of this machine (os.sysconf)."""
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def size(n: float) -> str:
    """Bytes in words: "13.6 GB", "512 kB" (powers of 1000)."""
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= scale:
            return f"{n / scale:.3g} {unit}"
    return f"{int(n)} bytes"


def memory_budget() -> tuple[int, str]:
    """(bytes, how they were set) of the memory budget: ``GRANCHAIN_MEMORY_BUDGET``, default 50% of physical memory."""
    text = os.environ.get(MEMORY_VARIABLE, "").strip() or DEFAULT_MEMORY_BUDGET
    allowed = "must be a percentage of physical memory (50%) or a size in bytes (8GB, 512MiB, 2e9)"
    if text.endswith("%"):
        try:
            percent = float(text[:-1])
        except ValueError:
            raise OptionError(MEMORY_VARIABLE, text, allowed) from None
        if not (math.isfinite(percent) and 0 < percent <= 100):
            raise OptionError(MEMORY_VARIABLE, text, "a percentage must be in (0, 100]")
        total = physical_memory()
        return int(total * percent / 100), f"{percent:g}% of {size(total)} physical memory"
    match = _SIZE.match(text)
    if match is None or match[2].lower() not in _UNITS:
        raise OptionError(MEMORY_VARIABLE, text, allowed)
    value = float(match[1]) * _UNITS[match[2].lower()]
    if not (math.isfinite(value) and value >= 1):
        raise OptionError(MEMORY_VARIABLE, text, allowed)
    return int(value), f"{MEMORY_VARIABLE}={text}"


def check_memory(needed: float, what: str, change: str, error: type[InputError] = SceneError) -> None:
    """Refuse (one `error` line) work whose output needs `needed` bytes of memory, when that exceeds the budget.

    `what` says what the bytes hold ("paper-10: 50000001 output samples of 34 values"), `change`
    what to change in the input to need less.
    """
    budget, how = memory_budget()
    if needed > budget:
        raise error(f"{what} would take {size(needed)} of memory, more than the budget of {size(budget)} ({how}); "
                    f"{change}, or set {MEMORY_VARIABLE} (e.g. 80% or 32GB)")  # fmt: skip


#: Peak memory of a simulation against the size of its output arrays: the blocks, the arrays they are joined into,
#: and the checks and summary of them (measured: 1.18 GB above a short run's for 408 MB of output, docs/robustness.md).
SIMULATION_PEAK = 3


def simulation_bytes(samples: int, spheres: int) -> int:
    """Peak bytes a simulation's output takes in memory: t, u, v (N each), force (N+1), horn_u, horn_v as float64,
    `SIMULATION_PEAK` times over."""
    return SIMULATION_PEAK * 8 * samples * (3 * spheres + 4)


def max_sweep_rows() -> int:
    """The largest sweep accepted: ``GRANCHAIN_SWEEP_MAX_ROWS``, default 100000."""
    text = os.environ.get(ROWS_VARIABLE, "").strip()
    if not text:
        return DEFAULT_SWEEP_MAX_ROWS
    try:
        value = int(text)
    except ValueError:
        raise OptionError(ROWS_VARIABLE, text, "must be a whole number >= 1") from None
    if value < 1:
        raise OptionError(ROWS_VARIABLE, text, "must be a whole number >= 1")
    return value
