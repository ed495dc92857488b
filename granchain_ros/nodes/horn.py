"""horn node: the transducer. Turns the function generator's bursts into the drive the chain is fed with.

Two ways to hand on the drive (`publish`):

- `description` (default, the drive is the model): on each change of the burst schedule, one
  small message on `horn/drive` (DriveSchedule: every burst's start and closed-form
  coefficients, physics/drive.py) that the chain evaluates inside its kernel at every step.
  The chain then runs at its own pace; nothing here follows the steps.
- `samples`: the tip motion at every integration step, in blocks on `horn/tip_motion`
  (TipMotion), the stream a measured or external drive uses too. The horn runs ahead of the
  chain by `lookahead_blocks` blocks of simulated time (it follows /clock, remapped to the
  rig's own), so the chain never waits and no queue grows.

Either way it starts once it has heard the function generator (transient-local topic), so a
burst scheduled at t = 0 is never missed, and a burst whose start the chain has already passed
is reported as late.

A measured drive (`measured`: a record, export or session, whose input channel is the tip's
velocity; a scene's `horn.drive.measured` in `granchain run`): the tip *is* that record, sampled
at every step from its first sample at t = 0 (`physics.measured.SampledDrive.tip_steps`, the
numbers `simulate` feeds its chain with), published as samples; the first burst only triggers it
(later ones are reported and not used), and it ends where the record ends (or at `duration`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from granchain_msgs.msg import DriveSchedule, TipMotion, ToneBurst
from rclpy.node import Node
from rosgraph_msgs.msg import Clock

from ..base.errors import InputError, ParameterError
from ..physics.drive import SCHEDULE_COLUMNS, HornDrive
from ..physics.drive import ToneBurst as Burst
from ..physics.measured import SampledDrive, evaluable_steps
from ..physics.scene import EFFECT_DEFAULTS
from ..physics.simulate import BLOCK_STEPS, tip_motion_block
from .common import CLOCK_TOPIC, ERROR, OK, WARN, GranchainNode, clock_qos, latched_qos, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field
from .function_generator import BURST_TOPIC
from .parameters import Changes, NodeParameters, param

TIP_TOPIC = "horn/tip_motion"
DRIVE_TOPIC = "horn/drive"
#: header.frame_id of the tip motion and of the drive description.
TIP_FRAME = "horn_tip"
#: DriveSchedule's arrays, one per column of a schedule row (physics/drive.py: `Horn.schedule`), in column order.
SCHEDULE_FIELDS = ("start", "life", "kind", "amplitude", "angular_frequency", "burst_duration", "decay_rate",
                   "damped_angular_frequency", "phasor_real", "phasor_imaginary", "end_displacement",
                   "end_velocity")  # fmt: skip
assert len(SCHEDULE_FIELDS) == SCHEDULE_COLUMNS


def schedule_message(
    schedule: np.ndarray, sequence: int, changed_from: float, q_factor: float, resonance_frequency: float
) -> DriveSchedule:
    """A DriveSchedule of `schedule` (B x SCHEDULE_COLUMNS rows); the drive is unchanged before `changed_from` [s]."""
    msg = DriveSchedule(sequence=sequence, q_factor=float(q_factor), resonance_frequency=float(resonance_frequency),
                        bursts=len(schedule))  # fmt: skip
    for column, name in enumerate(SCHEDULE_FIELDS):
        if name == "kind":
            msg.kind = bytes(int(k) for k in schedule[:, column])
        else:
            setattr(msg, name, to_field(schedule[:, column]))
    msg.header.stamp = stamp(changed_from)
    msg.header.frame_id = TIP_FRAME
    return msg


def message_schedule(msg: DriveSchedule) -> np.ndarray:
    """The schedule (B x SCHEDULE_COLUMNS) a DriveSchedule holds: the numbers the horn computed, bit for bit."""
    rows = np.empty((msg.bursts, SCHEDULE_COLUMNS))
    for column, name in enumerate(SCHEDULE_FIELDS):
        values = getattr(msg, name)
        if len(values) != msg.bursts:
            raise ValueError(f"drive schedule {msg.sequence}: {name} has {len(values)} entries for {msg.bursts} bursts")
        rows[:, column] = np.asarray(values, dtype=float) if name == "kind" else from_field(values)
    return rows


class HornParameters(NodeParameters):
    """The horn node's parameters (docs/nodes.md shows them)."""

    resonance: bool = param(
        True, "the horn_resonance effect: the horn's resonance shapes the tip motion", changes=Changes.UNTIL_RUN
    )
    q_factor: float = param(
        EFFECT_DEFAULTS["horn.q_factor"],  # the scene's, for a scene that lists horn_resonance without a Q
        "quality factor of the resonance",
        "",
        0.5,
        1.0e9,
        low_open=True,
        changes=Changes.UNTIL_RUN,
    )
    resonance_frequency: float = param(
        0.0, "resonance frequency; 0: the burst's frequency", "Hz", 0.0, 1.0e9, changes=Changes.UNTIL_RUN
    )
    publish: str = param(
        "description",
        "description: the drive's schedule on horn/drive, evaluated by the "
        "chain; samples: the tip motion at every step on horn/tip_motion",
        choices=("description", "samples"),
        changes=Changes.UNTIL_RUN,
    )
    time_step: float = param(
        1.0e-9,
        "with samples: the chain's integration step dt",
        "s",
        0.0,
        1.0e-3,
        low_open=True,
        changes=Changes.UNTIL_RUN,
    )
    block_steps: int = param(
        BLOCK_STEPS,
        "with samples: integration steps per tip-motion block",
        "",
        1,
        10_000_000,
        changes=Changes.UNTIL_RUN,
    )
    lookahead_blocks: int = param(2, "with samples: blocks of simulated time the horn runs ahead of /clock", "", 1, 32)
    duration: float = param(0.0, "with samples: stop after this simulated time; 0: never", "s", 0.0, 10.0)
    measured: str = param(
        "",
        "a record (export or session) whose input channel is the tip velocity: the tip is that record from t = 0, "
        "published as samples, triggered by the first burst; empty: the model drive",
        changes=Changes.UNTIL_RUN,
        allowed="the path of a record with an input channel",
    )
    sensitivity: float = param(
        0.0, "with measured: (m/s)/V of a record of volts (a WAV file); 0: it holds m/s", "(m/s)/V", 0.0, 1.0e6,
        changes=Changes.UNTIL_RUN,
    )  # fmt: skip


