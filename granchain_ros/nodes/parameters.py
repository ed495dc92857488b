"""Node parameters, declared once: one class per node gives its typed values, descriptors, checks and docs table.

Each node module declares its parameters as one `NodeParameters` subclass, an annotated class
attribute per parameter (`q_factor: float = param(40.0, "quality factor", ...)`; the annotation
is the type: bool, int, float, str or list[str]). The node declares them with
`GranchainNode.declare_params` and reads them as typed attributes (`self.params.q_factor`,
always the current value), so a misspelt name is an AttributeError that a linter or type checker
sees, not a string looked up at run time. The module's `PARAMETERS` is the class's `table`, the
`ParameterSpec`s in order; from it come

* the rclpy `ParameterDescriptor`s (`ParameterSpec.descriptor`): the description with the
  unit, `read_only` for what is fixed once the node has started, the closed range as
  `floating_point_range` / `integer_range` (rclpy checks it itself, before any callback);
* the checks (`ParameterSpec.validate`): type, range (with its open ends, which a
  descriptor cannot express), choices, and a node's own check (a scene that loads, a
  topic name); failures are `ParameterError`s naming key, value and range;
* the tables of docs/nodes.md (`markdown_table`), rewritten between marker comments by

      python -m granchain_ros.nodes.parameter_docs --markdown docs/nodes.md

  (`--check` only reports whether the file is up to date; a test does the same).
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, TypeVar

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterUninitializedException
from rclpy.parameter import Parameter

from ..base.errors import ParameterError
from ..base.validation import number, whole_number

if TYPE_CHECKING:
    from rclpy.node import Node


class Others:
    """What a node's own check sees of the node's other parameters: their values as attributes (`others.scene`),
    pending ones as they would be."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self._values = dict(values)

    def __getattr__(self, name: str) -> Any:
        try:
            return self.__dict__["_values"][name]
        except KeyError:
            raise AttributeError(f"no parameter {name!r} to check against") from None


#: A node's own check: (value, the node's other parameters) -> the accepted value.
Check = Callable[[Any, Others], Any]


class Changes(enum.Enum):
    """When a parameter may change; the value is what the docs' read-only column says."""

    ANY_TIME = "no"
    UNTIL_RUN = "once the run starts"  # refused once the node's run has started (the scene, the time step)
    NEVER = "yes"  # fixed once the node has started: the descriptor says read_only


_TYPE_NAMES = {bool: "bool", int: "int", float: "float", str: "str", list: "str list"}
_ROS_TYPES = {
    bool: Parameter.Type.BOOL,
    int: Parameter.Type.INTEGER,
    float: Parameter.Type.DOUBLE,
    str: Parameter.Type.STRING,
    list: Parameter.Type.STRING_ARRAY,
}


