"""Managed instrument nodes: lifecycle transitions through lifecycle_msgs services (ChangeState, GetState) against the
pyvisa-sim instruments of tests/visa/, and what goes over the wire at each transition (a spy on write_raw)."""

from __future__ import annotations

import subprocess
import sys

import make_rig
import pytest
import yaml
from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from simulated_rig import ERROR_QUERIES, GENERATOR, SCOPE, lab, spy_on_the_wire

from granchain_ros.instruments.lab import parse_lab, section_yaml

SAFE = "APPL:DC DEF,DEF,0"


@pytest.fixture
def sent(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """What the drivers send, in order, as the VISA library receives it (error-queue checks left out)."""
    return spy_on_the_wire(monkeypatch, skip=ERROR_QUERIES)


class Manager:
    """A node of the test's own calling a managed node's lifecycle services, as `ros2 lifecycle set` would."""

    def __init__(self, context, node) -> None:  # noqa: ANN001
        import rclpy

        self.node = node
        self.client_node = rclpy.create_node("lifecycle_manager", context=context)
        name = node.get_fully_qualified_name()
        self.change = self.client_node.create_client(ChangeState, f"{name}/change_state")
        self.get = self.client_node.create_client(GetState, f"{name}/get_state")
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(node)
        self.executor.add_node(self.client_node)
        assert self.change.wait_for_service(timeout_sec=60.0) and self.get.wait_for_service(timeout_sec=60.0)

    def call(self, client, request):  # noqa: ANN001, ANN201
        future = client.call_async(request)
        self.executor.spin_until_future_complete(future, timeout_sec=10.0)
        assert future.done()
        return future.result()

    def state(self) -> str:
        return self.call(self.get, GetState.Request()).current_state.label

    def transition(self, transition_id: int) -> bool:
        return self.call(self.change, ChangeState.Request(transition=Transition(id=transition_id))).success

    def close(self) -> None:
        self.executor.shutdown()
        self.client_node.destroy_node()


def generator_node(context, generator: dict | None = None, **parameters):  # noqa: ANN001, ANN201
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    config = parse_lab(lab(generator=generator or {})).function_generator
    overrides = [Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(config)),
                 Parameter("fire_at", value=-1.0), Parameter("autostart", value=False)]  # fmt: skip
    overrides += [Parameter(k, value=v) for k, v in parameters.items()]
    return FunctionGeneratorNode(context=context, parameter_overrides=overrides)


def test_33120a_commands_at_each_lifecycle_transition(context, sent):
    from granchain_ros.nodes.common import OK

    node = generator_node(context)
    manager = Manager(context, node)
    try:
        assert manager.state() == "unconfigured" and sent == []  # nothing is opened before configure
        assert node.hardware_id == "granchain"
        assert manager.transition(Transition.TRANSITION_CONFIGURE)
        assert manager.state() == "inactive"
        assert sent == ["*IDN?", SAFE]  # identity checked, output at 0 V dc
        assert node.hardware_id == f"{GENERATOR} {make_rig.GENERATOR_IDN}"
        sent.clear()
        accepted, message = node.fire(0.0)
        assert not accepted and "not active (lifecycle state inactive)" in message and sent == []
        assert manager.transition(Transition.TRANSITION_ACTIVATE)
        assert manager.state() == "active" and sent == []  # armed: the node takes triggers; nothing is sent yet
        accepted, _ = node.fire(0.0)
        assert accepted and node.health[0] == OK
        assert sent == ["*CLS", "OUTP:LOAD 50", "VOLT:UNIT VPP", "VOLT MIN", "FUNC:SHAP SIN", "FREQ 7.300000E+04",
                        "TRIG:SOUR BUS", "BM:SOUR INT", "BM:NCYC 20", "BM:PHAS 0", "BM:STAT ON", "VOLT:OFFS 0",
                        "VOLT 1.0000E+00", "*TRG"]  # fmt: skip
        sent.clear()
        assert manager.transition(Transition.TRANSITION_DEACTIVATE)
        assert manager.state() == "inactive" and sent == [SAFE]
        sent.clear()
        assert manager.transition(Transition.TRANSITION_CLEANUP)
        assert manager.state() == "unconfigured" and sent == [SAFE] and node.generator is None
        assert node.hardware_id == "granchain"
        sent.clear()
        assert manager.transition(Transition.TRANSITION_CONFIGURE)  # it opens again
        assert sent == ["*IDN?", SAFE]
        sent.clear()
        assert manager.transition(Transition.TRANSITION_INACTIVE_SHUTDOWN)
        assert manager.state() == "finalized" and sent == [SAFE]  # shutdown: safe state, then closed
    finally:
        manager.close()
        node.destroy_node()


