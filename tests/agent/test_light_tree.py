"""The light path of ``bt-linebot tree --format unicode``: the same answers as building the tree.

The text picture is drawn from the file checked against the node models
(:mod:`bt_linebot.agent.node_models`) instead of from the built tree. For every tree of the test
corpus (``data/tree_corpus.jsonl``: every tree text the loader, warning, rendering and behaviour
tests give the loader, good and bad) and every tree file of the repository, both paths must give
the same diagnostics, or the same picture (unicode and ascii) and the same warnings.
"""

from __future__ import annotations

import importlib.metadata
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from bt_linebot.agent import port_checks
from bt_linebot.agent.behaviours import REGISTRY
from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.node_models import DATA, builtin_models, from_json, models_of_classes, to_json
from bt_linebot.agent.node_packages import may_register_nodes
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.agent.tree_warnings import outline_warnings, tree_warnings
from bt_linebot.errors import TreeError
from bt_linebot.render.outline import outline_of_tree, outline_text
from bt_linebot.render.tree import render_tree

REPO = Path(__file__).resolve().parents[2]
CORPUS = [json.loads(line) for line in (Path(__file__).parent / "data" / "tree_corpus.jsonl").open()]
FILES = sorted({*REPO.glob("trees/*.xml"), *REPO.glob("tests/**/*.xml"), *REPO.glob("docs/**/*.xml")})


def answers(path: Path, text: str | bytes, source: str, inputs: Any, light: bool) -> list[str]:
    """Diagnostics, or the unicode and ascii pictures and the warnings, by one path."""
    registry = builtin_models() if light else None
    try:
        tree = TreeFile.from_string(text, source, registry)  # type: ignore[arg-type]  # bytes are read too
        if light:
            outline = outline_of_tree(tree, tree.check(inputs))
            pictures = [outline_text(outline), outline_text(outline, ascii_only=True)]
            cautions = outline_warnings(path, outline)
        else:
            root = tree.build(inputs)
            pictures = [render_tree(root, "unicode").decode(), render_tree(root, "ascii").decode()]
            cautions = tree_warnings(path, root)
    except TreeError as error:
        return ["error", *(d.format() for d in error.diagnostics)]
    return ["ok", *pictures, *(c.format() for c in cautions)]


def both(path: Path, text: str | bytes, source: str, inputs: Any = None) -> tuple[list[str], list[str]]:
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    return answers(path, text, source, inputs, light=False), answers(path, text, source, inputs, light=True)


@pytest.mark.parametrize("record", CORPUS, ids=[f"{k}-{r['source']}" for k, r in enumerate(CORPUS)])
def test_the_light_path_answers_as_the_built_tree(record: dict[str, Any], tmp_path: Path) -> None:
    text = record["text"].encode("latin-1") if record.get("bytes") else record["text"]
    full, light = both(tmp_path / "t.xml", text, record["source"], record.get("inputs"))
    assert light == full


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(REPO)))
def test_the_light_path_draws_every_tree_file_as_the_built_tree(path: Path, tmp_path: Path) -> None:
    full, light = both(tmp_path / path.name, path.read_bytes(), str(path))
    assert light == full


def test_the_corpus_holds_good_and_bad_trees(tmp_path: Path) -> None:
    outcomes = [answers(tmp_path / "t.xml", r["text"], r["source"], None, light=True)[0] for r in CORPUS]
    assert outcomes.count("ok") >= 100 and outcomes.count("error") >= 50


def test_the_cli_draws_a_tree_without_py_trees_or_the_nodes() -> None:
    code = (
        "import sys\nfrom bt_linebot.cli import main\n"
        f"status = main(['tree', {str(REPO / 'trees' / 'seed_agent.xml')!r}, '--format', 'unicode'])\n"
        "heavy = sorted(m for m in sys.modules if m.split('.')[0] in ('py_trees', 'numpy', 'pydantic', "
        "'shapely', 'importlib.metadata') or m.startswith(('bt_linebot.agent.behaviours', 'dataclasses')))\n"
        "print(status, heavy, file=sys.stderr)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stderr.splitlines()[-1] == "0 []"
    assert "-->" in done.stdout


# ------------------------------------------------------------------------------- the models are current
def test_the_node_models_file_matches_the_classes() -> None:
    # After changing a node's ports or checks: python -m bt_linebot.agent.node_models
    assert DATA.read_text(encoding="utf-8") == to_json(models_of_classes())
    assert to_json(from_json(DATA.read_text(encoding="utf-8"))) == DATA.read_text(encoding="utf-8")


@pytest.mark.parametrize("tag", sorted(REGISTRY))
def test_each_node_declares_its_checks_where_the_models_see_them(tag: str) -> None:
    cls = REGISTRY[tag]
    assert cls.check_ports.__func__ is LinebotBehaviour.check_ports.__func__  # type: ignore[attr-defined]
    for check in cls.PORT_CHECKS:
        assert getattr(port_checks, check.__name__) is check
    assert builtin_models()[tag].__class__.__name__ == "NodeModel" and tag == cls.__name__


# ------------------------------------------------------------------------------- installed node packages
def _dist(folder: Path, name: str, points: str) -> None:
    info = folder / f"{name}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(points)


def test_installed_node_packages_are_found_as_importlib_metadata_finds_them(tmp_path: Path) -> None:
    def metadata(path: list[str]) -> bool:
        found = importlib.metadata.distributions(path=path)
        return any(ep.group == "bt_linebot.nodes" for d in found for ep in d.entry_points)

    assert may_register_nodes() == bool(importlib.metadata.entry_points(group="bt_linebot.nodes"))
    _dist(tmp_path / "other", "other", "[console_scripts]\nx = y:z\n")
    _dist(tmp_path / "nodes", "nodes", "[console_scripts]\nx = y:z\n\n[bt_linebot.nodes]\nmine = my.nodes\n")
    for folder, expected in (("other", False), ("nodes", True)):
        path = [str(tmp_path / folder)]
        assert may_register_nodes(path=path) == metadata(path) == expected
