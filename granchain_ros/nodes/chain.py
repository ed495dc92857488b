"""chain node: integrates the granular chain driven by the horn; the source of /clock.

The drive comes one of two ways, whichever the horn sends (the first message decides for the run):

- described (`horn/drive`, DriveSchedule): the chain evaluates the drive's closed form inside its
  kernel and steps at its own pace, `block_steps` steps per block (computed in a thread of its
  own, `AHEAD_BLOCKS` ahead of what it has published). A newer description takes effect from the
  next block computed; one whose bursts start before the time the chain has reached then arrived
  late (WARN: the motion before that time is not in the run).
- sampled (`horn/tip_motion`, TipMotion: a measured or external drive, or the horn with
  `publish: samples`): one block per tip-motion block, which must continue the last one.

After each block it publishes the block's state on `chain/state` (every output sample), every
k-th sample of it on `chain/state_decimated` (`decimated_rate`: what the 3-D view draws and a
recording keeps by default), and the simulated time reached on /clock (which each rig remaps to
its own: `NS/clock`): every node of the graph runs on it.
"""

from __future__ import annotations

import math
import queue
import threading
from typing import Any

from granchain_msgs.msg import ChainState, DriveSchedule, TipMotion
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from ..base.errors import SceneError
from ..physics import Block, ChainStepper
from ..physics.scene import Scene, load_scene, parse_override, scene_from_dict, yaml_load
from ..physics.simulate import BLOCK_STEPS, feed_tip_block
from ..physics.stability import check_step
from .common import CLOCK_TOPIC, ERROR, OK, WARN, GranchainNode, clock_qos, reader_qos, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field
from .horn import DRIVE_TOPIC, TIP_TOPIC, message_schedule
from .parameters import Changes, NodeParameters, Others, param

STATE_TOPIC = "chain/state"
DECIMATED_STATE_TOPIC = "chain/state_decimated"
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


