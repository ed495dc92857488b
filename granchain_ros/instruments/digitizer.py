"""The digitizer behind the laser vibrometer's analogue velocity output: one interface, two implementations.

`KeysightInfiniiVision` drives a Keysight/Agilent InfiniiVision oscilloscope (DSO-X/MSO-X
2000-4000) over VISA: external trigger from the generator's SYNC output, a single
acquisition, 8-bit waveform records read as IEEE 488.2 blocks and scaled with the preamble.
`SimulatedDigitizer` answers the same calls from the virtual rig (simulate + the virtual
vibrometer), so the instrument path can be rehearsed without hardware.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from .lab import DigitizerConfig
from .visa import InstrumentError, VisaLink

if TYPE_CHECKING:
    from ..physics.scene import Scene


@dataclass(frozen=True)
class Trace:
    """One channel of one acquisition: samples [V] at `sample_rate` [Hz], the first at `start` [s] after the trigger."""

    volts: np.ndarray
    sample_rate: float
    start: float

    def velocity(self, sensitivity: float) -> np.ndarray:
        """The vibrometer's velocity [m/s] for its output sensitivity [(m/s)/V]."""
        return self.volts * sensitivity


class Digitizer(Protocol):
    label: str

    def identify(self) -> str: ...

    def configure(self) -> None: ...

    def arm(self) -> None: ...

    def acquisition_done(self) -> bool: ...

    def fetch(self) -> dict[str, Trace]: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class Preamble:
    """:WAVeform:PREamble? of an InfiniiVision scope (10 comma-separated fields)."""

    points: int
    x_increment: float
    x_origin: float
    x_reference: float
    y_increment: float
    y_origin: float
    y_reference: float

    @classmethod
    def parse(cls, text: str) -> Preamble:
        fields = text.split(",")
        if len(fields) != 10:
            raise ValueError(f"{len(fields)} fields, expected 10")
        v = [float(f) for f in fields]
        return cls(int(v[2]), v[4], v[5], v[6], v[7], v[8], v[9])

    def volts(self, codes: np.ndarray) -> np.ndarray:
        return (codes.astype(float) - self.y_reference) * self.y_increment + self.y_origin


#: Operation status condition register: bit 3 (8) is set while the scope is running.
RUN_BIT = 8


