"""Pictures drawn after a run from its recorded trace (record, then draw): never in the step loop.

Modules (import the one you need; matplotlib is loaded only by the plotting ones):

- :mod:`bt_linebot.render.tree`: a behaviour tree as text (py_trees' unicode/ascii trees) or a graph
  (py_trees' DOT, laid out by the Graphviz that the pygraphviz wheel bundles), with ports and statuses.
- :mod:`bt_linebot.render.ports`: what each port of a loaded node is wired to.
- :mod:`bt_linebot.render.snapshots`: :class:`~bt_linebot.render.snapshots.SnapshotRecorder`, the tree's
  state each time the active branch changes during a run, written as text, SVG and an index.
- :mod:`bt_linebot.render.track`: the compiled world to scale (``bt-linebot plot``).
- :mod:`bt_linebot.render.run_plot`: the robot's path coloured by behaviour, events, verdict.
- :mod:`bt_linebot.render.animation`: the run as a GIF (or MP4 through ffmpeg), by blitting.
- :mod:`bt_linebot.render.gif`: the streaming GIF writer the animation uses.
- :mod:`bt_linebot.render.replay`: the run as one self-contained HTML page (``run --html``): track,
  robot and the tree's statuses on one timeline; recorded during the run only when asked for.
- :mod:`bt_linebot.render.figure`, :mod:`~bt_linebot.render.palette`, :mod:`~bt_linebot.render.output`:
  headless figures, behaviour colours, and checks of output paths before any work is done.
"""
