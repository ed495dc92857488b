"""pyvisa-py end to end: the 33120A driver against a small SCPI instrument of this test's own on a loopback
TCPIP socket (127.0.0.1 only), and the wiring check naming each resource's backend and what it lacks."""

from __future__ import annotations

import socket
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import yaml

from granchain_ros.instruments.function_generator import ToneBurst
from granchain_ros.instruments.lab import load_lab, parse_lab
from granchain_ros.instruments.rig import open_generator, query_identities
from granchain_ros.instruments.visa import InstrumentError, missing_piece, resource_manager, visa_backend

REPO = Path(__file__).resolve().parents[2]
IDN = "HEWLETT-PACKARD,33120A,0,8.0-5.0-1.0"
NO_ERROR = '+0,"No error"'


class ScpiInstrument:
    """A 33120A-like SCPI instrument on 127.0.0.1: *IDN?, settings kept and read back with `HEADER?`,
    an error queue read with SYST:ERR?, an amplitude limit; every message received is kept."""

    def __init__(self, idn: str = IDN, max_vpp: float = 10.0) -> None:
        self.idn, self.max_vpp = idn, max_vpp
        self.received: list[str] = []
        self.settings: dict[str, str] = {}
        self.errors: list[str] = []
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(0.2)
        self.port = self.server.getsockname()[1]
        self.resource = f"TCPIP0::127.0.0.1::{self.port}::SOCKET"
        self.stopped = threading.Event()
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self) -> None:
        while not self.stopped.is_set():
            try:
                connection, _ = self.server.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            with connection:
                connection.settimeout(0.2)
                pending = b""
                while not self.stopped.is_set():
                    try:
                        data = connection.recv(4096)
                    except TimeoutError:
                        continue
                    if not data:
                        break
                    pending += data
                    while b"\n" in pending:
                        line, pending = pending.split(b"\n", 1)
                        answer = self.handle(line.decode().strip())
                        if answer is not None:
                            connection.sendall(answer.encode() + b"\n")

    def handle(self, message: str) -> str | None:
        self.received.append(message)
        if message == "*IDN?":
            return self.idn
        if message == "SYST:ERR?":
            return self.errors.pop(0) if self.errors else NO_ERROR
        header, _, value = message.partition(" ")
        if header.endswith("?"):
            return self.settings.get(header[:-1], "")
        if header == "VOLT" and value not in ("MIN", "MAX") and float(value) > self.max_vpp:
            self.errors.append('-222,"Data out of range"')
            return None
        self.settings[header] = value
        return None

    def close(self) -> None:
        self.stopped.set()
        self.server.close()
        self.thread.join(timeout=2.0)


@pytest.fixture
def instrument():
    device = ScpiInstrument()
    yield device
    device.close()


def generator_lab(address: str, **keys: object) -> dict:
    return {"visa_library": "@py", "function_generator": {"address": address, "horn_gain": 2.0e-6, "timeout": 1.0,
                                                          "limits": {"max_amplitude": 2.0}, **keys}}  # fmt: skip


def test_pyvisa_py_runs_the_33120a_burst_over_a_tcpip_socket(instrument):
    generator = open_generator(parse_lab(generator_lab(instrument.resource)).function_generator)
    assert generator.identity == IDN and generator.link.backend.startswith("pyvisa-py 0.8")
    generator.configure(ToneBurst(73.0e3, 20, 1.4e-6))  # 1.4 um of tip at 2 um/V: 1.4 Vpp
    generator.trigger()
    settings = ["*CLS", "OUTP:LOAD 50", "VOLT:UNIT VPP", "VOLT MIN", "FUNC:SHAP SIN", "FREQ 7.300000E+04",
                "TRIG:SOUR BUS", "BM:SOUR INT", "BM:NCYC 20", "BM:PHAS 0", "BM:STAT ON", "VOLT:OFFS 0",
                "VOLT 1.4000E+00", "*TRG"]  # fmt: skip
    # Over the wire: the identity, then each setting followed by its error-queue check.
    assert instrument.received == ["*IDN?"] + [m for s in settings for m in (s, "SYST:ERR?")]
    assert instrument.settings["FREQ"] == "7.300000E+04" and instrument.settings["BM:NCYC"] == "20"
    assert instrument.settings["VOLT"] == "1.4000E+00" and instrument.settings["BM:STAT"] == "ON"
    assert generator.link.query("BM:NCYC?") == "20"
    del instrument.received[:]
    generator.close()
    assert instrument.received == ["APPL:DC DEF,DEF,0", "SYST:ERR?"]  # the safe state, then the session closes


