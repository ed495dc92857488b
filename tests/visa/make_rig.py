"""Writes rig.yaml: the pyvisa-sim instruments the VISA tests talk to (run it after changing this file).

    python tests/visa/make_rig.py

The scope's waveform record is the paper-3 chain's last-sphere velocity as granchain
simulates it, seen through a vibrometer of 1 (m/s)/V and digitised as unsigned bytes
(0.012 V per code, code 64 = 0 V) at 2 MS/s. pyvisa-sim sends its answers as UTF-8 text, so
the codes must stay below 128; `waveform_codes` checks that. `test_visa.py` checks that the
committed rig.yaml is what this script writes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).parent
SAMPLE_RATE = 2.0e6  # Hz
POINTS = 1200  # 600 us
Y_INCREMENT = 0.012  # V per code
Y_REFERENCE = 64  # code of 0 V
SENSITIVITY = 1.0  # (m/s)/V

GENERATOR_IDN = "HEWLETT-PACKARD,33120A,0,8.0-5.0-1.0"
SCOPE_IDN = "KEYSIGHT TECHNOLOGIES,DSOX3024T,MY00000001,07.50.2021102830"
NO_ERROR = '+0,"No error"'


def waveform_codes() -> np.ndarray:
    from granchain_ros.physics import load_scene, simulate

    result = simulate(load_scene("paper-3"))
    step = int(round(result.scene.output_rate / SAMPLE_RATE))
    volts = result.output[::step][:POINTS] / SENSITIVITY
    codes = np.round(volts / Y_INCREMENT) + Y_REFERENCE
    if codes.min() < 0 or codes.max() > 127:
        raise SystemExit(f"codes {codes.min()}..{codes.max()} leave 0..127: change Y_INCREMENT")
    return codes.astype(np.uint8)


def block(data: bytes) -> str:
    text = data.decode("ascii")
    # pyvisa-sim turns the two characters backslash-r / backslash-n into CR / LF: avoid them.
    if "\\r" in text or "\\n" in text:
        raise SystemExit("the record holds a backslash before r or n; change Y_INCREMENT")
    return f"#{len(str(len(data)))}{len(data)}{text}"


def preamble(points: int) -> str:
    x, y = f"{1 / SAMPLE_RATE:+.8E}", f"{Y_INCREMENT:+.8E}"
    return f"+0,+0,+{points},+1,{x},+0.00000000E+00,+0,{y},+0.00000000E+00,+{Y_REFERENCE}"


def eom() -> dict:
    return {kind: {"q": "\n", "r": "\n"} for kind in ("GPIB INSTR", "USB INSTR", "TCPIP INSTR")}


def error_queue(query: str, refused: str) -> dict:
    return {"error_queue": [{"q": query, "default": NO_ERROR, "command_error": refused}]}


def generator(idn: str | None) -> dict:
    """A 33120A: settings are properties (their state can be read back), the rest dialogues."""

    def prop(default, setter, getter, specs):  # noqa: ANN001, ANN202
        return {"default": default, "setter": {"q": setter}, "getter": {"q": getter, "r": "{}"}, "specs": specs}

    dialogues = [{"q": q} for q in ("*CLS", "VOLT:UNIT VPP", "VOLT MIN", "*TRG", "APPL:DC DEF,DEF,0")]
    dialogues.insert(0, {"q": "*IDN?", "r": idn} if idn is not None else {"q": "*IDN?"})  # no r: never answers
    return {
        "eom": eom(),
        # pyvisa-sim reports every refused command with one error; a 33120A says -222 for a range error.
        "error": error_queue("SYST:ERR?", '-222,"Data out of range"'),
        "dialogues": dialogues,
        "properties": {
            "load": prop("50", "OUTP:LOAD {:s}", "OUTP:LOAD?", {"type": "str", "valid": ["50", "INF"]}),
            "shape": prop("SIN", "FUNC:SHAP {:s}", "FUNC:SHAP?", {"type": "str", "valid": ["SIN", "SQU", "TRI"]}),
            "frequency": prop(1000.0, "FREQ {:E}", "FREQ?", {"type": "float", "min": 1.0e-4, "max": 15.0e6}),
            "trigger_source": prop(
                "IMM", "TRIG:SOUR {:s}", "TRIG:SOUR?", {"type": "str", "valid": ["IMM", "EXT", "BUS"]}
            ),
            "burst_source": prop("INT", "BM:SOUR {:s}", "BM:SOUR?", {"type": "str", "valid": ["INT", "EXT"]}),
            "burst_cycles": prop(1, "BM:NCYC {:d}", "BM:NCYC?", {"type": "int", "min": 1, "max": 50000}),
            "burst_phase": prop(0, "BM:PHAS {:d}", "BM:PHAS?", {"type": "int", "min": -360, "max": 360}),
            "burst_state": prop("OFF", "BM:STAT {:s}", "BM:STAT?", {"type": "str", "valid": ["ON", "OFF"]}),
            "offset": prop(0, "VOLT:OFFS {:d}", "VOLT:OFFS?", {"type": "int", "min": -5, "max": 5}),
            # 50 mVpp..10 Vpp into 50 ohm.
            "amplitude": prop(0.1, "VOLT {:E}", "VOLT?", {"type": "float", "min": 0.05, "max": 10.0}),
        },
    }


def scope(data: str, points: int, condition: str = "+0") -> dict:
    setters = [
        "*CLS", ":STOP", ":TIMebase:MODE MAIN", ":TIMebase:REFerence LEFT", ":TIMebase:RANGe 6.000000E-04",
        ":TIMebase:POSition 0", ":ACQuire:TYPE NORMal", ":TRIGger:MODE EDGE", ":TRIGger:SWEep NORMal",
        ":TRIGger:EDGE:SOURce EXTernal", ":TRIGger:EDGE:SLOPe POSitive", ":TRIGger:EDGE:LEVel 1.0000E+00",
        ":CHANnel1:DISPlay 1", ":CHANnel1:COUPling DC", ":CHANnel1:SCALe 2.0000E-01", ":CHANnel1:OFFSet 0",
        ":WAVeform:FORMat BYTE", ":WAVeform:UNSigned 1", ":WAVeform:POINts:MODE RAW",
        f":WAVeform:POINts {POINTS}", ":SINGle", ":WAVeform:SOURce CHANnel1",
    ]  # fmt: skip
    dialogues = [{"q": "*IDN?", "r": SCOPE_IDN}] + [{"q": q} for q in setters]
    dialogues += [
        {"q": ":OPERegister:CONDition?", "r": condition},
        {"q": ":WAVeform:PREamble?", "r": preamble(points)},
        {"q": ":WAVeform:DATA?", "r": data},
    ]
    # An unknown command (a channel scale the table does not hold, say) is refused.
    return {"eom": eom(), "error": error_queue(":SYSTem:ERRor?", '-224,"Illegal parameter value"'),
            "dialogues": dialogues}  # fmt: skip


def rig() -> dict:
    codes = waveform_codes().tobytes()
    good = block(codes)
    devices = {
        "generator": generator(GENERATOR_IDN),
        "generator_33220a": generator("Agilent Technologies,33220A,MY44000000,2.02-2.02-22-2"),
        "generator_mute": generator(None),
        "scope": scope(good, POINTS),
        # The header announces the whole record; half of it comes.
        "scope_short_block": scope(f"#{len(str(len(codes)))}{len(codes)}{codes[: len(codes) // 2].decode()}", POINTS),
        "scope_corrupt_block": scope("ERR " + codes[:20].decode(), POINTS),
        "scope_never_triggered": scope(good, POINTS, condition="+8"),
    }
    resources = {
        "GPIB0::10::INSTR": "generator",
        "GPIB0::11::INSTR": "generator_33220a",
        "GPIB0::12::INSTR": "generator_mute",
        "USB0::0x2A8D::0x1766::MY00000001::INSTR": "scope",
        "USB0::0x2A8D::0x1766::MY00000002::INSTR": "scope_short_block",
        "USB0::0x2A8D::0x1766::MY00000003::INSTR": "scope_corrupt_block",
        "USB0::0x2A8D::0x1766::MY00000004::INSTR": "scope_never_triggered",
    }
    return {"spec": "1.1", "devices": devices, "resources": {k: {"device": v} for k, v in resources.items()}}


def text() -> str:
    header = "# Written by tests/visa/make_rig.py: pyvisa-sim instruments for test_visa.py. Do not edit by hand.\n"
    return header + yaml.safe_dump(rig(), sort_keys=False, width=120, allow_unicode=False)


if __name__ == "__main__":
    (HERE / "rig.yaml").write_text(text())
    print(f"wrote {HERE / 'rig.yaml'}")
