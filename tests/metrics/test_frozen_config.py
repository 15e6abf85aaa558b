"""metrics.frozen_config: the one way a frozen config is built from a mapping (unknown keys, text values, types),
on hand-built configs with known answers."""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from metrics.frozen_config import config_from_mapping, parse_text


class Refused(ValueError):
    pass


@dataclass(frozen=True)
class Toy:
    density: float = 0.2
    count: int = 3
    walls: bool = True
    spread: tuple[float, float] = (0.1, 0.5)
    cap: float | None = None
    label: str = "x"
    hidden: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        if not 0 <= self.density <= 1:
            raise Refused(f"density {self.density} must be in [0, 1]")


def test_text_values_parse_by_the_field_types() -> None:
    text = {"density": "0.5", "count": "7", "walls": "no", "spread": "0.3,1.0", "cap": "none", "label": "a b"}
    toy = config_from_mapping(Toy, text, what="toy", error=Refused, parse_strings=True)
    assert toy == Toy(density=0.5, count=7, walls=False, spread=(0.3, 1.0), cap=None, label="a b")
    assert config_from_mapping(Toy, {"cap": "2.5"}, what="toy", error=Refused, parse_strings=True).cap == 2.5


def test_unknown_keys_are_named_with_a_suggestion_and_the_valid_keys() -> None:
    with pytest.raises(Refused, match=r"unknown setting\(s\) 'densty', 'zzz' of toy \(did you mean 'density' for "
                                      r"'densty'\?\); valid settings: density, count, walls, spread, cap, label$"):
        config_from_mapping(Toy, {"densty": 1, "zzz": 2}, what="toy", error=Refused)
    with pytest.raises(Refused, match=r"^unknown setting\(s\) 'densty' of toy \(did you mean 'density'\?\); valid"):
        config_from_mapping(Toy, {"densty": 1}, what="toy", error=Refused)
    with pytest.raises(Refused, match="'hidden'"):  # not an init field
        config_from_mapping(Toy, {"hidden": 1}, what="toy", error=Refused)
    with pytest.raises(Refused, match=r"'count' of toy.*valid settings: density$"):
        config_from_mapping(Toy, {"count": 1}, what="toy", error=Refused, valid=["density"])


@pytest.mark.parametrize(("key", "value"), [("count", "2.5"), ("count", 2.5), ("walls", "maybe"), ("density", True),
                                            ("spread", "1"), ("label", 3), ("cap", "lots")])  # fmt: skip
def test_ill_typed_values_are_refused_naming_key_value_and_type(key: str, value: object) -> None:
    with pytest.raises(Refused, match=rf"setting '{key}' of toy: .* is not a valid"):
        config_from_mapping(Toy, {key: value}, what="toy", error=Refused, parse_strings=True)


def test_bounds_stay_the_config_s_own_check_and_none_means_defaults() -> None:
    with pytest.raises(Refused, match=r"density 1.5 must be in \[0, 1\]"):
        config_from_mapping(Toy, {"density": "1.5"}, what="toy", error=Refused, parse_strings=True)
    assert config_from_mapping(Toy, None, what="toy", error=Refused) == Toy()
    assert config_from_mapping(Toy, {"count": 4.0}, what="toy", error=Refused, parse_strings=True).count == 4


@pytest.mark.parametrize(("text", "hint", "expected"), [("1", bool, True), ("0", bool, False), ("-3", int, -3),
                                                        ("1e-2", float, 0.01), ("null", int | None, None)])  # fmt: skip
def test_parse_text(text: str, hint: object, expected: object) -> None:
    assert parse_text(text, hint) == expected
