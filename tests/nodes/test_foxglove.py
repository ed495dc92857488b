"""--foxglove: a client that is not ours (Foxglove's JavaScript ws-protocol client, node 20) watches a live run and
a replay; slow and vanishing clients change nothing; a port in use, bad addresses and Ctrl-C are handled.

The client (tests/foxglove_client/client.mjs) is installed from its committed package-lock.json with `npm ci`
(here when node_modules is missing; `make test` does it too). Everything binds 127.0.0.1.
"""

import json
import shutil
import signal
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.physics import load_scene, simulate

CLIENT = Path(__file__).resolve().parents[1] / "foxglove_client"
OUTPUT = "/vibrometer/output/velocity"


@pytest.fixture(scope="module")
def node_client():
    """The JavaScript client, installed with `npm ci` from the committed lock file when not yet there."""
    if shutil.which("node") is None or shutil.which("npm") is None:
        pytest.fail("node and npm are needed (the README's set-up line; .ci/run installs them)")
    if not (CLIENT / "node_modules" / "@foxglove" / "ws-protocol").is_dir():
        subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=CLIENT, check=True, capture_output=True,
                       timeout=300)  # fmt: skip
    return CLIENT / "client.mjs"


@pytest.fixture(scope="module")
def reference():
    return simulate(load_scene("paper-6")).output


