"""spectrum node: the paper's amplitude spectrum of any waveform topic, with its lines and period.

It collects `window` seconds of samples, publishes a Spectrum message for them, and starts
the next window (non-overlapping).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from granchain_msgs.msg import Spectrum, WaveformBlock

from ..analysis.spectrum import amplitude_spectrum, impulse_period, locking_order, spectral_lines
from ..errors import SceneError
from ..validation import number
from .common import ERROR, OK, GranchainNode, checked, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field


def _topic(key: str):  # noqa: ANN202
    def check(value: Any) -> str:
        if not isinstance(value, str) or not value.startswith("/"):
            raise SceneError(key, value, "must be an absolute topic name such as /vibrometer/output/velocity")
        return value

    return check


class SpectrumNode(GranchainNode):
    """Parameters: topic (WaveformBlock input), output_topic, window [s], drive_frequency [Hz] (for the
    locking order), relative_height (of a line against the largest peak), min_frequency [Hz]."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("spectrum", **kwargs)
        topic = self.parameter("topic", "/vibrometer/output/velocity", _topic("topic"), "waveform topic")
        output = self.parameter("output_topic", "/spectrum/output", _topic("output_topic"), "spectrum topic")
        self.parameter("window", 600.0e-6, checked(number, "window", "s", 0.0, 10.0), "window length [s]")
        self.parameter("drive_frequency", 73.0e3, checked(number, "drive_frequency", "Hz", 0.0, 1.0e9))
        self.parameter("relative_height", 0.25, checked(number, "relative_height", "", 0.0, 1.0))
        self.parameter("min_frequency", 5.0e3, checked(number, "min_frequency", "Hz", 0.0, 1.0e9, low_open=False))
        self.freeze("topic", "output_topic")
        self._spectrum_pub = self.create_publisher(Spectrum, output, stream_qos(8))
        self.create_subscription(WaveformBlock, topic, self._on_block, stream_qos())
        self._chunks: list[np.ndarray] = []
        self._count = 0
        self._start: float | None = None
        self._expected = 0
        self.published = 0
        self.report(OK, f"listening to {topic}")

    def _on_block(self, msg: WaveformBlock) -> None:
        if msg.sequence != self._expected:
            self.report(ERROR, f"blocks {self._expected}..{msg.sequence - 1} of the waveform are missing")
        self._expected = msg.sequence + 1
        self._meta = msg
        if self._start is None:
            self._start = seconds(msg.header.stamp)
        samples = from_field(msg.samples).copy()
        self._chunks.append(samples)
        self._count += len(samples)
        window = max(2, int(round(self.get_parameter("window").value * msg.sample_rate)))
        while self._count >= window:
            data = np.concatenate(self._chunks)
            self.publish_spectrum(data[:window], msg.sample_rate)
            rest = data[window:]
            self._chunks, self._count = [rest], len(rest)
            self._start += window / msg.sample_rate

    def publish_spectrum(self, samples: np.ndarray, rate: float) -> Spectrum:
        p = {name: self.get_parameter(name).value for name in ("drive_frequency", "relative_height", "min_frequency")}
        spectrum = amplitude_spectrum(samples, rate)
        lines = spectral_lines(spectrum, relative_height=p["relative_height"], min_frequency=p["min_frequency"])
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
            drive_frequency=p["drive_frequency"],
            locking_order=locking_order(lines.lowest, p["drive_frequency"]) or 0,
            impulse_period=impulse_period(samples, rate),
        )
        msg.header.stamp = stamp(self._start or 0.0)
        self._spectrum_pub.publish(msg)
        self.published += 1
        self.report(OK, f"published spectrum {self.published}", lowest_line=lines.lowest)
        return msg


def main(args: list[str] | None = None) -> int:
    return spin_node(SpectrumNode, args)
