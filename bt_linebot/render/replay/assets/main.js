// main.js: one function draws every panel for a tick; set-up; and the read-only inspection hook.

function show(tick) {
  state.tick = clampTick(tick);
  drawWorld(state.tick);
  drawTree(state.tick);
  drawTimeline(state.tick);
  drawBlackboard(state.tick);
  drawEvents(state.tick);
}

function nodeSummary(index) {
  if (index < 0) return null;
  const node = TREE.nodes[index];
  return { index, name: node.name, short: node.short };
}

// For tests and curious users: what the page shows right now, read from what it drew (the canvas
// pose, the SVG's classes), never a way to change it.
window.replay = Object.freeze({
  version: DATA.format,
  state() {
    const shownLeaf = treeSvg.querySelector("g.node.active-leaf");
    return {
      tick: state.tick,
      time: RUN.t[state.tick],
      steps: RUN.steps,
      playing: state.playing,
      speed: state.speed,
      frames: drawn.frames,
      robot: { x: drawn.x, y: drawn.y, heading: drawn.heading, tick: drawn.tick },
      robotPx: [drawn.u, drawn.v],
      view: { xmin: WORLD.view[0], ymax: WORLD.view[3], scale: view.scale, ox: view.ox, oy: view.oy },
      label: RUN.labels[RUN.label[state.tick]] ?? null,
      activeNode: shownLeaf ? nodeSummary(Number(shownLeaf.dataset.node)) : null,
      statuses: treeNodes.map((node) => node.group.dataset.status),
      markers: markers.children.length,
    };
  },
});

function start() {
  document.getElementById("noscript-note").hidden = true;
  setupTree();
  setupMarkers();
  setupTimebar();
  setupControls();
  setupBlackboard();
  setupEvents();
  setupLegend();
  const resize = () => { resizeWorld(); drawStrip(); show(state.tick); };
  new ResizeObserver(resize).observe(canvas);
  resize();
}

start();
