"""The physics: scenes (the problem), integrators (the algorithm), `simulate` (the solve)."""

from .contact import ChainConstants, chain_constants
from .scene import EFFECTS, Scene, builtin_scenes, load_scene, scene_from_dict
from .simulate import SimulationResult, iter_blocks, simulate
from .stepper import Block, ChainStepper

__all__ = [
    "EFFECTS",
    "Block",
    "ChainConstants",
    "ChainStepper",
    "Scene",
    "SimulationResult",
    "builtin_scenes",
    "chain_constants",
    "iter_blocks",
    "load_scene",
    "scene_from_dict",
    "simulate",
]
