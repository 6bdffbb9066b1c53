// data.js: the run's data, decoded once from the JSON block, and look-ups by tick.
// All files of assets/*.js are concatenated inside one function scope by page.py.

const DATA = JSON.parse(document.getElementById("replay-data").textContent);

function decode(base64, Type) {
  // Little-endian typed arrays (every browser platform in use is little-endian).
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return new Type(bytes.buffer);
}

const RUN = {
  steps: DATA.trace.steps,
  dt: DATA.dt,
  t: decode(DATA.trace.t, Float64Array),
  x: decode(DATA.trace.x, Float32Array),
  y: decode(DATA.trace.y, Float32Array),
  heading: decode(DATA.trace.heading, Float32Array),
  cmdLeft: decode(DATA.trace.cmd_left, Float32Array),
  cmdRight: decode(DATA.trace.cmd_right, Float32Array),
  line: decode(DATA.trace.line, Uint8Array),
  ranges: decode(DATA.trace.ranges, Int16Array),
  label: decode(DATA.trace.label, Int16Array),
  labels: DATA.trace.labels,
  colours: DATA.trace.colours,
  beliefs: {},
};
for (const [name, column] of Object.entries(DATA.beliefs)) RUN.beliefs[name] = decode(column, Float32Array);

const TREE = DATA.tree;
const NODE_COUNT = TREE.nodes.length;
const CHANGE_TICKS = TREE.changes.map((change) => change[0]);
const ACTIVE_TICKS = TREE.active.map((run) => run[0]);

// The last index i with sorted[i] <= value (-1 when value is before the first).
function lastAtOrBefore(sorted, value) {
  let lo = 0, hi = sorted.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid] <= value) { found = mid; lo = mid + 1; } else { hi = mid - 1; }
  }
  return found;
}

// Node statuses in force at a tick, one digit per node (0 not ticked, 1 success, 2 failure, 3 running).
function statusesAt(tick) {
  const i = lastAtOrBefore(CHANGE_TICKS, tick);
  return i < 0 ? "0".repeat(NODE_COUNT) : TREE.changes[i][1];
}

// Pre-order index of the driving leaf at a tick (-1: none).
function activeLeafAt(tick) {
  const i = lastAtOrBefore(ACTIVE_TICKS, tick);
  return i < 0 ? -1 : TREE.active[i][1];
}

// The row of the trace at (or last before) a sim time.
function tickAtTime(time) {
  return Math.max(0, lastAtOrBefore(RUN.t, time + 1e-9));
}

function clampTick(tick) {
  return Math.min(Math.max(0, Math.round(tick)), Math.max(RUN.steps - 1, 0));
}

function branchOf(leaf) {
  const branch = new Set();
  for (let i = leaf; i >= 0; i = TREE.nodes[i].parent) branch.add(i);
  return branch;
}

function fmt(value, digits) {
  return Number.isFinite(value) ? value.toFixed(digits) : "\u2014";
}
