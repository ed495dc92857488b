"""Strict YAML input: physicists' numbers, ambiguous YAML 1.1 forms, duplicate keys, alias bombs, bad bytes."""

import random
import time
import tracemalloc

import pytest

from granchain_ros.base.errors import InputError, LabError, SceneError, SweepError
from granchain_ros.base.yaml_input import dump_yaml, load_yaml, read_yaml
from granchain_ros.instruments.lab import load_lab
from granchain_ros.physics import load_scene
from granchain_ros.physics.scene import parse_override, scene_source
from granchain_ros.studies.sweep import load_sweep

SCENE = """\
name: tiny
chain: {spheres: 3, radius: 0.5e-3, material: chrome_steel}
horn:
  material: titanium
  drive: {frequency: 73e3, cycles: 2, amplitude: 2e-6}
wall: {material: chrome_steel}
duration: 1.0e-4
"""

# "Billion laughs" inside a scene's effects: 9**9 (387 million) strings once expanded.
BOMB = "effects:\n  - &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"  - &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(8)
)


@pytest.mark.parametrize(
    "text, value",
    [("2e-6", 2e-6), ("73e3", 73e3), ("1.0e-9", 1e-9), ("-3E+2", -300.0), (".5", 0.5), ("1.", 1.0), ("42", 42),
     ("-7", -7), ("0", 0), ("1e1", 10.0), (".inf", float("inf")), ("-.inf", float("-inf")), ("'010'", "010"),
     ("2024-05-01", "2024-05-01"), ("true", True), ("~", None), ("=", "=")],
)  # fmt: skip
def test_numbers_are_read_the_way_physicists_write_them(text, value):
    got = load_yaml(f"x: {text}\n", "s.yaml")["x"]
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize(
    "text, why",
    [("010", "octal 8"), ("-010", "octal -8"), ("09", "YAML 1.2 as 9"), ("1:20", r"base-60 number \(80\)"),
     ("1:20.5", "base-60"), ("0x1f", "hexadecimal"), ("0o17", "octal notation"), ("0b101", "binary"),
     ("1_000", "underscores"), ("!!int 010", "octal 8")],
)  # fmt: skip
def test_ambiguous_yaml_1_1_numbers_are_refused_naming_the_key(text, why):
    with pytest.raises(SceneError, match=why) as failure:
        load_yaml(f"chain:\n  spheres: {text}\n", "s.yaml")
    line = failure.value.line()
    assert line.startswith("scene error: s.yaml: chain.spheres = ") and "(line 2) is ambiguous" in line
    assert "\n" not in line


def test_scene_files_overrides_lab_and_sweep_files_follow_the_same_rules(tmp_path):
    scene = tmp_path / "octal.yaml"
    scene.write_text(SCENE.replace("spheres: 3", "spheres: 010"))
    with pytest.raises(SceneError, match=r"octal.yaml: chain.spheres = 010 \(line 2\) is ambiguous"):
        load_scene(str(scene))
    with pytest.raises(SceneError, match=r"--set: chain.spheres = 010 is ambiguous"):
        parse_override("chain.spheres=010")
    with pytest.raises(SceneError, match=r"horn.drive.cycles = 1:20 is ambiguous"):
        parse_override("horn.drive={frequency: 73e3, cycles: 1:20}")
    assert parse_override("duration=2e-6") == ("duration", 2e-6)
    assert parse_override("name={") == ("name", "{")  # not YAML: the text itself, as before
    good = tmp_path / "good.yaml"
    good.write_text(SCENE)
    assert load_scene(str(good), {"duration": 2e-6}).duration == 2e-6
    assert scene_source(str(good))["horn"]["drive"]["amplitude"] == 2e-6  # a float, not the string '2e-6'

    lab = tmp_path / "lab.yaml"
    lab.write_text("function_generator:\n  limits: {max_cycles: 0100}\n")
    with pytest.raises(LabError, match="lab.yaml: function_generator.limits.max_cycles = 0100"):
        load_lab(lab)
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("scene: paper-3\ngrid:\n  horn.drive.cycles: [2, 1:20]\n")
    with pytest.raises(SweepError, match=r"sweep.yaml: grid.horn.drive.cycles\[1\] = 1:20 \(line 3\)"):
        load_sweep(sweep)
    sweep.write_text("scene: paper-3\ngrid:\n  horn.drive.amplitude: [1e-6, 2e-6]\n")
    assert [r["horn.drive.amplitude"] for r in load_sweep(sweep).rows] == [1e-6, 2e-6]


def test_duplicate_keys_are_refused_naming_the_key_and_both_lines(tmp_path):
    path = tmp_path / "twice.yaml"
    path.write_text(SCENE + "chain: {spheres: 8}\n")
    with pytest.raises(SceneError) as failure:
        load_scene(str(path))
    assert failure.value.line() == (
        "scene error: twice.yaml: key chain is given twice, at line 2 and line 8; each key may appear once in a mapping"
    ).replace("twice.yaml", str(path))
    with pytest.raises(SceneError, match="key a.b is given twice, at line 1, columns 5 and 11"):
        load_yaml("a: {b: 1, b: 2}\n", "f.yaml")
    with pytest.raises(SceneError, match="key 1.0 is given twice"):  # equal as dict keys
        load_yaml("1: a\n1.0: b\n", "f.yaml")
    # A merge key is not a duplicate: explicit keys override merged ones, as YAML says.
    assert load_yaml("b: &b {m: 1, n: 2}\nd:\n  <<: *b\n  m: 3\n", "f.yaml")["d"] == {"m": 3, "n": 2}


