"""The drive as a description: the horn sends the burst schedule once, the chain evaluates it inside its kernel.

The graph's output must equal `simulate` (and the chain fed sampled tip motion) exactly, for one
burst and for a schedule of several; a description that comes after the chain has passed its
start is reported as late; a chain driven one way refuses the other.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from granchain_msgs.msg import ChainState, DriveSchedule, TipMotion
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from granchain_ros.nodes.chain import DECIMATED_STATE_TOPIC, STATE_TOPIC, ChainNode
from granchain_ros.nodes.common import latched_qos, reader_qos, stream_qos
from granchain_ros.nodes.convert import from_field
from granchain_ros.nodes.graph import run_graph
from granchain_ros.nodes.horn import DRIVE_TOPIC, SCHEDULE_FIELDS, TIP_TOPIC, message_schedule, schedule_message
from granchain_ros.physics import ChainStepper, load_scene, simulate
from granchain_ros.physics.drive import HornDrive, ToneBurst

SAMPLED = ["-p", "publish:=samples"]  # the horn's tip motion at every step instead of the description


@pytest.fixture(scope="module")
def paper3():
    scene = load_scene("paper-3")
    return scene, simulate(scene), run_graph(scene), run_graph(scene, ros_arguments=SAMPLED)


def test_the_described_drive_gives_simulate_exactly(paper3):
    scene, sim, described, _ = paper3
    assert not described.errors and described.gaps == {"input": 0, "output": 0}
    assert len(described.output) == scene.time_grid().samples == 60001
    np.testing.assert_array_equal(described.output, sim.output)  # bit for bit, not to rounding
    np.testing.assert_array_equal(described.input, sim.horn_v)
    np.testing.assert_allclose(described.t, sim.t, rtol=0, atol=1e-15)  # (the collector counts samples at its rate)


def test_the_sampled_drive_stays_exact_too(paper3):
    _, sim, _, sampled = paper3
    assert not sampled.errors and sampled.gaps == {"input": 0, "output": 0}
    np.testing.assert_array_equal(sampled.output, sim.output)
    np.testing.assert_array_equal(sampled.input, sim.horn_v)


def test_a_schedule_of_bursts_from_the_function_generator_is_driven_exactly():
    """Two bursts (repetition_period, bursts on the generator): the chain's output is the kernel's for the
    schedule of both, the same whether described or sampled, and differs from one burst's from the second on."""
    scene = load_scene("paper-3")
    period = 3.0e-4  # the 20-cycle burst lasts 274 us
    two = ["-p", f"repetition_period:={period!r}", "-p", "bursts:=2"]
    described = run_graph(scene, ros_arguments=two)
    sampled = run_graph(scene, ros_arguments=two + SAMPLED)
    assert not described.errors and not sampled.errors
    drive = HornDrive(scene.q_factor, scene.resonance_frequency)
    drive.add(0.0, ToneBurst(scene.drive.frequency, scene.drive.cycles, scene.drive.amplitude), period, 2)
    assert len(drive.schedule()) == 2
    truth = ChainStepper(scene).advance_drive(drive, scene.time_grid().steps)
    np.testing.assert_array_equal(described.output, truth.v[:, -1])
    np.testing.assert_array_equal(described.input, truth.horn_v)
    np.testing.assert_array_equal(sampled.output, described.output)
    one = simulate(scene)
    # The input channel is the tip velocity of both bursts in closed form, at the output times.
    np.testing.assert_array_equal(described.input, drive.tip_motion(one.t)[1])
    second = int(round(period / scene.output_interval))  # the second burst's first sample
    np.testing.assert_array_equal(described.output[: second + 1], one.output[: second + 1])
    late = described.input[second + 1 :] - one.horn_v[second + 1 :]
    assert np.abs(late).max() > 0.5 * np.abs(one.horn_v).max()  # the second burst reached the chain


