"""An animation of a run from its trace: robot body, line sensors, ranger rays, path so far, behaviour.

Frames are taken at a fixed rate of *sim* time (10 frames per sim second by default); a long run is
subsampled so that there are never more than ``max_frames`` frames, which bounds the work and the
memory whatever the run's length. Each frame is drawn by blitting on one reused figure: the track is
drawn once as the background; the path so far is added to that background a piece at a time; the
robot, its sensors and the texts are the only artists drawn per frame. GIF frames are quantised to one
palette (built from the track and every colour an animated artist can take) and streamed to the file
one at a time (:mod:`bt_linebot.render.gif`), so memory does not grow with the number of frames. MP4 frames
are piped to ``ffmpeg`` (the program matplotlib's FFMpegWriter uses) when it is on PATH.
"""

from __future__ import annotations

import math
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import matplotlib
import numpy as np
from matplotlib.animation import FFMpegWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle
from PIL import Image

from bt_linebot.errors import InputError
from bt_linebot.render.gif import MAX_COLOURS, StreamingGifWriter
from bt_linebot.render.output import check_output_file, output_error
from bt_linebot.render.palette import COLOURS, label_colours
from bt_linebot.render.run_plot import TraceLike
from bt_linebot.render.track import draw_track, figure_for, setup_axes
from bt_linebot.scenario.world import World

ANIMATION_SUFFIXES: tuple[str, ...] = (".gif", ".mp4")
DEFAULT_FPS = 10.0
DEFAULT_MAX_FRAMES = 300
#: Width in pixels of ``run --gif`` (``--gif-width``): at 800 px the 8-point texts are ~13 px high.
DEFAULT_WIDTH_PX = 800
#: The widths ``--gif-width`` accepts.
WIDTH_RANGE_PX = (200, 4000)

SENSOR_LIT = "#ffe600"
SENSOR_DARK = "#3b3b3b"
RAY_SEEN = "#ff4040"
RAY_CLEAR = "#ff9d9d"
BODY = "#5cff8d"


@dataclass(frozen=True)
class AnimationInfo:
    """What was written.

    Attributes:
        path: The file.
        frames: Number of frames.
        sim_per_frame: Sim seconds between frames (1/fps, more when subsampled).
        playback_fps: Frames per second of the file (one frame per ``1/fps`` s of playback).
    """

    path: Path
    frames: int
    sim_per_frame: float
    playback_fps: float

    @property
    def speedup(self) -> float:
        """How much faster than real time the animation plays (1 = real time)."""
        return self.sim_per_frame * self.playback_fps


def check_animation_target(path: str | Path, option: str = "--gif") -> Path:
    """Check the output before the run: a writable ``.gif`` (or ``.mp4`` when ffmpeg is installed)."""
    target = check_output_file(path, ANIMATION_SUFFIXES, option=option)
    if target.suffix.lower() == ".mp4" and not FFMpegWriter.isAvailable():
        raise output_error(
            target,
            f"{option}: cannot write .mp4: matplotlib's FFMpegWriter needs ffmpeg on PATH; write a "
            ".gif instead",
        )
    return target


def frame_indices(t: np.ndarray, fps: float, max_frames: int) -> tuple[np.ndarray, float]:
    """Trace rows to draw: one every ``1/fps`` sim seconds, spaced wider if that gives too many.

    Returns:
        ``(indices, sim_per_frame)``; the last row is always included.
    """
    if len(t) == 0:
        return np.zeros(0, dtype=int), 1.0 / fps
    duration = float(t[-1] - t[0])
    step = max(1.0 / fps, duration / max(max_frames - 1, 1))
    times = np.arange(float(t[0]), float(t[-1]) + 1e-9, step)[:max_frames]
    indices = np.searchsorted(t, times - 1e-9).clip(0, len(t) - 1)
    if indices[-1] != len(t) - 1:
        if len(indices) >= max_frames:
            indices[-1] = len(t) - 1
        else:
            indices = np.append(indices, len(t) - 1)
    return np.unique(indices), step


