"""What BehaviorTree.CPP has and this project does not support, each with why.

Tags and attributes listed here get a located error that says so (never a silent skip); Groot2's
own bookkeeping attributes (:data:`METADATA`) change nothing in a tree and are accepted on any node.
"""

from __future__ import annotations

METADATA = frozenset({"_description", "_uid", "_fullpath"})
"""Attributes Groot2 and BT.CPP write on any node, which change nothing in the tree."""

UNSUPPORTED_ATTRIBUTES = frozenset(
    {
        "_skipIf",
        "_successIf",
        "_failureIf",
        "_while",
        "_onSuccess",
        "_onFailure",
        "_post",
        "_onHalted",
    }
)
"""BT.CPP's scripted pre- and post-conditions."""

_SCRIPTS = "this project has no script language (write a behaviour node in Python instead)"
UNSUPPORTED: dict[str, str] = {
    **{
        tag.lower(): f"<{tag}> is a BehaviorTree.CPP script node, which is not supported: {_SCRIPTS}"
        for tag in ("Script", "ScriptCondition", "Precondition")
    },
    **{
        tag.lower(): f"<{tag}> (BehaviorTree.CPP) is not supported: the blackboard here holds the robot's "
        "state, written only by behaviour nodes"
        for tag in ("SetBlackboard", "UnsetBlackboard")
    },
    **{
        tag.lower(): f"<{tag}> (BehaviorTree.CPP) is not supported: use a Fallback of behaviours that guard "
        "themselves"
        for tag in ("Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "IfThenElse", "WhileDoElse")
    },
    **{
        tag.lower(): f"<{tag}> (BehaviorTree.CPP) is not supported: every node here is synchronous; use "
        f"<{tag[5:]}>"
        for tag in ("AsyncSequence", "AsyncFallback")
    },
    **{
        tag.lower(): f"<{tag}> (BehaviorTree.CPP) is not supported: it needs a queue on the blackboard"
        for tag in ("LoopInt", "LoopDouble", "LoopString", "LoopBool")
    },
    **{
        tag.lower(): f"<{tag}> (BehaviorTree.CPP) is not supported: blackboard entries here are "
        "written every tick"
        for tag in ("SkipUnlessUpdated", "WaitValueUpdate", "WasEntryUpdated", "EntryUpdatedAction")
    },
    "sleep": "<Sleep> (BehaviorTree.CPP) waits on the wall clock, which is not supported: use "
    "<Delay delay_msec=...> around <AlwaysSuccess/>, which waits on the sim clock",
    "parallelall": '<ParallelAll> (BehaviorTree.CPP) is not supported: use <Parallel success_count="-1">',
    "runonce": '<RunOnce> (BehaviorTree.CPP) is not supported: use <OneShot policy="on_completion">',
    "eternalguard": "EternalGuard needs a Python callable, which an XML file cannot give",
    "foreach": "ForEach is not supported in tree files",
    "statustoblackboard": "StatusToBlackboard is not supported in tree files",
    "import": "<Import> is not supported: put every <BehaviorTree> in one file",
    "include": "<Include> is not supported: put every <BehaviorTree> in one file",
}
"""Tags (lower case) with a specific explanation of why they cannot be used."""
