"""The rig's Agilent (HP) 33120A function generator over VISA (GPIB or RS-232).

The 33120A predates the 33220A's BURSt subsystem: its triggered bursts are "burst
modulation", BM:NCYC / BM:PHAS / BM:SOUR / BM:STAT, fired with *TRG when TRIG:SOUR BUS.
It also has no OUTPut ON|OFF command, so its safe state is 0 V dc (APPL:DC DEF,DEF,0,
which also ends burst modulation). Every setting is followed by SYST:ERR?, so a refusal
names the command that caused it.
"""

from __future__ import annotations

from ..base.errors import LabError
from ..physics.drive import ToneBurst
from .lab import GeneratorConfig, check_burst, drive_amplitude
from .visa import InstrumentError, VisaLink

IDENTITY = "33120A"
SAFE_STATE = "APPL:DC DEF,DEF,0"


class Agilent33120A:
    """A `FunctionGenerator` on a VISA link; `config` holds the horn gain and the safety limits."""

    max_bursts_per_trigger = 1  # burst modulation: one burst of BM:NCYC cycles per *TRG

    def __init__(self, link: VisaLink, config: GeneratorConfig) -> None:
        self.link, self.config = link, config
        self.label = link.label
        self.identity = ""  # the *IDN? answer, once identified
        self.configured: ToneBurst | None = None

    def identify(self) -> str:
        """*IDN?, refused unless it names a 33120A (another model speaks another burst dialect)."""
        idn = self.link.query("*IDN?")
        if IDENTITY not in idn.upper():
            raise InstrumentError(self.label, "*IDN?", f"answered {idn!r}; expected an HP/Agilent {IDENTITY}")
        self.identity = idn
        return idn

    def _send(self, command: str) -> None:
        self.link.send(command, "SYST:ERR?")

    def configure(self, burst: ToneBurst) -> None:
        """Set up a bus-triggered burst of `burst` (tip amplitude in m, via horn_gain); output idles at 0 V."""
        vpp = drive_amplitude(burst.amplitude, self.config)
        try:
            check_burst(burst.frequency, burst.cycles, vpp, self.config)
        except LabError as exc:
            raise InstrumentError(self.label, "configure", str(exc)) from None
        self.configured = None
        for command in (
            "*CLS",
            f"OUTP:LOAD {self.config.load}",
            "VOLT:UNIT VPP",
            "VOLT MIN",  # the least output while the rest changes
            "FUNC:SHAP SIN",
            f"FREQ {burst.frequency:.6E}",
            "TRIG:SOUR BUS",
            "BM:SOUR INT",
            f"BM:NCYC {burst.cycles:d}",
            "BM:PHAS 0",
            "BM:STAT ON",
            "VOLT:OFFS 0",
            f"VOLT {vpp:.4E}",
        ):
            self._send(command)
        self.configured = burst

    def trigger(self) -> None:
        if self.configured is None:
            raise InstrumentError(self.label, "*TRG", "not configured; refusing to trigger")
        self._send("*TRG")

    def output_off(self) -> bool:
        """The safe state (0 V dc); True when the instrument took it. Never raises."""
        self.configured = None
        try:
            self._send(SAFE_STATE)
        except InstrumentError:
            return False
        return True

    def close(self) -> None:
        self.output_off()
        self.link.close()
