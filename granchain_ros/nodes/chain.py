"""chain node: integrates the granular chain fed by the horn's tip motion; the source of /clock.

Every node of the graph runs on the simulated time this node publishes after each block (on
/clock, which each rig remaps to its own: `NS/clock`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from granchain_msgs.msg import ChainState, TipMotion
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from ..errors import SceneError
from ..physics.scene import Scene, load_scene, parse_override, scene_from_dict, yaml_load
from ..physics.simulate import feed_tip_block
from ..physics.stability import check_step
from ..physics.stepper import Block, ChainStepper
from .common import CLOCK_TOPIC, ERROR, OK, GranchainNode, clock_qos, reader_qos, spin_node, stream_qos
from .convert import from_field, stamp, to_field
from .horn import TIP_TOPIC
from .parameters import Changes, ParameterSpec, check_table

STATE_TOPIC = "chain/state"
#: header.frame_id of a chain state: the whole chain (every sphere, and the horn tip driving it).
STATE_FRAME = "chain"


def scene_from_parameters(scene: str, overrides: list[str] | None, scene_yaml: str) -> Scene:
    """The chain node's scene: `scene_yaml` (a whole scene) when given, else `scene` plus KEY=VALUE overrides."""
    if scene_yaml:
        result = scene_from_dict(yaml_load(scene_yaml))
    else:
        result = load_scene(scene, dict(parse_override(o) for o in overrides or []))
    if result.default_solver.method != "verlet":
        raise SceneError("solver.method", result.default_solver.method, "the chain node steps with verlet")
    check_step(result)
    return result


def state_message(block: Block, sequence: int, scene: Scene, dt: float) -> ChainState:
    """A ChainState message for a block of decimated output."""
    msg = ChainState(
        sequence=sequence,
        first_step=block.first_step,
        sample_rate=scene.output_rate,
        spheres=scene.spheres,
        samples=len(block),
        radius=scene.radius,
        displacement=to_field(block.u),
        velocity=to_field(block.v),
        contact_force=to_field(block.force),
        horn_displacement=to_field(block.horn_u),
        horn_velocity=to_field(block.horn_v),
    )
    msg.header.stamp = stamp(block.first_step * dt)
    msg.header.frame_id = STATE_FRAME
    return msg


def _check_overrides(value: list[str], others: Mapping[str, Any]) -> list[str]:
    scene_from_parameters(others["scene"], value, "")
    return value


def _check_scene_name(value: str, others: Mapping[str, Any]) -> str:
    scene_from_parameters(value, others["set"], "")
    return value


def _check_scene_yaml(value: str, others: Mapping[str, Any]) -> str:
    if value:
        scene_from_parameters("", [], value)
    return value


#: The chain node's parameters (docs/nodes.md shows them). `set` comes first: the scene's check applies it.
PARAMETERS = check_table([
    ParameterSpec("set", list, [], "scene overrides KEY=VALUE, applied to scene", changes=Changes.UNTIL_RUN,
                  allowed="KEY=VALUE, keys of the scene", check=_check_overrides),
    ParameterSpec("scene", str, "paper-6", "built-in scene name or scene YAML file", changes=Changes.UNTIL_RUN,
                  allowed="a scene that loads, solver verlet", check=_check_scene_name),
    ParameterSpec("scene_yaml", str, "", "a whole scene as YAML text; wins over scene and set when not empty",
                  changes=Changes.UNTIL_RUN, allowed="a scene that loads, solver verlet", check=_check_scene_yaml),
])  # fmt: skip


class ChainNode(GranchainNode):
    """The granular chain; its parameters are `PARAMETERS` (the table in docs/nodes.md).

    A change of the scene is applied right away (the scene is rebuilt) until the first tip
    motion arrives; from then on the scene is fixed.
    """

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("chain", sim_time=False, **kwargs)
        self.declare_table(PARAMETERS)
        self.scene = self._scene()
        self.stepper = ChainStepper(self.scene)
        self._sequence = 0
        self._expected_tip = 0
        self.done = False
        self._state_pub = self.create_publisher(ChainState, STATE_TOPIC, stream_qos())
        self._clock_pub = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
        self.create_subscription(TipMotion, TIP_TOPIC, self._on_tip, reader_qos())
        self.add_post_set_parameters_callback(self._on_scene_changed)
        self._publish_clock()
        self._report_ready()

    def _scene(self) -> Scene:
        return scene_from_parameters(self.value("scene"), self.value("set"), self.value("scene_yaml"))

    def _report_ready(self) -> None:
        self.report(OK, f"ready: {self.scene.name}, {self.scene.spheres} spheres, {self.stepper.grid.steps} steps")

    def _on_scene_changed(self, params: list[Parameter]) -> None:
        """Post-set callback: the values are set; rebuild the scene (only before the run: then they are fixed)."""
        if not any(p.name in ("scene", "set", "scene_yaml") for p in params):
            return
        self.scene = self._scene()  # the checks built this scene already: it loads
        self.stepper = ChainStepper(self.scene)
        self._report_ready()

    def _publish_clock(self) -> None:
        self._clock_pub.publish(Clock(clock=stamp(self.stepper.time)))

    def _on_tip(self, msg: TipMotion) -> None:
        if self.done:
            return
        if not self.stepper.started:
            self.begin_run()
        if msg.sequence != self._expected_tip or abs(msg.sample_rate * self.stepper.grid.dt - 1.0) > 1e-9:
            self.report(
                ERROR,
                f"tip motion block {msg.sequence} (first step {msg.first_step}, rate "
                f"{msg.sample_rate:g} Hz) does not continue block {self._expected_tip - 1} at "
                f"1/dt = {1 / self.stepper.grid.dt:g} Hz",
            )
            return
        self._expected_tip += 1
        try:
            block = feed_tip_block(self.stepper, msg.first_step, from_field(msg.displacement), from_field(msg.velocity))
        except Exception as exc:  # a non-finite state, an inconsistent stream: report, stay up
            self.report(ERROR, f"integration stopped at step {self.stepper.step}: {exc}")
            self.done = True
            return
        if block is not None and len(block):
            self._state_pub.publish(state_message(block, self._sequence, self.scene, self.stepper.grid.dt))
            self._sequence += 1
        self._publish_clock()
        if self.stepper.step >= self.stepper.grid.steps:
            self.done = True
            # With plasticity the stepper carries each contact's history; the largest permanent dent [m] is reported.
            plastic = self.scene.has("plasticity")
            dent = {"residual_overlap": float(self.stepper.plastic_history[2].max())} if plastic else {}
            self.report(OK, "done", simulated_time=self.stepper.time, state_blocks=self._sequence, **dent)


def main(args: list[str] | None = None) -> int:
    return spin_node(ChainNode, args)
