"""``bt-linebot plot``: every shipped scenario draws; bad input and bad outputs exit 2 with a clear error."""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = sorted((REPO / "scenarios").glob("*.yaml"))


def test_there_are_scenarios() -> None:
    assert len(SCENARIOS) >= 4


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda p: p.stem)
def test_plot_every_scenario(scenario: Path, tmp_path: Path) -> None:
    out = tmp_path / f"{scenario.stem}.png"
    assert main(["plot", str(scenario), "-o", str(out)]) == 0
    with Image.open(out) as image:
        image.load()
        assert image.format == "PNG"
        assert image.width >= 600 and image.height >= 300
    assert out.stat().st_size < 300_000


def test_svg_output(tmp_path: Path) -> None:
    out = tmp_path / "track.svg"
    assert main(["plot", str(SCENARIOS[0]), "-o", str(out)]) == 0
    assert "<svg" in out.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["-o", "{tmp}/track.bmp"], "cannot tell the picture format"),
        (["-o", "{tmp}/no/such/dir/track.png"], "does not exist"),
        (["-o", "{tmp}/t.png", "--tick-every", "0"], "--tick-every"),
    ],
)
def test_bad_options_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(["plot", str(SCENARIOS[0]), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and ": error: " in err


def test_bad_scenario_is_located(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nname: bad\ntrack:\n  line_width: 0.02\n  pathh: []\n")
    out = tmp_path / "bad.png"
    assert main(["plot", str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:" in err and "error:" in err
    assert not out.exists()
