"""Frames of a running episode, drawn like the GIF of ``bt-linebot run --gif``.

The animation's scene (track as a blitted background, the path so far added a piece at a time, the
robot, its sensors and rays drawn per frame) is reused as it is; only its arrays are refreshed from
the episode's trace before each frame, since an episode's trace grows while it is drawn.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from bt_linebot.pose import Pose
from bt_linebot.render.animation import _Scene
from bt_linebot.scenario.world import World
from bt_linebot.sim.observation import Observation
from bt_linebot.sim.trace import Trace


class LiveFrames:
    """Draws the state of an episode whenever asked.

    Args:
        world: The episode's world (the view is the whole world, laid out once).
        dpi: Pixels per inch.
        width_in: The figure's longer side in inches.
    """

    def __init__(self, world: World, dpi: float = 80.0, width_in: float = 6.0) -> None:
        minx, miny, maxx, maxy = world.bounds
        view = SimpleNamespace(
            t=np.zeros(2),
            x=np.array([minx, maxx]),
            y=np.array([miny, maxy]),
            heading=np.zeros(2),
            line=np.zeros((2, 5), dtype=bool),
            ranges=np.zeros((2, 3), dtype=np.int16),
            label=np.zeros(2, dtype=np.int16),
            labels=["agent"],
        )
        self.scene = _Scene(world, view, dpi, width_in)
        self._window: Any = None
        self._image: Any = None

    def frame(self, trace: Trace, pose: Pose, observation: Observation) -> np.ndarray:
        """The RGB pixels (H, W, 3) of the robot at *pose* seeing *observation*, after *trace*."""
        scene = self.scene
        scene.t = np.append(trace.t, observation.time)
        scene.x = np.append(trace.x, pose.x)
        scene.y = np.append(trace.y, pose.y)
        scene.heading = np.append(trace.heading, pose.heading)
        scene.line = np.vstack([trace.line, np.asarray(observation.line, dtype=bool)[None, :]])
        scene.ranges = np.vstack([trace.ranges, np.asarray(observation.ranges, dtype=np.int16)[None, :]])
        scene.label = np.zeros(len(scene.t), dtype=np.int16)
        return scene.frame(len(scene.t) - 1)

    def show(self, frame: np.ndarray) -> None:
        """Show *frame* in a matplotlib window (opened on the first call)."""
        import matplotlib.pyplot as plt

        if self._window is None:
            self._window, ax = plt.subplots()
            ax.set_axis_off()
            self._image = ax.imshow(frame)
            plt.show(block=False)
        else:
            self._image.set_data(frame)
        self._window.canvas.draw_idle()
        plt.pause(0.001)

    def close(self) -> None:
        """Close the window, if one was opened."""
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window)
            self._window = None
