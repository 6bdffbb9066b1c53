"""The matrix: seed and noise specs, scenario discovery (directories skip the bases they extend), specs."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from bt_linebot.errors import InputError
from bt_linebot.sweep import build_matrix, discover, parse_noise_scales, parse_seeds, parse_settings

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("text", "seeds"),
    [("1-3", [1, 2, 3]), ("1,5,9", [1, 5, 9]), ("1-3,7", [1, 2, 3, 7]), ("0", [0]), ("4-4", [4])],
)
def test_seed_specs(text: str, seeds: list[int]) -> None:
    assert parse_seeds(text) == seeds


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("5-1", "runs backwards"),
        ("x", "expected seeds"),
        ("1,,2", "expected seeds"),
        ("1-3,2", "given twice"),
        ("-1", "expected seeds"),
        ("1-99999999999999999999", "must be <"),
        ("１", "expected seeds"),
    ],
)
def test_bad_seed_specs(text: str, message: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_seeds(text)
    assert caught.value.diagnostics[0].file == "--seeds"
    assert message in caught.value.diagnostics[0].message


def test_noise_scales() -> None:
    assert parse_noise_scales("0,0.5,2") == [0.0, 0.5, 2.0]
    for bad, message in (
        ("-1", "0 or more"),
        ("fast", "expected numbers"),
        ("1,1", "twice"),
        ("inf", "expected"),
    ):
        with pytest.raises(InputError, match=message):
            parse_noise_scales(bad)


def test_noise_scales_of_one_source() -> None:
    from bt_linebot.sweep import NoiseSourceScale

    assert parse_noise_scales("1, slip=5,line_flip=2.5") == [
        1.0,
        NoiseSourceScale("slip", 5.0),
        NoiseSourceScale("line_flip", 2.5),
    ]
    assert parse_noise_scales("slip=0")[0].key == "slip x0"
    for bad, message in (
        ("slp=5", "unknown noise source 'slp' in 'slp=5'; did you mean `slip`?"),
        ("=5", "unknown noise source ''"),
        ("slip=-2", "the slip scale must be 0 or more"),
        ("slip=fast", "expected numbers like 0.5,1,2 or SOURCE=K"),
        ("slip=", "expected numbers"),
        ("slip=5,slip=5.0", "slip=5.0 is given twice"),
    ):
        with pytest.raises(InputError, match=re.escape(message)):
            parse_noise_scales(bad)


def test_a_noise_source_scale_is_the_first_modifier_of_its_runs(oval: Path) -> None:
    from bt_linebot.sweep import NoiseSourceScale

    fault = NoiseSourceScale("motor", 0.0)  # any modifier given to the whole matrix
    specs = build_matrix(
        [str(oval)], seeds=[1, 2], noise_scales=parse_noise_scales("2,slip=5"), modifiers=[fault]
    )
    assert [(s.noise_scale, [m.key for m in s.modifiers]) for s in specs] == [
        (2.0, ["motor x0"]),
        (2.0, ["motor x0"]),
        (1.0, ["slip x5", "motor x0"]),
        (1.0, ["slip x5", "motor x0"]),
    ]


def test_settings_are_parsed_at_the_last_dot() -> None:
    (setting,) = parse_settings(["follow.line v2.kp=15,19"])
    assert (setting.target, setting.port, setting.values) == ("follow.line v2", "kp", ("15", "19"))
    for bad in ("kp=1", "FollowLine.kp", ".kp=1", "FollowLine.kp=1,,2", "FollowLine.kp=1,1"):
        with pytest.raises(InputError):
            parse_settings([bad])
    with pytest.raises(InputError, match="set twice"):
        parse_settings(["FollowLine.kp=1", "FollowLine.kp=2"])


def test_the_scenarios_directory_runs_the_four_challenges_not_their_track_bases() -> None:
    found = discover([str(REPO / "scenarios")])
    assert [Path(f).name for f in found.files] == [f"challenge{n}.yaml" for n in (1, 2, 3, 4)]
    skipped = {Path(k).name: sorted(Path(u).name for u in v) for k, v in found.skipped.items()}
    # challenge2 extends challenge1 (which extends track1), but challenge1 is a challenge itself.
    assert skipped == {"track1.yaml": ["challenge1.yaml"], "track2.yaml": ["challenge3.yaml"]}


def test_a_base_named_on_its_own_is_run() -> None:
    found = discover([str(REPO / "scenarios" / "track1.yaml")])
    assert [Path(f).name for f in found.files] == ["track1.yaml"] and not found.skipped


def test_a_directory_without_scenarios_is_an_error(tmp_path: Path) -> None:
    (tmp_path / "notes.txt").write_text("nothing", encoding="utf-8")
    with pytest.raises(InputError) as caught:
        discover([str(tmp_path)])
    assert caught.value.diagnostics[0].file == str(tmp_path)
    assert "no scenario" in caught.value.diagnostics[0].message


def test_the_matrix_is_the_product(oval: Path) -> None:
    settings = parse_settings(["FollowLine.kp=15,19", "FollowLine.base_speed=50,60,70"])
    specs = build_matrix(
        [str(oval), str(oval.with_name("b.yaml"))],
        trees=["a.xml", "b.xml"],
        seeds=[1, 2],
        settings=settings,
        noise_scales=[0.5, 1.0],
    )
    assert len(specs) == 2 * 2 * 2 * 6 * 2
    assert len({(s.scenario, s.tree, s.seed, s.settings, s.noise_scale) for s in specs}) == len(specs)
    assert specs[0].settings == (("FollowLine.base_speed", "50"), ("FollowLine.kp", "15"))
