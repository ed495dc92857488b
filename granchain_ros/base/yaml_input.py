"""YAML input read strictly: what a scene, lab or sweep file says is what the program gets, or one clear line.

Base layer: imports only `granchain_ros.base.errors` and `granchain_ros.base.text_files`. The caller picks
the error kind (a scene file raises `SceneError`, lab.yaml `LabError`, a sweep file `SweepError`);
every message names the file (or `--set`), the key and line where it can, what is wrong and what
is allowed, on one line.

Rules, on top of PyYAML's safe loader (nothing but plain data is built):

- Numbers are read the way physicists write them: ``2e-6``, ``73e3``, ``1.0e-9``, ``-3E+2`` and
  ``.5`` are floats (PyYAML's YAML 1.1 resolver reads ``2e-6`` as a string), ``42`` and ``-7``
  are ints, ``.inf`` and ``.nan`` floats. Forms YAML 1.1 and YAML 1.2 read differently are
  refused naming the key, as ambiguous: ``010`` (octal 8 in 1.1), ``1:20`` (base 60, 80 in 1.1),
  ``0x1f``, ``0o17``, ``0b101`` and ``1_000``. Quoted, each is a string.
- A key given twice in one mapping is refused, naming the key and both lines.
- Aliases are expanded into independent copies (changing one never changes another), up to
  `MAX_NODES` values and `MAX_EXPANDED_CHARS` characters in all: an alias bomb ("billion
  laughs") is refused at once, before anything is built; an alias inside itself (a recursive
  structure) and nesting deeper than `MAX_DEPTH` too.
- Dates stay strings (``2024-05-01``); ``yes``/``no``/``on``/``off``/``true``/``false`` are booleans
  and ``~``/``null`` is None, as in YAML 1.1.
- Files: binary content, text that is not UTF-8 (naming the byte offset), control characters and
  files over `MAX_BYTES` are refused; a UTF-8 byte-order mark is skipped.
- A syntax error is one line: ``FILE: is not valid YAML at line L, column C: PROBLEM``.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from .errors import InputError, SceneError
from .text_files import decode_text, read_bytes

#: Largest YAML input file [bytes].
MAX_BYTES = 4 * 1024 * 1024
#: Most values (scalars, lists, mappings) a document may hold once its aliases are expanded.
MAX_NODES = 200_000
#: Most characters of text (keys and values) a document may hold once its aliases are expanded.
MAX_EXPANDED_CHARS = 32 * 1024 * 1024
#: Deepest nesting of lists and mappings.
MAX_DEPTH = 64

_INT_TAG = "tag:yaml.org,2002:int"
_FLOAT_TAG = "tag:yaml.org,2002:float"
_MERGE_TAG = "tag:yaml.org,2002:merge"
_AMBIGUOUS_TAG = "tag:granchain:ambiguous-number"

_INT = re.compile(r"^[-+]?(?:0|[1-9][0-9]*)$")
_FLOAT = re.compile(
    r"""^(?:[-+]?(?:[0-9]+\.[0-9]*(?:[eE][-+]?[0-9]+)?
               |\.[0-9]+(?:[eE][-+]?[0-9]+)?
               |[0-9]+[eE][-+]?[0-9]+)
          |[-+]?\.(?:inf|Inf|INF)
          |\.(?:nan|NaN|NAN))$""",
    re.X,
)
_LEADING_ZERO = re.compile(r"^[-+]?0[0-9_]+$")
_PREFIXED = re.compile(r"^[-+]?0(?:[xX][0-9a-fA-F_]+|[oO][0-7_]+|[bB][01_]+)$")
_SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?$")
_UNDERSCORED = re.compile(r"^[-+]?(?:[0-9][0-9_]*_[0-9_]*(?:\.[0-9_]*)?|[0-9]*\.[0-9_]*_[0-9_]*)(?:[eE][-+]?[0-9]+)?$")
_AMBIGUOUS = (_LEADING_ZERO, _PREFIXED, _SEXAGESIMAL, _UNDERSCORED)
# Characters YAML text may not hold (the YAML 1.1 printable set, as PyYAML's reader checks it).
_NON_PRINTABLE = re.compile("[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


class _Resolver(yaml.resolver.BaseResolver):
    """YAML 1.1's implicit types without its ambiguous numbers and dates; physicists' floats."""

    yaml_implicit_resolvers: dict = {}


for _first, _entries in yaml.resolver.Resolver.yaml_implicit_resolvers.items():
    for _tag, _regexp in _entries:
        if _tag in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:null", _MERGE_TAG):
            _Resolver.add_implicit_resolver(_tag, _regexp, [_first])
_NUMBER_START = list("-+0123456789.")
_Resolver.add_implicit_resolver(_INT_TAG, _INT, _NUMBER_START)
_Resolver.add_implicit_resolver(_FLOAT_TAG, _FLOAT, _NUMBER_START)
for _pattern in _AMBIGUOUS:
    _Resolver.add_implicit_resolver(_AMBIGUOUS_TAG, _pattern, _NUMBER_START)


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """The safe loader (libyaml's parser when PyYAML has it: 10x faster) with the rules above.

    Ints and floats are parsed by the rules above, also under explicit tags (``!!int 1e3`` is refused).
    """

    yaml_implicit_resolvers = _Resolver.yaml_implicit_resolvers

    def construct_yaml_int(self, node: ScalarNode) -> int:
        value = self.construct_scalar(node)
        if not _INT.match(value):
            raise yaml.constructor.ConstructorError(
                None, None, f"{value!r} is not a whole number written in decimal", node.start_mark
            )
        return int(value)

    def construct_yaml_float(self, node: ScalarNode) -> float:
        value = self.construct_scalar(node)
        if not (_INT.match(value) or _FLOAT.match(value)):
            raise yaml.constructor.ConstructorError(None, None, f"{value!r} is not a number", node.start_mark)
        lowered = value.lower()
        if lowered.endswith(".inf"):
            return float(lowered.replace(".inf", "inf"))
        if lowered == ".nan":
            return float("nan")
        return float(value)


_Loader.add_constructor(_INT_TAG, _Loader.construct_yaml_int)
_Loader.add_constructor(_FLOAT_TAG, _Loader.construct_yaml_float)


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    """The safe dumper, quoting every string the rules above would read as something else."""

    yaml_implicit_resolvers = _Resolver.yaml_implicit_resolvers


def _ambiguity(text: str) -> str:
    """Why a number as written is ambiguous, and how to write it instead."""
    sign = -1 if text.startswith("-") else 1
    digits = text.lstrip("+-").replace("_", "")
    if _PREFIXED.match(text):
        base = {"x": 16, "o": 8, "b": 2}[digits[1].lower()]
        name = {16: "hexadecimal", 8: "octal", 2: "binary"}[base]
        return (
            f"{name} notation, which YAML 1.1 and YAML 1.2 do not read alike; write it in decimal "
            f"({sign * int(digits[2:], base)})"
        )
    if _SEXAGESIMAL.match(text):
        value = 0.0
        for part in digits.split(":"):
            value = value * 60 + float(part)
        shown = int(value) if value.is_integer() and "." not in digits else value
        return (
            f"YAML 1.1 reads it as a base-60 number ({sign * shown}), YAML 1.2 as the text {text!r}; "
            "write the number itself, or quote it for text"
        )
    if _LEADING_ZERO.match(text):
        try:
            old = f"octal {sign * int(digits, 8)}"
        except ValueError:
            old = f"the text {text!r}"
        return (
            f"YAML 1.1 reads it as {old}, YAML 1.2 as {sign * int(digits)}; write it without leading zeros, "
            "or quote it for text"
        )
    return "YAML 1.1 reads it as a number, YAML 1.2 as text; write it without underscores, or quote it for text"


def _problem_line(exc: yaml.YAMLError) -> str:
    """A YAML error as one line: where (line, column) and what."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    problem = getattr(exc, "problem", None) or str(exc)
    context = getattr(exc, "context", None)
    context_mark = getattr(exc, "context_mark", None)
    at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    if context and context.startswith("while parsing "):
        inside = re.sub(r"^while parsing (an? )?", "", context)
        text = f"is not valid YAML{at}: {problem} (in the {inside}"
        if context_mark is not None and context_mark is not mark:
            text += f" that starts at line {context_mark.line + 1}, column {context_mark.column + 1}"
        text += ")"
    elif context:
        text = f"is not valid YAML{at}: {context}, {problem}"
    else:
        text = f"is not valid YAML{at}: {problem}"
    return " ".join(text.split())


class _Checker:
    """One pass over the composed nodes: ambiguous numbers, duplicate keys, size after aliases, depth."""

    def __init__(
        self, loader: _Loader, where: str, error: type[InputError], key: str, lines: bool, max_nodes: int,
        max_depth: int,
    ) -> None:  # fmt: skip
        self.loader, self.where, self.error, self.key = loader, where, error, key
        self.lines, self.max_nodes, self.max_depth = lines, max_nodes, max_depth
        self.max_chars = MAX_EXPANDED_CHARS
        self.sizes: dict[int, tuple[int, int]] = {}
        self.aliased = False  # a node was reached a second time (through an alias)
        self.active: set[int] = set()

    def name(self, path: list[Any]) -> str:
        text = self.key
        for part in path:
            if isinstance(part, int):
                text += f"[{part}]"
            else:
                text = f"{text}.{part}" if text else str(part)
        return text or "the document"

    def at(self, node: Node) -> str:
        return f" (line {node.start_mark.line + 1})" if self.lines else ""

    def fail(self, message: str) -> InputError:
        return self.error(f"{self.where}: {message}")

    def size(self, node: Node, path: list[Any], depth: int) -> tuple[int, int]:
        """(values, characters of text) `node` stands for once aliases are expanded; each node is checked once."""
        nid = id(node)
        if nid in self.sizes:
            self.aliased = True
            return self.sizes[nid]
        if nid in self.active:
            raise self.fail(f"{self.name(path)}{self.at(node)} contains itself through an alias; "
                            "a recursive structure cannot be read as data")  # fmt: skip
        if depth > self.max_depth:
            raise self.fail(f"{self.name(path)}{self.at(node)} is nested more than {self.max_depth} levels deep")
        self.active.add(nid)
        values, chars = 1, 0
        children: list[tuple[Node, list[Any]]] = []
        if isinstance(node, ScalarNode):
            self.check_number(node, path)
            chars = len(node.value)
        elif isinstance(node, SequenceNode):
            children = [(item, [*path, i]) for i, item in enumerate(node.value)]
        elif isinstance(node, MappingNode):
            seen: dict[Any, tuple[int, int]] = {}
            for key_node, value_node in node.value:
                key_values, key_chars = self.size(key_node, [*path, "<key>"], depth + 1)  # checked before its value
                values, chars = values + key_values, chars + key_chars
                label = self.key_label(key_node)
                if label is not None:
                    here = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
                    if label in seen:
                        first = seen[label]
                        if first[0] != here[0]:
                            lines = f", at line {first[0]} and line {here[0]}"
                        else:
                            lines = f", at line {here[0]}, columns {first[1]} and {here[1]}"
                        lines = lines if self.lines else ""
                        raise self.fail(f"key {self.name([*path, label])} is given twice{lines}; "
                                        "each key may appear once in a mapping")  # fmt: skip
                    seen[label] = here
                children.append((value_node, [*path, label if label is not None else "<key>"]))
        for child, child_path in children:
            child_values, child_chars = self.size(child, child_path, depth + 1)
            values, chars = values + child_values, chars + child_chars
            if values > self.max_nodes or chars > self.max_chars:
                what = f"{self.max_nodes} values" if values > self.max_nodes else f"{self.max_chars} characters"
                line = f", line {node.start_mark.line + 1}" if self.lines else ""
                if self.aliased:
                    raise self.fail(f"expands to more than {what} through its aliases (at {self.name(path)}{line}); "
                                    "an alias bomb? write the values out")  # fmt: skip
                raise self.fail(f"holds more than {what} (at {self.name(path)}{line}); a scene, lab or sweep file "
                                "needs far fewer")  # fmt: skip
        self.active.discard(nid)
        self.sizes[nid] = (values, chars)
        return values, chars

    def key_label(self, node: Node) -> Any:
        """A scalar key's value (keys that compare equal in a dict are duplicates); None for merges and others."""
        if not isinstance(node, ScalarNode) or node.tag == _MERGE_TAG:
            return None
        try:
            value = self.loader.construct_object(node)
            hash(value)
        except (yaml.YAMLError, TypeError, ValueError):
            return None
        return value

    def check_number(self, node: ScalarNode, path: list[Any]) -> None:
        text = node.value
        explicit_number = node.tag in (_INT_TAG, _FLOAT_TAG)
        if node.tag == _AMBIGUOUS_TAG or (explicit_number and any(p.match(text) for p in _AMBIGUOUS)):
            raise self.fail(f"{self.name(path)} = {text}{self.at(node)} is ambiguous: {_ambiguity(text)}")


def _expanded(value: Any) -> Any:
    """`value` with every shared list and mapping (from aliases) copied, so no two keys share one object."""
    if isinstance(value, dict):
        return {k: _expanded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_expanded(v) for v in value]
    return value


def load_yaml(
    text: str | bytes,
    where: str,
    error: type[InputError] = SceneError,
    *,
    key: str = "",
    invalid_as_text: bool = False,
    max_nodes: int = MAX_NODES,
    max_depth: int = MAX_DEPTH,
) -> Any:
    """Parse one YAML document by the rules in the module text; a refusal is an `error` naming `where`.

    `where` names the source in messages (a file name, ``--set``); `key` is prefixed to the key
    paths named (``chain.spheres`` for ``--set chain.spheres=010``). With `invalid_as_text`, text
    that is not valid YAML is returned as the string itself (a ``--set`` value such as ``{``);
    ambiguous numbers, duplicate keys and alias bombs are refused all the same.
    """
    if isinstance(text, bytes):
        text = decode_text(text, where, error)
    text = text.removeprefix("\ufeff")
    bad = _NON_PRINTABLE.search(text)
    if bad is not None:
        line = text.count("\n", 0, bad.start()) + 1
        column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
        raise error(
            f"{where}: holds the control character U+{ord(bad.group()):04X} at line {line}, column {column}; "
            "YAML text may hold tabs, line breaks and printable characters only"
        )
    loader = _Loader(text)
    try:
        try:
            node = loader.get_single_node()
        except yaml.YAMLError as exc:
            if invalid_as_text:
                return text
            raise error(f"{where}: {_problem_line(exc)}") from None
        if node is None:
            return None
        # Line numbers are named for text of several lines (a file), not for a one-line --set value.
        _Checker(loader, where, error, key, "\n" in text, max_nodes, max_depth).size(node, [], 0)
        try:
            data = loader.construct_document(node)
        except yaml.YAMLError as exc:
            raise error(f"{where}: {_problem_line(exc)}") from None
        except RecursionError:
            raise error(f"{where}: is nested too deeply to read") from None
    finally:
        loader.dispose()
    return _expanded(data)


def read_yaml(
    path: str | Path,
    error: type[InputError] = SceneError,
    *,
    max_bytes: int = MAX_BYTES,
    max_nodes: int = MAX_NODES,
) -> Any:
    """A YAML file read by `load_yaml`'s rules; missing, unreadable, binary or non-UTF-8 files are an `error`."""
    data = read_bytes(path, error, max_bytes)
    return load_yaml(decode_text(data, str(path), error), str(path), error, max_nodes=max_nodes)


def dump_yaml(data: Any, sort_keys: bool = False) -> str:
    """`data` as YAML that `load_yaml` reads back to the same values.

    Strings that these rules would read as numbers (``'1e3'``, ``'010'``) are quoted, which
    PyYAML's YAML 1.1 dumper does not do for ``1e3``.
    """
    return yaml.dump(data, Dumper=_Dumper, sort_keys=sort_keys, allow_unicode=True)