def test_a_failed_configure_names_the_instrument_and_leaves_the_node_unconfigured(context, sent):
    from granchain_ros.nodes.common import ERROR

    node = generator_node(context, {"address": "GPIB0::12::INSTR"})
    manager = Manager(context, node)
    try:
        assert not manager.transition(Transition.TRANSITION_CONFIGURE)
        assert manager.state() == "unconfigured" and sent == ["*IDN?"]
        assert node.health[0] == ERROR and "configure failed" in node.health[1] and "*IDN?: no answer" in node.health[1]
        assert "GPIB0::12::INSTR" in node.transition_error
        assert not manager.transition(Transition.TRANSITION_ACTIVATE)  # not available from unconfigured
    finally:
        manager.close()
        node.destroy_node()


def test_shutting_down_an_active_generator_sends_the_safe_state(context, sent):
    node = generator_node(context, autostart=True)
    assert node.lifecycle_state == "active" and sent == ["*IDN?", SAFE]
    sent.clear()
    node.destroy_node()
    assert sent == [SAFE]


def test_digitizer_vibrometer_commands_at_each_transition(context, sent):
    from granchain_ros.nodes.vibrometer import VibrometerNode

    config = parse_lab(lab(digitizer={})).digitizer
    node = VibrometerNode(context=context, parameter_overrides=[
        Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(config)),
        Parameter("autostart", value=False)])  # fmt: skip
    manager = Manager(context, node)
    try:
        assert manager.state() == "unconfigured" and sent == []
        assert manager.transition(Transition.TRANSITION_CONFIGURE)
        assert sent[:4] == ["*IDN?", "*CLS", ":STOP", ":TIMebase:MODE MAIN"] and ":SINGle" not in sent
        assert sent[-1] == f":WAVeform:POINts {make_rig.POINTS}"
        assert node.hardware_id == f"{SCOPE} {make_rig.SCOPE_IDN}"
        sent.clear()
        assert manager.transition(Transition.TRANSITION_ACTIVATE)
        assert sent == [":SINGle"]  # armed: a single acquisition
        sent.clear()
        assert manager.transition(Transition.TRANSITION_DEACTIVATE) and manager.state() == "inactive"
        assert manager.transition(Transition.TRANSITION_CLEANUP) and manager.state() == "unconfigured"
        assert node.backend.digitizer is None
    finally:
        manager.close()
        node.destroy_node()


def test_plain_nodes_start_by_themselves_and_name_their_hardware(context):
    from diagnostic_msgs.msg import DiagnosticArray

    from granchain_ros.nodes.function_generator import FunctionGeneratorNode
    from granchain_ros.nodes.vibrometer import VibrometerNode

    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("fire_at", value=-1.0)])
    vibrometer = VibrometerNode(context=context)
    assert generator.lifecycle_state == "active" and vibrometer.lifecycle_state == "active"
    assert generator.hardware_id == "simulated granchain,simulated 33120A,0,model"
    assert vibrometer.hardware_id == "virtual vibrometer (granchain)"
    got: list = []
    import rclpy

    listener = rclpy.create_node("health_listener", context=context)
    listener.create_subscription(DiagnosticArray, "/diagnostics", got.append, 50)
    executor = SingleThreadedExecutor(context=context)
    for n in (generator, vibrometer, listener):
        executor.add_node(n)
    generator.report(generator.health[0], "checking")
    for _ in range(50):
        executor.spin_once(timeout_sec=0.05)
        if any(s.name == "/function_generator" for d in got for s in d.status):
            break
    status = next(s for d in got for s in d.status if s.name == "/function_generator")
    assert status.hardware_id == generator.hardware_id
    assert {kv.key: kv.value for kv in status.values}["lifecycle_state"] == "active"
    executor.shutdown()
    for n in (generator, vibrometer, listener):
        n.destroy_node()


def test_run_reports_a_failed_transition_by_name_and_exits_1(tmp_path):
    path = tmp_path / "lab.yaml"
    path.write_text(yaml.safe_dump(lab(generator={"address": "GPIB0::12::INSTR"}, digitizer={})))
    proc = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--instruments", str(path)],
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 1, proc.stderr
    assert ("error from /function_generator: transition configure failed: function generator at GPIB0::12::INSTR: "
            "*IDN?: no answer within 0.3 s") in proc.stdout  # fmt: skip
    assert "Traceback" not in proc.stderr
