"""vibrometer node: the virtual laser vibrometer on the horn tip (input) and the last sphere (output).

Instrument effects are opt-in through parameters (`PARAMETERS`); a parameter at 0 is an
effect not called for. Publishes vibrometer/input/velocity and vibrometer/output/velocity
(relative to the node's namespace) as WaveformBlock messages whose header.frame_id is the
measured point (`horn_tip`, `sphere_N`).

A managed (lifecycle) node: configure opens the backend (the virtual vibrometer subscribes to
the chain; the digitizer is opened, its identity checked and set up), activate arms it
(measuring; the digitizer's first single acquisition), deactivate stops measuring, cleanup and
shutdown close it. With `autostart` (default) it configures and activates itself.

`backend: visa` measures instead: the vibrometer's analogue output is captured by the
digitizer named in `instrument_yaml` (the digitizer section of a lab.yaml; `resource`
overrides its address). The node arms a single acquisition at start and after each record,
polls it, scales the record to velocity with each channel's sensitivity and publishes it on
the same topics with source `measured`, stamped from the last burst's trigger time. A
fault (timeout, corrupt block, no trigger) is reported on /diagnostics; the node stays up.
"""

from __future__ import annotations

from typing import Any, Protocol

from granchain_msgs.msg import ChainState, ToneBurst, WaveformBlock
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rosgraph_msgs.msg import Clock

from ..base.errors import ParameterError
from ..instruments.digitizer import Digitizer
from ..instruments.lab import DigitizerConfig
from ..instruments.vibrometer import VibrometerChannel
from ..instruments.visa import InstrumentError
from ..physics.scene import EFFECT_DEFAULTS, VibrometerSettings, check_vibrometer
from .chain import STATE_TOPIC
from .common import (
    CLOCK_TOPIC,
    ERROR,
    OK,
    ManagedNode,
    ManagedParameters,
    clock_qos,
    latched_qos,
    reader_qos,
    spin_node,
    stream_qos,
)
from .convert import from_field, seconds, stamp, to_field
from .function_generator import BURST_TOPIC
from .parameters import Changes, param

CHANNELS = ("input", "output")
#: Samples per published block of a measured record.
MEASURED_BLOCK = 65536


def channel_topic(channel: str) -> str:
    """The topic of a vibrometer channel (relative to the rig's namespace)."""
    return f"vibrometer/{channel}/velocity"


class VibrometerParameters(ManagedParameters):
    """The vibrometer node's parameters (docs/nodes.md shows them). The effects are opt-in: 0 is an effect not
    called for."""

    sample_rate: float = param(
        0.0, "sample rate; 0: the chain's output rate (it must divide it)", "Hz", 0.0, 1.0e12, changes=Changes.UNTIL_RUN
    )
    bandwidth: float = param(
        0.0,
        "analogue bandwidth (2nd-order Butterworth low-pass); 0: none",
        "Hz",
        0.0,
        1.0e12,
        changes=Changes.UNTIL_RUN,
    )
    noise: bool = param(False, "add the noise floor", changes=Changes.UNTIL_RUN)
    noise_floor: float = param(
        0.0, "rms of the white noise (with noise true)", "m/s", 0.0, 1.0e3, changes=Changes.UNTIL_RUN
    )
    seed: int = param(0, "seed of the noise", "", 0, 2**63 - 1, changes=Changes.UNTIL_RUN)
    range: float = param(
        EFFECT_DEFAULTS["vibrometer.range"],  # the scene's, for vibrometer_quantisation without a range
        "full scale +/- range of the digitiser (with bits)",
        "m/s",
        0.0,
        1.0e4,
        low_open=True,
        changes=Changes.UNTIL_RUN,
    )
    bits: int = param(0, "digitiser bits; 0: no quantisation", "", 0, 32, changes=Changes.UNTIL_RUN)
    backend: str = param(
        "sim",
        "sim: the virtual vibrometer; visa: a digitizer on the real one",
        choices=("sim", "visa"),
        changes=Changes.NEVER,
    )
    resource: str = param("", "VISA address of the digitizer (wins over instrument_yaml's)", changes=Changes.NEVER)
    instrument_yaml: str = param("", "the digitizer section of a lab.yaml, as YAML text", changes=Changes.NEVER)
    scene_yaml: str = param("", "the scene a simulated digitizer (driver: simulated) records", changes=Changes.NEVER)
    output_target: str = param("last_sphere", "target name of the output channel (visa)")
    records: int = param(0, "records to take (visa); 0: no end", "", 0, 10**9)


PARAMETERS = VibrometerParameters.table


class VibrometerBackend(Protocol):
    """What stands behind the vibrometer node: the virtual vibrometer or a digitizer on the real one.

    The methods are the node's lifecycle transitions: `configure` opens the instrument and
    checks its identity, `activate` arms it, `deactivate` puts it in a safe state, `cleanup`
    closes it. A fault is reported on the node's health and kept in `fault`; no method raises
    for an instrument fault. `hardware_id` names what measures (address and identity).
    """

    fault: str | None
    hardware_id: str

    def configure(self) -> None: ...

    def activate(self) -> None: ...

    def deactivate(self) -> None: ...

    def cleanup(self) -> None: ...


