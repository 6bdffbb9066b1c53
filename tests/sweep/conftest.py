"""Small scenarios for sweep tests: a 3 m oval driven for one lap (about 8 sim seconds)."""

from __future__ import annotations

from pathlib import Path

import pytest

from drivers import write_one_lap_oval as write_oval

__all__ = ["oval", "write_oval"]


@pytest.fixture
def oval(tmp_path: Path) -> Path:
    return write_oval(tmp_path)
