"""The referee's thresholds: every number a rule of the challenge is judged by, in one place."""

from __future__ import annotations

from dataclasses import dataclass

FORWARD = 1
BACKWARD = -1
DIRECTION_NAMES = {FORWARD: "forward", BACKWARD: "backward"}


@dataclass(frozen=True)
class RefereeConfig:
    """The referee's thresholds (metres, seconds, m/s).

    Attributes:
        lap_tolerance: A lap counts when the robot centre is this close to the start line (its body's
            front has reached it).
        turn_margin: After a turn-around, the next lap ends at the first start-line passage at least
            this fraction of a lap away (turning around on the start line is not a lap).
        reversal_distance: How far the robot must travel back along the path for its direction of
            travel to count as reversed (not judged while going around an obstacle: off the line,
            i.e. farther than ``on_line_distance``, and within ``obstacle_clearance`` of one).
        rest_speed: Below this speed (of the faster wheel over the ground) the robot is at rest.
        rest_time: It must stay at rest this long for a stop to count.
        stop_tolerance: A stop is on the start line when the centre is within this of the line.
        on_line_distance: The centre within this of the centre line counts as on the line (for the
            cross-track error and the time off the line).
        off_track_distance: The centre farther than this from the centre line is off the track.
        off_track_time: Off the track for longer than this (while not near an obstacle) fails the run.
        obstacle_clearance: Within this distance of an obstacle, being off the track is going around it.
        no_progress_time: No progress along the path for longer than this fails the run.
        progress_step: Progress means getting this much farther along the path than before.
        contact_gap: Contacts with one obstacle less than this apart belong to one collision.
    """

    lap_tolerance: float = 0.10
    turn_margin: float = 0.5
    reversal_distance: float = 0.15
    rest_speed: float = 0.01
    rest_time: float = 0.5
    stop_tolerance: float = 0.10
    on_line_distance: float = 0.05
    off_track_distance: float = 0.25
    off_track_time: float = 3.0
    obstacle_clearance: float = 0.45
    no_progress_time: float = 15.0
    progress_step: float = 0.05
    contact_gap: float = 0.2


def plural(n: int, word: str) -> str:
    """``1 lap``, ``2 laps``."""
    return f"{n} {word}" if n == 1 else f"{n} {word}s"
