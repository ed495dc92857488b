"""Reading a YAML launch file into a `LaunchDescription`: substitutions, scopes, namespaces, parameters."""

from __future__ import annotations

import re
import shlex
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from ...base.errors import LaunchFileError, OptionError
from .description import ACTIONS, FORMAT_KEYS, OUTPUTS, SUPPORTED_KEYS, LaunchArgument, LaunchDescription, NodeAction


# -- namespaces (launch_ros.utilities.namespace_utils) ------------------------------------------
def prefix_namespace(base: str | None, namespace: str | None) -> str | None:
    """`namespace` under `base` when relative; an absolute `namespace` stands alone; trailing '/' dropped."""
    if base is None and namespace is None:
        return None
    if namespace is None:
        combined = base
    elif not base or namespace.startswith("/"):
        combined = namespace
    else:
        combined = ("" if base == "/" else base) + "/" + namespace
    return combined if combined == "/" else combined.rstrip("/")


def absolute_namespace(namespace: str | None) -> str | None:
    if namespace is None or namespace.startswith("/"):
        return namespace
    return "/" + namespace


def _check_namespace(namespace: str, where: str) -> str:
    from rclpy.exceptions import InvalidNamespaceException
    from rclpy.validate_namespace import validate_namespace

    try:
        validate_namespace(namespace)
    except InvalidNamespaceException as exc:
        raise LaunchFileError(where, namespace, f"is not a valid ROS namespace ({str(exc).splitlines()[0]})") from None
    return namespace


def _check_node_name(name: str, where: str) -> str:
    from rclpy.exceptions import InvalidNodeNameException
    from rclpy.validate_node_name import validate_node_name

    try:
        validate_node_name(name)
    except InvalidNodeNameException as exc:
        raise LaunchFileError(where, name, f"is not a valid ROS node name ({str(exc).splitlines()[0]})") from None
    return name


#: Where the folder of the launch file is kept among the substitution values (not a launch argument's name).
DIRNAME = "$(dirname)"


# -- reading the file ---------------------------------------------------------------------------
def substitute(text: str, config: Mapping[str, str], where: str) -> str:
    """`text` with each `$(var NAME)` replaced by the launch argument NAME; other substitutions are refused."""
    out, i = [], 0
    while (start := text.find("$(", i)) >= 0:
        out.append(text[i:start])
        end = text.find(")", start)
        body = text[start + 2 : end] if end >= 0 else text[start + 2 :]
        if end < 0 or "$(" in body:
            raise LaunchFileError(where, text, "has a $( without its ) or a nested substitution")
        words = body.split()
        if words == ["dirname"] and DIRNAME in config:  # the folder of this launch file, as launch substitutes it
            out.append(config[DIRNAME])
            i = end + 1
            continue
        if not words or words[0] != "var":
            raise LaunchFileError(
                where,
                text,
                f"$({body}): granchain launch substitutes only $(var NAME) and $(dirname)",
            )
        if len(words) != 2:
            raise LaunchFileError(where, text, "$(var NAME) takes one argument name")
        if words[1] not in config:
            raise LaunchFileError(where, text, f"no launch argument {words[1]!r} is declared before this point")
        out.append(config[words[1]])
        i = end + 1
    out.append(text[i:])
    return "".join(out)


def _keys(entity: Any, kind: str, where: str) -> dict:
    """`entity` as a mapping whose keys are all in the supported subset of `kind`."""
    if not isinstance(entity, dict):
        raise LaunchFileError(where, entity, f"must be a mapping of {kind} keys")
    for key in entity:
        if key in SUPPORTED_KEYS[kind]:
            continue
        supported = ", ".join(sorted(SUPPORTED_KEYS[kind]))
        if key in FORMAT_KEYS[kind]:
            raise LaunchFileError(
                f"{where}.{key}: a key of the ROS 2 launch format that granchain launch does not run "
                f"(it runs {kind} keys {supported})"
            )
        raise LaunchFileError(f"{where}.{key}: not a key of the ROS 2 launch format's {kind} (supported: {supported})")
    return entity


def _text(entity: dict, key: str, where: str, config: Mapping[str, str] | None, required: bool = True) -> str | None:
    """A string key (substitutions done when `config` is given); None when absent and not required."""
    if key not in entity:
        if required:
            raise LaunchFileError(f"{where}: needs {key}")
        return None
    value = entity[key]
    if not isinstance(value, str):
        raise LaunchFileError(f"{where}.{key}", value, "must be a string (the launch format reads text here; quote it)")
    return substitute(value, config, f"{where}.{key}") if config is not None else value


