"""A streaming animated-GIF writer: each frame goes to the file as it comes, so memory stays flat.

Pillow's multi-frame GIF saving keeps every frame until the end (it compares and merges them first),
which makes memory grow with the number of frames. This writer instead writes the GIF89a stream
itself, one frame at a time, and keeps only the previous frame:

- all frames share one palette (the caller quantises them to it), written once as the global
  colour table;
- each frame is cropped to the rectangle that changed since the previous one, and inside it the
  unchanged pixels are made transparent (with "do not dispose", the previous frame shows through),
  which is what keeps an animation of a small robot on a big static track small;
- the pixels are compressed by Pillow's own GIF (LZW) encoder: the cropped frame is saved as a
  one-frame GIF in memory and its image data is copied into the stream.

The file follows the GIF89a specification (https://www.w3.org/Graphics/GIF/spec-gif89a.txt).
"""

from __future__ import annotations

import io
import struct
from pathlib import Path
from types import TracebackType
from typing import BinaryIO

import numpy as np
from PIL import Image

# Palette index kept free for "unchanged pixel" (transparent). Frames must not use it.
TRANSPARENT = 255
# Colours a frame may use: indices 0..254.
MAX_COLOURS = 255


def _skip_sub_blocks(data: bytes, pos: int) -> int:
    """Return the position after a chain of GIF data sub-blocks starting at *pos*."""
    while True:
        size = data[pos]
        pos += 1
        if size == 0:
            return pos
        pos += size


def _image_data(single_frame_gif: bytes) -> tuple[bytes, bool]:
    """The LZW-compressed image data (code size byte + sub-blocks) of a one-frame GIF from Pillow,
    and whether its rows are stored interlaced."""
    data = single_frame_gif
    if data[:3] != b"GIF":
        raise ValueError("not a GIF stream")
    packed = data[10]
    pos = 13
    if packed & 0x80:
        pos += 3 * (2 ** ((packed & 0x07) + 1))
    while pos < len(data):
        marker = data[pos]
        if marker == 0x21:  # extension: label, then sub-blocks
            pos = _skip_sub_blocks(data, pos + 2)
        elif marker == 0x2C:  # image descriptor
            descriptor_packed = data[pos + 9]
            pos += 10
            if descriptor_packed & 0x80:
                pos += 3 * (2 ** ((descriptor_packed & 0x07) + 1))
            end = _skip_sub_blocks(data, pos + 1)
            return data[pos:end], bool(descriptor_packed & 0x40)
        else:
            break
    raise ValueError("no image in the GIF stream")


class StreamingGifWriter:
    """Write frames (``(H, W)`` uint8 palette indices) to an animated GIF as they come.

    Args:
        path: The file to write.
        palette: ``256 * 3`` RGB bytes (index :data:`TRANSPARENT` is reserved).
        size: ``(width, height)`` of every frame.
        duration_ms: Display time of each frame.
        loop: Times to play (0: forever).

    Use as a context manager; :meth:`close` writes the trailer.
    """

    def __init__(
        self, path: Path, palette: bytes, size: tuple[int, int], duration_ms: int, loop: int = 0
    ) -> None:
        if len(palette) != 768:
            raise ValueError("the palette must have 256 RGB entries")
        self.path = path
        self.size = size
        self.palette = palette
        # GIF stores delays in hundredths of a second.
        self.delay_cs = max(int(round(duration_ms / 10)), 1)
        self.frames = 0
        self._previous: np.ndarray | None = None
        self._fp: BinaryIO = path.open("wb")
        width, height = size
        # Header, logical screen descriptor with a 256-entry global colour table, the table, and the
        # NETSCAPE2.0 application extension that makes the animation loop.
        self._fp.write(b"GIF89a" + struct.pack("<HHBBB", width, height, 0xF7, 0, 0) + palette)
        self._fp.write(b"\x21\xff\x0bNETSCAPE2.0\x03\x01" + struct.pack("<H", loop) + b"\x00")

    def __enter__(self) -> StreamingGifWriter:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, value: BaseException | None, traceback: TracebackType | None
    ) -> None:
        self.close()

    def add(self, indices: np.ndarray) -> None:
        """Append one frame of palette indices (values 0..254)."""
        height, width = indices.shape
        if (width, height) != self.size:
            raise ValueError(f"frame is {width}x{height}, the animation is {self.size[0]}x{self.size[1]}")
        previous = self._previous
        if previous is None:
            left, top, crop, transparent = 0, 0, indices, False
        else:
            changed = indices != previous
            rows = np.flatnonzero(changed.any(axis=1))
            if len(rows) == 0:
                # Nothing moved: a 1x1 transparent frame keeps the timing without repainting.
                left, top, crop, transparent = 0, 0, np.full((1, 1), TRANSPARENT, np.uint8), True
            else:
                cols = np.flatnonzero(changed.any(axis=0))
                top, bottom, left, right = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
                crop = np.where(changed[top:bottom, left:right], indices[top:bottom, left:right], TRANSPARENT)
                crop = crop.astype(np.uint8)
                transparent = True
        self._previous = indices.copy()
        image = Image.fromarray(np.ascontiguousarray(crop, dtype=np.uint8), mode="P")
        image.putpalette(self.palette)
        buffer = io.BytesIO()
        # optimize=False keeps the palette (and so the indices) as given; no interlacing.
        image.save(buffer, format="GIF", optimize=False, interlace=False)
        data, interlaced = _image_data(buffer.getvalue())
        # Graphic control extension: disposal 1 (leave the frame in place), transparency if used.
        flags = (1 << 2) | (1 if transparent else 0)
        self._fp.write(b"\x21\xf9\x04" + struct.pack("<BHB", flags, self.delay_cs, TRANSPARENT) + b"\x00")
        # Image descriptor at the crop's offset, no local colour table: the global one applies.
        ch, cw = crop.shape
        self._fp.write(
            b"\x2c" + struct.pack("<HHHHB", int(left), int(top), cw, ch, 0x40 if interlaced else 0)
        )
        self._fp.write(data)
        self.frames += 1

    def close(self) -> None:
        """Write the trailer and close the file (safe to call twice)."""
        if not self._fp.closed:
            self._fp.write(b"\x3b")
            self._fp.close()