class KeysightInfiniiVision:
    def __init__(self, link: VisaLink, config: DigitizerConfig) -> None:
        self.link, self.config = link, config
        self.label = link.label
        self.identity = ""  # the *IDN? answer, once identified
        self._armed_at: float | None = None

    def identify(self) -> str:
        idn = self.link.query("*IDN?")
        fields = [f.strip() for f in idn.split(",")]
        maker_ok = len(fields) >= 2 and any(m in fields[0].upper() for m in ("KEYSIGHT", "AGILENT"))
        if not maker_ok or not fields[1].upper().startswith(("DSO-X", "MSO-X", "DSOX", "MSOX")):
            raise InstrumentError(self.label, "*IDN?", f"answered {idn!r}; expected a Keysight InfiniiVision scope")
        self.identity = idn
        return idn

    def _send(self, command: str) -> None:
        self.link.send(command, ":SYSTem:ERRor?")

    def configure(self) -> None:
        c = self.config
        commands = [
            "*CLS",
            ":STOP",
            ":TIMebase:MODE MAIN",
            ":TIMebase:REFerence LEFT",
            f":TIMebase:RANGe {c.record_length:.6E}",
            ":TIMebase:POSition 0",
            ":ACQuire:TYPE NORMal",
            ":TRIGger:MODE EDGE",
            ":TRIGger:SWEep NORMal",
            ":TRIGger:EDGE:SOURce EXTernal",
            ":TRIGger:EDGE:SLOPe POSitive",
            f":TRIGger:EDGE:LEVel {c.trigger_level:.4E}",
        ]
        for ch in c.channels.values():
            commands += [
                f":CHANnel{ch.channel}:DISPlay 1",
                f":CHANnel{ch.channel}:COUPling DC",
                f":CHANnel{ch.channel}:SCALe {ch.volts_per_division:.4E}",
                f":CHANnel{ch.channel}:OFFSet 0",
            ]
        commands += [":WAVeform:FORMat BYTE", ":WAVeform:UNSigned 1", ":WAVeform:POINts:MODE RAW",
                     f":WAVeform:POINts {c.points:d}"]  # fmt: skip
        for command in commands:
            self._send(command)

    def arm(self) -> None:
        """Start a single acquisition; it completes on the next trigger."""
        self.link.write(":SINGle")
        self._armed_at = time.monotonic()

    def acquisition_done(self) -> bool:
        """True once the single acquisition has finished; InstrumentError past acquisition_timeout."""
        if self._armed_at is None:
            raise InstrumentError(self.label, ":SINGle", "not armed")
        text = self.link.query(":OPERegister:CONDition?")
        try:
            running = int(text) & RUN_BIT
        except ValueError:
            raise InstrumentError(self.label, ":OPERegister:CONDition?", f"answered {text!r}, not a number") from None
        if not running:
            return True
        if time.monotonic() - self._armed_at > self.config.acquisition_timeout:
            self._armed_at = None
            raise InstrumentError(self.label, ":SINGle", f"no trigger within acquisition_timeout = "
                                  f"{self.config.acquisition_timeout:g} s (is SYNC wired to EXT TRIG?)")  # fmt: skip
        return False

    def fetch(self) -> dict[str, Trace]:
        self._armed_at = None
        traces = {}
        for name, ch in self.config.channels.items():
            self._send(f":WAVeform:SOURce CHANnel{ch.channel}")
            text = self.link.query(":WAVeform:PREamble?")
            try:
                pre = Preamble.parse(text)
            except ValueError as exc:
                raise InstrumentError(self.label, ":WAVeform:PREamble?", f"unreadable answer {text!r}: {exc}") from None
            c = self.config
            if pre.points != c.points or abs(pre.x_increment * c.sample_rate - 1.0) > 0.01:
                raise InstrumentError(self.label, ":WAVeform:PREamble?",
                                      f"the scope recorded {pre.points} points at {1 / pre.x_increment:g} Hz; lab.yaml "
                                      f"asks for digitizer.points = {c.points} at sample_rate = {c.sample_rate:g} Hz "
                                      "(choose values this scope records at that timebase)")  # fmt: skip
            data = self.link.query_block(":WAVeform:DATA?")
            if len(data) != pre.points:
                reason = f"short block: {len(data)} bytes for the {pre.points} points of the preamble"
                raise InstrumentError(self.label, ":WAVeform:DATA?", reason)
            codes = np.frombuffer(data, dtype=np.uint8)
            start = (0.0 - pre.x_reference) * pre.x_increment + pre.x_origin
            traces[name] = Trace(volts=pre.volts(codes), sample_rate=1.0 / pre.x_increment, start=start)
        return traces

    def close(self) -> None:
        self.link.close()


class SimulatedDigitizer:
    """The virtual rig behind the digitizer interface: `fetch` returns what the scope would record.

    The chain is simulated for the scene, both channels pass through the virtual vibrometer
    (the scene's vibrometer effects) and are converted to volts with each channel's
    sensitivity, then sampled at the configured rate and record length.
    """

    label = "simulated digitizer"

    def __init__(self, config: DigitizerConfig, scene: Scene) -> None:
        self.config, self.scene = config, scene
        self._armed = False

    def identify(self) -> str:
        return "granchain,simulated InfiniiVision,0,model"

    def configure(self) -> None:
        pass

    def arm(self) -> None:
        self._armed = True

    def acquisition_done(self) -> bool:
        return self._armed

    def fetch(self) -> dict[str, Trace]:
        from ..physics.simulate import simulate
        from .vibrometer import VibrometerChannel

        self._armed = False
        result = simulate(self.scene)
        rate = self.scene.output_rate
        signals = {"input": result.horn_v, "output": result.v[:, -1]}
        t = np.arange(self.config.points) / self.config.sample_rate
        traces = {}
        for i, (name, ch) in enumerate(self.config.channels.items()):
            vib = VibrometerChannel(rate, self.scene.vibrometer, i)
            _, measured = vib.process(signals[name])
            t_measured = np.arange(len(measured)) / vib.sample_rate
            velocity = np.interp(t, t_measured, measured, right=0.0)
            traces[name] = Trace(volts=velocity / ch.sensitivity, sample_rate=self.config.sample_rate, start=0.0)
        return traces

    def close(self) -> None:
        pass