PARAMETERS = HornParameters.table


class HornNode(GranchainNode):
    """The transducer; its parameters are `PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("horn", **kwargs)
        self.params = self.declare_params(HornParameters)
        self._drive: HornDrive | None = None
        self._measured: SampledDrive | None = None  # a measured drive (`measured`): used once the run starts
        self._read: tuple[tuple[str, float], SampledDrive] | None = None  # the record read: (path, sensitivity)
        if self.params.measured:  # read at start: a record that cannot drive is refused (the executable: exit 2)
            try:
                self._read_record()
            except InputError as exc:
                name, given = self.get_name(), self.params.measured
                Node.destroy_node(self)  # (as for a refused parameter: nothing of the node is left to tear down)
                raise ParameterError(f"{name}: measured", given, str(exc)) from None
        self._index = 0  # next tip-motion block (samples)
        self._schedules = 0  # drive descriptions published (description)
        self._sim_time = 0.0
        self._tip_pub = None
        self._drive_pub = None
        self.create_subscription(ToneBurst, BURST_TOPIC, self._on_burst, latched_qos())
        self.create_subscription(Clock, CLOCK_TOPIC, self._on_clock, clock_qos())
        self.report(OK, "waiting for the function generator")

    @property
    def described(self) -> bool:
        """Whether the drive goes out as a description (else as sampled tip motion; always for a measured drive)."""
        return self.params.publish == "description" and not self.params.measured

    def _read_record(self) -> SampledDrive:
        """The record of `measured` (read again only when `measured` or `sensitivity` changed since)."""
        given = (self.params.measured, self.params.sensitivity)
        if self._read is None or self._read[0] != given:
            self._read = (given, _read_measured(given[0], given[1] or None))
        return self._read[1]

    def _start_drive(self) -> HornDrive:
        if self.params.measured:
            self._measured = self._read_record()
        self.begin_run()
        # The publisher of the chosen stream only, created when the run starts (`publish` is fixed from then on).
        if self.described:
            self._drive_pub = self.create_publisher(DriveSchedule, DRIVE_TOPIC, latched_qos())
        else:
            self._tip_pub = self.create_publisher(TipMotion, TIP_TOPIC, stream_qos())
        if self.params.resonance:
            return HornDrive(self.params.q_factor, self.params.resonance_frequency or None)
        return HornDrive()

    def _produced_until(self) -> float:
        """Simulated time up to which tip motion has been published [s] (samples)."""
        return self._index * self.params.block_steps * self.params.time_step

    def _on_burst(self, msg: ToneBurst) -> None:
        if self._drive is None:
            try:
                self._drive = self._start_drive()
            except InputError as exc:  # a record that cannot be read: said, and nothing is driven
                self.report(ERROR, f"measured drive: {exc}")
                return
        elif self._measured is not None:
            self.report(WARN, f"burst {msg.burst_index} ignored: the drive is the measured record "
                        f"{self.params.measured}")  # fmt: skip
            return
        if self._measured is not None:
            self.report(OK, f"driving: the measured record {self.params.measured} from t = 0 "
                        f"({self._measured.samples} samples at {self._measured.sample_rate:g} Hz)")  # fmt: skip
            self._produce()
            return
        trigger = seconds(msg.header.stamp)
        # Late: the chain has gone past the trigger. Sampled, the tip motion already published is what it
        # gets; described, /clock (the chain's time after its last block) is the least it has reached.
        late = (self._produced_until() if not self.described else self._sim_time) - trigger
        self._drive.add(
            trigger,
            Burst(msg.frequency, int(msg.cycles), msg.amplitude),
            msg.repetition_period,
            max(1, int(msg.bursts)),
        )
        if late > 0:
            self.report(
                WARN,
                f"burst {msg.burst_index} at t = {trigger:.9g} s arrived {late:.3g} s late; "
                + ("the tip motion already published does not contain its start" if not self.described else
                   "the chain has already passed its start"),
            )  # fmt: skip
        else:
            self.report(OK, f"driving: burst {msg.burst_index} at t = {trigger:.9g} s")
        if self.described:
            self._publish_description(trigger)
        else:
            self._produce()

    def _publish_description(self, changed_from: float) -> None:
        resonant = self.params.resonance
        msg = schedule_message(self._drive.schedule(), self._schedules, changed_from,
                               self.params.q_factor if resonant else math.inf,
                               self.params.resonance_frequency if resonant else 0.0)  # fmt: skip
        self._drive_pub.publish(msg)
        self._schedules += 1

    def _on_clock(self, msg: Clock) -> None:
        self._sim_time = seconds(msg.clock)
        if not self.described:
            self._produce()

    def _produce(self) -> None:
        if self._drive is None:
            return
        dt, steps = self.params.time_step, self.params.block_steps
        duration = self.params.duration
        last_step = math.ceil(duration / dt - 1e-9) if duration > 0 else None
        if self._measured is not None:  # the record determines the tip at steps 0 .. covered
            covered = evaluable_steps(self._measured.samples, self._measured.sample_rate, dt) - 1
            last_step = covered if last_step is None else min(last_step, covered)
        horizon = self._sim_time + self.params.lookahead_blocks * steps * dt
        while self._produced_until() <= horizon:
            if last_step is not None and self._index * steps >= last_step:
                if self.health[1] != "done":
                    self.report(OK, "done", blocks=self._index)
                return
            if self._measured is not None:  # block k: steps kB+1 .. (k+1)B (block 0 from step 0), none past the last
                first = self._index * steps + (self._index > 0)
                u, v = self._measured.tip_steps(dt, first, min((self._index + 1) * steps, last_step) - first + 1)
            else:
                first, u, v = tip_motion_block(self._drive.tip_motion, dt, self._index, steps)
            msg = TipMotion(
                sequence=self._index,
                first_step=first,
                sample_rate=1.0 / dt,
                displacement=to_field(u),
                velocity=to_field(v),
            )
            msg.header.stamp = stamp(first * dt)
            msg.header.frame_id = TIP_FRAME
            self._tip_pub.publish(msg)
            self._index += 1


def _read_measured(path: str, sensitivity: float | None) -> SampledDrive:
    """The tip velocity of a record (its input channel), checked for non-finite samples; FileError naming it."""
    from ..io.records import drive_of, read_record

    samples = drive_of(read_record(path, sensitivity))
    samples.check_finite()
    return samples


def main(args: list[str] | None = None) -> int:
    return spin_node(HornNode, args)