def granchain(*args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "granchain_ros.cli", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip


def served_url(proc: subprocess.Popen) -> str:
    """Read the command's stderr up to its `foxglove: serving ... on ws://HOST:PORT` line; the URL."""
    for line in proc.stderr:
        if line.startswith("foxglove: serving "):
            return line.split(" on ")[-1].strip()
    proc.kill()
    pytest.fail(f"no foxglove line; exit {proc.wait()}: {proc.stdout.read()}")


def watch(client: Path, url: str, out: Path, mode: str = "read") -> subprocess.Popen:
    return subprocess.Popen(["node", str(client), url, OUTPUT, str(out), mode], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip


def seen(out: Path) -> tuple[dict, np.ndarray]:
    return json.loads(out.with_suffix(".json").read_text()), np.fromfile(out.with_suffix(".f64"), dtype="<f8")


def finished(proc: subprocess.Popen, timeout: float = 180) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


@pytest.fixture(scope="module")
def live(node_client, tmp_path_factory):
    """`granchain run paper-6 --foxglove 127.0.0.1:0 --foxglove-wait --record`, watched whole by the JS client."""
    folder = tmp_path_factory.mktemp("foxglove")
    run = granchain("run", "paper-6", "--foxglove", "127.0.0.1:0", "--foxglove-wait", "--record",
                    str(folder / "live.mcap"), "--out", str(folder / "live.npz"))  # fmt: skip
    client = watch(node_client, served_url(run), folder / "live")
    code, out, err = finished(run)
    assert code == 0, out + err
    assert finished(client, 60)[0] == 0
    return folder, seen(folder / "live")


def test_a_foxglove_client_sees_every_block_of_the_live_run_as_simulate_gives_it(live, reference):
    folder, (info, samples) = live
    assert info["schemaName"] == "granchain_msgs/msg/WaveformBlock"
    assert (info["encoding"], info["schemaEncoding"]) == ("cdr", "ros2msg")
    assert info["contiguous"] and info["sequences"] == list(range(10)) and info["errors"] == []
    assert (info["sampleRate"], info["unit"], info["source"]) == (100e6, "m/s", "simulated")
    assert len(samples) == len(reference) == 60001
    np.testing.assert_array_equal(samples, reference)  # to 0.0
    # The graph's topics are offered, the twin's and /diagnostics included, and a trace channel per waveform.
    assert {"/vibrometer/input/velocity", OUTPUT, "/spectrum/output", "/twin/output/velocity", "/twin/residual",
            "/diagnostics", "/clock", f"{OUTPUT}/trace"} <= set(info["channels"])  # fmt: skip
    # Simulated time: the messages' log times are their stamps, and the server's time follows /clock to 600 us.
    assert info["firstLogTimeNs"] == info["firstStampNs"] == "0"
    assert info["times"] >= 10 and int(info["lastTimeNs"]) == 600_000
    # The trace: every 100th sample of each block (1 MS/s of 100 MS/s), one message each: 601 over 600 us, plus
    # one where a block's length is not a multiple of 100.
    assert 601 <= info["traceMessages"] <= 611
    # The recording is untouched: complete, every block.
    summary = inspect_session(folder / "live.mcap")
    assert summary.topics[OUTPUT][1] == 10 and sum(summary.gaps.values()) == 0


def test_a_foxglove_client_sees_a_replay_of_the_recording_block_for_block(live, node_client, reference, tmp_path):
    folder, _ = live
    replay = granchain("replay", str(folder / "live.mcap"), "--rate", "0", "--foxglove", "127.0.0.1:0",
                       "--foxglove-wait")  # fmt: skip
    client = watch(node_client, served_url(replay), tmp_path / "replayed")
    code, out, err = finished(replay)
    assert code == 0, out + err
    assert finished(client, 60)[0] == 0
    info, samples = seen(tmp_path / "replayed")
    assert info["contiguous"] and info["sequences"] == list(range(10))
    assert info["schemaName"] == "granchain_msgs/msg/WaveformBlock" and info["source"] == "simulated"
    np.testing.assert_array_equal(samples, reference)


def test_a_foxglove_client_sees_an_ingested_export_as_measured_blocks(live, node_client, reference, tmp_path):
    folder, _ = live
    export = tmp_path / "live.h5"
    assert granchain("export", str(folder / "live.mcap"), "--out", str(export)).wait(timeout=120) == 0
    ingest = granchain("ingest", str(export), "--foxglove", "127.0.0.1:0", "--foxglove-wait")
    client = watch(node_client, served_url(ingest), tmp_path / "ingested")
    code, out, err = finished(ingest)
    assert code == 0, out + err
    assert finished(client, 60)[0] == 0
    info, samples = seen(tmp_path / "ingested")
    assert info["contiguous"] and info["blocks"] >= 1 and info["source"] == "measured"
    np.testing.assert_array_equal(samples, reference)


def test_the_layout_draws_channels_the_server_offers(live):
    _, (info, _) = live
    layout = json.loads((Path(__file__).resolve().parents[2] / "docs" / "foxglove" / "rig-layout.json").read_text())
    panels = layout["configById"]
    assert {p.split("!")[0] for p in panels} >= {"Plot", "DiagnosticSummary"}
    paths = [p["value"] for panel in panels.values() for p in panel.get("paths", [])]
    paths += [panel["xAxisPath"]["value"] for panel in panels.values() if "xAxisPath" in panel]
    topics = {path.split(".")[0] for path in paths} | {panels["DiagnosticSummary!health"]["topicToRender"]}
    assert {f"{OUTPUT}/trace", "/vibrometer/input/velocity/trace", "/twin/residual/trace", "/spectrum/output",
            "/diagnostics"} <= topics <= set(info["channels"])  # fmt: skip


def test_a_client_that_vanishes_midway_changes_nothing_in_the_run(node_client, reference, tmp_path):
    run = granchain("run", "paper-6", "--foxglove", "127.0.0.1:0", "--foxglove-wait", "--record",
                    str(tmp_path / "s.mcap"), "--out", str(tmp_path / "s.npz"))  # fmt: skip
    client = watch(node_client, served_url(run), tmp_path / "client", "disconnect")
    code, out, err = finished(run)
    assert code == 0, out + err
    np.testing.assert_array_equal(np.load(tmp_path / "s.npz")["output"], reference)
    summary = inspect_session(tmp_path / "s.mcap")
    assert summary.topics[OUTPUT][1] == 10 and sum(summary.gaps.values()) == 0
    assert finished(client, 60)[0] == 0
    info, samples = seen(tmp_path / "client")
    assert info["sequences"] == [0] and 0 < len(samples) < 60001
    np.testing.assert_array_equal(samples, reference[: len(samples)])


def test_a_client_that_stops_reading_neither_blocks_the_run_nor_touches_the_recording(node_client, tmp_path):
    """3 ms of paper-6: 50 output blocks and 3000 trace messages for a client that reads nothing until the run is
    over, more than the SDK's backlog of 1024 messages: the run does not wait for it, the recording is whole, and
    what the client gets afterwards is blocks in order, the ones the SDK dropped counted by their sequence."""
    run = granchain("run", "paper-6", "--duration", "3e-3", "--foxglove", "127.0.0.1:0", "--foxglove-wait",
                    "--record", str(tmp_path / "s.mcap"), "--out", str(tmp_path / "s.npz"))  # fmt: skip
    client = watch(node_client, served_url(run), tmp_path / "client", "slow")
    code, out, err = finished(run)
    assert code == 0, out + err
    reference = simulate(load_scene("paper-6", {"duration": 3e-3})).output
    np.testing.assert_array_equal(np.load(tmp_path / "s.npz")["output"], reference)
    summary = inspect_session(tmp_path / "s.mcap")
    blocks = summary.topics[OUTPUT][1]
    assert blocks >= 45 and sum(summary.gaps.values()) == 0
    client.send_signal(signal.SIGUSR2)  # now read what the server kept
    assert finished(client, 60)[0] == 0
    info, _ = seen(tmp_path / "client")
    got = info["sequences"]
    assert got == sorted(set(got)) and all(0 <= s < blocks for s in got)
    assert info["missed"] == (got[-1] + 1 - len(got) if got else 0)


def test_a_port_in_use_is_one_line_and_exit_2():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        code, out, err = finished(granchain("run", "paper-3", "--foxglove", f"127.0.0.1:{port}"), 120)
    assert code == 2
    assert err.strip().count("\n") == 0 and f"127.0.0.1:{port}" in err and "in use" in err and "Traceback" not in err


def test_a_bare_port_binds_this_machine_only_and_other_hosts_only_when_named():
    from granchain_ros.nodes.foxglove import DEFAULT_HOST, parse_address

    assert DEFAULT_HOST == "127.0.0.1"
    assert parse_address("8765") == ("127.0.0.1", 8765)
    assert parse_address("127.0.0.1:0") == ("127.0.0.1", 0)
    assert parse_address("0.0.0.0:9000") == ("0.0.0.0", 9000)
    assert parse_address("[::1]:8765") == ("::1", 8765)
    code, out, err = finished(granchain("run", "--help"), 120)
    assert "--foxglove [[HOST:]PORT]" in out and "127.0.0.1:8765" in out


@pytest.mark.parametrize("value", ["localhost:http", "127.0.0.1:70000", ":8765", "-1"])
def test_a_bad_address_is_one_line_naming_what_is_allowed(value):
    code, out, err = finished(granchain("run", "paper-3", f"--foxglove={value}"), 120)
    assert code == 2 and err.strip().count("\n") == 0 and "[HOST:]PORT" in err


def test_foxglove_wait_without_foxglove_is_one_line():
    code, out, err = finished(granchain("replay", "none.mcap", "--foxglove-wait"), 120)
    assert code == 2 and err.strip().count("\n") == 0 and "--foxglove-wait" in err and "--foxglove" in err


def test_ctrl_c_stops_the_server_with_the_run_and_keeps_the_recording(tmp_path):
    run = granchain("run", "paper-6", "--foxglove", "127.0.0.1:0", "--foxglove-wait", "--record",
                    str(tmp_path / "s.mcap"))  # fmt: skip
    url = served_url(run)  # the server is up and holds the burst: nobody subscribes
    port = int(url.rsplit(":", 1)[1])
    run.send_signal(signal.SIGINT)
    code, out, err = finished(run)
    assert code == 130, out + err
    assert "interrupted" in out
    inspect_session(tmp_path / "s.mcap")  # finished and readable
    with socket.socket() as probe:  # the server went with the command
        assert probe.connect_ex(("127.0.0.1", port)) != 0
