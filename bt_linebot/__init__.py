"""bt-linebot: behaviour-tree agents for line-following robots.

The package is split the way the work flows:

* :mod:`bt_linebot.scenario` -- YAML challenge files compiled once to shapely geometry (a :class:`World`).
* :mod:`bt_linebot.robot` -- the Micro-Rato's constants and noise settings, in one place.
* :mod:`bt_linebot.sim` -- the headless kinematic simulator: motors, wheels, sensors, collisions.
* :mod:`bt_linebot.referee` -- judges a run from ground truth, criterion by criterion.
* :mod:`bt_linebot.agent` -- the behaviour-tree agent (py_trees), its nodes and the XML tree loader.
* :mod:`bt_linebot.render` -- pictures made after a run from its recorded trace.
* :mod:`bt_linebot.cli` -- the ``bt-linebot`` command.
"""

__version__ = "0.1.0"
