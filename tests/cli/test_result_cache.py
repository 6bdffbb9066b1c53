"""``bt-linebot tree`` in text forms gives back an earlier identical answer, and never a stale one.

Each check runs the command in a fresh process (the cache is only consulted there) with its own
cache directory, and asks the child process whether it imported py_trees: a remembered answer
does not, a worked-out one does.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from bt_linebot.cli import result_cache
from bt_linebot.cli.result_cache import ResultCache

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"

# Runs the command like the console script, then says on stderr whether py_trees was imported.
_CHILD = (
    "import sys\n"
    "from bt_linebot.cli import main\n"
    "status = main(sys.argv[1:])\n"
    "sys.stdout.flush()\n"
    "print('PY_TREES' if 'py_trees' in sys.modules else 'NO_PY_TREES', file=sys.stderr)\n"
    "sys.exit(status)\n"
)


def tree_command(*words: str, cache: Path | str, cwd: Path) -> tuple[int, str, str, bool]:
    """(status, stdout, stderr without the marker line, whether py_trees was imported)."""
    env = {**os.environ, result_cache.ENV_DIR: str(cache)}
    done = subprocess.run([sys.executable, "-c", _CHILD, "tree", *words], capture_output=True, text=True,
                          cwd=cwd, env=env, check=False)
    err_lines = done.stderr.splitlines(keepends=True)
    marker = err_lines.pop().strip()
    assert marker in ("PY_TREES", "NO_PY_TREES"), done.stderr
    return done.returncode, done.stdout, "".join(err_lines), marker == "PY_TREES"


def test_the_second_identical_run_is_answered_from_the_cache(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    first = tree_command(str(SEED_TREE), "--format", "unicode", cache=cache, cwd=tmp_path)
    second = tree_command(str(SEED_TREE), "--format", "unicode", cache=cache, cwd=tmp_path)
    assert first[0] == second[0] == 0
    assert first[3] and not second[3]  # worked out, then remembered
    assert second[1] == first[1] and second[2] == first[2]
    assert "[o] drive" in second[1]
    off = tree_command(str(SEED_TREE), "--format", "unicode", cache="", cwd=tmp_path)
    assert off[3] and off[1] == first[1]  # an empty directory name turns the cache off


def test_a_changed_tree_file_is_worked_out_again(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    tree = tmp_path / "tree.xml"
    tree.write_text(SEED_TREE.read_text(encoding="utf-8"), encoding="utf-8")
    tree_command("tree.xml", "--format", "ascii", cache=cache, cwd=tmp_path)
    tree.write_text(SEED_TREE.read_text(encoding="utf-8").replace('kp="19" base_speed="60"/>',
                                                                  'kp="21" base_speed="60"/>'), encoding="utf-8")
    status, out, _, imported = tree_command("tree.xml", "--format", "ascii", cache=cache, cwd=tmp_path)
    assert status == 0 and imported
    assert "kp = 21" in out


def test_warnings_are_given_again_and_errors_are_never_remembered(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    tree = tmp_path / "fraction.xml"
    tree.write_text(SEED_TREE.read_text(encoding="utf-8").replace('kp="19" base_speed="60"/>',
                                                                  'kp="19" base_speed="0.6"/>'), encoding="utf-8")
    first = tree_command("fraction.xml", cache=cache, cwd=tmp_path)
    second = tree_command("fraction.xml", cache=cache, cwd=tmp_path)
    assert "warning: base_speed=\"0.6\" is a motor command" in first[2]
    assert not second[3] and second[1:3] == first[1:3]

    broken = tmp_path / "broken.xml"
    broken.write_text("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><FollowLine kp=\"x\"/></BehaviorTree></root>",
                      encoding="utf-8")
    for _ in range(2):
        status, out, err, imported = tree_command("broken.xml", cache=cache, cwd=tmp_path)
        assert status == 2 and out == "" and imported
        assert err.startswith("broken.xml:1:") and "error:" in err


def test_own_nodes_are_never_answered_from_the_cache(tmp_path: Path) -> None:
    nodes = tmp_path / "my_nodes.py"
    nodes.write_text(
        "from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status\n\n"
        "class Idle(LinebotBehaviour):\n"
        "    INPUT_PORTS = {}\n\n"
        "    def step(self):\n"
        "        return Status.SUCCESS\n",
        encoding="utf-8",
    )
    tree = tmp_path / "idle.xml"
    tree.write_text("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Idle name=\"idle\"/></BehaviorTree></root>",
                    encoding="utf-8")
    cache = tmp_path / "cache"
    for _ in range(2):
        status, out, _, imported = tree_command("idle.xml", "--nodes", "my_nodes.py", cache=cache, cwd=tmp_path)
        assert status == 0 and imported and "--> idle" in out
    assert not cache.exists()


def test_an_unwritable_cache_changes_nothing(tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-directory"
    blocker.write_text("", encoding="utf-8")
    for _ in range(2):
        status, out, _, imported = tree_command(str(SEED_TREE), cache=blocker / "cache", cwd=tmp_path)
        assert status == 0 and imported and "[o] drive" in out


def test_the_code_fingerprint_sees_a_changed_module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    module = package / "sub" / "node.py"
    module.write_text("A = 1\n", encoding="utf-8")
    monkeypatch.setattr(result_cache, "_PACKAGE", package)
    before = result_cache.code_fingerprint()
    module.write_text("A = 22\n", encoding="utf-8")  # another size (and mtime)
    assert result_cache.code_fingerprint() != before
    (package / "sub" / "other.py").write_text("", encoding="utf-8")
    assert str(package / "sub" / "other.py") in result_cache.code_fingerprint()


def test_the_cache_is_not_used_once_py_trees_is_imported(tmp_path: Path) -> None:
    assert "py_trees" in sys.modules  # the test process has it (conftest)
    assert ResultCache.for_command(["tree", str(SEED_TREE), "unicode"], str(SEED_TREE)) is None


def test_an_answer_for_other_inputs_is_not_given(tmp_path: Path) -> None:
    tree = tmp_path / "t.xml"
    tree.write_text("one", encoding="utf-8")
    cache = ResultCache(["tree", "t.xml", "unicode"], str(tree), tmp_path / "cache")
    inputs = cache.inputs()
    cache.store("drawn\n", "", inputs)
    assert cache.lookup(cache.inputs()) == ("drawn\n", "")
    tree.write_text("two", encoding="utf-8")
    assert cache.lookup(cache.inputs()) is None
    cache.store("stale\n", "", inputs)  # worked out from the old file: not kept
    tree.write_text("one", encoding="utf-8")
    assert cache.lookup(cache.inputs()) == ("drawn\n", "")


def test_nodes_from_an_installed_package_are_never_answered_from_the_cache(tmp_path: Path) -> None:
    site = tmp_path / "site"
    (site / "idle_pkg").mkdir(parents=True)
    (site / "idle_pkg" / "__init__.py").write_text("", encoding="utf-8")
    (site / "idle_pkg" / "nodes.py").write_text(
        "from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status\n\n"
        "class Idle(LinebotBehaviour):\n"
        "    INPUT_PORTS = {}\n\n"
        "    def step(self):\n"
        "        return Status.SUCCESS\n",
        encoding="utf-8",
    )
    info = site / "idle_pkg-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: idle-pkg\nVersion: 1.0\n", encoding="utf-8")
    (info / "entry_points.txt").write_text("[bt_linebot.nodes]\nidle = idle_pkg.nodes\n", encoding="utf-8")
    tree = tmp_path / "idle.xml"
    tree.write_text("<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Idle name=\"idle\"/></BehaviorTree></root>",
                    encoding="utf-8")
    cache = tmp_path / "cache"
    env = {**os.environ, result_cache.ENV_DIR: str(cache),
           "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    for _ in range(2):
        done = subprocess.run([sys.executable, "-c", _CHILD, "tree", "idle.xml"], capture_output=True, text=True,
                              cwd=tmp_path, env=env, check=False)
        assert done.returncode == 0, done.stderr
        assert "--> idle" in done.stdout and done.stderr.splitlines()[-1] == "PY_TREES"
    assert not cache.exists() or not any(cache.iterdir())
