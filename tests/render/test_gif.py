"""The streaming GIF writer: what Pillow decodes is exactly what was written, frame by frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bt_linebot.render.gif import StreamingGifWriter


def palette_bytes(rng: np.random.Generator) -> bytes:
    colours = rng.integers(0, 256, size=(256, 3), dtype=np.uint8)
    colours[255] = 0  # the reserved transparent index
    return colours.tobytes()


def frames(rng: np.random.Generator, count: int, height: int = 40, width: int = 64) -> list[np.ndarray]:
    """A static background with a moving square, plus one unchanged frame and one all-new frame."""
    background = rng.integers(0, 200, size=(height, width), dtype=np.uint8)
    out = []
    for k in range(count):
        frame = background.copy()
        frame[5:15, 2 + 3 * k : 12 + 3 * k] = 250
        out.append(frame)
    out.append(out[-1].copy())  # nothing changed
    out.append(rng.integers(0, 255, size=(height, width), dtype=np.uint8))  # everything changed
    return out


def test_decoded_frames_match_exactly(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    palette = palette_bytes(rng)
    table = np.frombuffer(palette, dtype=np.uint8).reshape(256, 3)
    written = frames(rng, 8)
    out = tmp_path / "a.gif"
    with StreamingGifWriter(out, palette, (64, 40), duration_ms=100) as writer:
        for frame in written:
            writer.add(frame)
    assert writer.frames == len(written)
    with Image.open(out) as image:
        assert image.n_frames == len(written)
        assert image.info["loop"] == 0 and image.info["duration"] == 100
        for k, frame in enumerate(written):
            image.seek(k)
            decoded = np.asarray(image.convert("RGB"))
            assert np.array_equal(decoded, table[frame]), f"frame {k}"


def test_wrong_frame_size_and_palette(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="256 RGB entries"):
        StreamingGifWriter(tmp_path / "b.gif", b"\x00" * 30, (4, 4), 100)
    with StreamingGifWriter(tmp_path / "c.gif", bytes(768), (4, 4), 100) as writer:
        with pytest.raises(ValueError, match="frame is 5x4"):
            writer.add(np.zeros((4, 5), dtype=np.uint8))
