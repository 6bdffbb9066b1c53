"""Build hook: ship the repository's trees/*.xml inside the package (as bt_linebot/trees/).

Everything else is configured in pyproject.toml. The trees stay at the top of the repository, where
users and the docs name them (``trees/seed_agent.xml``); an installed bt-linebot finds its default
tree in the package instead (see ``bt_linebot.api.default_tree``).
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

TREES = Path(__file__).resolve().parent / "trees"


class BuildPyWithTrees(build_py):
    """setuptools' build_py, then the tree files copied into the built package."""

    def run(self) -> None:
        super().run()
        target = Path(self.build_lib) / "bt_linebot" / "trees"
        self.mkpath(str(target))
        for tree in sorted(TREES.glob("*.xml")):
            self.copy_file(str(tree), str(target / tree.name))


setup(cmdclass={"build_py": BuildPyWithTrees})