def state_message(block: Block, sequence: int, scene: Scene, dt: float, sample_rate: float | None = None) -> ChainState:
    """A ChainState message for a block of output samples (at the scene's output rate unless `sample_rate` [Hz])."""
    msg = ChainState(
        sequence=sequence,
        first_step=block.first_step,
        sample_rate=scene.output_rate if sample_rate is None else sample_rate,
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


def decimation(scene: Scene, rate: float) -> int:
    """k: every k-th output sample makes a stream of at most `rate` [Hz] (the least such whole k); 0 for rate 0."""
    if rate <= 0.0:
        return 0
    return max(1, math.ceil(scene.output_rate / rate * (1.0 - 1e-12)))


def decimated_block(block: Block, every: int, k: int) -> Block | None:
    """The samples of `block` whose output-sample index (step / `every`) is a multiple of `k`; None when none is.

    Across consecutive blocks these make one uniform stream: t = 0, k, 2k, ... output samples.
    """
    first_index = block.first_step // every
    offset = (-first_index) % k
    if offset >= len(block):
        return None
    pick = slice(offset, None, k)
    return Block(block.t[pick], block.u[pick], block.v[pick], block.force[pick], block.horn_u[pick],
                 block.horn_v[pick], block.first_step + offset * every)  # fmt: skip


def _check_overrides(value: list[str], others: Others) -> list[str]:
    if not others.scene_yaml:  # (a whole scene wins: the scene_yaml check builds that one)
        scene_from_parameters(others.scene, value, "")
    return value


def _check_scene_name(value: str, others: Others) -> str:
    if not others.scene_yaml:
        scene_from_parameters(value, others.set, "")
    return value


def _check_scene_yaml(value: str, others: Others) -> str:
    if value:
        scene_from_parameters("", [], value)
    else:  # back to scene and set: they must make a scene
        scene_from_parameters(others.scene, others.set, "")
    return value


class ChainParameters(NodeParameters):
    """The chain node's parameters (docs/nodes.md shows them). `set` comes first: the scene's check applies it."""

    set: list[str] = param(
        [],
        "scene overrides KEY=VALUE, applied to scene",
        changes=Changes.UNTIL_RUN,
        allowed="KEY=VALUE, keys of the scene",
        check=_check_overrides,
    )
    scene: str = param(
        "paper-6",
        "built-in scene name or scene YAML file",
        changes=Changes.UNTIL_RUN,
        allowed="a scene that loads, solver verlet",
        check=_check_scene_name,
    )
    scene_yaml: str = param(
        "",
        "a whole scene as YAML text; wins over scene and set when not empty",
        changes=Changes.UNTIL_RUN,
        allowed="a scene that loads, solver verlet",
        check=_check_scene_yaml,
    )
    block_steps: int = param(
        BLOCK_STEPS,
        "integration steps per block with a described drive (a sampled one: the tip-motion blocks)",
        "",
        1,
        10_000_000,
        changes=Changes.UNTIL_RUN,
    )
    decimated_rate: float = param(
        1.0e6,
        "most samples per second on chain/state_decimated (every k-th output sample, k whole); 0: not published",
        "Hz",
        0.0,
        1.0e12,
        changes=Changes.UNTIL_RUN,
    )


PARAMETERS = ChainParameters.table


#: Blocks of a described drive the chain computes ahead of those it has published (bounds the memory held).
AHEAD_BLOCKS = 2


class ChainNode(GranchainNode):
    """The granular chain; its parameters are `PARAMETERS` (the table in docs/nodes.md).

    A change of the scene is applied right away (the scene is rebuilt) until the first drive
    message (a description or tip motion) arrives; from then on the scene is fixed.

    With a described drive the blocks are computed in a thread of the node's own, at most
    `AHEAD_BLOCKS` ahead of those published: the kernel releases the GIL, so the next block is
    integrated while the executor publishes this one and the other nodes take it. Publishing
    stays on the executor's thread, in block order; the numbers are those of one block after
    the other, as `simulate` computes them.
    """

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("chain", sim_time=False, **kwargs)
        self.params = self.declare_params(ChainParameters)
        self.scene = self._scene()
        self.stepper = ChainStepper(self.scene)
        self._sequence = 0
        self._decimated_sequence = 0
        self._expected_tip = 0
        self.drive = ""  # "described" or "sampled" once the first drive message has come
        self.done = False
        # A described drive: the newest schedule not yet taken by the worker (schedule, sequence, changed from [s]).
        self._pending: tuple[Any, int, float] | None = None
        self._lock = threading.Lock()
        self._ready: queue.Queue = queue.Queue()  # computed blocks (or a failure, or a late notice), in order
        self._slots = threading.Semaphore(AHEAD_BLOCKS)
        self._stop = threading.Event()
        self._worker: threading.Thread | None = None
        self._state_pub = self.create_publisher(ChainState, STATE_TOPIC, stream_qos())
        self._decimated_pub = self.create_publisher(ChainState, DECIMATED_STATE_TOPIC, stream_qos())
        self._clock_pub = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
        self.create_subscription(TipMotion, TIP_TOPIC, self._on_tip, reader_qos())
        self.create_subscription(DriveSchedule, DRIVE_TOPIC, self._on_drive, reader_qos())
        self._computed = self.create_guard_condition(self._publish_computed)  # triggered by the worker
        self.add_post_set_parameters_callback(self._on_scene_changed)
        self._publish_clock(0)
        self._report_ready()

    def _scene(self) -> Scene:
        return scene_from_parameters(self.params.scene, self.params.set, self.params.scene_yaml)

    def _report_ready(self) -> None:
        self.report(OK, f"ready: {self.scene.name}, {self.scene.spheres} spheres, {self.stepper.grid.steps} steps")

    def _on_scene_changed(self, params: list[Parameter]) -> None:
        """Post-set callback: the values are set; rebuild the scene (only before the run: then they are fixed)."""
        if not any(p.name in ("scene", "set", "scene_yaml") for p in params):
            return
        self.scene = self._scene()  # the checks built this scene already: it loads
        self.stepper = ChainStepper(self.scene)
        self._report_ready()

    def _publish_clock(self, step: int) -> None:
        self._clock_pub.publish(Clock(clock=stamp(step * self.stepper.grid.dt)))

    def _take_drive(self, kind: str) -> bool:
        """The first drive message fixes how the chain is driven for the run; a message of the other kind is refused."""
        if self.done:
            return False
        if not self.drive:
            self.drive = kind
            self.begin_run()
            return True
        if self.drive != kind:
            names = {"described": "a drive description", "sampled": "sampled tip motion"}
            self.report(ERROR, f"{names[kind]} arrived, but this run is driven by {names[self.drive]}; ignored")
            return False
        return True

    # -- a described drive ---------------------------------------------------------------------
    def _on_drive(self, msg: DriveSchedule) -> None:
        if not self._take_drive("described"):
            return
        try:
            schedule = message_schedule(msg)
        except ValueError as exc:
            self.report(ERROR, str(exc))
            return
        changed_from = seconds(msg.header.stamp)
        with self._lock:  # the worker takes it at the start of its next block
            if self._pending is not None:  # one not yet taken: the drive has changed from the earlier of the two
                changed_from = min(changed_from, self._pending[2])
            self._pending = (schedule, msg.sequence, changed_from)
        if self._worker is None:
            self._worker = threading.Thread(target=self._work, name="chain-kernel", daemon=True)
            self._worker.start()

    def _work(self) -> None:
        """The worker: block after block with the newest schedule, each handed to the executor's thread."""
        stepper, schedule = self.stepper, None
        block_steps, k = self.params.block_steps, decimation(self.scene, self.params.decimated_rate)
        while not self._stop.is_set():
            if not self._slots.acquire(timeout=0.1):
                continue
            with self._lock:
                pending, self._pending = self._pending, None
            if pending is not None:
                schedule, sequence, changed_from = pending
                reached = stepper.time
                if stepper.started and changed_from < reached:
                    self._hand_over(("late", sequence, changed_from, reached))
            steps = max(0, min(block_steps, stepper.grid.steps - stepper.step))
            try:
                block = stepper.advance_drive(schedule, steps)
            except Exception as exc:  # a non-finite state: reported by the executor's thread
                self._hand_over(("failed", stepper.step, exc))
                return
            self._hand_over(("block", stepper.step, *self._messages(block, k)))
            if stepper.step >= stepper.grid.steps:
                return

    def _hand_over(self, item: tuple) -> None:
        self._ready.put(item)
        self._computed.trigger()

    def _publish_computed(self) -> None:
        """Guard condition (the executor's thread): publish what the worker has computed, in order."""
        while True:
            try:
                item = self._ready.get_nowait()
            except queue.Empty:
                return
            if item[0] == "late":
                _, sequence, changed_from, reached = item
                self.report(WARN, f"drive schedule {sequence} (bursts from t = {changed_from:.9g} s) arrived "
                            f"{reached - changed_from:.3g} s late: the chain was at t = {reached:.9g} s; the "
                            "motion before that is not in the run")  # fmt: skip
                continue
            self._slots.release()
            if item[0] == "failed":
                self.report(ERROR, f"integration stopped at step {item[1]}: {item[2]}")
                self.done = True
                return
            self._publish(*item[1:])

    # -- a sampled drive -----------------------------------------------------------------------
    def _on_tip(self, msg: TipMotion) -> None:
        if not self._take_drive("sampled"):
            return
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
        k = decimation(self.scene, self.params.decimated_rate)
        self._publish(self.stepper.step, *self._messages(block, k))

    # -- either ----------------------------------------------------------------------------------
    def _messages(self, block: Block | None, k: int) -> tuple[ChainState | None, ChainState | None]:
        """The block's state and its decimated state (every k-th output sample) as messages; None where empty.

        Numbered here, so that they are made in block order (the worker's thread or the executor's).
        """
        if block is None or not len(block):
            return None, None
        dt = self.stepper.grid.dt
        state = state_message(block, self._sequence, self.scene, dt)
        self._sequence += 1
        few = decimated_block(block, self.stepper.grid.every, k) if k else None
        if few is None:
            return state, None
        decimated = state_message(few, self._decimated_sequence, self.scene, dt, self.scene.output_rate / k)
        self._decimated_sequence += 1
        return state, decimated

    def _publish(self, step: int, state: ChainState | None, decimated: ChainState | None) -> None:
        """A block's messages, then the time reached (`step`) on /clock; done at the scene's duration."""
        if state is not None:
            self._state_pub.publish(state)
        if decimated is not None:
            self._decimated_pub.publish(decimated)
        self._publish_clock(step)
        if step >= self.stepper.grid.steps:
            self.done = True
            # With plasticity the stepper carries each contact's history; the largest permanent dent [m] is reported.
            plastic = self.scene.has("plasticity")
            dent = {"residual_overlap": float(self.stepper.plastic_history[2].max())} if plastic else {}
            self.report(OK, "done", simulated_time=step * self.stepper.grid.dt, state_blocks=self._sequence, **dent)

    def destroy_node(self) -> None:
        """Stop the worker (after the block it is computing) before the node goes."""
        self._stop.set()
        if self._worker is not None:
            self._slots.release()
            self._worker.join()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return spin_node(ChainNode, args)
