"""The docs' screenshot command: ``python -m bt_linebot.render.replay.browser REPLAY --time S -o PNG``.

It uses the same functions as the browser tests (:mod:`bt_linebot.render.replay.browser`); this
checks that the command itself works, since docs/visuals.md tells users to run it.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image

from bt_linebot.render.replay.browser import main

from .conftest import RecordedRun, chromium_or_skip


def test_the_screenshot_command_writes_the_page_at_the_time_asked(
    bypass_run: RecordedRun, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    chromium_or_skip()
    out = tmp_path / "replay.png"
    assert main([str(bypass_run.html), "--time", "9.4", "-o", str(out)]) == 0
    assert "at t = 9.40 s (active: follow the wall on the left)" in capsys.readouterr().out
    with Image.open(out) as image:
        assert image.width >= 1200 and image.height >= 900


def test_without_chromium_the_browser_tests_skip_locally_and_fail_in_ci(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv("BT_LINEBOT_CHROMIUM", "/nonexistent/chromium")
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="apt-get install chromium"):
        chromium_or_skip()
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="CI=true"):
        chromium_or_skip()