class _Scene:
    """The reused figure and its animated artists."""

    def __init__(
        self, world: World, trace: TraceLike, dpi: float, width_in: float, width_px: int | None = None
    ) -> None:
        self.world = world
        # The trace's arrays, read once (its properties flush and slice on every access) and not
        # copied: everything per step is derived a frame's worth at a time, so the animation adds
        # no memory proportional to the run's length.
        self.t = np.asarray(trace.t)
        self.x = np.asarray(trace.x)
        self.y = np.asarray(trace.y)
        self.heading = np.asarray(trace.heading)
        self.line = np.asarray(trace.line)
        self.ranges = np.asarray(trace.ranges)
        self.label = np.asarray(trace.label)
        self.labels = list(trace.labels)
        robot = world.robot
        extent = np.array([[self.x.min(), self.y.min()], [self.x.max(), self.y.max()]])
        self.figure: Figure = figure_for(world, width_in, dpi=dpi, points=extent)
        if width_px is not None:  # the same drawing, scaled: texts grow with the picture
            self.figure.set_dpi(width_px / self.figure.get_figwidth())
        ax = self.figure.add_subplot()
        self.ax = ax
        setup_axes(ax, world, grid=False, points=extent)
        ax.set_xticks([])
        ax.set_yticks([])
        draw_track(ax, world, tick_every=None, details=False)
        ax.set_title(world.name, fontsize=9)
        colours = label_colours(self.labels) or [COLOURS[0]]
        self.colour_table = np.array([_rgba(c) for c in colours])
        self.path = LineCollection([], linewidths=1.8, capstyle="round", zorder=10, animated=True)
        self.body = Circle(
            (0, 0),
            robot.body_radius,
            facecolor=BODY,
            alpha=0.25,
            edgecolor=BODY,
            linewidth=1.5,
            zorder=12,
            animated=True,
        )
        self.nose = Line2D([], [], color=BODY, linewidth=1.5, zorder=13, animated=True)
        self.rays = LineCollection([], linewidths=1.3, zorder=11, animated=True)
        self.sensors = ax.scatter(np.zeros(5), np.zeros(5), s=9, zorder=14, animated=True, edgecolors="none")
        self.clock = ax.text(
            0.01,
            0.99,
            "",
            transform=ax.transAxes,
            ha="left",
            va="top",
            fontsize=8,
            color="white",
            family="monospace",
            fontweight="bold",
            zorder=15,
            animated=True,
            bbox={"facecolor": "#000000", "edgecolor": "none", "pad": 2},
        )
        clock_box = self.clock.get_bbox_patch()
        assert clock_box is not None  # made with bbox= just above
        self.clock_box = clock_box
        ax.add_collection(self.path)
        ax.add_collection(self.rays)
        ax.add_patch(self.body)
        ax.add_line(self.nose)
        self.lateral = np.array(robot.line_sensor_offsets)
        self.ahead = robot.line_sensor_ahead
        self.ranger_angles = np.radians(np.array(robot.ranger_angles))
        self.radius = robot.body_radius
        self.ranger_max = robot.ranger_max
        self._lit, self._dark = _rgba(SENSOR_LIT), _rgba(SENSOR_DARK)
        self._ray_seen, self._ray_clear = _rgba(RAY_SEEN), _rgba(RAY_CLEAR, 0.45)
        # Lay out once, then freeze the layout so that blitting stays valid from frame to frame.
        # figure_for's figures are drawn on their own Agg canvas (render.figure.new_figure).
        self.canvas = canvas = cast(FigureCanvasAgg, self.figure.canvas)
        canvas.draw()
        self.figure.set_layout_engine("none")
        self.background = canvas.copy_from_bbox(self.figure.bbox)
        self.drawn_until = 0

    def frame(self, i: int) -> np.ndarray:
        """Draw the state at trace row *i* and return the RGB pixels (H, W, 3)."""
        canvas = self.canvas
        ax = self.ax
        canvas.restore_region(self.background)
        if i > self.drawn_until:
            # Add the new piece of path to the background, so earlier pieces are never redrawn.
            a, b = self.drawn_until, i
            start = np.column_stack([self.x[a:b], self.y[a:b]])
            end = np.column_stack([self.x[a + 1 : b + 1], self.y[a + 1 : b + 1]])
            self.path.set_segments(list(np.stack([start, end], axis=1)))
            self.path.set_color(self.colour_table[self.label[a:b]])
            ax.draw_artist(self.path)
            self.background = canvas.copy_from_bbox(self.figure.bbox)
            self.drawn_until = i
        x, y, h = float(self.x[i]), float(self.y[i]), float(self.heading[i])
        c, s = math.cos(h), math.sin(h)
        self.body.center = (x, y)
        self.nose.set_data([x, x + c * self.radius], [y, y + s * self.radius])
        sx = x + self.ahead * c - self.lateral * s
        sy = y + self.ahead * s + self.lateral * c
        self.sensors.set_offsets(np.column_stack([sx, sy]))
        lit = self.line[i]
        # matplotlib's stubs leave out the (N, 4) RGBA array its colour setters take.
        self.sensors.set_facecolor(np.where(lit[:, None], self._lit, self._dark))  # type: ignore[arg-type]
        angles = h + self.ranger_angles
        start = np.column_stack([x + self.radius * np.cos(angles), y + self.radius * np.sin(angles)])
        reach = self.ranges[i].astype(float) / 100.0  # whole cm to metres
        end = start + reach[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
        self.rays.set_segments(list(np.stack([start, end], axis=1)))
        seen = reach < self.ranger_max - 1e-6
        # The stubs again: an (N, 4) RGBA array.
        self.rays.set_color(np.where(seen[:, None], self._ray_seen, self._ray_clear))  # type: ignore[arg-type]
        label = self.labels[self.label[i]] if self.labels else ""
        self.clock.set_text(f"t = {self.t[i]:6.2f} s  {label}")
        # The box takes the behaviour's colour, as its stretch of path does.
        self.clock_box.set_facecolor(self.colour_table[self.label[i]] if self.labels else "black")
        for artist in (self.rays, self.body, self.nose, self.sensors, self.clock):
            ax.draw_artist(artist)
        rgba = np.asarray(canvas.buffer_rgba())
        return rgba[:, :, :3].copy()

    def palette_colours(self) -> list[tuple[int, int, int]]:
        """Every flat colour an animated artist can take (so the GIF palette has each of them exactly)."""
        colours = [SENSOR_LIT, SENSOR_DARK, RAY_SEEN, RAY_CLEAR, BODY, "#000000", "#ffffff"]
        return [_rgb8(_rgba(c)) for c in colours] + [_rgb8(row) for row in self.colour_table]


def _rgb8(rgba: np.ndarray) -> tuple[int, int, int]:
    red, green, blue = (int(round(v * 255)) for v in rgba[:3])
    return red, green, blue


def _rgba(colour: str, alpha: float = 1.0) -> np.ndarray:
    return np.array(to_rgba(colour, alpha))


def _build_palette(first: np.ndarray, extra: list[tuple[int, int, int]], colours: int = 200) -> Image.Image:
    """A GIF palette from the first frame plus swatches of every animated colour.

    Quantising every frame to one palette keeps the static track from flickering between frames
    and lets the GIF writer store only what changed; the swatches make sure colours that appear
    only later in the run (a behaviour that starts after the first frame) are in it.
    """
    swatch = np.zeros((8, first.shape[1], 3), dtype=np.uint8)
    width = max(first.shape[1] // max(len(extra), 1), 1)
    for k, colour in enumerate(extra):
        swatch[:, k * width : (k + 1) * width] = colour
    sample = np.vstack([first, np.repeat(swatch, 6, axis=0)])
    return Image.fromarray(sample).quantize(
        colors=colours, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
    )


def animate_run(
    world: World,
    trace: TraceLike,
    out: Path | str,
    *,
    fps: float = DEFAULT_FPS,
    max_frames: int = DEFAULT_MAX_FRAMES,
    dpi: float = 80.0,
    width_in: float = 6.0,
    width_px: int | None = None,
) -> AnimationInfo:
    """Write an animation of the run (GIF, or MP4 when ffmpeg is available).

    Args:
        world: The compiled world the run used.
        trace: The recorded run.
        out: ``.gif`` or ``.mp4`` file (checked here too).
        fps: Frames per second of sim time; the file also plays at this rate (real time) unless the
            run is long enough to be subsampled.
        max_frames: Upper bound on the number of frames.
        dpi: Resolution (pixels per inch of the figure).
        width_in: Size of the figure's longer side in inches.
        width_px: Width of the frames in pixels (the resolution is chosen for it, so the texts scale
            with the picture); None uses *dpi*.

    Returns:
        What was written.

    Raises:
        InputError: Bad output path, an .mp4 without ffmpeg, or an empty trace.
    """
    target = check_animation_target(out)
    if fps <= 0 or max_frames < 2:
        raise InputError.single(
            str(target), 0, 0, "the frame rate must be positive and max_frames at least 2"
        )
    if len(trace.t) == 0:
        raise InputError.single(str(target), 0, 0, "the run recorded no steps: nothing to animate")
    indices, sim_per_frame = frame_indices(np.asarray(trace.t), fps, max_frames)
    scene = _Scene(world, trace, dpi, width_in, width_px)
    if target.suffix.lower() == ".mp4":
        _write_mp4(scene, indices, target, fps)
    else:
        _write_gif(scene, indices, target, fps)
    return AnimationInfo(target, len(indices), sim_per_frame, fps)


def _write_gif(scene: _Scene, indices: np.ndarray, target: Path, fps: float) -> None:
    first = scene.frame(int(indices[0]))
    palette = _build_palette(first, scene.palette_colours())
    colours = bytes(palette.getpalette() or [])[: 3 * MAX_COLOURS]
    table = colours + bytes(768 - len(colours))
    height, width = first.shape[:2]
    try:
        with StreamingGifWriter(target, table, (width, height), int(round(1000 / fps))) as writer:
            for k, i in enumerate(indices):
                rgb = first if k == 0 else scene.frame(int(i))
                quantised = Image.fromarray(rgb).quantize(palette=palette, dither=Image.Dither.NONE)
                writer.add(np.asarray(quantised))
    except OSError as error:
        raise output_error(target, f"cannot write file: {error.strerror or error}") from error


def _write_mp4(scene: _Scene, indices: np.ndarray, target: Path, fps: float) -> None:
    """Pipe the frames to ffmpeg as raw RGB, one at a time, so nothing accumulates in memory.

    matplotlib's FFMpegWriter would redraw the whole figure per frame (and skip the blitted
    artists), so the frames drawn here are written to the same ffmpeg command it would run.
    """
    height, width = scene.frame(int(indices[0])).shape[:2]
    command = [
        str(matplotlib.rcParams["animation.ffmpeg_path"]),
        "-y",
        "-loglevel",
        "error",
        "-f",
        "rawvideo",
        "-pix_fmt",
        "rgb24",
        "-s",
        f"{width}x{height}",
        "-r",
        f"{fps:g}",
        "-i",
        "-",
        "-vf",
        "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        "-vcodec",
        "libx264",
        "-pix_fmt",
        "yuv420p",
        str(target),
    ]
    process = subprocess.Popen(command, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    assert process.stdin is not None
    try:
        for i in indices:
            process.stdin.write(scene.frame(int(i)).tobytes())
        process.stdin.close()
    except BrokenPipeError:
        pass
    error = process.stderr.read().decode("utf-8", "replace") if process.stderr else ""
    if process.wait() != 0:
        raise output_error(
            target, f"ffmpeg failed: {error.strip() or 'exit status ' + str(process.returncode)}"
        )
