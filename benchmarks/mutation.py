"""Mutation testing of the behaviours (not part of CI): the share of mutants their tests kill.

mutmut (configured in ``[tool.mutmut]`` of pyproject.toml: mutants of ``bt_linebot/agent/behaviours/``,
tested by ``tests/behaviours/``) changes one operator, constant or call at a time and runs the tests
that cover it; a mutant the tests still pass ("survived") is a change to the code nobody would
notice. This script runs mutmut, then reads its summary (``mutmut export-cicd-stats``) and prints
the counts and the killed share of the mutants that were tested.

    pip install -e '.[mutation]'
    python benchmarks/mutation.py [--jobs N] [--report-only]

Then ``mutmut results`` lists the survivors and ``mutmut show NAME`` shows one; ``mutmut run NAME...``
re-tests just those (names may be globs), which is how to check that a new test kills its mutant.
A full run takes about an hour on two shared cores (1539 mutants before the health nodes landed).
Target (issue 13): at least 90 % killed.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
STATS = REPO / "mutants" / "mutmut-cicd-stats.json"
TARGET = 0.90


def main() -> int:
    """Run mutmut (unless --report-only) and report the killed share; exit 1 under the target."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="mutants tested in parallel (default 2)")
    parser.add_argument("--report-only", action="store_true", help="only report the last run's results")
    args = parser.parse_args()
    if not args.report_only:
        subprocess.run(["mutmut", "run", "--max-children", str(args.jobs)], cwd=REPO, check=False)
    subprocess.run(["mutmut", "export-cicd-stats"], cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    stats = json.loads(STATS.read_text(encoding="utf-8"))
    tested = stats["killed"] + stats["survived"] + stats["timeout"] + stats["suspicious"] + stats["no_tests"]
    killed = stats["killed"] + stats["timeout"]  # a mutant that hangs the tests is caught too
    for key in ("total", "killed", "survived", "no_tests", "timeout", "suspicious", "skipped", "segfault"):
        print(f"{key:<12}{stats[key]:>6}")
    share = killed / tested if tested else 0.0
    ok = share >= TARGET
    verdict = "met" if ok else "MISSED"
    print(f"killed {killed} of {tested} tested mutants: {share:.1%} (target >= {TARGET:.0%}): {verdict}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