def test_an_alias_bomb_is_refused_fast_in_bounded_memory_naming_the_file(tmp_path):
    path = tmp_path / "bomb.yaml"
    path.write_text(SCENE + BOMB)
    tracemalloc.start()
    start = time.process_time()  # this process's CPU time: a loaded machine's waits are not counted
    try:
        with pytest.raises(SceneError, match="bomb.yaml: expands to more than .* values through its aliases"):
            load_scene(str(path))
        elapsed = time.process_time() - start
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert elapsed < 0.5 and peak < 20e6
    with pytest.raises(SceneError, match="characters through its aliases"):  # few values, much text
        load_yaml("a: &a " + "x" * 100_000 + "\nb: [" + ", ".join(["*a"] * 400) + "]\n", "long.yaml")
    with pytest.raises(SceneError, match=r"big.yaml: holds more than 200000 values \(at x, line 1\)"):
        load_yaml("x: [" + "1, " * 250_000 + "]\n", "big.yaml")  # no alias: a file that is simply too large
    with pytest.raises(SceneError, match=r"a\[0\] \(line 1\) contains itself through an alias"):
        load_yaml("a: &a [*a]\n", "loop.yaml")
    with pytest.raises(SceneError, match="nested more than 64 levels deep"):
        load_yaml("x: " + "[" * 100 + "]" * 100 + "\n", "deep.yaml")
    with pytest.raises(SceneError, match="deeper.yaml: is not valid YAML"):  # libyaml's own limit
        load_yaml("x: " + "[" * 5000 + "]" * 5000 + "\n", "deeper.yaml")


def test_aliases_are_expanded_into_independent_copies():
    data = load_yaml("a: &x {b: [1, 2]}\nc: *x\n", "f.yaml")
    data["a"]["b"].append(3)
    assert data["c"] == {"b": [1, 2]}


def test_syntax_errors_are_one_line_naming_file_line_and_column(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("chain: [1, 2\nhorn: 3\n")
    with pytest.raises(SceneError) as failure:
        load_scene(str(path))
    line = failure.value.line()
    assert line.startswith(f"scene error: {path}: is not valid YAML at line 2, column ") and "\n" not in line
    assert "flow sequence that starts at line 1, column 8" in line
    for text, problem in (("a: 1\n---\nb: 2\n", "a single document"), ("a: !foo 3\n", "'!foo'"),
                          ("x: !!int 1e3\n", "not a whole number"), ("a: *nothing\n", "line 1")):  # fmt: skip
        with pytest.raises(SceneError, match=problem) as failure:
            load_yaml(text, "f.yaml")
        assert "\n" not in failure.value.line()


def test_empty_and_non_mapping_scenes_name_the_file(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("# nothing here\n")
    with pytest.raises(SceneError, match="empty.yaml: the scene is empty"):
        load_scene(str(path))
    path.write_text("- a\n- list\n")
    with pytest.raises(SceneError, match=r"empty.yaml: holds a list, not a scene \(a mapping"):
        load_scene(str(path))


def test_bad_bytes_are_refused_naming_the_byte_offset(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(SCENE.encode() + "# Geschwindigkeit in \u00b5m/s\n".encode("latin-1"))
    offset = len(SCENE.encode()) + len("# Geschwindigkeit in ")
    with pytest.raises(SceneError, match=f"latin1.yaml: is not UTF-8 text: byte 0xb5 at byte offset {offset} "
                                         r"\(line 8\)"):  # fmt: skip
        load_scene(str(path))
    path.write_bytes(b"\xef\xbb\xbf" + SCENE.encode())  # a byte-order mark is skipped
    assert load_scene(str(path)).spheres == 3
    path.write_bytes(SCENE.encode("utf-16"))
    with pytest.raises(SceneError, match="is UTF-16 text; save it as UTF-8"):
        load_scene(str(path))
    path.write_bytes(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR")
    with pytest.raises(SceneError, match="is a binary file, not text"):
        load_scene(str(path))
    path.write_text("x: a\x07b\n")
    with pytest.raises(SceneError, match="control character U.0007 at line 1, column 5"):
        read_yaml(path)
    with pytest.raises(LabError, match="is larger than 3 bytes"):
        read_yaml(path, LabError, max_bytes=3)
    with pytest.raises(LabError, match="is a folder"):
        read_yaml(tmp_path, LabError)


def test_truncated_and_random_files_give_one_input_error(tmp_path):
    data = (SCENE + "effects: [contact_damping]\ndamping: 0.3\n").encode()
    path = tmp_path / "cut.yaml"
    for cut in (1, 5, 17, 40, 63, 100, len(data) // 2, len(data) - 5, len(data) - 1):
        path.write_bytes(data[:cut])
        try:
            load_scene(str(path))
        except InputError as exc:
            assert "\n" not in exc.line()
    rng = random.Random(18)
    for i in range(40):
        path.write_bytes(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 400))))
        with pytest.raises(InputError) as failure:
            load_scene(str(path))
        assert "\n" not in failure.value.line(), i


def test_dump_yaml_writes_what_load_yaml_reads_back():
    data = {"name": "1e3", "a": "010", "b": 2e-6, "c": [1, 2.5, float("inf")], "d": "1:20", "e": "yes", "f": None}
    assert load_yaml(dump_yaml(data), "dumped") == data
