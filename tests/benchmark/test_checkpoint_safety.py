"""Agent checkpoints are loaded with ``weights_only=True``: a planted file cannot run code, old ones still load."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import torch

from benchmark.agents.config import AgentConfigError
from benchmark.agents.folder import load_checkpoint


class _Planted:
    """What a hostile checkpoint pickles: an object whose unpickling runs a command."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_a_checkpoint_that_would_run_code_is_refused_and_runs_nothing(tmp_path: Path) -> None:
    marker = tmp_path / "code-ran"
    path = tmp_path / "latest.pt"
    torch.save({"q": {"w": torch.zeros(2)}, "global_step": 5, "payload": _Planted(marker)}, path)
    torch.load(path, weights_only=False)  # the reference: an unrestricted load does run it
    assert marker.exists()
    marker.unlink()
    with pytest.raises(AgentConfigError, match="could run code") as err:
        load_checkpoint(path)
    assert "\n" not in str(err.value)
    assert not marker.exists()


def test_checkpoints_of_tensors_plain_data_and_older_numpy_grids_load(tmp_path: Path) -> None:
    rng_state = np.random.default_rng(3).bit_generator.state
    state = {"q": {"w": torch.arange(4.0)}, "rng": rng_state, "outcomes": ["success", "collision"],
             "visits": np.arange(6, dtype=np.int64).reshape(2, 3), "global_step": 7}  # fmt: skip
    torch.save(state, tmp_path / "old.pt")
    loaded = load_checkpoint(tmp_path / "old.pt")
    np.testing.assert_array_equal(loaded["visits"], state["visits"])
    assert loaded["rng"] == rng_state and loaded["outcomes"] == state["outcomes"] and loaded["global_step"] == 7
    assert torch.equal(loaded["q"]["w"], state["q"]["w"])
    (tmp_path / "corrupt.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(AgentConfigError, match=r"corrupt\.pt"):
        load_checkpoint(tmp_path / "corrupt.pt")
