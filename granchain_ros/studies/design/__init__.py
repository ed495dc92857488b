"""`granchain design`: the chain and drive that emit a wanted impulse train, with its margin (issue 25).

`design(target, budget=...)` (search.py) returns a `DesignResult`; `design_grid(target, levels=...)` (grid.py)
evaluates every cell of a regular grid over the search space instead and returns a `GridResult`; target.py
reads TARGET.yaml.
"""

from .grid import GridResult, design_grid
from .search import Candidate, DesignResult, Margin, Verification, design, round_seed, violations
from .target import Target, TargetError, load_target, parse_target

__all__ = ["Candidate", "DesignResult", "GridResult", "Margin", "Target", "TargetError", "Verification", "design",
           "design_grid", "load_target", "parse_target", "round_seed", "violations"]  # fmt: skip
