"""Packaging for a ROS install: package.xml names what the code uses, a colcon-style install puts the
executables where `ros2 run` looks (lib/granchain_ros), and the editable install of the Makefile still builds."""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SOURCE = REPO / "granchain_ros"
#: ROS packages granchain_ros uses without importing them, and why (package.xml says the same).
USED_NOT_IMPORTED = {
    "std_msgs": "session files carry std_msgs/msg/Header.msg, read by io/sessions/schemas.py",
    "ros2launch": "launch/*.launch.yaml run under `ros2 launch` on a full ROS install",
}


def imported_modules() -> set[str]:
    """Top-level names of every absolute import under granchain_ros/."""
    names = set()
    for path in SOURCE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names.update(alias.name.split(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return names


def ros_packages(names: set[str]) -> set[str]:
    """Those of `names` that are ROS packages: registered in an ament index (this environment's, AMENT_PREFIX_PATH)."""
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [Path(sys.prefix)]
    index = [p / "share" / "ament_index" / "resource_index" / "packages" for p in prefixes]
    return {n for n in names if any((i / n).is_file() for i in index)}


def exec_depends() -> set[str]:
    return {e.text.strip() for e in ET.parse(REPO / "package.xml").getroot().iter("exec_depend")}


def test_package_xml_names_the_ros_packages_the_code_imports():
    imported = ros_packages(imported_modules())
    assert {"rclpy", "granchain_msgs", "rosgraph_msgs", "diagnostic_msgs", "builtin_interfaces"} <= imported
    ros_depends = {d for d in exec_depends() if not d.startswith("python3-")}
    assert ros_depends == imported | set(USED_NOT_IMPORTED)
    assert "sensor_msgs" not in ros_depends


def copy_of_the_package(target: Path) -> Path:
    target.mkdir()
    for name in ("setup.py", "setup.cfg", "package.xml"):
        shutil.copy2(REPO / name, target / name)
    for name in ("granchain_ros", "resource", "launch"):
        shutil.copytree(REPO / name, target / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return target


def test_a_colcon_style_install_puts_the_executables_in_lib_granchain_ros(tmp_path):
    import configparser

    cfg = configparser.ConfigParser(interpolation=None)
    cfg.read(REPO / "setup.cfg")
    assert cfg["install"]["install_scripts"] == "$base/lib/granchain_ros"
    assert "develop" not in cfg  # setuptools' `setup.py develop` (colcon --symlink-install) refuses script_dir
    source = copy_of_the_package(tmp_path / "src")  # never the working tree: setup.py writes beside itself
    prefix = tmp_path / "install"
    (tmp_path / "egg").mkdir()
    # What colcon's ament_python build runs (colcon-core's python build task, without --symlink-install).
    proc = subprocess.run(
        [sys.executable, "setup.py", "egg_info", "--egg-base", str(tmp_path / "egg"), "build", "--build-base",
         str(tmp_path / "build"), "install", "--prefix", str(prefix), "--record", str(tmp_path / "record.txt"),
         "--single-version-externally-managed"],
        cwd=source, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    lib = prefix / "lib" / "granchain_ros"
    for script in ("granchain", "granchain-function-generator", "granchain-horn", "granchain-chain",
                   "granchain-vibrometer", "granchain-spectrum", "granchain-recorder", "granchain-file-source",
                   "granchain-replay", "granchain-visualiser"):  # fmt: skip
        assert os.access(lib / script, os.X_OK), script
    share = prefix / "share"
    assert (share / "ament_index" / "resource_index" / "packages" / "granchain_ros").is_file()
    assert (share / "granchain_ros" / "package.xml").is_file()
    assert (share / "granchain_ros" / "launch" / "rig.launch.yaml").read_text() == (
        REPO / "launch" / "rig.launch.yaml").read_text()  # fmt: skip
    assert not (prefix / "bin").exists()


def test_the_editable_install_of_the_makefile_still_builds(tmp_path):
    source = copy_of_the_package(tmp_path / "src")
    wheels = tmp_path / "wheels"
    wheels.mkdir()
    # pip install -e . calls the PEP 660 hook of the build backend; build its editable wheel without installing
    # it (installing would replace this environment's own editable granchain_ros).
    code = f"from setuptools import build_meta; print(build_meta.build_editable({str(wheels)!r}))"
    proc = subprocess.run([sys.executable, "-c", code], cwd=source, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    wheel = wheels / proc.stdout.strip().splitlines()[-1]
    import zipfile

    with zipfile.ZipFile(wheel) as z:
        points = next(n for n in z.namelist() if n.endswith("entry_points.txt"))
        text = z.read(points).decode()
    assert "granchain-horn = granchain_ros.nodes.horn:main" in text
