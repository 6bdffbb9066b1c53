"""The quiet composites' direct tick does what py_trees' generator tick does, step for step.

Random trees of selectors, sequences (with and without memory), parallels (each policy) and a
decorator, over scripted leaves of both kinds (a plain py_trees behaviour, ticked through its
generator, and a ``LinebotBehaviour``, ticked directly), are built twice from one seed: once with
py_trees' own composites ticked by ``tick()``, once quietened and ticked by ``tick_direct``. Every
tick must leave every node with the same status and current child, and the leaves must see the
same ``initialise`` / ``update`` / ``terminate`` calls in the same order.
"""

from __future__ import annotations

import random
from typing import Any

import py_trees
import pytest
from py_trees.common import ParallelPolicy, Status

from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.quiet_composites import QUIET, direct_tick, quieten

STATUSES = (Status.SUCCESS, Status.FAILURE, Status.RUNNING)


class Script:
    """What the leaves answer (per leaf, tick after tick) and the calls they saw."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)
        self.answers: dict[str, list[Status]] = {}
        self.calls: list[str] = []

    def answer(self, name: str) -> Status:
        queue = self.answers.setdefault(name, [])
        if not queue:
            queue.extend(self.rng.choice(STATUSES) for _ in range(64))
        return queue.pop(0)


class PlainLeaf(py_trees.behaviour.Behaviour):
    """A py_trees leaf (no direct tick): goes through its generator."""

    def __init__(self, name: str, script: Script) -> None:
        super().__init__(name=name)
        self.script = script

    def initialise(self) -> None:
        self.script.calls.append(f"init {self.name}")

    def update(self) -> Status:
        self.script.calls.append(f"update {self.name}")
        return self.script.answer(self.name)

    def terminate(self, new_status: Status) -> None:
        self.script.calls.append(f"terminate {self.name} {new_status.name}")


class LinebotLeaf(LinebotBehaviour):
    """A project leaf (direct tick)."""

    INPUT_PORTS: dict[str, Any] = {}

    def __init__(self, name: str, script: Script) -> None:
        self.script = script
        super().__init__(name=name)
        self._ports_loaded = True

    def initialise(self) -> None:
        self.script.calls.append(f"init {self.name}")

    def step(self) -> Status:
        self.script.calls.append(f"update {self.name}")
        return self.script.answer(self.name)

    def terminate(self, new_status: Status) -> None:
        self.script.calls.append(f"terminate {self.name} {new_status.name}")


def random_tree(seed: int, script: Script) -> py_trees.behaviour.Behaviour:
    """A random tree (the same for the same seed), built from py_trees' own composites."""
    rng = random.Random(seed)
    counter = iter(range(10_000))

    def node(depth: int) -> py_trees.behaviour.Behaviour:
        name = f"n{next(counter)}"
        if depth >= 3 or rng.random() < 0.35:
            return (PlainLeaf if rng.random() < 0.5 else LinebotLeaf)(name, script)
        children = [node(depth + 1) for _ in range(rng.randint(1, 4))]
        kind = rng.choice(("selector", "sequence", "parallel", "decorator"))
        if kind == "selector":
            return py_trees.composites.Selector(name=name, memory=rng.random() < 0.5, children=children)
        if kind == "sequence":
            return py_trees.composites.Sequence(name=name, memory=rng.random() < 0.5, children=children)
        if kind == "parallel":
            policy = rng.choice(
                (
                    ParallelPolicy.SuccessOnOne(),
                    ParallelPolicy.SuccessOnAll(synchronise=False),
                    ParallelPolicy.SuccessOnAll(synchronise=True),
                    ParallelPolicy.SuccessOnSelected(children=children[:1], synchronise=rng.random() < 0.5),
                )
            )
            return py_trees.composites.Parallel(name=name, policy=policy, children=children)
        return py_trees.decorators.Inverter(name=name, child=children[0])

    return py_trees.composites.Selector(name="root", memory=False, children=[node(0) for _ in range(3)])


def state(root: py_trees.behaviour.Behaviour) -> list[tuple[str, str, str | None]]:
    """Every node's name, status and current child (composites)."""
    return [
        (n.name, n.status.name, getattr(getattr(n, "current_child", None), "name", None))
        for n in root.iterate()
    ]


@pytest.mark.parametrize("seed", range(40))
def test_direct_tick_is_the_generator_tick(seed: int) -> None:
    stock_script, quiet_script = Script(seed), Script(seed)
    stock = random_tree(seed, stock_script)
    quiet = random_tree(seed, quiet_script)
    quieten(quiet)
    assert any(type(n) in QUIET.values() for n in quiet.iterate())
    tick = direct_tick(quiet)
    for number in range(60):
        for _ in stock.tick():
            pass
        status = tick()
        assert status is quiet.status
        assert state(quiet) == state(stock), f"tick {number}"
        assert quiet_script.calls == stock_script.calls, f"tick {number}"
        if number % 17 == 16:  # a halt from outside, as the agent's reset does
            stock.stop(Status.INVALID)
            quiet.stop(Status.INVALID)
            assert state(quiet) == state(stock)
            assert quiet_script.calls == stock_script.calls


def test_a_child_added_later_is_ticked() -> None:
    script = Script(0)
    root = py_trees.composites.Sequence(name="root", memory=False, children=[LinebotLeaf("a", script)])
    quieten(root)
    script.answers["a"] = [Status.SUCCESS] * 2
    script.answers["b"] = [Status.RUNNING] * 2
    assert root.tick_direct() is Status.SUCCESS
    root.add_child(PlainLeaf("b", script))
    assert root.tick_direct() is Status.RUNNING
    assert script.calls[-2:] == ["init b", "update b"]
