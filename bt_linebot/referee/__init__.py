"""The referee: judges a run from ground truth, one criterion record at a time."""

from bt_linebot.referee.criteria import Criterion, Event, verdict
from bt_linebot.referee.referee import Referee, RefereeConfig

__all__ = ["Criterion", "Event", "Referee", "RefereeConfig", "verdict"]
