"""The physics: scenes (the problem), solvers and integrators (the algorithm), `simulate` (the solve).

The ground floor of granchain: it imports nothing from instruments, analysis, io, viz,
nodes, sweeps, benchmarks or the command line (tests/test_layers.py holds it to that).
"""

from .contact import ChainConstants, chain_constants
from .methods import METHODS
from .methods.base import Block
from .methods.verlet import ChainStepper
from .model import EffectSet
from .scene import EFFECTS, Scene, builtin_scenes, load_scene, scene_from_dict
from .simulate import SimulationResult, iter_blocks, simulate
from .solver import Solver

__all__ = [
    "EFFECTS",
    "METHODS",
    "Block",
    "ChainConstants",
    "ChainStepper",
    "EffectSet",
    "Scene",
    "SimulationResult",
    "Solver",
    "builtin_scenes",
    "chain_constants",
    "iter_blocks",
    "load_scene",
    "scene_from_dict",
    "simulate",
]