def test_a_description_round_trips_bit_for_bit_and_names_its_units():
    drive = HornDrive(40.0, 73.0e3)
    drive.add(1.0e-5, ToneBurst(73.0e3, 20, 1.2e-6), 4.0e-4, 3)
    drive.add(0.0, ToneBurst(70.0e3, 5, 0.3e-6))
    schedule = drive.schedule()
    msg = schedule_message(schedule, 4, 0.0, 40.0, 73.0e3)
    assert msg.bursts == 4 and list(msg.kind) == [1, 1, 1, 1] and msg.header.frame_id == "horn_tip"
    np.testing.assert_array_equal(message_schedule(msg), schedule)
    assert list(msg.start) == [0.0, 1.0e-5, 1.0e-5 + 4.0e-4, 1.0e-5 + 2 * 4.0e-4]  # in order of start
    fields = DriveSchedule.get_fields_and_field_types()
    assert set(SCHEDULE_FIELDS) <= set(fields)
    definition = (Path(sys.prefix) / "share" / "granchain_msgs" / "msg" / "DriveSchedule.msg").read_text()
    lines = definition.splitlines()
    for i, line in enumerate(lines):  # every field has a comment just above it, with its unit where it has one
        words = line.split()
        if len(words) == 2 and not line.startswith("#") and words[1] in fields:
            j = i
            while j > 0 and lines[j - 1].startswith("#"):
                j -= 1
            above = " ".join(lines[j:i])  # the comment block right above the field
            assert above, words[1]
            if words[1] in (
                "start",
                "life",
                "burst_duration",
                "amplitude",
                "end_displacement",
                "end_velocity",
                "angular_frequency",
                "damped_angular_frequency",
                "decay_rate",
                "resonance_frequency",
            ):
                assert "[" in above and "]" in above, (words[1], above)


class Rig:
    """A chain node and a test node that plays the horn, on one private executor."""

    def __init__(self, context, scene: str, duration: float, block_steps: int = 4096) -> None:  # noqa: ANN001
        self.chain = ChainNode(context=context, parameter_overrides=[
            Parameter("scene", value=scene), Parameter("set", value=[f"duration={duration!r}"]),
            Parameter("block_steps", value=block_steps)])  # fmt: skip
        self.node = rclpy.create_node("horn_stand_in", context=context)
        self.drive = self.node.create_publisher(DriveSchedule, DRIVE_TOPIC, latched_qos())
        self.tip = self.node.create_publisher(TipMotion, TIP_TOPIC, stream_qos())
        self.states: list[ChainState] = []
        self.decimated: list[ChainState] = []
        self.node.create_subscription(ChainState, STATE_TOPIC, self.states.append, reader_qos())
        self.node.create_subscription(ChainState, DECIMATED_STATE_TOPIC, self.decimated.append, reader_qos())
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.chain)
        self.executor.add_node(self.node)

    def spin_until(self, done, timeout: float = 60.0) -> None:  # noqa: ANN001
        deadline = time.monotonic() + timeout
        while not done() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)

    def close(self) -> None:
        self.executor.shutdown()
        self.chain.destroy_node()
        self.node.destroy_node()


def description(scene, start: float, sequence: int, changed_from: float) -> DriveSchedule:  # noqa: ANN001
    drive = HornDrive(scene.q_factor, scene.resonance_frequency)
    drive.add(0.0, scene.drive)
    if start > 0:
        drive.add(start, scene.drive)
    return schedule_message(drive.schedule(), sequence, changed_from, scene.q_factor, scene.resonance_frequency)


def test_a_description_that_comes_after_the_chain_passed_its_start_is_late(context):
    rig = Rig(context, "paper-3", 5.0e-3)
    try:
        scene = rig.chain.scene
        rig.drive.publish(description(scene, 0.0, 0, 0.0))
        rig.spin_until(lambda: len(rig.states) >= 3)  # 3 blocks of 4096 steps: the chain is past 12 us
        assert rig.chain.health[0] == DiagnosticStatus.OK and rig.chain.drive == "described"
        rig.drive.publish(description(scene, 2.0e-6, 1, 2.0e-6))  # a burst starting at 2 us: already passed
        rig.spin_until(lambda: "late" in rig.chain.health[1])
        level, message, _ = rig.chain.health
        assert level == DiagnosticStatus.WARN, message
        assert "drive schedule 1 (bursts from t = 2e-06 s) arrived" in message, message
        assert "the motion before that is not in the run" in message
        # The blocks go on without a gap, and the clock with them.
        rig.spin_until(lambda: len(rig.states) >= 8)
        assert [m.sequence for m in rig.states[:8]] == list(range(8))
        # Sampled tip motion is refused once the run is described.
        rig.tip.publish(TipMotion(sequence=0, first_step=0, sample_rate=1e9))
        rig.spin_until(lambda: "sampled tip motion arrived" in rig.chain.health[1])
        level, message, _ = rig.chain.health
        assert level == DiagnosticStatus.ERROR and "driven by a drive description; ignored" in message
    finally:
        rig.close()


