"""Strict JSON for the leaderboard's exports and API: NaN and infinities (unknown scores) are written as null."""

from __future__ import annotations

import json
import math
from typing import Any

__all__ = ["to_json"]


def to_json(doc: Any) -> str:
    """JSON with NaN written as null (strict JSON)."""

    def clean(v: Any) -> Any:
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, list | tuple):
            return [clean(x) for x in v]
        return v

    return json.dumps(clean(doc), indent=1, allow_nan=False)
