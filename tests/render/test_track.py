"""The track plot: a valid image of the compiled world, to scale."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bt_linebot.errors import InputError
from bt_linebot.render.output import check_output_file
from bt_linebot.render.track import path_between, plot_world, points_at, track_title

from .synthetic import oval_world


def test_plot_world_writes_a_png(tmp_path: Path) -> None:
    out = tmp_path / "track.png"
    plot_world(oval_world(), out)
    with Image.open(out) as image:
        image.load()
        assert image.format == "PNG"
        assert image.width >= 600 and image.height >= 400
    assert out.stat().st_size < 300_000


def test_plot_world_svg(tmp_path: Path) -> None:
    out = tmp_path / "track.svg"
    plot_world(oval_world(with_obstacle=False), out)
    assert out.read_text(encoding="utf-8").lstrip().startswith("<?xml")


def test_points_and_tangents_along_the_path() -> None:
    world = oval_world()
    xy, tangent = points_at(world, np.array([0.5, 1.2 + 0.4 * np.pi / 2]))
    assert xy[0] == pytest.approx([0.5, 0.0], abs=1e-6)
    assert tangent[0] == pytest.approx([1.0, 0.0], abs=1e-6)
    assert xy[1] == pytest.approx([1.6, 0.4], abs=2e-3)  # the top of the first half-turn
    assert tangent[1] == pytest.approx([0.0, 1.0], abs=1e-2)
    gap = path_between(world, 0.6, 0.8)
    assert gap[0] == pytest.approx([0.6, 0.0]) and gap[-1] == pytest.approx([0.8, 0.0])


def test_title_counts() -> None:
    assert track_title(oval_world()) == "oval: path 4.91 m (closed), 1 cross, 1 gap, 1 obstacle"


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("track.jpg", "cannot tell the picture format"),
        ("missing/track.png", "does not exist"),
        (".", "directory"),
    ],
)
def test_bad_output_paths(tmp_path: Path, name: str, message: str) -> None:
    with pytest.raises(InputError, match=message):
        check_output_file(tmp_path / name, (".png", ".svg"))
