"""The one registry (metrics.registry) and the five registries built on it: id grammar, bare names meaning the
newest version (versions compare as numbers), deprecated aliases, "did you mean", tags, each package's own error."""

from __future__ import annotations

import pytest

from benchmark.errors import ObservationError
from benchmark.observations import OBSERVATIONS, get_observation, observation_names
from benchmark.policies import POLICIES, PolicyLoadError, load_policy
from leaderboard.errors import ProtocolError
from leaderboard.protocol import PROTOCOLS, get_protocol
from metrics.registry import Registry, split_id
from scenegen.errors import ConfigError, SuiteError
from scenegen.families import FAMILIES
from scenegen.suites import SUITES, get_suite_spec


class Unknown(LookupError):
    pass


@pytest.mark.parametrize("good", ["clutter-v0", "open_space-v12", "leaderboard-dev-v1", "a-b-c-v3"])
def test_ids_of_the_grammar_split_into_name_and_version(good: str) -> None:
    name, version = split_id(good)
    assert f"{name}-v{version}" == good


@pytest.mark.parametrize("bad", ["clutter", "Clutter-v0", "clutter-v", "clutter-v01", "leaderboard-v1-dev",
                                 "-v0", "x--y-v0", "clutter-v0 ", 3])  # fmt: skip
def test_ids_off_the_grammar_are_refused_with_the_grammar_named(bad: object) -> None:
    with pytest.raises(ValueError, match="name-vN"):
        split_id(bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="name-vN"):
        Registry("thing", Unknown).register(bad, 1)  # type: ignore[arg-type]


def test_a_bare_name_means_the_numerically_newest_version() -> None:
    reg: Registry[str] = Registry("thing", Unknown)
    for version in (0, 2, 10, 9):
        reg.register(f"thing-v{version}", f"value {version}")
    assert reg.resolve("thing") == "thing-v10"  # 10 > 9 as numbers, not as text
    assert reg.get("thing-v2") == "value 2"
    assert reg.ids() == ["thing-v0", "thing-v10", "thing-v2", "thing-v9"] and reg.names() == ["thing"]
    assert "thing" in reg and "thing-v10" in reg and "thing-v3" not in reg and len(reg) == 4


def test_unknown_ids_raise_the_registry_s_error_with_the_nearest_suggested() -> None:
    reg: Registry[int] = Registry("widget", Unknown)
    reg.register("sprocket-v0", 1)
    with pytest.raises(Unknown, match=r"unknown widget 'sprockett'; did you mean 'sprocket.*registered: sprocket-v0"):
        reg.get("sprockett")
    with pytest.raises(Unknown, match=r"unknown widget 'zzz' \(registered"):
        reg.get("zzz")


def test_duplicates_are_refused_and_deprecated_aliases_warn_and_resolve() -> None:
    reg: Registry[int] = Registry("widget", Unknown)
    reg.register("new-name-v1", 1)
    with pytest.raises(ValueError, match="registered already"):
        reg.register("new-name-v1", 2)
    reg.deprecate("old-v1-name", "new-name-v1")
    with pytest.warns(DeprecationWarning, match="'old-v1-name' is deprecated; use 'new-name-v1'"):
        assert reg.get("old-v1-name") == 1
    assert "old-v1-name" in reg and reg.ids() == ["new-name-v1"]
    with pytest.raises(ValueError, match="not registered"):
        reg.deprecate("x", "missing-v0")


def test_tags_select_ids() -> None:
    reg: Registry[int] = Registry("widget", Unknown)
    reg.register("a-v0", 1, tags=("x",))
    reg.register("b-v0", 2, tags=("x", "y"))
    reg.register("c-v0", 3)
    assert reg.ids(tag="x") == ["a-v0", "b-v0"] and reg.ids(tag="y") == ["b-v0"]


def test_the_five_registries_follow_the_grammar_and_raise_their_package_s_errors() -> None:
    for registry in (FAMILIES, SUITES, POLICIES, OBSERVATIONS, PROTOCOLS):
        assert registry.ids(), registry
        for entry_id in registry.ids():
            split_id(entry_id)
    with pytest.raises(ConfigError, match="did you mean 'clutter"):
        FAMILIES.get("cluter")
    with pytest.raises(SuiteError, match="did you mean 'paper12"):
        get_suite_spec("paper13-v0")
    with pytest.raises(PolicyLoadError, match="did you mean 'apf"):
        load_policy("apff")
    with pytest.raises(ObservationError, match="did you mean 'local_map"):
        get_observation("local_mapp")
    with pytest.raises(ProtocolError, match="did you mean 'leaderboard-v1"):
        get_protocol("leaderbord-v1")


def test_bare_names_and_versioned_ids_build_the_same_things() -> None:
    assert get_suite_spec("paper12").name == "paper12-v0"
    assert type(load_policy("apf")) is type(load_policy("apf-v0"))
    assert get_observation("local_map") == get_observation("local_map-v0")
    assert "local_map" in observation_names() and all("-v" not in n for n in observation_names())
    assert get_protocol("leaderboard").name == "leaderboard-v1"


@pytest.mark.parametrize(("old", "new"), [("leaderboard-v1-dev", "leaderboard-dev-v1"),
                                          ("leaderboard-test", "leaderboard-test-v0"),
                                          ("leaderboard-smoke", "leaderboard-smoke-v0")])  # fmt: skip
def test_protocol_ids_renamed_to_the_grammar_still_resolve_with_a_warning(old: str, new: str) -> None:
    with pytest.warns(DeprecationWarning, match=new):
        assert get_protocol(old).name == new


def test_a_synonym_suggests_what_the_word_means_not_what_it_is_spelled_like() -> None:
    from benchmark.observations import OBSERVATIONS

    with pytest.raises(ObservationError, match="did you mean 'scan-v0'"):  # spelling alone suggested 'ipaprec'
        OBSERVATIONS.resolve("lidar")
    with pytest.raises(ObservationError, match="did you mean 'local_map-v0'"):
        OBSERVATIONS.resolve("image")
    with pytest.raises(ValueError, match="not registered"):
        OBSERVATIONS.synonym("radar", "radar-v0")
