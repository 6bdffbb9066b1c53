"""Every node a tree file may use has its own test module here, named test_<node>.py."""

from __future__ import annotations

import re
from pathlib import Path

from bt_linebot.agent.behaviours import REGISTRY


def snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def test_every_registered_node_has_a_test_module():
    here = Path(__file__).parent
    missing = [tag for tag in REGISTRY if not (here / f"test_{snake(tag)}.py").is_file()]
    assert missing == []


def test_every_node_declares_only_known_blackboard_keys():
    from bt_linebot.agent import blackboard_keys as keys

    for tag, cls in REGISTRY.items():
        unknown = [k for k in (*cls.READS, *cls.WRITES) if k not in keys.ALL_KEYS]
        assert unknown == [], tag