class VirtualVibrometer:
    """Backend sim: measures the chain's state through the instrument effects (`VibrometerChannel`)."""

    def __init__(self, node: VibrometerNode) -> None:
        self.node = node
        self.fault: str | None = None
        self.channels: dict[str, VibrometerChannel] = {}
        self.gaps = 0
        self._expected = 0
        self._blocks = 0
        self._target = ""
        self._subscription = None
        self._active = False
        self.hardware_id = "virtual vibrometer (granchain)"

    def configure(self) -> None:
        if self._subscription is None:
            self._subscription = self.node.create_subscription(ChainState, STATE_TOPIC, self._on_state, reader_qos())
        self.node.report(OK, "configured: waiting to be activated")

    def activate(self) -> None:
        self._active = True
        self.node.report(OK, "waiting for the chain")

    def deactivate(self) -> None:
        self._active = False

    def cleanup(self) -> None:
        if self._subscription is not None:
            self.node.destroy_subscription(self._subscription)
            self._subscription = None
        self.channels = {}

    def settings(self) -> VibrometerSettings:
        """The instrument effects the parameters call for (a parameter at 0 is an effect not called for)."""
        p = self.node.params
        return VibrometerSettings(
            sample_rate=p.sample_rate or None,
            bandwidth=p.bandwidth or None,
            noise_floor=p.noise_floor if p.noise else None,
            seed=p.seed,
            range=p.range if p.bits else None,
            bits=p.bits or None,
        )

    def _open(self, rate: float) -> None:
        settings = check_vibrometer(self.settings(), rate, prefix="", error=ParameterError)
        self.channels = {c: VibrometerChannel(rate, settings, i) for i, c in enumerate(CHANNELS)}
        self.node.begin_run()

    def _on_state(self, msg: ChainState) -> None:
        if not self._active:
            return
        node = self.node
        if not self.channels:
            try:
                self._open(msg.sample_rate)
            except ParameterError as exc:
                node.report(ERROR, f"cannot measure: {exc}")
                return
            self._target = f"sphere_{msg.spheres}"
        if msg.sequence != self._expected:
            self.gaps += 1
            node.report(ERROR, f"chain state blocks {self._expected}..{msg.sequence - 1} missing", gaps=self.gaps)
        self._expected = msg.sequence + 1
        n = msg.spheres
        velocity = from_field(msg.velocity).reshape(msg.samples, n)
        signals = {"input": from_field(msg.horn_velocity), "output": velocity[:, n - 1]}
        targets = {"input": "horn_tip", "output": self._target}
        start = seconds(msg.header.stamp)
        for channel, signal in signals.items():
            vib = self.channels[channel]
            offset, measured = vib.process(signal)
            if not len(measured):
                continue
            out = WaveformBlock(
                sample_rate=vib.sample_rate,
                quantity="velocity",
                unit="m/s",
                source=WaveformBlock.SOURCE_SIMULATED,
                target=targets[channel],
                samples=to_field(measured),
            )
            out.header.stamp = stamp(start + offset / msg.sample_rate)
            out.header.frame_id = targets[channel]
            node.publish_block(channel, out)
        self._blocks += 1
        if node.health[0] == OK:
            node.report(OK, "measuring", blocks=self._blocks)


