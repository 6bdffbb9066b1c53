"""One judged run: the simulator, an agent and the referee in a loop, recorded in a trace.

Each control step the agent answers the latest observation with two motor commands, the trace
records the step, the simulator applies the commands for one period, and the referee judges the
new ground-truth state. The loop ends when the referee says the run is over (goal complete, a final
failure, or the time limit).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from bt_linebot.agent.protocol import Agent
from bt_linebot.referee.criteria import Criterion, verdict
from bt_linebot.referee.referee import Referee
from bt_linebot.scenario.world import World
from bt_linebot.sim.simulation import Simulation
from bt_linebot.sim.trace import Trace

ProgressCallback = Callable[[float, float], None]
"""Called as ``progress(sim_time, time_limit)`` about once per simulated second."""

PROGRESS_EVERY = 100
"""Control steps between progress callbacks."""

SETTLE_AFTER_GOAL = 0.3
"""Sim seconds the agent keeps driving, unjudged and unrecorded, after the goal is complete.

The referee counts a lap when the robot's centre is within reach of the start line, a few
centimetres before the agent's sensors have crossed all of the bar; like a robot rolling on past a
judge's line, the agent gets this short settle time so that its own belief (its lap count) is read
after it has seen what the referee saw. The verdict, the metrics and the trace end with the goal.
"""


@dataclass
class RunResult:
    """Everything a run produced.

    Attributes:
        scenario: The scenario's name.
        source: The scenario file.
        seed: The seed the run used.
        passed: The verdict: every criterion passed.
        criteria: The referee's records.
        metrics: The referee's measurements (sim_time, laps, lap_times, distance, collisions, ...).
        belief: What the agent believes about its run (``agent.belief()`` at the end).
        trace: The per-step record.
        events: Every criterion's events in time order, tagged with the criterion's name.
        faults: The referee's view of the faults: each as the scenario states it (``to_dict`` of
            :class:`~bt_linebot.scenario.faults.Fault`) with the intervals it acted in the run.
    """

    scenario: str
    source: str
    seed: int
    passed: bool
    criteria: list[Criterion]
    metrics: dict[str, object]
    belief: dict[str, object]
    trace: Trace
    events: list[dict[str, object]]
    faults: list[dict[str, object]] = field(default_factory=list)

    def to_dict(self) -> dict[str, object]:
        """The JSON report of SPEC section 2.

        The trace itself is arrays, not a report: only its length and digest are included (equal
        digests mean bit-identical runs, across machines and processes).
        """
        return {
            "scenario": self.scenario,
            "source": self.source,
            "seed": self.seed,
            "passed": self.passed,
            "criteria": [c.to_dict() for c in self.criteria],
            "metrics": self.metrics,
            "agent_belief": self.belief,
            "events": self.events,
            "faults": self.faults,
            "steps": len(self.trace),
            "trace_digest": self.trace.digest(),
        }


class Episode:
    """A run being played: owns the simulation, the referee and the trace.

    Args:
        world: The compiled scenario.
        agent: The driver; it sees only observations.
        seed: The run's seed; None uses the scenario's.
    """

    def __init__(self, world: World, agent: Agent, seed: int | None = None) -> None:
        self.world = world
        self.agent = agent
        # The mission comes from the world unless the agent was given one (BehaviourTreeAgent).
        adopt = getattr(agent, "adopt_challenge", None)
        if adopt is not None:
            adopt(world)
        self.sim = Simulation(world, seed)
        self.seed = self.sim.seed
        self.referee = Referee(world)
        steps = math.ceil(world.challenge.time_limit / world.robot.control_period) + 1
        self.trace = Trace(capacity=min(steps, 1 << 16))
        self.trace.faults = world.faults

    def run(self, progress: ProgressCallback | None = None) -> RunResult:
        """Play the run to its end and return the result."""
        sim = self.sim
        referee = self.referee
        agent = self.agent
        trace = self.trace
        append = trace.append
        time_limit = float(self.world.challenge.time_limit)
        agent.reset(self.world.robot)
        observation = sim.reset()
        steps = 0
        # The pose the referee judged after one step is the pose the trace records before the next:
        # build it once a step.
        pose = sim.pose
        while not referee.done:
            left, right = agent.act(observation)
            append(
                observation.time,
                pose[0],
                pose[1],
                pose[2],
                left,
                right,
                observation.line,
                observation.ranges,
                agent.label,
            )
            observation = sim.step(left, right)
            pose = sim.pose
            referee.update(sim.time, pose, sim.speed, sim.contacts)
            steps += 1
            if progress is not None and steps % PROGRESS_EVERY == 0:
                progress(sim.time, time_limit)
        trace.flush()
        if progress is not None:
            progress(sim.time, time_limit)
        if referee.end_reason == "goal complete":
            for _ in range(round(SETTLE_AFTER_GOAL / self.world.robot.control_period)):
                observation = sim.step(*agent.act(observation))
        criteria = referee.criteria()
        return RunResult(
            scenario=self.world.name,
            source=str(self.world.source),
            seed=self.seed,
            passed=verdict(criteria),
            criteria=criteria,
            metrics=referee.metrics(),
            belief=dict(agent.belief()),
            trace=trace,
            events=referee.events(),
            faults=[
                {**f.to_dict(), "active": span["active"]}
                for f, span in zip(trace.faults, trace.fault_spans())
            ],
        )


def run_episode(
    world: World, agent: Agent, seed: int | None = None, *, progress: ProgressCallback | None = None
) -> RunResult:
    """Run *agent* on *world* once, judged by the referee.

    Args:
        world: The compiled scenario.
        agent: The driver.
        seed: The run's seed; None uses ``world.seed``.
        progress: Optional callback, about once per simulated second.

    Returns:
        The verdict, the criteria, the metrics, the agent's belief and the trace.
    """
    return Episode(world, agent, seed).run(progress=progress)