@dataclass(frozen=True)
class ParameterSpec:
    """One node parameter: name, type (bool, int, float, str or list: of str), SI unit, range, default, changes.

    Numbers have a range from `low` to `high`; `low_open` / `high_open` leave out that end
    (frequency in (0, 1e9] Hz: low_open). Integers have closed ranges. Text may be limited to
    `choices`; `allowed` says in words what else a node's `check` asks of a value. A list of
    text with an empty default is "not set" until given.
    """

    name: str
    type: type
    default: Any
    description: str
    unit: str = ""
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    changes: Changes = Changes.ANY_TIME
    choices: tuple[str, ...] = ()
    allowed: str = ""
    check: Check | None = None

    def __post_init__(self) -> None:
        if self.type not in _TYPE_NAMES:
            raise TypeError(f"{self.name}: type must be one of bool, int, float, str, list")
        numeric = self.type in (int, float)
        if numeric != (self.low is not None and self.high is not None):
            raise ValueError(f"{self.name}: numbers need low and high, other types neither")
        if self.type is int and (self.low_open or self.high_open):
            raise ValueError(f"{self.name}: integer ranges are closed")
        self._validate_type_and_range(self.default)  # a default outside its own range is a programming error

    # -- rclpy -------------------------------------------------------------------------------
    @property
    def ros_type(self) -> Parameter.Type:
        return _ROS_TYPES[self.type]

    @property
    def read_only(self) -> bool:
        return self.changes is Changes.NEVER

    def descriptor(self) -> ParameterDescriptor:
        """The rclpy descriptor: description with unit, read_only, the closed range, the allowed values in words."""
        description = f"{self.description} [{self.unit}]" if self.unit else self.description
        if self.changes is Changes.UNTIL_RUN:
            description += "; fixed once the run starts"
        d = ParameterDescriptor(
            name=self.name,
            type=self.ros_type.value,
            description=description,
            additional_constraints=self.range_text(with_unit=True),
            read_only=self.read_only,
        )
        if self.type is float:
            d.floating_point_range = [FloatingPointRange(from_value=float(self.low), to_value=float(self.high))]
        elif self.type is int:
            d.integer_range = [IntegerRange(from_value=int(self.low), to_value=int(self.high), step=1)]
        return d

    def coerce(self, value: Any) -> Any:
        """`value` as this parameter's type where that loses nothing: 1 -> 1.0 for a float, 20.0 -> 20 for an int.

        A number written without a point arrives as an integer (`-p duration:=1`, `duration: 1`
        in a params file); rclpy would refuse it for a float parameter.
        """
        if self.type is float and isinstance(value, int) and not isinstance(value, bool):
            return float(value)
        if self.type is int and isinstance(value, float) and value.is_integer():
            return int(value)
        if self.type is list and isinstance(value, (list, tuple)) and not value:
            return []
        return value

    def coerced(self, parameter: Parameter) -> Parameter:
        """`parameter` with its value coerced (`coerce`) to this parameter's type; itself when nothing changes."""
        value = self.coerce(parameter.value)
        if value is parameter.value and parameter.type_ in (self.ros_type, Parameter.Type.NOT_SET):
            return parameter
        try:
            return Parameter(parameter.name, self.ros_type, value)
        except ValueError:  # another type altogether: rclpy refuses it, saying so
            return parameter

    # -- checks ------------------------------------------------------------------------------
    def validate(self, value: Any, others: Mapping[str, Any] | None = None) -> Any:
        """The accepted value, or a `ParameterError` naming key, value and what is allowed.

        `others` holds the node's other parameter values by name, for a `check` that needs them.
        """
        value = self._validate_type_and_range(value)
        return value if self.check is None else self.check(value, Others(others or {}))

    def _validate_type_and_range(self, value: Any) -> Any:
        key = self.name
        if self.type is bool:
            if not isinstance(value, bool):
                raise ParameterError(key, value, "must be true or false")
        elif self.type is int:
            value = whole_number(value, key, int(self.low), int(self.high), error=ParameterError)
        elif self.type is float:
            value = number(value, key, self.unit, self.low, self.high, self.low_open, ParameterError, self.high_open)
        elif self.type is str:
            if not isinstance(value, str):
                raise ParameterError(key, value, "must be text")
            if self.choices and value not in self.choices:
                raise ParameterError(key, value, f"must be one of {', '.join(map(repr, self.choices))}")
        else:
            value = [] if value is None else value  # not set
            if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
                raise ParameterError(key, value, "must be a list of text")
            value = list(value)
        return value

    @property
    def type_requirement(self) -> str:
        """What a value of the wrong type is told."""
        return {
            bool: "must be true or false",
            int: "must be a whole number",
            float: f"must be a number in {self.unit}" if self.unit else "must be a number",
            str: "must be text",
            list: "must be a list of text",
        }[self.type]

    # -- docs --------------------------------------------------------------------------------
    def range_text(self, with_unit: bool = False) -> str:
        """The range as the checks word it: (0, 1e+09] for numbers, the choices or `allowed` for text."""
        if self.type in (int, float):
            show = str if self.type is int else (lambda x: f"{x:g}")
            text = f"{'(' if self.low_open else '['}{show(self.low)}, {show(self.high)}{')' if self.high_open else ']'}"
            return f"{text} {self.unit}" if with_unit and self.unit else text
        if self.choices:
            return ", ".join(f'"{c}"' if not c else c for c in self.choices)
        return self.allowed

    def default_text(self) -> str:
        """The default as a ROS command line would write it (`not set` for a text list without one)."""
        if self.type is bool:
            return "true" if self.default else "false"
        if self.type is str:
            return self.default if self.default else '""'
        if self.type is list:
            return f"[{', '.join(self.default)}]" if self.default else "not set"
        return repr(self.default)


