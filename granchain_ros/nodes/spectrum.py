"""spectrum node: the paper's amplitude spectrum of any waveform topic, with its lines and period.

It collects `window` seconds of samples, publishes a Spectrum message for them, and starts
the next window (non-overlapping). Topic names may be relative (to the node's namespace, the
default) or absolute.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from granchain_msgs.msg import Spectrum, WaveformBlock

from ..analysis.spectrum import amplitude_spectrum, impulse_period, locking_order, spectral_lines
from ..base.errors import ParameterError
from .common import ERROR, OK, GranchainNode, reader_qos, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field
from .parameters import Changes, Check, NodeParameters, Others, param

SPECTRUM_TOPIC = "spectrum/output"
TOPIC_NAME = "a ROS topic name, relative (vibrometer/output/velocity) or absolute (/rig1/vibrometer/output/velocity)"


def _topic_name(key: str) -> Check:
    def check(value: str, others: Others) -> str:
        from rclpy.exceptions import InvalidTopicNameException
        from rclpy.validate_topic_name import validate_topic_name

        try:
            validate_topic_name(value)
        except InvalidTopicNameException as exc:
            reason = str(exc).splitlines()[0].removeprefix("Invalid topic name: ").rstrip(":")
            raise ParameterError(key, value, f"must be {TOPIC_NAME}: {reason}") from None
        return value

    return check


class SpectrumParameters(NodeParameters):
    """The spectrum node's parameters (docs/nodes.md shows them)."""

    topic: str = param(
        "vibrometer/output/velocity",
        "the WaveformBlock topic to analyse",
        changes=Changes.NEVER,
        allowed="a topic name, relative or absolute",
        check=_topic_name("topic"),
    )
    output_topic: str = param(
        SPECTRUM_TOPIC,
        "the Spectrum topic to publish on",
        changes=Changes.NEVER,
        allowed="a topic name, relative or absolute",
        check=_topic_name("output_topic"),
    )
    window: float = param(600.0e-6, "length of each (non-overlapping) window", "s", 0.0, 10.0, low_open=True)
    drive_frequency: float = param(
        73.0e3, "the drive frequency, for the locking order f/k", "Hz", 0.0, 1.0e9, low_open=True
    )
    relative_height: float = param(0.25, "height of a line against the largest peak", "", 0.0, 1.0, low_open=True)
    min_frequency: float = param(5.0e3, "lines below this frequency are not counted", "Hz", 0.0, 1.0e9)


PARAMETERS = SpectrumParameters.table


class SpectrumNode(GranchainNode):
    """The paper's amplitude spectrum; its parameters are `PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("spectrum", **kwargs)
        self.params = p = self.declare_params(SpectrumParameters)
        topic, output = p.topic, p.output_topic
        self._spectrum_pub = self.create_publisher(Spectrum, output, stream_qos(8))
        self.create_subscription(WaveformBlock, topic, self._on_block, reader_qos())
        self._chunks: list[np.ndarray] = []
        self._count = 0
        self._start: float | None = None
        self._expected = 0
        self.blocks = 0  # blocks taken
        self.published = 0
        self.report(OK, f"listening to {self.resolve_topic_name(topic)}")

    def _on_block(self, msg: WaveformBlock) -> None:
        if msg.sequence != self._expected:
            self.report(ERROR, f"blocks {self._expected}..{msg.sequence - 1} of the waveform are missing")
        self._expected = msg.sequence + 1
        self.blocks += 1
        self._meta = msg
        if self._start is None:
            self._start = seconds(msg.header.stamp)
        samples = from_field(msg.samples).copy()
        self._chunks.append(samples)
        self._count += len(samples)
        window = max(2, int(round(self.params.window * msg.sample_rate)))
        while self._count >= window:
            data = np.concatenate(self._chunks)
            self.publish_spectrum(data[:window], msg.sample_rate)
            rest = data[window:]
            self._chunks, self._count = [rest], len(rest)
            self._start += window / msg.sample_rate

    def publish_spectrum(self, samples: np.ndarray, rate: float) -> Spectrum:
        p = self.params
        spectrum = amplitude_spectrum(samples, rate)
        lines = spectral_lines(spectrum, relative_height=p.relative_height, min_frequency=p.min_frequency)
        meta = self._meta
        msg = Spectrum(
            source=meta.source,
            target=meta.target,
            quantity=meta.quantity,
            unit=meta.unit,
            window_duration=len(samples) / rate,
            sample_rate=rate,
            samples=len(samples),
            frequencies=to_field(spectrum.frequencies),
            amplitudes=to_field(spectrum.amplitudes),
            line_frequencies=to_field(lines.frequencies),
            line_amplitudes=to_field(lines.amplitudes),
            lowest_line=lines.lowest,
            drive_frequency=p.drive_frequency,
            locking_order=locking_order(lines.lowest, p.drive_frequency) or 0,
            impulse_period=impulse_period(samples, rate),
        )
        msg.header.stamp = stamp(self._start or 0.0)
        msg.header.frame_id = meta.header.frame_id or meta.target
        self._spectrum_pub.publish(msg)
        self.published += 1
        self.report(OK, f"published spectrum {self.published}", lowest_line=lines.lowest)
        return msg


def main(args: list[str] | None = None) -> int:
    return spin_node(SpectrumNode, args)
