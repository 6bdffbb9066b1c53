"""A learned (or any Python) controller as a leaf: observation in, two motor commands out."""

from __future__ import annotations

import importlib
import importlib.util
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent import port_checks
from bt_linebot.agent.behaviours.base import FAILURE, RUNNING, LinebotBehaviour, PortInformation, Status
from bt_linebot.agent.learned import ObservationArrays

PolicyFunction = Callable[[dict[str, Any]], Any]


class Policy(LinebotBehaviour):
    """Drive with a Python callable, e.g. a policy learned in the Gymnasium environment.

    The callable named by ``callable`` (``package.module:function``, or ``path/to/file.py:function``
    relative to the working directory) gets the observation in the environment's array form
    (:mod:`bt_linebot.agent.learned`: ``line``, ``ranges``, ``encoders`` of the last period,
    ``time``) and returns the two motor commands ``(left, right)``, or None when it has no answer
    (the node then FAILS, so a fallback can take over — the same contract as ``FollowLine``).
    The tree around it can keep counting laps and handling obstacles.

    Returns RUNNING while the callable drives, FAILURE when it returns None.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "callable": PortInformation(
            data_type=str,
            required=True,
            description="The controller, as module:function or file.py:function.",
        ),
    }
    OUTPUT_PORTS: dict[str, PortInformation] = {}
    READS = (keys.OBSERVATION,)
    WRITES = (keys.COMMAND,)
    PORT_CHECKS = (port_checks.importable_callable,)

    def configure(self) -> None:
        """Import the callable once."""
        self._policy = load_callable(self.p.callable)

    def reset_state(self) -> None:
        """A new run: encoder counts are counted from its first observation."""
        self._arrays: ObservationArrays | None = None

    def step(self) -> Status:
        """Ask the callable for this period's commands."""
        observation = self.read(keys.OBSERVATION)
        if self._arrays is None:
            self._arrays = ObservationArrays(observation)
        answer = self._policy(self._arrays(observation))
        if answer is None:
            return FAILURE
        try:
            left, right = (float(v) for v in answer)
        except (TypeError, ValueError):
            raise ValueError(
                f"{self.name}: {self.p.callable} must return (left, right) or None, got {answer!r}"
            ) from None
        if not (math.isfinite(left) and math.isfinite(right)):
            raise ValueError(f"{self.name}: {self.p.callable} returned non-finite commands ({left}, {right})")
        self.write(keys.COMMAND, (left, right))
        return RUNNING


_loaded: dict[str, PolicyFunction] = {}


def load_callable(spec: str) -> PolicyFunction:
    """Resolve ``module:function`` or ``file.py:function`` to the function.

    Raises:
        ValueError: A malformed spec, a module or file that cannot be imported, or a name that is
            not there or not callable.
    """
    if spec in _loaded:
        return _loaded[spec]
    where, colon, name = spec.rpartition(":")
    if not colon or not where or not name:
        raise ValueError(f"expected module:function or file.py:function, got {spec!r}")
    if where.endswith(".py"):
        path = Path(where)
        if not path.is_file():
            raise ValueError(f"no such file {where!r} (relative paths are from the working directory)")
        module_name = f"_bt_linebot_policy_{len(_loaded)}_{path.stem}"
        module_spec = importlib.util.spec_from_file_location(module_name, path)
        if module_spec is None or module_spec.loader is None:
            raise ValueError(f"cannot import {where!r}")
        module = importlib.util.module_from_spec(module_spec)
        sys.modules[module_name] = module
        try:
            module_spec.loader.exec_module(module)
        except Exception as error:  # the user's file: any failure is a bad port value
            del sys.modules[module_name]
            raise ValueError(f"importing {where!r} failed: {type(error).__name__}: {error}") from None
    else:
        try:
            module = importlib.import_module(where)
        except Exception as error:  # noqa: BLE001 - ImportError or whatever the module raises
            raise ValueError(f"cannot import module {where!r}: {type(error).__name__}: {error}") from None
    function = getattr(module, name, None)
    if function is None:
        raise ValueError(f"{where!r} has no {name!r}")
    if not callable(function):
        raise ValueError(f"{where}:{name} is not callable")
    _loaded[spec] = function
    return function
