"""The run plot and the run animation, from a synthetic trace (the simulator is not needed)."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

from bt_linebot.errors import InputError
from bt_linebot.render.animation import animate_run, check_animation_target, frame_indices
from bt_linebot.render.run_plot import event_kind, plot_run, time_marks_every, verdict_title

from .synthetic import oval_trace, oval_world

EVENTS = [
    {"time": 5.0, "x": 0.5, "y": 0.5, "what": "hit obstacle 1 (box)"},
    {"time": 12.0, "x": 0.0, "y": 0.0, "what": "lap 1 (forward) in 12.10 s"},
    {"time": 13.0, "x": 0.0, "y": 0.0, "what": "turned around: now travelling backward"},
    {"time": 14.0, "x": 0.0, "y": 0.0, "what": "stopped 0.010 m from the start line"},
]


def test_event_kinds() -> None:
    assert [event_kind(str(e["what"])) for e in EVENTS] == ["collision", "lap", "turn", "stop"]
    assert event_kind("lap count restarts after 2 laps") == "other"
    assert event_kind("time limit of 60 s reached") == "other"


def test_verdict_title_names_failed_criteria() -> None:
    criteria = [
        SimpleNamespace(name="goal1_laps", expected="2 laps", actual="1 lap", passed=False),
        SimpleNamespace(name="collisions", expected="none", actual="none", passed=True),
    ]
    assert verdict_title("c2", True, criteria, 3) == "c2 (seed 3): PASSED"
    failed = verdict_title("c2", False, criteria, 3)
    assert failed.startswith("c2 (seed 3): FAILED: goal1_laps: 1 lap (expected 2 laps)")
    assert "collisions" not in failed
    later = [
        SimpleNamespace(name=f"goal{i}", expected="x", actual="not reached", passed=False) for i in (2, 3)
    ]
    assert verdict_title("c2", False, [criteria[0], *later]).endswith("; 2 later goal steps not reached")


def test_run_plot_is_a_valid_png(tmp_path: Path) -> None:
    world = oval_world()
    out = tmp_path / "run.png"
    criteria = [SimpleNamespace(name="goal1_laps", expected="2 laps", actual="1 lap", passed=False)]
    plot_run(world, oval_trace(world, 20.0), out, passed=False, criteria=criteria, events=EVENTS, seed=1)
    with Image.open(out) as image:
        image.load()
        assert image.format == "PNG" and image.width >= 600
    assert out.stat().st_size < 300_000


def test_time_marks_spacing() -> None:
    assert time_marks_every(10.0) == 1.0
    assert time_marks_every(60.0) == 5.0
    assert time_marks_every(300.0) == 30.0


def test_frame_indices_follow_sim_time_and_are_capped() -> None:
    t = np.arange(1000) * 0.01  # 10 s
    idx, step = frame_indices(t, fps=10.0, max_frames=300)
    assert step == pytest.approx(0.1) and len(idx) == 101 and idx[-1] == 999  # 0.0 .. 9.9 s, then the end
    assert np.all(np.diff(t[idx[:-1]]) == pytest.approx(0.1))
    t = np.arange(30000) * 0.01  # 300 s: subsampled
    idx, step = frame_indices(t, fps=10.0, max_frames=300)
    assert len(idx) <= 300 and idx[-1] == 29999 and step > 0.9


def test_gif_decodes_with_the_expected_frames(tmp_path: Path) -> None:
    world = oval_world()
    out = tmp_path / "run.gif"
    info = animate_run(world, oval_trace(world, 3.0), out, fps=10.0, dpi=50)
    assert info.frames == 31  # 0.0 .. 2.9 s, then the last step
    with Image.open(out) as image:
        assert image.format == "GIF"
        assert image.n_frames == 31
        image.seek(image.n_frames - 1)
        image.load()
        assert image.width > 150
        assert image.info["duration"] == 100


def test_gif_frames_change_as_the_robot_moves(tmp_path: Path) -> None:
    world = oval_world()
    out = tmp_path / "run.gif"
    animate_run(world, oval_trace(world, 2.0), out, fps=5.0, dpi=50)
    with Image.open(out) as image:
        first = np.asarray(image.convert("RGB")).copy()
        image.seek(image.n_frames - 1)
        last = np.asarray(image.convert("RGB"))
    assert (first != last).any(axis=2).sum() > 100


@pytest.mark.parametrize(
    ("name", "message"), [("run.avi", "cannot tell the picture format"), ("nope/run.gif", "does not exist")]
)
def test_bad_animation_targets(tmp_path: Path, name: str, message: str) -> None:
    with pytest.raises(InputError, match=message):
        check_animation_target(tmp_path / name)


def test_mp4_without_ffmpeg_is_a_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from matplotlib.animation import FFMpegWriter

    monkeypatch.setattr(FFMpegWriter, "isAvailable", classmethod(lambda cls: False))
    with pytest.raises(InputError, match="needs ffmpeg on PATH; write a .gif instead"):
        check_animation_target(tmp_path / "run.mp4")


def test_mp4_frames_are_piped_to_ffmpeg(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """With a stand-in ffmpeg (a script that counts the bytes it is piped), check what an .mp4 run sends."""
    import matplotlib

    fake = tmp_path / "ffmpeg"
    fake.write_text(
        "#!/usr/bin/env python3\nimport sys\ndata = sys.stdin.buffer.read()\nargs = "
        "sys.argv[1:]\nopen(args[-1], 'w').write(f\"{len(data)} {args[args.index('-s') + 1]} "
        "{args[args.index('-r') + 1]}\")\n"
    )
    fake.chmod(0o755)
    monkeypatch.setitem(matplotlib.rcParams, "animation.ffmpeg_path", str(fake))
    world = oval_world()
    out = tmp_path / "run.mp4"
    info = animate_run(world, oval_trace(world, 1.0), out, fps=10.0, dpi=40)
    size, geometry, rate = out.read_text().split()
    width, height = (int(v) for v in geometry.split("x"))
    assert rate == "10"
    assert int(size) == info.frames * width * height * 3  # raw RGB, every frame


def test_ffmpeg_failure_is_reported(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import matplotlib

    fake = tmp_path / "ffmpeg"
    fake.write_text("#!/bin/sh\ncat > /dev/null\necho 'Unknown encoder libx264' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setitem(matplotlib.rcParams, "animation.ffmpeg_path", str(fake))
    world = oval_world()
    with pytest.raises(InputError, match="ffmpeg failed: Unknown encoder libx264"):
        animate_run(world, oval_trace(world, 0.5), tmp_path / "run.mp4", dpi=40)


def test_labels_of_points_in_one_place_are_grouped_not_piled() -> None:
    from bt_linebot.render.run_plot import label_groups

    # Three laps ending on the start line, a time mark elsewhere and one a little beside the line.
    xs, ys = [0.0, 0.01, 1.5, -0.02, 0.3], [0.0, 0.0, 0.8, 0.01, 0.0]
    assert label_groups(xs, ys, radius=0.1) == [[0, 1, 3], [2], [4]]


def test_laps_on_the_start_line_get_one_label(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from matplotlib.axes import Axes

    texts: list[str] = []
    original = Axes.annotate

    def record(self, text, *args, **kwargs):  # type: ignore[no-untyped-def]
        texts.append(str(text))
        return original(self, text, *args, **kwargs)

    monkeypatch.setattr(Axes, "annotate", record)
    world = oval_world()
    laps = [
        {"time": 12.0 * k, "x": 0.002 * k, "y": 0.0, "what": f"lap {k} (forward) in 12.0 s"}
        for k in (1, 2, 3)
    ]
    plot_run(world, oval_trace(world, 40.0), tmp_path / "run.png", passed=True, events=laps, seed=1)
    assert [t for t in texts if t.startswith("lap")] == ["laps 1, 2, 3"]


def test_gif_width_sets_the_frame_width_and_scales_the_text(tmp_path: Path) -> None:
    world = oval_world()
    out = tmp_path / "run.gif"
    animate_run(world, oval_trace(world, 1.0), out, fps=5.0, width_px=800)
    with Image.open(out) as image:
        assert abs(image.width - 800) <= 1