class DigitizerVibrometer:
    """Backend visa: a digitizer records the real vibrometer's analogue output (`open_digitizer`), polled.

    It takes a single acquisition at a time: armed at start and after each record; each
    record is scaled to velocity with each channel's sensitivity, published with source
    `measured`, stamped from the last burst's trigger time.
    """

    def __init__(self, node: VibrometerNode) -> None:
        self.node = node
        self.fault: str | None = None
        self.digitizer: Digitizer | None = None
        self.config: DigitizerConfig | None = None
        self.records = 0
        self._trigger_time = 0.0
        self._timer = None
        self._clock_pub = None
        self.hardware_id = "digitizer (not connected)"

    def configure(self) -> None:
        """Open the digitizer the parameters name, check its identity and set it up."""
        from ..instruments.lab import digitizer_from_yaml
        from ..instruments.rig import open_digitizer
        from ..physics.scene import scene_from_dict, yaml_load

        node = self.node
        if self._clock_pub is None:
            self._clock_pub = node.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
            node.create_subscription(ToneBurst, BURST_TOPIC, self._on_burst, latched_qos())
        self.fault = None
        self.config = digitizer_from_yaml(node.params.instrument_yaml, node.params.resource)
        scene_yaml = node.params.scene_yaml
        scene = scene_from_dict(yaml_load(scene_yaml)) if scene_yaml else None
        try:
            self.digitizer = open_digitizer(self.config, scene)
            self.digitizer.configure()
        except InstrumentError as exc:
            self._fail(str(exc))
            return
        simulated = self.config.driver == "simulated"
        identity = self.digitizer.identify() if simulated else getattr(self.digitizer, "identity", "")
        self.hardware_id = f"{'simulated' if simulated else self.config.address} {identity}".strip()
        node.report(OK, f"{self.digitizer.label}: configured")

    def activate(self) -> None:
        """Arm the first acquisition and poll for it."""
        if self.digitizer is not None and self.fault is None:
            try:
                self.digitizer.arm()
            except InstrumentError as exc:
                self._fail(str(exc))
                return
            self.node.report(OK, f"{self.digitizer.label}: armed, waiting for the trigger")
        if self._timer is None:
            self._timer = self.node.create_timer(0.01, self._poll, clock=RosClock(clock_type=ClockType.STEADY_TIME))
        else:
            self._timer.reset()

    def deactivate(self) -> None:
        """Stop polling (a digitizer only listens: nothing to switch off)."""
        if self._timer is not None:
            self._timer.cancel()

    def cleanup(self) -> None:
        if self.digitizer is not None:
            self.digitizer.close()
            self.digitizer = None

    def _fail(self, message: str) -> None:
        self.fault = message
        self.node.report(ERROR, message, records=self.records)

    def _on_burst(self, msg: ToneBurst) -> None:
        self._trigger_time = seconds(msg.header.stamp)

    def _poll(self) -> None:
        if self.digitizer is None or self.fault is not None:
            return
        node = self.node
        try:
            if not self.digitizer.acquisition_done():
                return
            traces = self.digitizer.fetch()
        except InstrumentError as exc:
            self._fail(str(exc))
            return
        targets = {"input": "horn_tip", "output": node.params.output_target}
        end = self._trigger_time
        for channel, trace in traces.items():
            velocity = trace.velocity(self.config.channels[channel].sensitivity)
            start = self._trigger_time + trace.start
            for first in range(0, len(velocity), MEASURED_BLOCK):
                out = WaveformBlock(sample_rate=trace.sample_rate, quantity="velocity", unit="m/s",
                                    source=WaveformBlock.SOURCE_MEASURED, target=targets[channel],
                                    samples=to_field(velocity[first : first + MEASURED_BLOCK]))  # fmt: skip
                out.header.stamp = stamp(start + first / trace.sample_rate)
                out.header.frame_id = targets[channel]
                node.publish_block(channel, out)
            end = max(end, start + len(velocity) / trace.sample_rate)
        self._clock_pub.publish(Clock(clock=stamp(end)))
        self.records += 1
        label = self.digitizer.label
        if self.records == node.params.records:
            node.report(OK, f"{label}: record {self.records} published; done", records=self.records)
            self.cleanup()
            return
        try:
            self.digitizer.arm()  # ready for the next burst
        except InstrumentError as exc:
            self._fail(str(exc))
            return
        node.report(OK, f"{label}: record {self.records} published, armed again", records=self.records)


class VibrometerNode(ManagedNode):
    """The laser vibrometer's two channels; its parameters are `PARAMETERS` (the table in docs/nodes.md).

    `backend` picks what measures: `VirtualVibrometer` (sim) or `DigitizerVibrometer` (visa);
    the lifecycle transitions are the backend's.
    """

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("vibrometer", **kwargs)
        self.params = p = self.declare_params(VibrometerParameters)
        self._channel_pubs = {c: self.create_publisher(WaveformBlock, channel_topic(c), stream_qos()) for c in CHANNELS}
        self._sequence = dict.fromkeys(CHANNELS, 0)
        self.backend: VibrometerBackend = DigitizerVibrometer(self) if p.backend == "visa" else VirtualVibrometer(self)
        self.report(OK, "unconfigured")
        self.autostart()

    # -- lifecycle: the backend's --------------------------------------------------------
    def _checked(self, action: Any) -> None:
        action()
        if self.backend.fault is not None:
            raise InstrumentError("vibrometer", "", self.backend.fault)

    def configure_instrument(self) -> None:
        self._checked(self.backend.configure)
        self.hardware_id = self.backend.hardware_id

    def activate_instrument(self) -> None:
        self._checked(self.backend.activate)

    def deactivate_instrument(self) -> None:
        self.backend.deactivate()

    def safe_state(self) -> None:
        backend = getattr(self, "backend", None)
        if backend is not None:
            backend.deactivate()

    def close_instrument(self) -> None:
        backend = getattr(self, "backend", None)
        if backend is not None:
            backend.deactivate()
            backend.cleanup()
        self.hardware_id = type(self).hardware_id

    @property
    def fault(self) -> str | None:
        """The instrument fault that stopped the measurement, if any."""
        return self.backend.fault

    def publish_block(self, channel: str, block: WaveformBlock) -> None:
        """Publish `block` on `channel`'s topic with the channel's next sequence number."""
        block.sequence = self._sequence[channel]
        self._channel_pubs[channel].publish(block)
        self._sequence[channel] += 1


def main(args: list[str] | None = None) -> int:
    return spin_node(VibrometerNode, args)
