"""What ``bt-linebot run`` writes besides its verdict, and the notes saying so.

Every target is checked before the run (a typo must not cost a whole run, and no output may name
an input), the recorders are attached to the agent before it starts, and the pictures are drawn
from the finished run's trace (record, then draw). The JSON and JUnit reports are written by the
pipeline's ``report`` step (:mod:`bt_linebot.cli.run`).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bt_linebot.cli.agent_options import check_btlog
from bt_linebot.cli.run_options import parse_gif_width
from bt_linebot.errors import InputError
from bt_linebot.render.output import atomic_output, check_output_file

if TYPE_CHECKING:
    from bt_linebot.agent.protocol import Agent
    from bt_linebot.runner import RunResult
    from bt_linebot.scenario import World


def check_outputs(args: argparse.Namespace) -> dict[str, Path | None]:
    """Check every output path before the run (a typo must not cost a whole run)."""
    outputs: dict[str, Path | None] = {"json": None, "junit": None}
    if args.json is not None and args.json != "-":
        outputs["json"] = check_output_file(args.json, option="--json")
    if args.junit is not None:
        outputs["junit"] = check_output_file(args.junit, option="--junit")
    outputs.update(check_picture_outputs(args))
    outputs["btlog"] = check_btlog(getattr(args, "btlog", None))
    return outputs


def check_picture_outputs(args: argparse.Namespace) -> dict[str, Path | None]:
    """Check the ``--plot``, ``--gif`` and ``--snapshots`` targets.

    The snapshot directory is only checked here (see :func:`check_snapshot_dir`); it is created by
    :func:`make_snapshot_dir` once every input is valid, so a refused run leaves nothing behind.
    """
    outputs: dict[str, Path | None] = {"plot": None, "gif": None, "snapshots": None}
    plot, gif, snapshots = (getattr(args, name, None) for name in ("plot", "gif", "snapshots"))
    if plot is not None:
        outputs["plot"] = check_output_file(plot, (".png", ".svg", ".pdf"), option="--plot")
    if gif is not None:
        from bt_linebot.render.animation import check_animation_target

        outputs["gif"] = check_animation_target(gif, option="--gif")
    width = getattr(args, "gif_width", None)
    if width is not None and gif is None:
        raise InputError.single(
            "--gif-width", 0, 0, "sets the width of the --gif animation: give --gif FILE too"
        )
    args.gif_width = parse_gif_width(width)
    if getattr(args, "snapshots_max", 1) < 1:
        raise InputError.single("--snapshots-max", 0, 0, f"must be 1 or more, got {args.snapshots_max}")
    if snapshots is not None:
        outputs["snapshots"] = check_snapshot_dir(snapshots)
    if getattr(args, "html", None) is not None:
        from bt_linebot.render.replay import check_replay_target

        outputs["html"] = check_replay_target(args.html)
    return outputs


def check_snapshot_dir(path: str, option: str = "--snapshots") -> Path:
    """Check, without creating anything, that ``--snapshots DIR`` (or *option*) can be used as a directory.

    It must be an existing writable directory, or not exist and have a nearest existing ancestor
    that is a writable directory (``mkdir -p`` will then succeed).
    """
    from bt_linebot.render.output import output_error

    if not path.strip():
        raise output_error(repr(path), f"{option}: the directory name is empty")
    if "\0" in path:  # only from Python callers: a command line cannot carry a NUL byte
        raise output_error(path.replace("\0", "\\0"), f"{option}: the directory name contains a NUL byte")
    target = Path(path)
    ancestor = target
    try:
        while not ancestor.exists():
            if ancestor.parent == ancestor:
                break
            ancestor = ancestor.parent
    except OSError as error:  # e.g. a component longer than the file system allows
        raise output_error(target, f"{option}: cannot create directory: {error.strerror or error}") from None
    if ancestor == target:
        if not target.is_dir():
            raise output_error(target, f"{option}: exists and is not a directory")
        if not os.access(target, os.W_OK | os.X_OK):
            raise output_error(target, f"{option}: directory is not writable")
    elif not ancestor.is_dir():
        raise output_error(target, f"{option}: cannot create directory: {ancestor} is not a directory")
    elif not os.access(ancestor, os.W_OK | os.X_OK):
        raise output_error(target, f"{option}: cannot create directory: {ancestor} is not writable")
    return target


def guard_outputs(args: argparse.Namespace, world: World, tree_path: Path) -> None:
    """Refuse an output naming an input of the run or another output (:mod:`bt_linebot.cli.outputs`)."""
    from bt_linebot.cli.outputs import OutputPlan, snapshot_file

    plan = OutputPlan()
    for option in ("json", "junit", "plot", "gif", "html", "btlog"):
        plan.output(f"--{option}", getattr(args, option, None))
    plan.output_dir("--snapshots", getattr(args, "snapshots", None), owns=snapshot_file)
    plan.scenario_inputs(world)
    plan.input(tree_path, "the behaviour tree")
    for node_file in getattr(args, "nodes", None) or []:
        plan.input(node_file, "a node file (--nodes)")
    plan.check()


def make_snapshot_dir(directory: Path | None) -> None:
    """Create the ``--snapshots`` directory (checked earlier), right before the run."""
    if directory is not None:
        from bt_linebot.render.output import check_output_dir

        check_output_dir(directory, option="--snapshots")


def attach_snapshots(agent: Agent, directory: Path | None, limit: int) -> Any:
    """Start recording tree snapshots on the agent's tree (None when ``--snapshots`` is not given)."""
    if directory is None:
        return None
    tree = getattr(agent, "tree", None)
    if tree is None:
        raise InputError.single("--snapshots", 0, 0, "needs a behaviour-tree agent (this agent has no tree)")
    import py_trees

    from bt_linebot.agent import blackboard_keys as keys
    from bt_linebot.render.snapshots import SnapshotRecorder

    # The tick's sim time is the observation the agent put on the blackboard just before ticking.
    return SnapshotRecorder(
        tree, clock=lambda: py_trees.blackboard.Blackboard.get(keys.OBSERVATION).time, max_snapshots=limit
    )


