"""ROS 2 message types in a session: the ros2msg schema text, QoS profiles as rosbag2 writes them, type hashes."""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path
from typing import Any

import yaml

SEPARATOR = "=" * 80


_PRIMITIVES = {
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
    "int64", "uint64", "string", "wstring",
}  # fmt: skip


def _share_dirs() -> list[Path]:
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    return [Path(p) / "share" for p in prefixes]


def _msg_text(package: str, name: str) -> str:
    for share in _share_dirs():
        path = share / package / "msg" / f"{name}.msg"
        if path.is_file():
            return path.read_text()
    raise FileNotFoundError(f"no definition of {package}/msg/{name} under {', '.join(map(str, _share_dirs()))}")


def _field_types(text: str, package: str) -> list[tuple[str, str]]:
    """(package, name) of the non-primitive field types of a .msg definition, in order."""
    found = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or "=" in line.split()[0]:
            continue
        words = line.split()
        if len(words) < 2 or "=" in words[1]:
            continue  # a constant
        base = re.sub(r"(\[.*\]|<=\d+)$", "", words[0])
        base = re.sub(r"<=\d+$", "", base)
        if base in _PRIMITIVES:
            continue
        if base == "Header":
            found.append(("std_msgs", "Header"))
        elif "/" in base:
            pkg, _, name = base.partition("/")
            found.append((pkg, name.split("/")[-1]))
        else:
            found.append((package, base))
    return found


def schema_text(type_name: str) -> str:
    """The ros2msg schema of `pkg/msg/Type`: its definition, then every dependency's, once each."""
    package, _, name = type_name.partition("/msg/")
    main = _msg_text(package, name)
    parts, seen = [main.rstrip("\n")], set()
    stack = list(reversed(_field_types(main, package)))
    order = []
    while stack:
        dep = stack.pop()
        if dep in seen:
            continue
        seen.add(dep)
        order.append(dep)
        text = _msg_text(*dep)
        stack.extend(reversed(_field_types(text, dep[0])))
    for pkg, dep_name in order:
        parts.append(f"{SEPARATOR}\nMSG: {pkg}/{dep_name}\n{_msg_text(pkg, dep_name).rstrip(chr(10))}")
    return "\n".join(parts) + "\n"


def qos_yaml(profiles: list[dict[str, Any]]) -> str:
    """`offered_qos_profiles` of an MCAP channel, as rosbag2 writes it (a YAML list of QoS mappings, as text)."""
    return yaml.safe_dump(profiles, sort_keys=False)


def qos_dict(qos: Any) -> dict[str, Any]:
    """A QoS profile (rclpy QoSProfile) as a rosbag2 YAML mapping."""

    def duration(d: Any) -> dict[str, int]:
        ns = int(getattr(d, "nanoseconds", 0))
        return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}

    return {
        "history": qos.history.name.lower(),
        "depth": int(qos.depth),
        "reliability": qos.reliability.name.lower(),
        "durability": qos.durability.name.lower(),
        "deadline": duration(qos.deadline),
        "lifespan": duration(qos.lifespan),
        "liveliness": qos.liveliness.name.lower(),
        "liveliness_lease_duration": duration(qos.liveliness_lease_duration),
        "avoid_ros_namespace_conventions": bool(qos.avoid_ros_namespace_conventions),
    }


def parse_qos_profiles(text: str | list | None) -> list[dict[str, Any]]:
    """The QoS mappings of a channel's `offered_qos_profiles` (YAML text or a list); [] when absent or unreadable."""
    if not text:
        return []
    try:
        profiles = yaml.safe_load(text) if isinstance(text, str) else text
    except yaml.YAMLError:
        return []
    return [p for p in profiles if isinstance(p, dict)] if isinstance(profiles, list) else []


def type_hash(type_name: str) -> str:
    """The RIHS01 type description hash of `pkg/msg/Type` ("" when its type description is not installed).

    rosidl writes it into `share/PKG/msg/TYPE.json` (`type_hashes`); it is what
    `get_publishers_info_by_topic` reports as `topic_type_hash` and rosbag2 records as
    `type_description_hash`.
    """
    import json

    package, _, name = type_name.partition("/msg/")
    for share in _share_dirs():
        path = share / package / "msg" / f"{name}.json"
        if path.is_file():
            try:
                entries = json.loads(path.read_text()).get("type_hashes", [])
            except (OSError, ValueError, AttributeError):
                return ""
            for entry in entries:
                if isinstance(entry, dict) and entry.get("type_name") == type_name:
                    return str(entry.get("hash_string", ""))
    return ""
