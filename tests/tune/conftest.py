"""A short oval for tuning tests (`drivers.ONE_LAP_OVAL`, a lap of about 3 m: a trial of one seed, 1-2 s)."""

from __future__ import annotations

from pathlib import Path

import pytest

from drivers import write_one_lap_oval as write_oval

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"


@pytest.fixture
def oval(tmp_path: Path) -> Path:
    return write_oval(tmp_path)
