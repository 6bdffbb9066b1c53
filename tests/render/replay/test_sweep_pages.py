"""``bt-linebot sweep ... --html DIR [--html-all]``: an index page linking to the runs' replays."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from drivers import oval_yaml

from bt_linebot.cli import main

from .conftest import cut_challenge2


def links(index: Path) -> list[tuple[str, str]]:
    """(href, text) of every replay link of the index."""
    return re.findall(r'<a href="([^"]+)">([^<]+)</a>', index.read_text(encoding="utf-8"))


def replay_data(page: Path) -> dict[str, object]:
    block = re.search(
        r'<script id="replay-data" type="application/json">(.*?)</script>',
        page.read_text(encoding="utf-8"),
        re.DOTALL,
    )
    assert block is not None
    return json.loads(block.group(1))


def test_the_index_links_the_replays_of_the_failing_runs(tmp_path: Path) -> None:
    failing = tmp_path / "cut.yaml"
    failing.write_text(cut_challenge2(3, "cut-3s"))
    out = tmp_path / "html"
    results = tmp_path / "results.jsonl"
    code = main(
        [
            "sweep",
            str(failing),
            "--seeds",
            "1-2",
            "--workers",
            "1",
            "--results",
            str(results),
            "--html",
            str(out),
            "--quiet",
        ]
    )
    assert code == 1
    index = out / "index.html"
    found = links(index)
    assert [text for _, text in found] == ["seed 1: time_limit", "seed 2: time_limit"]
    records = [json.loads(line) for line in results.read_text().splitlines()]
    for (href, _), record in zip(found, records, strict=True):
        page = out / href
        assert page.is_file() and page.parent == out / "runs"
        data = replay_data(page)
        assert data["seed"] == record["seed"] and data["passed"] is False
    assert "differs" not in index.read_text(encoding="utf-8")  # replayed bit for bit
    assert "default-src 'none'" in index.read_text(encoding="utf-8")


def test_html_all_links_passing_runs_too_and_resumed_runs_are_replayed(tmp_path: Path) -> None:
    passing = tmp_path / "oval.yaml"
    passing.write_text(oval_yaml(goal="[{laps: 1}, stop_at_start]", time_limit=40))
    results = tmp_path / "results.jsonl"
    out = tmp_path / "html"
    base = ["sweep", str(passing), "--seeds", "1", "--workers", "1", "--results", str(results), "--quiet"]
    assert main(base) == 0
    assert main([*base, "--resume", "--html", str(out)]) == 0
    assert links(out / "index.html") == []
    assert "none failed" in (out / "index.html").read_text(encoding="utf-8")
    assert main([*base, "--resume", "--html", str(out), "--html-all"]) == 0  # the run comes from the file
    found = links(out / "index.html")
    assert [text for _, text in found] == ["seed 1: passed"]
    assert replay_data(out / found[0][0])["passed"] is True


def test_bad_html_options_are_refused_before_any_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scenario = tmp_path / "cut.yaml"
    scenario.write_text(cut_challenge2(1, "cut"))
    results = str(tmp_path / "r.jsonl")
    assert main(["sweep", str(scenario), "--results", results, "--html-all"]) == 2
    assert "--html-all:0:0: error: needs --html DIR" in capsys.readouterr().err
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    assert main(["sweep", str(scenario), "--results", results, "--html", str(a_file)]) == 2
    assert "--html: exists and is not a directory" in capsys.readouterr().err
    assert not Path(results).exists()