def draw_pictures(
    world: World, result: RunResult, args: argparse.Namespace, outputs: dict[str, Path | None], recorder: Any
) -> None:
    """Draw what was asked for, from the finished run (nothing is drawn during it)."""
    plot_path = outputs.get("plot")
    if plot_path is not None:
        from bt_linebot.render.run_plot import plot_result

        with atomic_output(plot_path) as temporary:
            plot_result(world, result, temporary)
        note(args, f"wrote {plot_path}")
    gif_path = outputs.get("gif")
    if gif_path is not None:
        from bt_linebot.render.animation import animate_run

        with atomic_output(gif_path) as temporary:
            info = animate_run(world, result.trace, temporary, width_px=getattr(args, "gif_width", None))
        note(args, f"wrote {gif_path} ({info.frames} frames, {info.speedup:.1f}x real time)")
    snap_dir = outputs.get("snapshots")
    if recorder is not None and snap_dir is not None:
        recorder.detach()
        rows = recorder.write(snap_dir)
        dropped = f"; {recorder.dropped} later changes not kept (--snapshots-max)" if recorder.dropped else ""
        note(args, f"wrote {len(rows)} snapshots to {snap_dir}{dropped}")


def attach_replay(agent: Agent, path: Path | None) -> Any:
    """Start recording for the ``--html`` replay (None, and nothing recorded or imported, without it)."""
    if path is None:
        return None
    from bt_linebot.render.replay import Replay

    return Replay(agent, path)


def note(args: argparse.Namespace, message: str) -> None:
    """A note on stderr, unless ``--quiet``."""
    if not args.quiet:
        print(message, file=sys.stderr)
