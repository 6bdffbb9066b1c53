"""One judge per criterion: each follows the run step by step and keeps its own record.

Every judge has ``update(step)`` (judge one control step from the shared :class:`Step`; return an
end reason when its failure is final, else None) and ``criteria()`` (its records as of now). The
:class:`~bt_linebot.referee.referee.Referee` keeps the robot's progress along the path and its
direction of travel, fills the :class:`Step`, and iterates its judges in a fixed order.
"""

from bt_linebot.referee.judges.collisions import CollisionJudge
from bt_linebot.referee.judges.direction import DirectionJudge
from bt_linebot.referee.judges.goal import GoalJudge
from bt_linebot.referee.judges.progress import ProgressJudge
from bt_linebot.referee.judges.step import Judge, Step
from bt_linebot.referee.judges.time_limit import TimeLimitJudge
from bt_linebot.referee.judges.track import TrackJudge

__all__ = [
    "CollisionJudge",
    "DirectionJudge",
    "GoalJudge",
    "Judge",
    "ProgressJudge",
    "Step",
    "TimeLimitJudge",
    "TrackJudge",
]