def test_the_decimated_state_is_every_kth_sample_of_the_state_at_its_own_rate(context):
    rig = Rig(context, "paper-3", 1.0e-4, block_steps=7777)  # blocks of 777.7 samples: offsets differ per block
    try:
        scene = rig.chain.scene
        rig.drive.publish(description(scene, 0.0, 0, 0.0))
        # every full-rate sample (10001) and every decimated one (101) has arrived: a state, not a time
        rig.spin_until(lambda: rig.chain.done and sum(len(m.horn_velocity) for m in rig.states) >= 10001
                       and sum(len(m.horn_velocity) for m in rig.decimated) >= 101)  # fmt: skip
    finally:
        rig.close()
    full = {name: np.concatenate([from_field(getattr(m, name)) for m in rig.states]) for name in ("velocity",
            "contact_force", "horn_velocity")}  # fmt: skip
    few = {name: np.concatenate([from_field(getattr(m, name)) for m in rig.decimated]) for name in full}
    n = scene.spheres
    assert len(full["horn_velocity"]) == 10001 and len(few["horn_velocity"]) == 101  # 100 MS/s and 1 MS/s
    np.testing.assert_array_equal(few["velocity"].reshape(-1, n), full["velocity"].reshape(-1, n)[::100])
    np.testing.assert_array_equal(few["contact_force"].reshape(-1, n + 1),
                                  full["contact_force"].reshape(-1, n + 1)[::100])  # fmt: skip
    np.testing.assert_array_equal(few["horn_velocity"], full["horn_velocity"][::100])
    assert {m.sample_rate for m in rig.decimated} == {1.0e6}
    assert [m.sequence for m in rig.decimated] == list(range(len(rig.decimated)))
    for m in rig.decimated:  # each block starts on the 1 us grid, its header at that time
        t = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9
        assert m.first_step % 1000 == 0 and t == pytest.approx(m.first_step * 1e-9, abs=1e-15)


def test_the_horn_publishes_one_description_per_schedule_change(context):
    from granchain_msgs.msg import ToneBurst as BurstMsg

    from granchain_ros.nodes.convert import stamp
    from granchain_ros.nodes.function_generator import BURST_TOPIC
    from granchain_ros.nodes.horn import HornNode

    horn = HornNode(context=context)
    node = rclpy.create_node("generator_stand_in", context=context)
    bursts = node.create_publisher(BurstMsg, BURST_TOPIC, latched_qos())
    got: list[DriveSchedule] = []
    tips: list[TipMotion] = []
    node.create_subscription(DriveSchedule, DRIVE_TOPIC, got.append, reader_qos())
    node.create_subscription(TipMotion, TIP_TOPIC, tips.append, reader_qos())
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(horn)
    executor.add_node(node)
    try:
        for index, t0 in enumerate((0.0, 5.0e-4)):
            msg = BurstMsg(burst_index=index, frequency=73.0e3, cycles=20, amplitude=1.0e-6, bursts=1)
            msg.header.stamp = stamp(t0)
            bursts.publish(msg)
            deadline = time.monotonic() + 60.0  # the loop ends when the burst arrived
            while len(got) <= index and time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.02)
        assert [m.sequence for m in got] == [0, 1] and [m.bursts for m in got] == [1, 2]
        assert [m.header.stamp.nanosec for m in got] == [0, 500_000]  # from where each changes the drive
        assert got[1].q_factor == 40.0 and got[1].resonance_frequency == 0.0  # 0: the burst's own frequency
        drive = HornDrive(40.0)
        drive.add(0.0, ToneBurst(73.0e3, 20, 1.0e-6))
        drive.add(5.0e-4, ToneBurst(73.0e3, 20, 1.0e-6))
        np.testing.assert_array_equal(message_schedule(got[1]), drive.schedule())
        assert not tips  # no sampled tip motion with a description
    finally:
        executor.shutdown()
        horn.destroy_node()
        node.destroy_node()
