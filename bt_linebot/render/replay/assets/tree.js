// tree.js: the behaviour tree (Graphviz's SVG, as `bt-linebot tree` lays it out) coloured by the
// status each node returned at the current tick; the driving leaf and its branch outlined; ports on hover.

const ACCENT = "#ff2d95";
const treeSvg = document.getElementById("tree-svg");
const nodeInfo = document.getElementById("node-info");
const treeNodes = [];  // per pre-order index: {group, shape, texts}
const treeEdges = [];  // {group, paths, from, to}
const treeShown = { statuses: null, leaf: null };

function setupTree() {
  const style = document.documentElement.style;
  TREE.status_colours.forEach((colour, code) => style.setProperty(`--s${code}`, colour));
  for (let i = 0; i < NODE_COUNT; i++) {
    const group = treeSvg.querySelector(`g.node[data-node="${i}"]`);
    if (!group) throw new Error(`the tree picture has no node ${i}`);
    const shape = group.querySelector("polygon, ellipse, path");
    treeNodes.push({ group, shape, texts: Array.from(group.querySelectorAll("text")) });
    group.addEventListener("mouseenter", (event) => showNodeInfo(i, event));
    group.addEventListener("mousemove", (event) => placeNodeInfo(event));
    group.addEventListener("mouseleave", () => { nodeInfo.hidden = true; });
  }
  for (const group of treeSvg.querySelectorAll("g.edge")) {
    treeEdges.push({ group, paths: Array.from(group.querySelectorAll("path, polygon")),
      from: Number(group.dataset.from), to: Number(group.dataset.to) });
  }
  // Fit the picture to its panel (Graphviz gives a size in points); the button toggles its own size.
  const box = document.getElementById("tree");
  box.style.setProperty("--tree-width", treeSvg.getAttribute("width"));
  box.style.setProperty("--tree-height", treeSvg.getAttribute("height"));
  treeSvg.removeAttribute("width"); treeSvg.removeAttribute("height");
  treeSvg.setAttribute("preserveAspectRatio", "xMidYMid meet");
  const zoom = document.getElementById("tree-zoom");
  zoom.addEventListener("click", () => {
    const actual = box.classList.toggle("actual-size");
    zoom.textContent = actual ? "fit to panel" : "actual size";
  });
}

function drawTree(tick) {
  const statuses = statusesAt(tick);
  const leaf = activeLeafAt(tick);
  if (statuses === treeShown.statuses && leaf === treeShown.leaf) return;
  const branch = leaf >= 0 ? branchOf(leaf) : new Set();
  treeNodes.forEach((node, i) => {
    const code = Number(statuses[i]);
    node.shape.setAttribute("fill", TREE.status_colours[code]);
    for (const text of node.texts) text.setAttribute("fill", TREE.status_text_colours[code]);
    const isLeaf = i === leaf, onBranch = branch.has(i);
    node.shape.setAttribute("stroke", isLeaf ? ACCENT : "black");
    node.shape.setAttribute("stroke-width", isLeaf ? "5" : onBranch ? "2.5" : "1");
    node.group.dataset.status = TREE.status_words[code];
    node.group.classList.toggle("active-leaf", isLeaf);
    node.group.classList.toggle("on-branch", onBranch);
  });
  for (const edge of treeEdges) {
    const visited = Number(statuses[edge.to]) !== 0;
    const bold = branch.has(edge.to);
    for (const path of edge.paths) {
      path.setAttribute("stroke", bold ? ACCENT : visited ? "black" : "#b4b4b4");
      if (path.tagName === "polygon") path.setAttribute("fill", bold ? ACCENT : visited ? "black" : "#b4b4b4");
      path.setAttribute("stroke-width", bold ? "2.5" : "1");
    }
  }
  treeShown.statuses = statuses; treeShown.leaf = leaf;
  if (!nodeInfo.hidden && nodeInfo.dataset.node !== undefined) fillNodeInfo(Number(nodeInfo.dataset.node));
}

function fillNodeInfo(i) {
  const node = TREE.nodes[i];
  const code = Number(statusesAt(state.tick)[i]);
  nodeInfo.replaceChildren();
  const title = document.createElement("div");
  title.innerHTML = "<b></b> <span class='kind'></span>";
  title.querySelector("b").textContent = node.short;
  title.querySelector(".kind").textContent = `(${node.kind})`;
  const full = document.createElement("div");
  full.textContent = node.name;
  full.style.opacity = "0.75";
  const status = document.createElement("div");
  status.className = "status";
  status.textContent = `at ${fmt(RUN.t[state.tick], 2)} s: ${TREE.status_words[code]}` +
    (i === activeLeafAt(state.tick) ? " \u2014 driving the robot" : "");
  nodeInfo.append(title, full, status);
  if (node.ports.length) {
    const list = document.createElement("ul");
    list.className = "ports";
    for (const port of node.ports) { const item = document.createElement("li"); item.textContent = port; list.append(item); }
    nodeInfo.append(list);
  } else {
    const none = document.createElement("div"); none.textContent = "no ports"; nodeInfo.append(none);
  }
  nodeInfo.dataset.node = String(i);
}

function showNodeInfo(i, event) {
  fillNodeInfo(i);
  nodeInfo.hidden = false;
  placeNodeInfo(event);
}

function placeNodeInfo(event) {
  const panel = nodeInfo.parentElement.getBoundingClientRect();
  const left = Math.min(event.clientX - panel.left + 14, panel.width - nodeInfo.offsetWidth - 4);
  nodeInfo.style.left = `${Math.max(4, left)}px`;
  nodeInfo.style.top = `${event.clientY - panel.top + 14}px`;
}