Table = Sequence[ParameterSpec]


def check_table(table: Table) -> Table:
    """`table` itself, once its names are known to be unique (call it where a node's table is written)."""
    names = [s.name for s in table]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError(f"parameters declared twice: {', '.join(duplicates)}")
    return tuple(table)


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def markdown_table(table: Table) -> str:
    """The docs table of one node: name, type, unit, range, default, read-only, description."""
    rows = [
        "| name | type | unit | range | default | read-only | description |",
        "|---|---|---|---|---|---|---|",
    ]
    for s in table:
        default = s.default_text() if s.type is list and not s.default else f"`{s.default_text()}`"
        cells = (f"`{s.name}`", _TYPE_NAMES[s.type], s.unit, s.range_text(), default, s.changes.value, s.description)
        rows.append("| " + " | ".join(_cell(c) for c in cells) + " |")
    return "\n".join(rows)


# -- the declaration ----------------------------------------------------------------------------
#: The annotations a `NodeParameters` attribute may carry, and the parameter type each stands for.
_ANNOTATIONS = {"bool": bool, "int": int, "float": float, "str": str, "list[str]": list}


@dataclass(frozen=True)
class Declared:
    """What `param` returns: a `ParameterSpec` less its name and type (the attribute's name and annotation)."""

    default: Any
    description: str
    unit: str = ""
    low: float | None = None
    high: float | None = None
    options: Mapping[str, Any] = field(default_factory=dict)  # low_open, high_open, changes, choices, allowed, check

    def spec(self, name: str, kind: type) -> ParameterSpec:
        return ParameterSpec(name, kind, self.default, self.description, self.unit, self.low, self.high,
                             **self.options)  # fmt: skip


def param(
    default: Any, description: str, unit: str = "", low: float | None = None, high: float | None = None, **options: Any
) -> Any:
    """One parameter of a `NodeParameters` class, in `ParameterSpec`'s order less name and type.

    Typed `Any`, as `dataclasses.field` is, so that the attribute reads as its annotation says.
    """
    return Declared(default, description, unit, low, high, dict(options))


class _Value:
    """The class attribute behind one parameter: on the class its `ParameterSpec`, on an instance the node's value."""

    def __init__(self, spec: ParameterSpec) -> None:
        self.spec = spec

    def __get__(self, obj: NodeParameters | None, owner: type) -> Any:
        if obj is None:
            return self.spec
        try:
            return obj.node.get_parameter(self.spec.name).value
        except ParameterUninitializedException:  # a text list not set reads as []
            return []

    def __set__(self, obj: NodeParameters, value: Any) -> None:
        raise AttributeError(f"{self.spec.name}: a node parameter is set through set_parameters, not assigned")


P = TypeVar("P", bound="NodeParameters")


class NodeParameters:
    """A node's parameters: subclass it with one annotated `param(...)` attribute per parameter.

    `table` is the class's `ParameterSpec`s: its own in the order written, then those of the class
    it extends (the managed nodes' `autostart` comes last). An instance, bound to the node that
    declared them, reads each as the node's current value.
    """

    table: ClassVar[tuple[ParameterSpec, ...]] = ()

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        own = []
        for name, annotation in cls.__dict__.get("__annotations__", {}).items():
            declared = cls.__dict__.get(name)
            if not isinstance(declared, Declared):
                raise TypeError(f"{cls.__name__}.{name}: declare it as `{name}: TYPE = param(...)`")
            kind = _ANNOTATIONS.get(str(annotation).replace(" ", ""))
            if kind is None:
                raise TypeError(f"{cls.__name__}.{name}: annotate it as one of {', '.join(_ANNOTATIONS)}")
            spec = declared.spec(name, kind)
            setattr(cls, name, _Value(spec))
            own.append(spec)
        cls.table = check_table([*own, *cls.table])

    def __init__(self, node: Node) -> None:
        self.node = node
