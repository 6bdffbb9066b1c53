"""``collisions``: no contact with an obstacle (one collision per contact episode; not final)."""

from __future__ import annotations

from bt_linebot.referee.config import RefereeConfig, plural
from bt_linebot.referee.criteria import Criterion, Event, make_event
from bt_linebot.referee.judges.step import Step
from bt_linebot.scenario.world import World


class CollisionJudge:
    """Counts collisions: contacts with one obstacle less than ``contact_gap`` apart are one."""

    def __init__(self, world: World, config: RefereeConfig) -> None:
        self._kinds = [o.kind for o in world.obstacles]
        self._gap = config.contact_gap
        self._last_contact: dict[int, float] = {}
        self.collisions = 0
        self._events: list[Event] = []

    def update(self, step: Step) -> str | None:
        """Count this step's new contact episodes (a collision never ends the run)."""
        time = step.time
        for contact in step.contacts:
            last = self._last_contact.get(contact.obstacle)
            if last is None or time - last > self._gap:
                self.collisions += 1
                kind = self._kinds[contact.obstacle]
                self._events.append(
                    make_event(time, contact.x, contact.y, f"hit obstacle {contact.obstacle} ({kind})")
                )
            self._last_contact[contact.obstacle] = time
        return None

    def criteria(self) -> list[Criterion]:
        """The ``collisions`` record."""
        n = self.collisions
        return [Criterion("collisions", "0 collisions", plural(n, "collision"), n == 0, list(self._events))]
