"""A real install: the wheel carries the trees and the schema, and an installed bt-linebot runs a
challenge from another directory with its default tree."""

from __future__ import annotations

import json
import os
import site
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(REPO), "--no-deps", "-q", "-w", str(out)],
        check=True,
        capture_output=True,
        text=True,
    )
    (built,) = out.glob("bt_linebot-*.whl")
    return built


def test_the_wheel_ships_the_trees_and_the_schema(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = sorted(tree.name for tree in (REPO / "trees").glob("*.xml"))
    assert {"seed_agent.xml", "fast_straights.xml", "competition.xml"} <= set(shipped)
    for name in shipped:
        assert f"bt_linebot/trees/{name}" in names
    assert "bt_linebot/scenario/scenario.schema.json" in names
    assert "bt_linebot/agent/node_models.json" in names  # the light path of `bt-linebot tree`
    assert not any(name.startswith("trees/") for name in names)  # inside the package, not beside it


def test_an_installed_bt_linebot_finds_its_default_tree(
    wheel: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    env_dir = tmp_path / "venv"
    # No pip of its own (ensurepip is most of a venv's cost): this environment's pip installs into it.
    venv.create(env_dir, with_pip=False)
    python = env_dir / "bin" / "python"
    subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps", "--no-index"]
        + [str(wheel)],
        check=True,
        capture_output=True,
        text=True,
    )
    # The dependencies come from this test's environment (PYTHONPATH is not scanned for .pth files, so
    # this checkout's editable install is not seen): bt_linebot itself is the installed wheel.
    deps = os.pathsep.join(site.getsitepackages())
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    scenario = REPO / "scenarios" / "challenge1.yaml"
    result = subprocess.run(
        [str(env_dir / "bin" / "bt-linebot"), "run", str(scenario), "--json", "-", "--quiet"],
        cwd=elsewhere,
        env={**os.environ, "PYTHONPATH": deps},
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    where = subprocess.run(
        [str(python), "-c", "import bt_linebot.cli.run as r; print(r.DEFAULT_TREE)"],
        cwd=elsewhere,
        env={**os.environ, "PYTHONPATH": deps},
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert Path(where).is_relative_to(env_dir), where
    assert (Path(where).parent / "competition.xml").is_file()  # the other trees beside the default one
    assert json.loads(result.stdout)["passed"] is True
    # `bt-linebot tree` draws the installed tree from the shipped node models, without py_trees.
    code = (
        "import sys\nfrom bt_linebot.cli import main\n"
        f"status = main(['tree', {where!r}, '--format', 'unicode'])\n"
        "print(status, 'py_trees' in sys.modules, file=sys.stderr)\n"
    )
    drawn = subprocess.run(
        [str(python), "-c", code],
        cwd=elsewhere,
        env={**os.environ, "PYTHONPATH": deps},
        capture_output=True,
        text=True,
    )
    assert drawn.stderr.splitlines()[-1:] == ["0 False"], drawn.stderr
    from bt_linebot.cli import main

    assert main(["tree", str(REPO / "trees" / "seed_agent.xml"), "--format", "unicode"]) == 0
    assert drawn.stdout == capsys.readouterr().out