def _yaml_value(text: str, name: str, where: str) -> Any:
    """A substituted parameter text read as YAML, the way launch_ros types it when the file gives no type."""
    try:
        value = yaml.safe_load(text) if text else ""
    except yaml.YAMLError:
        raise LaunchFileError(where, text, f"parameter {name}: is not valid YAML") from None
    if isinstance(value, str) and _looks_numeric(value):
        raise LaunchFileError(
            where,
            text,
            f"parameter {name}: ros2 launch reads this as a string, not a number (YAML 1.1 wants a dot and a signed "
            "exponent: 2.0e-6, 7.3e+4 or 73000.0)",
        )
    return value


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return text.strip().lower() not in ("nan", "inf", "-inf", "+inf", "infinity", "-infinity")


def _parameter_value(raw: Any, name: str, where: str, config: Mapping[str, str]) -> Any:
    """A `value` of a `param` entry: a YAML scalar or a list of them, strings substituted and YAML-read."""
    if isinstance(raw, str):
        value = _yaml_value(substitute(raw, config, where), name, where)
    elif isinstance(raw, list):
        if not raw:
            raise LaunchFileError(where, raw, f"parameter {name}: an empty list has no type (ROS 2 refuses it)")
        value = [_yaml_value(substitute(v, config, where), name, where) if isinstance(v, str) else v for v in raw]
    else:
        value = raw
    items = value if isinstance(value, list) else [value]
    kinds = {type(v) for v in items}
    if not kinds <= {bool, int, float, str} or len(kinds) != 1:
        raise LaunchFileError(
            where, raw, f"parameter {name}: must be a bool, integer, float or string, or a list of one of those kinds"
        )
    return value


def render_parameter(value: Any) -> str:
    """A parameter value as `-p name:=VALUE` text that rcl reads back with the same type."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    return "[" + ", ".join(render_parameter(v) for v in value) + "]"


@dataclass
class _Scope:
    config: dict[str, str]
    namespace: str | None


class _Reader:
    """Walks a launch file's actions in order, as launch visits them: arguments set, namespaces pushed, nodes kept."""

    def __init__(self) -> None:
        self.declared: list[LaunchArgument] = []
        self.nodes: list[NodeAction] = []

    def children(self, entity: Any, where: str) -> list:
        if isinstance(entity, dict):
            _keys(entity, "group", where)
            entity = entity.get("children")
        if not isinstance(entity, list):
            raise LaunchFileError(where, entity, "must be a list of actions")
        return entity

    def actions(self, entries: list, scope: _Scope, where: str) -> None:
        for index, entry in enumerate(entries):
            at = f"{where}[{index}]"
            if not isinstance(entry, dict) or len(entry) != 1:
                raise LaunchFileError(at, entry, "must be one action: a mapping with one key (arg, node, group, ...)")
            ((kind, body),) = entry.items()
            at = f"{at}.{kind}"
            if kind not in ACTIONS:
                raise LaunchFileError(f"{at}: granchain launch runs only the actions {', '.join(ACTIONS[:4])}")
            if kind == "arg":
                self.argument(body, scope, at)
            elif kind == "node":
                self.node(body, scope, at)
            elif kind == "group":
                inner = _Scope(dict(scope.config), scope.namespace)  # scoped: popped at the group's end
                self.actions(self.children(body, at), inner, at)
            else:
                entity = _keys(body, kind, at)
                pushed = _text(entity, "namespace", at, scope.config)
                scope.namespace = _check_namespace(absolute_namespace(prefix_namespace(scope.namespace, pushed)), at)

    def argument(self, body: Any, scope: _Scope, where: str) -> None:
        entity = _keys(body, "arg", where)
        name = _text(entity, "name", where, None)
        default = _text(entity, "default", where, scope.config, required=False)
        description = _text(entity, "description", where, None, required=False) or ""
        self.declared.append(LaunchArgument(name, entity.get("default"), description))
        if name not in scope.config:
            if default is None:
                raise LaunchFileError(f"{where}: launch argument {name!r} has no default; give {name}:=VALUE")
            scope.config[name] = default

    def node(self, body: Any, scope: _Scope, where: str) -> None:
        entity = _keys(body, "node", where)
        config = scope.config
        name = _text(entity, "name", where, config, required=False)
        if name is not None:
            _check_node_name(name, f"{where}.name")
        namespace = absolute_namespace(
            prefix_namespace(scope.namespace, _text(entity, "namespace", where, config, required=False))
        )
        if namespace is not None:
            _check_namespace(namespace, f"{where}.namespace")
        output = _text(entity, "output", where, config, required=False)
        if output is not None and output not in OUTPUTS:
            raise LaunchFileError(
                f"{where}.output",
                output,
                "granchain launch keeps no log files: screen or both (every line on the screen)",
            )
        node = NodeAction(
            package=_text(entity, "pkg", where, config, required=False),
            executable=_text(entity, "exec", where, config),
            name=name,
            namespace=namespace,
            arguments=shlex.split(_text(entity, "args", where, config, required=False) or ""),
            ros_arguments=shlex.split(_text(entity, "ros_args", where, config, required=False) or ""),
            where=where,
        )
        for index, item in enumerate(self.entries(entity, "param", where)):
            at = f"{where}.param[{index}]"
            item = _keys(item, "param", at)
            if ("from" in item) == ("name" in item):
                raise LaunchFileError(f"{at}: needs either name and value, or from (a parameters file)")
            if "from" in item:
                path = _text(item, "from", at, config)
                node.parameters.append(("--params-file", _params_file(path, config, f"{at}.from")))
                continue
            pname = _text(item, "name", at, config)
            if "value" not in item:
                raise LaunchFileError(f"{at}: parameter {pname} needs a value")
            value = _parameter_value(item["value"], pname, f"{at}.value", config)
            node.parameters.append(("-p", f"{pname}:={render_parameter(value)}"))
        for index, item in enumerate(self.entries(entity, "remap", where)):
            at = f"{where}.remap[{index}]"
            item = _keys(item, "remap", at)
            node.remappings.append((_text(item, "from", at, config), _text(item, "to", at, config)))
        self.nodes.append(node)

    @staticmethod
    def entries(entity: dict, key: str, where: str) -> list:
        items = entity.get(key, [])
        if not isinstance(items, list):
            raise LaunchFileError(f"{where}.{key}", items, f"must be a list of {key} entries")
        return items


