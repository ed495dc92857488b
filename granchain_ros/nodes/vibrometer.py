"""vibrometer node: the virtual laser vibrometer on the horn tip (input) and the last sphere (output).

Instrument effects are opt-in through parameters; a parameter at 0 is an effect not called for:
sample_rate [Hz] (0: the chain's output rate), bandwidth [Hz], noise_floor [m/s rms] (with
noise true), range [m/s] with bits. Publishes /vibrometer/input/velocity and
/vibrometer/output/velocity as WaveformBlock messages.
"""

from __future__ import annotations

from typing import Any

from granchain_msgs.msg import ChainState, WaveformBlock

from ..errors import SceneError
from ..instruments.vibrometer import VibrometerChannel
from ..physics.scene import VibrometerSettings
from ..validation import number, whole_number
from .chain import STATE_TOPIC
from .common import ERROR, OK, GranchainNode, checked, flag, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field

CHANNELS = ("input", "output")


def channel_topic(channel: str) -> str:
    return f"/vibrometer/{channel}/velocity"


def _non_negative(key: str, unit: str, high: float):  # noqa: ANN202
    return checked(number, key, unit, 0.0, high, low_open=False)


class VibrometerNode(GranchainNode):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("vibrometer", **kwargs)
        self.parameter("sample_rate", 0.0, _non_negative("sample_rate", "Hz", 1.0e12), "0: the chain's output rate")
        self.parameter("bandwidth", 0.0, _non_negative("bandwidth", "Hz", 1.0e12), "analogue bandwidth; 0: none")
        self.parameter("noise", False, flag("noise"), "add the noise floor")
        self.parameter("noise_floor", 0.0, _non_negative("noise_floor", "m/s", 1.0e3), "rms noise [m/s]")
        self.parameter("seed", 0, checked(whole_number, "seed", 0, 2**63 - 1), "noise seed")
        self.parameter("range", 2.0, checked(number, "range", "m/s", 0.0, 1.0e4), "full scale +/- [m/s]")
        self.parameter("bits", 0, checked(whole_number, "bits", 0, 32), "digitiser bits; 0: no quantisation")
        self._channels: dict[str, VibrometerChannel] = {}
        self._channel_pubs = {c: self.create_publisher(WaveformBlock, channel_topic(c), stream_qos()) for c in CHANNELS}
        self._sequence = dict.fromkeys(CHANNELS, 0)
        self._expected = 0
        self._blocks = 0
        self.gaps = 0
        self.create_subscription(ChainState, STATE_TOPIC, self._on_state, stream_qos())
        self.report(OK, "waiting for the chain")

    def settings(self) -> VibrometerSettings:
        p = {name: self.get_parameter(name).value for name in self._checks}
        return VibrometerSettings(
            sample_rate=p["sample_rate"] or None,
            bandwidth=p["bandwidth"] or None,
            noise_floor=p["noise_floor"] if p["noise"] else None,
            seed=p["seed"],
            range=p["range"] if p["bits"] else None,
            bits=p["bits"] or None,
        )

    def _open(self, rate: float) -> None:
        settings = self.settings()
        if settings.sample_rate is not None:
            ratio = rate / settings.sample_rate
            if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
                raise SceneError(
                    "sample_rate",
                    settings.sample_rate,
                    f"must divide the chain's output rate {rate:g} Hz by a whole number",
                )
        if settings.bandwidth is not None and settings.bandwidth >= rate / 2:
            raise SceneError("bandwidth", settings.bandwidth, f"must be below half the chain's rate, {rate / 2:g} Hz")
        self._channels = {c: VibrometerChannel(rate, settings, i) for i, c in enumerate(CHANNELS)}
        self.freeze(*self._checks)

    def _on_state(self, msg: ChainState) -> None:
        if not self._channels:
            try:
                self._open(msg.sample_rate)
            except SceneError as exc:
                self.report(ERROR, f"cannot measure: {exc}")
                return
            self._target = f"sphere_{msg.spheres}"
        if msg.sequence != self._expected:
            self.gaps += 1
            self.report(ERROR, f"chain state blocks {self._expected}..{msg.sequence - 1} missing", gaps=self.gaps)
        self._expected = msg.sequence + 1
        n = msg.spheres
        velocity = from_field(msg.velocity).reshape(msg.samples, n)
        signals = {"input": from_field(msg.horn_velocity), "output": velocity[:, n - 1]}
        targets = {"input": "horn_tip", "output": self._target}
        start = seconds(msg.header.stamp)
        for channel, signal in signals.items():
            vib = self._channels[channel]
            offset, measured = vib.process(signal)
            if not len(measured):
                continue
            out = WaveformBlock(
                sequence=self._sequence[channel],
                sample_rate=vib.sample_rate,
                quantity="velocity",
                unit="m/s",
                source=WaveformBlock.SOURCE_SIMULATED,
                target=targets[channel],
                samples=to_field(measured),
            )
            out.header.stamp = stamp(start + offset / msg.sample_rate)
            self._channel_pubs[channel].publish(out)
            self._sequence[channel] += 1
        self._blocks += 1
        if self.health[0] == OK:
            self.report(OK, "measuring", blocks=self._blocks)


def main(args: list[str] | None = None) -> int:
    return spin_node(VibrometerNode, args)
