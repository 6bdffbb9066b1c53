"""docs/gym.md: its Python example runs as written, and the learning example runs on a tiny budget."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOC = (REPO / "docs" / "gym.md").read_text(encoding="utf-8")


def test_the_random_agent_example_runs(monkeypatch, capsys):
    monkeypatch.chdir(REPO)
    (code,) = [
        block for block in re.findall(r"```python\n(.*?)```", DOC, flags=re.S) if "gymnasium.make" in block
    ]
    exec(compile(code, "docs/gym.md", "exec"), {})
    printed = capsys.readouterr().out.split()
    assert float(printed[0]) > 0.0


@pytest.mark.parametrize(
    "budget", [["--iterations", "2", "--population", "4", "--elite", "2", "--episode-time", "3"]]
)
def test_the_learning_example_runs_and_is_judged(budget, tmp_path):
    curve = tmp_path / "curve.png"
    done = subprocess.run(
        [sys.executable, str(REPO / "docs" / "examples" / "gym_cem.py"), *budget, "--plot", str(curve)],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=tmp_path,
        env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    assert done.returncode == 0, done.stderr
    assert "iteration  2: best return" in done.stdout
    assert re.search(r"on challenge 1 the referee counts \d+ laps", done.stdout)
    assert curve.stat().st_size > 1000
