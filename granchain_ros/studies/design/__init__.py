"""`granchain design`: the chain and drive that emit a wanted impulse train, with its margin (issue 25).

`design(target, budget=...)` (search.py) returns a `DesignResult`; target.py reads TARGET.yaml.
"""

from .search import Candidate, DesignResult, Margin, Verification, design, round_seed, violations
from .target import Target, TargetError, load_target, parse_target

__all__ = ["Candidate", "DesignResult", "Margin", "Target", "TargetError", "Verification", "design", "load_target",
           "parse_target", "round_seed", "violations"]  # fmt: skip