def test_a_setting_the_instrument_refuses_names_its_command(instrument):
    instrument.max_vpp = 1.0
    generator = open_generator(parse_lab(generator_lab(instrument.resource)).function_generator)
    with pytest.raises(InstrumentError) as err:
        generator.configure(ToneBurst(73.0e3, 20, 1.4e-6))
    assert err.value.command == "VOLT 1.4000E+00"
    assert err.value.reason == 'the instrument refused it: -222,"Data out of range"'
    generator.close()


def test_an_instrument_that_is_not_listening_is_a_fault_naming_the_address():
    with socket.create_server(("127.0.0.1", 0)) as probe:
        port = probe.getsockname()[1]  # closed again before the driver connects: nobody listens there
    address = f"TCPIP0::127.0.0.1::{port}::SOCKET"
    with pytest.raises(InstrumentError) as err:
        open_generator(parse_lab(generator_lab(address)).function_generator)
    assert address in str(err.value) and err.value.command in ("open", "*IDN?")


def test_gpib_under_pyvisa_py_names_the_missing_piece_before_opening():
    manager = resource_manager("@py")
    assert missing_piece(manager, "GPIB0::10::INSTR").startswith("needs linux-gpib or gpib-ctypes")
    assert missing_piece(manager, "TCPIP0::127.0.0.1::5025::SOCKET") == ""
    assert missing_piece(manager, "USB0::0x2A8D::0x1766::MY00000000::INSTR") == ""  # PyUSB and libusb-package
    with pytest.raises(InstrumentError) as err:
        open_generator(parse_lab(generator_lab("GPIB0::10::INSTR")).function_generator)
    assert err.value.command == "open" and "needs linux-gpib or gpib-ctypes" in err.value.reason


def test_dry_run_names_each_resource_s_backend_and_what_it_lacks(instrument, tmp_path):
    lab = generator_lab(instrument.resource)
    lab["visa_library"] = ""  # pyvisa's default: a vendor VISA when installed, else pyvisa-py
    lab["digitizer"] = {"address": "GPIB0::7::INSTR", "channels": {"output": {"channel": 1, "sensitivity": 1.0}}}
    path = tmp_path / "lab.yaml"
    path.write_text(yaml.safe_dump(lab))
    rows = query_identities(load_lab(path))
    backend = visa_backend("")
    assert [(r.kind, r.address, r.backend) for r in rows] == [
        ("function generator", instrument.resource, backend), ("digitizer", "GPIB0::7::INSTR", backend)]  # fmt: skip
    assert rows[0].answer == IDN and instrument.received == ["*IDN?"]
    if backend.startswith("pyvisa-py"):
        assert rows[1].answer.startswith("FAULT open: needs linux-gpib or gpib-ctypes")


def test_the_documented_lab_file_finds_a_visa_implementation():
    proc = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--instruments",
                           str(REPO / "docs" / "lab.example.yaml"), "--dry-run"],
                          capture_output=True, text=True, timeout=60)  # fmt: skip
    assert proc.returncode == 1 and "Traceback" not in proc.stderr  # no instruments on this machine: faults
    assert "Could not locate a VISA implementation" not in proc.stdout
    backend = visa_backend("")
    rows = proc.stdout.splitlines()
    assert len(rows) == 2 and all(backend in row for row in rows)
    if backend.startswith("pyvisa-py"):
        assert "GPIB0::10::INSTR" in rows[0] and "FAULT open: needs linux-gpib or gpib-ctypes" in rows[0]
        assert "USB0::0x2A8D::0x1766::MY00000000::INSTR" in rows[1] and "instrument not found" in rows[1]
