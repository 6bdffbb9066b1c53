"""HealthBelief.spans: each belief with when it was held, closed by a clear or by a new label."""

from __future__ import annotations

from bt_linebot.agent.health_belief import HealthBelief


def test_spans_end_where_a_belief_is_cleared_or_replaced_and_stay_open_otherwise() -> None:
    health = HealthBelief()
    health.believe("line_sensor[4]", "line_sensor[4] stuck 0", 1.0)
    health.believe("ranger[1]", "ranger[1] stuck 8", 2.0)
    health.clear("line_sensor[4]", 3.5)
    health.believe("ranger[1]", "ranger[1] stuck 80", 4.0)  # a new label closes the old belief
    assert health.spans() == [
        {"device": "line_sensor[4]", "fault": "line_sensor[4] stuck 0", "active": [1.0, 3.5]},
        {"device": "ranger[1]", "fault": "ranger[1] stuck 8", "active": [2.0, 4.0]},
        {"device": "ranger[1]", "fault": "ranger[1] stuck 80", "active": [4.0, None]},
    ]
    assert health.spans(end=9.0)[-1]["active"] == [4.0, 9.0]
    assert health.labels() == ["ranger[1] stuck 80"]
