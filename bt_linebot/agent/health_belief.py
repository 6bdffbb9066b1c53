"""What the agent believes is broken: one mutable record on the blackboard, kept by the health nodes.

The health nodes (``EncoderHealth``, ``WheelSlipHealth``, ``LineSensorHealth``, ``RangerHealth``)
each watch their sensors and, when a reading contradicts the others or the robot's own motion, say
so here (and mask the sensor). A belief is named like the referee's faults (``line_sensor[4] stuck
0``, ``ranger[1] stuck 8``, ``encoder left dead``, ``wheel left slip 0.05``) so that the report can
put the two side by side. A sensor that behaves again is believed healthy again.
"""

from __future__ import annotations


class HealthBelief:
    """The sensors the agent believes broken, with the sim time each belief began.

    Stored once on the blackboard (``/health/faults``) and updated in place, like the ground history.
    """

    __slots__ = ("_since", "detections", "history")

    def __init__(self) -> None:
        self._since: dict[str, tuple[str, float]] = {}
        self.detections = 0
        self.history: list[tuple[float, str, str]] = []
        """Every change of belief in time order: ``(time, device, label)``, label ``""`` when the
        device was believed healthy again (rare events: a replay shows what was believed when)."""

    def believe(self, device: str, label: str, time: float) -> None:
        """Believe *device* (e.g. ``line_sensor[4]``) broken as *label* from *time* on."""
        if self._since.get(device, ("", 0.0))[0] != label:
            self._since[device] = (label, time)
            self.detections += 1
            self.history.append((time, device, label))

    def clear(self, device: str, time: float) -> None:
        """*device* behaves again from *time* on: no longer believed broken."""
        if self._since.pop(device, None) is not None:
            self.history.append((time, device, ""))

    def broken(self, device: str) -> bool:
        """Whether *device* is believed broken."""
        return device in self._since

    def labels(self) -> list[str]:
        """Every current belief's label, sorted."""
        return sorted(label for label, _ in self._since.values())

    def spans(self, end: float | None = None) -> list[dict[str, object]]:
        """Each belief held during the run with when it was held, like the referee's fault spans.

        Args:
            end: Where a belief still held ends (None: it is still held).

        Returns:
            ``{"device", "fault", "active": [t0, t1]}`` per belief held, in the order they began.
        """
        out: list[dict[str, object]] = []
        open_: dict[str, tuple[float, dict[str, object]]] = {}  # device -> (since, its record)
        for time, device, label in self.history:
            held = open_.pop(device, None)
            if held is not None:
                since, record = held
                record["active"] = [since, time]
            if label:
                record = {"device": device, "fault": label, "active": [time, end]}
                open_[device] = (time, record)
                out.append(record)
        return out

    def to_list(self) -> list[dict[str, object]]:
        """The beliefs as ``{"device", "fault", "since"}`` records, by device."""
        return [{"device": d, "fault": label, "since": t} for d, (label, t) in sorted(self._since.items())]
