"""Real-instrument drivers against pyvisa-sim instruments (tests/visa/rig.yaml), never real hardware.

What the drivers send is read where pyvisa hands bytes to the VISA library (a spy on
`write_raw`), not from the drivers' own bookkeeping; what the instruments ended up set to
is read back from the simulated instruments' state.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import make_rig
import numpy as np
import pytest
import yaml
from simulated_rig import ERROR_QUERIES, GENERATOR, RIG, SCOPE, lab, spy_on_the_wire

from granchain_ros.base.errors import LabError
from granchain_ros.instruments.lab import load_lab, parse_lab
from granchain_ros.instruments.rig import open_digitizer, open_generator, query_identities
from granchain_ros.instruments.visa import InstrumentError
from granchain_ros.physics.drive import ToneBurst

HERE = Path(__file__).resolve().parents[1]  # tests/, where visa/ (the simulated rig) is


@pytest.fixture
def sent(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """Every message the drivers send, in order, as the VISA library receives it."""
    return spy_on_the_wire(monkeypatch)


def without_error_queries(log: list[str]) -> list[str]:
    return [m for m in log if m not in ERROR_QUERIES]


def test_the_committed_simulated_rig_is_what_make_rig_writes() -> None:
    assert (HERE / "visa" / "rig.yaml").read_text() == make_rig.text()


# -- function generator (Agilent 33120A) ---------------------------------------------------------
def test_33120a_burst_is_sent_command_by_command_and_set(sent: list[str]) -> None:
    config = parse_lab(lab(generator={})).function_generator
    generator = open_generator(config)
    generator.configure(ToneBurst(73.0e3, 20, 1.4e-6))  # 1.4 um of tip at 2 um/V: 1.4 Vpp
    generator.trigger()
    assert without_error_queries(sent) == [
        "*IDN?", "*CLS", "OUTP:LOAD 50", "VOLT:UNIT VPP", "VOLT MIN", "FUNC:SHAP SIN", "FREQ 7.300000E+04",
        "TRIG:SOUR BUS", "BM:SOUR INT", "BM:NCYC 20", "BM:PHAS 0", "BM:STAT ON", "VOLT:OFFS 0",
        "VOLT 1.4000E+00", "*TRG",
    ]  # fmt: skip
    # Each setting is followed by an error-queue check, so a refusal names its command.
    assert sent.count("SYST:ERR?") == 14
    r = generator.link.resource
    state = {q: r.query(q) for q in ("FREQ?", "VOLT?", "BM:NCYC?", "BM:STAT?", "TRIG:SOUR?", "BM:SOUR?")}
    assert state == {"FREQ?": "73000.0", "VOLT?": "1.4", "BM:NCYC?": "20", "BM:STAT?": "ON",
                     "TRIG:SOUR?": "BUS", "BM:SOUR?": "INT"}  # fmt: skip
    sent.clear()
    generator.close()
    assert without_error_queries(sent) == ["APPL:DC DEF,DEF,0"]  # the safe state, then the session closes


def test_33120a_limits_are_enforced_before_anything_is_sent(sent: list[str]) -> None:
    generator = open_generator(parse_lab(lab(generator={})).function_generator)
    sent.clear()
    with pytest.raises(InstrumentError) as err:
        generator.configure(ToneBurst(73.0e3, 20, 2.5e-6))  # 2.5 Vpp > max_amplitude 2.0
    assert "max_amplitude = 2 Vpp" in str(err.value) and "2.5 Vpp" in str(err.value)
    assert sent == []
    with pytest.raises(InstrumentError, match="frequency"):
        generator.configure(ToneBurst(200.0e3, 20, 1.0e-6))
    with pytest.raises(InstrumentError, match="not configured"):
        generator.trigger()
    assert sent == []


def test_33120a_refusal_names_the_command_and_the_instrument_error() -> None:
    # lab.yaml allows 15 Vpp into high impedance; this simulated 33120A stops at 10 Vpp.
    config = parse_lab(lab(generator={"load": "INF", "limits": {"max_amplitude": 15.0}})).function_generator
    generator = open_generator(config)
    with pytest.raises(InstrumentError) as err:
        generator.configure(ToneBurst(73.0e3, 20, 12.0e-6))
    assert err.value.command == "VOLT 1.2000E+01"
    assert err.value.reason == 'the instrument refused it: -222,"Data out of range"'
    assert err.value.instrument == f"function generator at {GENERATOR}"


@pytest.mark.parametrize(
    ("address", "command", "reason"),
    [
        ("GPIB0::11::INSTR", "*IDN?", "answered 'Agilent Technologies,33220A,MY44000000,2.02-2.02-22-2'; expected"),
        ("GPIB0::12::INSTR", "*IDN?", "no answer within 0.3 s (timeout)"),
        ("GPIB0::99::INSTR", "open", "instrument not found"),
    ],
)
def test_generator_faults_name_instrument_and_command(address: str, command: str, reason: str) -> None:
    config = parse_lab(lab(generator={"address": address})).function_generator
    with pytest.raises(InstrumentError) as err:
        open_generator(config)
    assert err.value.command == command and err.value.reason.startswith(reason)
    assert address in str(err.value)


# -- digitizer (Keysight InfiniiVision) ----------------------------------------------------------
def test_scope_record_is_scaled_with_preamble_and_sensitivity(sent: list[str]) -> None:
    config = parse_lab(lab(digitizer={"channels": {"output": {"channel": 1, "sensitivity": 0.5}}})).digitizer
    scope = open_digitizer(config)
    scope.configure()
    scope.arm()
    assert scope.acquisition_done()
    trace = scope.fetch()["output"]
    expected_volts = (make_rig.waveform_codes().astype(float) - 64) * 0.012
    np.testing.assert_allclose(trace.volts, expected_volts, rtol=0, atol=1e-15)
    np.testing.assert_allclose(trace.velocity(0.5), 0.5 * expected_volts, rtol=0, atol=1e-15)
    assert trace.sample_rate == pytest.approx(2.0e6, rel=1e-12) and trace.start == 0.0
    commands = without_error_queries(sent)
    assert commands[:4] == ["*IDN?", "*CLS", ":STOP", ":TIMebase:MODE MAIN"]
    assert ":TIMebase:RANGe 6.000000E-04" in commands and ":TRIGger:EDGE:SOURce EXTernal" in commands
    assert commands[-6:] == [":WAVeform:POINts 1200", ":SINGle", ":OPERegister:CONDition?",
                             ":WAVeform:SOURce CHANnel1", ":WAVeform:PREamble?", ":WAVeform:DATA?"]  # fmt: skip


@pytest.mark.parametrize(
    ("serial", "stage", "command", "reason"),
    [
        ("MY00000002", "fetch", ":WAVeform:DATA?", "short block: the header announces 1200 bytes (no answer within"),
        ("MY00000003", "fetch", ":WAVeform:DATA?", "corrupt block: starts with b'ER'"),
        ("MY00000004", "wait", ":SINGle", "no trigger within acquisition_timeout = 0.3 s"),
    ],
)
def test_scope_faults_name_the_command(serial: str, stage: str, command: str, reason: str) -> None:
    config = parse_lab(lab(digitizer={"address": f"USB0::0x2A8D::0x1766::{serial}::INSTR"})).digitizer
    scope = open_digitizer(config)
    scope.configure()
    scope.arm()
    with pytest.raises(InstrumentError) as err:
        if stage == "fetch":
            scope.fetch()
        else:
            while not scope.acquisition_done():
                pass
    assert err.value.command == command and err.value.reason.startswith(reason), str(err.value)


def test_scope_refuses_a_setting_it_does_not_take() -> None:
    config = parse_lab(lab(digitizer={"channels": {"output": {"channel": 1, "sensitivity": 1.0,
                                                              "volts_per_division": 0.3}}})).digitizer  # fmt: skip
    scope = open_digitizer(config)
    with pytest.raises(InstrumentError) as err:
        scope.configure()
    assert err.value.command == ":CHANnel1:SCALe 3.0000E-01" and "-224" in err.value.reason


# -- lab.yaml ------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"function_generator": {"address": GENERATOR, "limits": {"max_amplitude": 11.0}}},
         "function_generator.limits.max_amplitude"),
        ({"function_generator": {"address": GENERATOR, "volts": 1}}, "function_generator.volts"),
        ({"digitizer": {"address": SCOPE, "channels": {"input": {"channel": 2, "sensitivity": 1}}}},
         "digitizer.channels"),
        ({"digitizer": {"address": SCOPE, "channels": {"output": {"channel": 5, "sensitivity": 1}}}},
         "digitizer.channels.output.channel"),
    ],
)  # fmt: skip
def test_lab_file_errors_name_the_key(change: dict, key: str) -> None:
    with pytest.raises(LabError) as err:
        parse_lab({"visa_library": RIG, **change})
    assert err.value.key == key


def test_lab_file_errors_read_from_a_file_name_it(tmp_path: Path) -> None:
    path = tmp_path / "bench-lab.yaml"
    path.write_text(yaml.safe_dump({"visa_library": RIG, "function_generator": {"address": GENERATOR, "volts": 1}}))
    with pytest.raises(LabError) as err:
        load_lab(path)
    assert err.value.line() == (f"lab error: {path}: function_generator.volts = 1: unknown key; known keys: "
                                + str(err.value).split("known keys: ")[1])  # fmt: skip
    assert err.value.key == f"{path}: function_generator.volts" and err.value.value == 1


def test_dry_run_queries_identities_only(sent: list[str], tmp_path: Path) -> None:
    path = tmp_path / "lab.yaml"
    path.write_text(yaml.safe_dump(lab(generator={}, digitizer={})))
    rows = query_identities(load_lab(path))
    assert [r[2] for r in rows] == [make_rig.GENERATOR_IDN, make_rig.SCOPE_IDN]
    assert sent == ["*IDN?", "*IDN?"]


def test_dry_run_command_reports_a_fault_and_exits_1(tmp_path: Path) -> None:
    path = tmp_path / "lab.yaml"
    path.write_text(yaml.safe_dump(lab(generator={"address": "GPIB0::12::INSTR"}, digitizer={})))
    proc = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--instruments", str(path),
                           "--dry-run"], capture_output=True, text=True, timeout=60)  # fmt: skip
    assert proc.returncode == 1, proc.stderr
    assert "GPIB0::12::INSTR" in proc.stdout and "FAULT *IDN?: no answer within 0.3 s" in proc.stdout
    assert make_rig.SCOPE_IDN in proc.stdout and "Traceback" not in proc.stderr


# -- behind the nodes ----------------------------------------------------------------------------
def test_generator_node_fault_reports_turns_output_off_and_stays_up(context, sent: list[str]) -> None:
    from rclpy.parameter import Parameter

    from granchain_ros.instruments.lab import section_yaml
    from granchain_ros.nodes.common import ERROR, OK
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    config = parse_lab(lab(generator={})).function_generator
    node = FunctionGeneratorNode(context=context, parameter_overrides=[
        Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(config)),
        Parameter("fire_at", value=-1.0), Parameter("amplitude", value=2.5e-6)])  # fmt: skip
    try:
        assert node.health[0] == OK and sent[-2:] == ["APPL:DC DEF,DEF,0", "SYST:ERR?"]
        sent.clear()
        accepted, message = node.fire(0.0)
        assert not accepted and "max_amplitude = 2 Vpp" in message
        assert node.health[0] == ERROR and GENERATOR in node.health[1]
        assert without_error_queries(sent) == ["APPL:DC DEF,DEF,0"]  # nothing but the safe state was sent
        node.set_parameters([Parameter("amplitude", value=1.0e-6)])
        accepted, _ = node.fire(0.0)
        assert accepted and node.health[0] == OK
        assert "VOLT 1.0000E+00" in sent and sent[-2:] == ["*TRG", "SYST:ERR?"]
        sent.clear()
    finally:
        node.destroy_node()
    assert without_error_queries(sent) == ["APPL:DC DEF,DEF,0"]  # shutdown: the safe state first


def test_generator_node_on_the_33120a_fires_one_burst_per_trigger(context, sent: list[str]) -> None:
    from rclpy.parameter import Parameter

    from granchain_ros.instruments.lab import section_yaml
    from granchain_ros.nodes.common import WARN
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    config = parse_lab(lab(generator={})).function_generator
    node = FunctionGeneratorNode(context=context, parameter_overrides=[
        Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(config)),
        Parameter("fire_at", value=-1.0), Parameter("bursts", value=2),
        Parameter("repetition_period", value=1e-3)])  # fmt: skip
    try:
        sent.clear()
        accepted, message = node.fire(0.0)
        assert not accepted
        assert message == f"bursts = 2: function generator at {GENERATOR} fires one burst per trigger; call fire again"
        assert node.health[0] == WARN and sent == []  # refused before anything is sent
    finally:
        node.destroy_node()


def test_generator_node_without_its_instrument_stays_up_and_says_why(context) -> None:
    from rclpy.parameter import Parameter

    from granchain_ros.instruments.lab import section_yaml
    from granchain_ros.nodes.common import ERROR
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    config = parse_lab(lab(generator={"address": "GPIB0::12::INSTR"})).function_generator
    node = FunctionGeneratorNode(context=context, parameter_overrides=[
        Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(config))])  # fmt: skip
    try:
        assert node.health[0] == ERROR and "*IDN?: no answer within 0.3 s" in node.health[1]
        accepted, message = node.fire(0.0)
        assert not accepted and message.startswith("no generator")
    finally:
        node.destroy_node()


def decoded(path: Path, topic: str) -> list:
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, "rb") as f:
        return [m for _, _, _, m in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages([topic])]


def test_graph_on_the_instruments_publishes_the_measured_record(tmp_path: Path) -> None:
    from granchain_ros.analysis.spectrum import amplitude_spectrum, spectral_lines
    from granchain_ros.nodes.graph import run_graph
    from granchain_ros.physics import load_scene

    scene = load_scene("paper-3")
    session = tmp_path / "lab.mcap"
    result = run_graph(scene, instruments=parse_lab(lab(generator={}, digitizer={})), record=str(session))
    assert result.errors == {} and not result.interrupted
    volts = (make_rig.waveform_codes().astype(float) - 64) * 0.012
    np.testing.assert_allclose(result.output, volts * 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(result.t, np.arange(make_rig.POINTS) / 2.0e6, rtol=0, atol=1e-12)
    # The spectrum node's line is what the analysis finds in the same samples: f/2 for three spheres.
    lines = spectral_lines(amplitude_spectrum(volts, 2.0e6))
    assert result.spectrum.lowest_line == pytest.approx(lines.lowest, rel=1e-9)
    assert result.spectrum.lowest_line == pytest.approx(73.0e3 / 2, rel=0.01)
    blocks = decoded(session, "/vibrometer/output/velocity")
    assert [(b.source, b.target, len(b.samples)) for b in blocks] == [("measured", "sphere_3", make_rig.POINTS)]
    bursts = decoded(session, "/function_generator/burst")
    assert [(b.frequency, b.cycles, b.amplitude) for b in bursts] == [(73.0e3, 20, 1.4e-6)]


def test_a_digitizer_fault_stops_the_run_and_the_recording_keeps_what_came(tmp_path: Path) -> None:
    from granchain_ros.nodes.graph import run_graph
    from granchain_ros.physics import load_scene

    session = tmp_path / "fault.mcap"
    bad = lab(generator={}, digitizer={"address": "USB0::0x2A8D::0x1766::MY00000003::INSTR"})
    result = run_graph(load_scene("paper-3"), instruments=parse_lab(bad), record=str(session))
    assert list(result.errors) == ["/vibrometer"]
    assert ":WAVeform:DATA?: corrupt block" in result.errors["/vibrometer"]
    assert len(result.output) == 0 and result.wall_time < 20
    assert len(decoded(session, "/function_generator/burst")) == 1  # the burst that was fired is kept
    health = [s for d in decoded(session, "/diagnostics") for s in d.status if s.name == "/vibrometer"]
    assert health[-1].level == 2 and "MY00000003" in health[-1].message


def test_the_simulated_digitizer_records_what_the_virtual_rig_measures() -> None:
    from granchain_ros.nodes.graph import run_graph
    from granchain_ros.physics import load_scene, simulate

    scene = load_scene("paper-3")
    channels = {"output": {"channel": 1, "sensitivity": 0.5}, "input": {"channel": 2, "sensitivity": 2.0}}
    digitizer = {"driver": "simulated", "points": 1000, "sample_rate": 2.0e6, "channels": channels}
    result = run_graph(scene, instruments=parse_lab({"digitizer": digitizer}))
    assert result.errors == {}
    truth = simulate(scene)
    step = int(round(scene.output_rate / 2.0e6))
    np.testing.assert_allclose(result.output, truth.output[::step][:1000], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(result.input, truth.horn_v[::step][:1000], rtol=1e-12, atol=1e-15)


def test_the_documented_lab_file_is_valid() -> None:
    config = load_lab(HERE.parent / "docs" / "lab.example.yaml")
    assert config.function_generator.limits.max_amplitude == 1.5
    assert config.digitizer.record_length == pytest.approx(600e-6)
