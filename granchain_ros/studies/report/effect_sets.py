"""Effect sets: the variants of the model the report runs at the paper's drive."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ...physics import EFFECTS

#: The effects of the paper's model (the built-in scenes' list).
PAPER_EFFECTS = ("contact_damping", "precompression", "horn_resonance")


@dataclass(frozen=True, eq=False)
class EffectSet:
    """A variant of the model: scene overrides on paper-3/6/10 (`effects`, the full list, and the effects' keys).

    An empty mapping is the built-in scenes' model (the paper's). A key set to None is removed
    (a key whose effect the set leaves out must be removed, e.g. horn.q_factor without horn_resonance).
    Two sets are the same set only when they are the same object (the entries of EFFECT_SETS).
    """

    name: str
    overrides: Mapping[str, Any] = field(default_factory=dict)

    @property
    def effects(self) -> tuple[str, ...]:
        return tuple(self.overrides.get("effects", PAPER_EFFECTS))

    def awaits(self) -> list[str]:
        """The effects this set names that the physics does not have yet (`physics.scene.EFFECTS`)."""
        return [e for e in self.effects if e not in EFFECTS]

    def keys(self) -> str:
        """Its keys other than `effects`, as `key = value` ('-' when none)."""
        shown = [f"{k} = {'(removed)' if v is None else f'{v:g}' if isinstance(v, float) else v}"
                 for k, v in self.overrides.items() if k != "effects"]  # fmt: skip
        return ", ".join(shown) or "-"


def _plus(*added: str, **keys: Any) -> dict[str, Any]:
    """Overrides: the paper's effects plus `added`, and scene keys (dots written as __)."""
    return {"effects": [*PAPER_EFFECTS, *added], **{k.replace("__", "."): v for k, v in keys.items()}}


#: The effect sets the report runs at the paper's drive, in order (the first is the paper's model, the
#: reference). Append an entry to add one; a set naming an effect the physics lacks is skipped with a line.
EFFECT_SETS: tuple[EffectSet, ...] = (
    EffectSet("the paper's model"),
    EffectSet(
        "pure tone burst (no horn resonance)", {"effects": ["contact_damping", "precompression"], "horn.q_factor": None}
    ),  # fmt: skip
    EffectSet("horn Q = 10", {"horn.q_factor": 10.0}),
    EffectSet("horn Q = 160", {"horn.q_factor": 160.0}),
    EffectSet("damping x 1/2", {"damping": 0.16}),
    EffectSet("damping x 2", {"damping": 0.64}),
    EffectSet("precompression x 1/3", {"precompression": 0.004}),
    EffectSet("precompression x 3", {"precompression": 0.036}),
    EffectSet("+ nontensile_damping", _plus("nontensile_damping")),
    EffectSet("+ plasticity", _plus("plasticity")),
    EffectSet("+ plasticity, softer spheres", _plus("plasticity", chain__yield_strength=1.0e9)),
    EffectSet("+ holder_friction, drag 0.01", _plus("holder_friction", holder__drag=0.01)),
    EffectSet("+ holder_friction, drag 0.03", _plus("holder_friction", holder__drag=0.03)),
    EffectSet("+ holder_friction, drag 0.1", _plus("holder_friction", holder__drag=0.1)),
    EffectSet("+ nontensile_damping + plasticity", _plus("nontensile_damping", "plasticity")),
    EffectSet(
        "+ nontensile_damping + plasticity + holder_friction, drag 0.03",
        _plus("nontensile_damping", "plasticity", "holder_friction", holder__drag=0.03),
    ),  # fmt: skip
)


def quick_effect_sets() -> tuple[EffectSet, ...]:
    """`--quick`: the paper's model, the pure tone burst and the sets still awaiting an effect (they cost nothing)."""
    return EFFECT_SETS[:2] + tuple(s for s in EFFECT_SETS[2:] if s.awaits())
