"""`granchain bench stress`: the stress suite's hard cases for every integrator (the cases: studies/stress.py)."""

from __future__ import annotations

from .common import Emit


def stress(hard: bool = False, emit: Emit = print) -> None:
    """The stress suite's table (`stress.table`): every integrator on each case, the long ones with `hard`."""
    from ..stress import table

    table(hard=hard, emit=emit)
