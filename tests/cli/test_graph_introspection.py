"""`granchain graph list|echo|hz|params` against nodes this test starts: in-process ones in an rclpy context of
their own, and `granchain run` subprocesses (private unless --discoverable)."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest
import yaml
from runs import start_run

from granchain_ros.cli import main


@pytest.fixture
def domain(monkeypatch: pytest.MonkeyPatch) -> str:
    """A DDS domain of this test run's own (other test runs on this machine use theirs)."""
    value = str(51 + os.getpid() % 50)  # 51-100: apart from test_launch.py's, which may run beside it (xdist)
    monkeypatch.setenv("ROS_DOMAIN_ID", value)
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return value


@pytest.fixture
def graph(domain):
    """A function generator node and a node with ranged parameters publishing ChainState at 20 Hz."""
    import rclpy
    from granchain_msgs.msg import ChainState
    from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.parameter import Parameter

    from granchain_ros.nodes.common import stream_qos
    from granchain_ros.nodes.convert import to_field
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    context = Context()
    rclpy.init(context=context)
    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("fire_at", value=-1.0)])
    ranged = Node("ranged", context=context)
    ranged.declare_parameter(
        "gap",
        2.0e-4,
        ParameterDescriptor(
            description="air gap [m]", floating_point_range=[FloatingPointRange(from_value=0.0, to_value=1.0e-3)]
        ),
    )
    ranged.declare_parameter(
        "spheres", 6, ParameterDescriptor(integer_range=[IntegerRange(from_value=1, to_value=100, step=1)])
    )
    ranged.declare_parameter("material", "chrome_steel", ParameterDescriptor(read_only=True))
    publisher = ranged.create_publisher(ChainState, "/test/state", stream_qos())
    sent = {"count": 0}
    values = np.linspace(-1.0, 2.0, 30)

    def publish() -> None:
        publisher.publish(ChainState(sequence=sent["count"], spheres=6, displacement=to_field(values)))
        sent["count"] += 1

    ranged.create_timer(0.05, publish)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(generator)
    executor.add_node(ranged)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    yield values
    executor.shutdown()
    spinner.join(timeout=5)
    generator.destroy_node()
    ranged.destroy_node()
    rclpy.try_shutdown(context=context)


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(["graph", *args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def list_until(capsys, shown, deadline: float = 60.0) -> tuple[int, str]:
    """`graph list` again until `shown(out)` (a state): one listing is 3-6 s of discovery, which a loaded machine's
    DDS can need more than once for participants in other processes."""
    end = time.monotonic() + deadline
    while True:
        code, out, _ = run(capsys, "list")
        if code != 0 or shown(out) or time.monotonic() > end:
            return code, out


def test_list_shows_nodes_and_topics_with_types_and_counts_but_not_itself(graph, capsys):
    code, out = list_until(capsys, lambda out: "  /function_generator\n" in out and "  /ranged\n" in out
                           and "/function_generator/burst" in out and "/diagnostics" in out)  # fmt: skip
    assert code == 0
    nodes = out.split("topics (")[0]
    assert "  /function_generator\n" in nodes and "  /ranged\n" in nodes and "granchain_graph" not in out
    lines = {line.split()[0]: line for line in out.splitlines() if line.startswith("  /")}
    assert lines["/test/state"].split()[1:] == ["granchain_msgs/msg/ChainState", "1", "publisher,", "0", "subscribers"]
    assert "diagnostic_msgs/msg/DiagnosticArray" in lines["/diagnostics"]
    assert "/function_generator/burst" in lines and "rosgraph_msgs/msg/Clock" in lines["/clock"]


def test_echo_prints_a_custom_type_as_yaml_with_long_arrays_summarised(graph, capsys):
    # --wait 30: up to 30 s for the publisher to be discovered (each echo is a new participant; the command
    # answers as soon as it is discovered, and the default 3 s was too short on a loaded CI machine).
    code, out, err = run(capsys, "echo", "/test/state", "--count", "2", "--wait", "30")
    assert code == 0, err
    messages = [m for m in yaml.safe_load_all(out) if m]
    assert len(messages) == 2 and messages[1]["sequence"] == messages[0]["sequence"] + 1
    summary = messages[0]["displacement"]
    assert summary == {"length": 30, "first": graph[:8].tolist(), "min": -1.0, "max": 2.0}
    assert messages[0]["spheres"] == 6 and messages[0]["velocity"] == [] and messages[0]["header"]["frame_id"] == ""
    code, out, err = run(capsys, "echo", "/test/state", "--count", "1", "--array-items", "30", "--wait", "30")
    assert code == 0, err
    assert [m for m in yaml.safe_load_all(out) if m][0]["displacement"] == graph.tolist()


def test_hz_measures_the_arrival_rate(graph, capsys):
    code, out, err = run(capsys, "hz", "/test/state", "--duration", "5", "--window", "20", "--wait", "30")
    assert code == 0, err
    rates = [float(line.split()[2]) for line in out.splitlines() if line.startswith("average rate:")]
    assert rates and 5.0 < rates[-1] < 60.0  # published every 50 ms; this machine is shared
    assert "window: 21" in out.splitlines()[-2] and "/test/state (granchain_msgs/msg/ChainState)" in out


def test_params_shows_values_types_ranges_and_descriptions(graph, capsys):
    # --wait 30: up to 30 s for the node's parameter services to be discovered (the command answers as soon as
    # they are; the default 3 s was too short once on a fresh clone's CI run, for the second node asked).
    code, out, err = run(capsys, "params", "ranged", "--wait", "30")
    assert code == 0, err
    lines = {line.split()[0]: line for line in out.splitlines()[1:]}
    assert "= 0.0002  (double; range [0, 0.001])  air gap [m]" in lines["gap"]
    assert "= 6  (integer; range [1, 100] step 1)" in lines["spheres"]
    assert "= 'chrome_steel'  (string; read-only)" in lines["material"]
    code, out, err = run(capsys, "params", "/function_generator", "--wait", "30")
    assert code == 0, err
    lines = {line.split()[0]: line for line in out.splitlines()[1:]}
    # The node's own declaration table gives the descriptors their ranges, read-only flags and units.
    assert "= 1e-06  (double; range [0, 0.001]; [0, 0.001] m)  tip displacement amplitude" in lines["amplitude"]
    assert "= -1.0  (double; range [-1, 10]" in lines["fire_at"] and "read-only" in lines["fire_at"]


def test_what_the_graph_does_not_have_is_one_line_exit_2(domain, capsys):
    code, _, err = run(capsys, "params", "/nobody", "--wait", "1")
    assert code == 2 and err.startswith("granchain: graph error: node = '/nobody': answers no parameter service")
    code, _, err = run(capsys, "echo", "/nothing", "--wait", "1")
    assert code == 2 and err.startswith("granchain: graph error: topic = '/nothing': has no publisher")


def test_a_run_is_seen_only_when_discoverable(domain, capsys):
    for flags, seen in (((), False), (("--discoverable",), True)):
        # 0.5 s of simulated time (about 20 s here): the run outlives `list`'s 3-4 s of discovery, which a 50 ms
        # run (3-4 s from its first progress line) did not always do on a fast machine.
        proc = start_run("paper-3", "--duration", "0.5", *flags)
        try:
            if seen:  # listed again until the run's nodes show, while it runs
                code, out = list_until(capsys, lambda out: ("  /chain\n" in out and "/vibrometer/output/velocity"
                                                            in out) or proc.poll() is not None)  # noqa: B023 # fmt: skip
            else:
                code, out, _ = run(capsys, "list")
            alive = proc.poll() is None
        finally:
            proc.send_signal(signal.SIGINT)
            proc.communicate(timeout=60)
        assert code == 0
        assert alive, "the run ended before the listing did"
        assert ("  /chain\n" in out and "/vibrometer/output/velocity" in out) is seen, out


def test_a_service_answer_lost_to_discovery_is_asked_for_again_until_the_wait_runs_out(monkeypatch):
    """`_call` against a stand-in client whose first answer never arrives (the reader of answers not yet matched,
    as a loaded CI run once saw): the request goes out again after CALL_RETRY seconds and the second answer is
    returned; a server that never answers gives None once --wait has passed, after one request per retry."""
    from types import SimpleNamespace

    from granchain_ros.cli import graph

    class Client:
        def __init__(self, answer_on: int) -> None:
            self.sent, self.dropped, self.answer_on = 0, 0, answer_on

        def service_is_ready(self) -> bool:
            return True

        def call_async(self, request: object) -> object:
            self.sent += 1
            done = self.sent == self.answer_on
            return SimpleNamespace(done=lambda: done, result=lambda: f"answer {self.sent}")

        def remove_pending_request(self, future: object) -> None:
            self.dropped += 1

    clock = [0.0]
    monkeypatch.setattr(graph.time, "monotonic", lambda: clock[0])

    def session_for(client: Client) -> object:
        def spin_until(future: object, timeout_sec: float) -> None:
            clock[0] += timeout_sec  # no answer: the whole timeout passes

        node = SimpleNamespace(create_client=lambda *a: client, destroy_client=lambda c: None)
        return SimpleNamespace(node=node, spin=lambda t: None,
                               executor=SimpleNamespace(spin_until_future_complete=spin_until))  # fmt: skip

    late = Client(answer_on=2)
    assert graph._call(session_for(late), object, "/n/list_parameters", None, wait=30.0) == "answer 2"
    assert late.sent == 2 and late.dropped == 1 and clock[0] == pytest.approx(2 * graph.CALL_RETRY)
    clock[0] = 0.0
    never = Client(answer_on=0)
    assert graph._call(session_for(never), object, "/n/list_parameters", None, wait=7.0) is None
    assert never.sent == 4 and clock[0] == pytest.approx(7.0)  # at 0, 2, 4 and 6 s; the last waits 1 s
