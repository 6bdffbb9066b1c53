"""Regenerate the snapshot story of docs/visuals.md from a real run, so the page cannot drift.

The table of section 3 (the first trip round the box in challenge 2, snapshot by snapshot) and the
sentence about the flicker after it are written from the snapshots of ``bt-linebot run
scenarios/challenge2.yaml --snapshots DIR``, between the markers ``<!-- snapshot-story:begin -->``
and ``<!-- snapshot-story:end -->``. ``tests/test_docs.py`` fails when the page and the code differ.

Usage (from the repository root)::

    python docs/update_visuals.py            # rewrite docs/visuals.md
    python docs/update_visuals.py --check    # exit 1 if it is out of date
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PAGE = REPO / "docs" / "visuals.md"
SCENARIO = REPO / "scenarios" / "challenge2.yaml"
BEGIN, END = "<!-- snapshot-story:begin -->", "<!-- snapshot-story:end -->"

#: What a reader should know about a leaf the first time it appears in the table.
NOTES = {
    "approach": "approach (the box is close: confirming)",
    "apply motors": "apply motors (for one tick no leaf is running)",
}


def snapshot_rows() -> list[dict[str, object]]:
    """The index rows of the challenge 2 run's snapshots, recorded as ``run --snapshots`` does."""
    from bt_linebot.cli.run import attach_snapshots, make_agent, resolve_tree
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world

    world = load_world(SCENARIO)
    agent = make_agent(world, resolve_tree(None, world))
    recorder = attach_snapshots(agent, Path("unused"), 200)
    run_episode(world, agent)
    recorder.detach()
    with tempfile.TemporaryDirectory() as folder:
        return recorder.write(Path(folder), svg=False, png=False)


def story(rows: list[dict[str, object]]) -> str:
    """The markdown between the markers: the first trip round the box, then the first flicker."""
    leaves = [str(r["active_leaf"]) for r in rows]
    first = leaves.index("approach")
    rejoin = leaves.index("rejoin the line", first)
    back = leaves.index("follow line", rejoin)
    lines = ["| index | time (s) | active leaf |", "|---:|---:|---|"]
    for row in rows[first - 1 : back + 1]:
        leaf = str(row["active_leaf"])
        lines.append(f"| {row['index']} | {float(row['time']):.2f} | {NOTES.get(leaf, leaf)} |")
    flicker = next(
        k
        for k in range(back + 1, len(rows) - 2)
        if leaves[k : k + 3] == ["approach", "follow line", "approach"]
    )
    lines += [
        "",
        "(`active_path` in the file gives the whole branch.) Short flickers show up too: on the second lap",
        (
            "`approach` and `follow line` alternate for a few ticks at "
            f"{float(rows[flicker]['time']):.2f} s, the confirmation of a close"
        ),
        "reading (`confirm_time = 0.03`) doing its job.",
    ]
    return "\n".join(lines)


def rewritten(page: str, body: str) -> str:
    """*page* with the text between the markers replaced by *body*."""
    head, rest = page.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{body}\n{END}{tail}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if docs/visuals.md is out of date")
    args = parser.parse_args(argv)
    page = PAGE.read_text(encoding="utf-8")
    wanted = rewritten(page, story(snapshot_rows()))
    if args.check:
        if wanted != page:
            print("docs/visuals.md is out of date: run python docs/update_visuals.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(wanted, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
