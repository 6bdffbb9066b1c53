"""``sweep --fault 'YAML'``: a fault added to every run of a sweep, as a :class:`WorldModifier`."""

from __future__ import annotations

import math
from dataclasses import dataclass

from bt_linebot.scenario.faults import Fault, parse_fault, with_faults
from bt_linebot.scenario.world import World


@dataclass(frozen=True)
class InjectFault:
    """Add one compiled fault to the run's world (after the scenario's own faults).

    Its ``key`` (the run's identity for ``--resume``, the results file's ``modifiers``, the report's
    group) is the fault's label, with its time window when it has one:
    ``fault line_sensor[4] stuck 0`` or ``fault ranger[1] stuck min from 20 until 40``.
    """

    fault: Fault

    @property
    def key(self) -> str:
        window = ""
        if self.fault.start > 0:
            window += f" from {self.fault.start:g}"
        if not math.isinf(self.fault.end):
            window += f" until {self.fault.end:g}"
        return f"fault {self.fault.label}{window}"

    def apply(self, world: World) -> World:
        return with_faults(world, [self.fault])


def parse_fault_options(texts: list[str]) -> list[InjectFault]:
    """Every ``--fault`` option, validated like a scenario's ``faults:`` item.

    Raises:
        ScenarioError: Located problems (``--fault:LINE:COL: error: ...``), of every option at once.
    """
    from bt_linebot.errors import InputError, ScenarioError

    found: list[InjectFault] = []
    problems = []
    for text in texts:
        try:
            found.append(InjectFault(parse_fault(text, source="--fault")))
        except InputError as error:
            problems.extend(error.diagnostics)
    if problems:
        raise ScenarioError(problems)
    return found