def _params_file(path: str, config: Mapping[str, str], where: str) -> str:
    """A `param: [{from: FILE}]` path: relative to the launch file's folder, and a regular file of YAML text."""
    from ...base.paths import resolve_in_file

    return str(resolve_in_file(path, config.get(DIRNAME, "."), where, "a parameters file (YAML)", LaunchFileError))


def parse_launch_arguments(pairs: Sequence[str]) -> dict[str, str]:
    """`name:=value` command-line pairs as a dict."""
    given: dict[str, str] = {}
    for pair in pairs:
        name, sep, value = pair.partition(":=")
        if not sep or not name or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_\-]*", name):
            raise OptionError("launch argument", pair, "must be name:=value (a name the launch file declares)")
        given[name] = value
    return given


def load_launch_file(path: str | Path, arguments: Mapping[str, str] | None = None) -> LaunchDescription:
    """Read a YAML launch file with its launch arguments set; refuse what is outside the supported subset."""
    from ...base.text_files import read_text
    from ...base.yaml_input import load_yaml

    given = dict(arguments or {})
    text = read_text(path, error=LaunchFileError)
    # The strict reader first (duplicate keys, alias bombs, ambiguous numbers such as 010 are refused);
    # then the values as ros2 launch reads them (PyYAML's YAML 1.1: `6e-4` is a string there).
    load_yaml(text, str(path), LaunchFileError)
    data = yaml.safe_load(text)
    if not isinstance(data, dict) or list(data) != ["launch"]:
        raise LaunchFileError(f"{path}: a launch file is one mapping `launch:` holding the list of actions")
    reader = _Reader()
    # Values given on the command line are set from the start, as ros2 launch sets them.
    root = _Scope({**given, DIRNAME: str(Path(path).resolve().parent)}, None)
    reader.actions(reader.children(data["launch"], "launch"), root, "launch")
    declared = {a.name for a in reader.declared}
    unknown = sorted(set(given) - declared)
    if unknown:
        known = ", ".join(sorted(declared)) or "none"
        raise LaunchFileError("launch argument", unknown[0], f"is not declared in {path} (its arguments: {known})")
    seen: dict[str, str] = {}
    for node in reader.nodes:
        if node.full_name in seen:
            raise LaunchFileError(
                f"{node.where}: node {node.full_name} is also started by {seen[node.full_name]}; "
                "two nodes of one graph cannot share a name"
            )
        seen[node.full_name] = node.where
    values = {k: v for k, v in root.config.items() if k != DIRNAME}
    return LaunchDescription(str(path), reader.declared, reader.nodes, values)
