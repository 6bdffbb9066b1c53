// panels.js: what the agent holds at the tick (its blackboard), the referee's events, the legend.

const blackboardBody = document.querySelector("#blackboard tbody");
const eventsList = document.getElementById("events");
const blackboardCells = {};
const LAP_TICKS = DATA.events.filter((e) => e.kind === "lap").map((e) => e.tick);

const BLACKBOARD_ROWS = [
  ["time", "sim time, tick"],
  ["behaviour", "the driving behaviour (the trace's label)"],
  ["mode", "follow_line, or obstacle while going round one (/obstacle/active, /obstacle/corners)"],
  ["line", "the five line bits, leftmost first (/sensors/line)"],
  ["ranges", "rangers left, front, right in cm; 80 = nothing seen (/sensors/ranges)"],
  ["odometry", "x, y, heading from the encoders, in the frame the robot started in (/odometry/pose)"],
  ["distance", "odometry distance travelled (/odometry/distance)"],
  ["laps", "laps the agent counted (/mission/laps) and the referee's count so far"],
  ["turned", "turn-arounds done (/mission/turned); done: the mission is over (/mission/done)"],
  ["speed scale", "obstacle slow-down factor (/motors/speed_scale)"],
  ["motors", "the commands the agent answered with, left and right (-100..100)"],
  ["faults", "the scenario's faults acting at this tick (the referee's view: the agent never sees this)"],
  ["believed broken", "what the agent's health nodes believe is broken at this tick (/health/faults)"],
];

// The labels of the faults whose spans ([[t0, t1], ...]) contain sim time t.
function faultsAt(faults, t) {
  return faults.filter((f) => f.active.some(([t0, t1]) => t0 <= t && t <= t1)).map((f) => f.label);
}

function setupBlackboard() {
  for (const [name, help] of BLACKBOARD_ROWS) {
    const row = document.createElement("tr");
    const head = document.createElement("th"); head.textContent = name; head.title = help;
    const cell = document.createElement("td"); cell.dataset.key = name;
    row.append(head, cell); blackboardBody.append(row);
    blackboardCells[name] = cell;
  }
}

function belief(name, tick) {
  const column = RUN.beliefs[name];
  return column ? column[tick] : NaN;
}

function lineBits(bits) {
  const box = document.createElement("span"); box.className = "bits";
  for (let k = 0; k < 5; k++) {
    const bit = document.createElement("span");
    bit.className = (bits >> k) & 1 ? "bit on" : "bit";
    box.append(bit);
  }
  const text = document.createElement("span");
  text.textContent = " " + Array.from({ length: 5 }, (_, k) => ((bits >> k) & 1 ? "1" : "0")).join("");
  return [box, text];
}

function drawBlackboard(tick) {
  const cell = blackboardCells;
  cell.time.textContent = `${fmt(RUN.t[tick], 2)} s (tick ${tick})`;
  const label = RUN.labels[RUN.label[tick]] ?? "";
  const swatch = document.createElement("span"); swatch.className = "swatch";
  swatch.style.background = RUN.colours[RUN.label[tick]] || "transparent";
  cell.behaviour.replaceChildren(swatch, document.createTextNode(" " + label));
  const obstacle = belief("obstacle", tick);
  const corners = belief("corners", tick);
  cell.mode.textContent = !Number.isFinite(obstacle) ? "\u2014" :
    obstacle > 0 ? `obstacle (${fmt(corners, 0)} corners)` : "follow_line";
  cell.line.replaceChildren(...lineBits(RUN.line[tick]));
  const r = RUN.ranges;
  cell.ranges.textContent = `${r[3 * tick]} / ${r[3 * tick + 1]} / ${r[3 * tick + 2]} cm`;
  cell.odometry.textContent = `x ${fmt(belief("odom_x", tick), 3)} m, y ${fmt(belief("odom_y", tick), 3)} m, ` +
    `heading ${fmt(belief("odom_heading", tick) * 180 / Math.PI, 1)}\u00b0`;
  cell.distance.textContent = `${fmt(belief("odom_distance", tick), 3)} m`;
  const agentLaps = belief("laps", tick);
  const refereeLaps = lastAtOrBefore(LAP_TICKS, tick) + 1;
  cell.laps.textContent = `${fmt(agentLaps, 0)} (referee: ${refereeLaps})`;
  cell.laps.classList.toggle("disagree", Number.isFinite(agentLaps) && agentLaps !== refereeLaps);
  const done = belief("done", tick);
  cell.turned.textContent = `${fmt(belief("turned", tick), 0)}` + (done > 0 ? ", done" : "");
  cell["speed scale"].textContent = fmt(belief("speed_scale", tick), 2);
  cell.motors.textContent = `${fmt(RUN.cmdLeft[tick], 1)} / ${fmt(RUN.cmdRight[tick], 1)}`;
  const acting = faultsAt(DATA.faults.referee, RUN.t[tick]);
  const believed = faultsAt(DATA.faults.agent, RUN.t[tick]);
  cell.faults.textContent = acting.length ? acting.join(", ") : "none";
  cell["believed broken"].textContent = believed.length ? believed.join(", ") : "none";
  cell["believed broken"].classList.toggle("disagree", acting.join() !== believed.join());
}

function setupEvents() {
  if (!DATA.events.length) {
    const item = document.createElement("li"); item.textContent = "none"; eventsList.append(item);
  }
  DATA.events.forEach((event, index) => {
    const item = document.createElement("li");
    item.dataset.event = String(index);
    item.textContent = `${event.time.toFixed(2)} s \u2014 ${event.what} [${event.criterion}]` +
      (event.ending ? " \u2014 ended the run" : "");
    if (event.failure) item.classList.add("failure");
    item.addEventListener("click", () => { pause(); seek(event.tick); });
    eventsList.append(item);
  });
}

function drawEvents(tick) {
  for (const item of eventsList.children) {
    if (item.dataset.event === undefined) continue;
    const event = DATA.events[Number(item.dataset.event)];
    item.classList.toggle("past", event.tick < tick);
    item.classList.toggle("current", event.tick === tick);
  }
}

function setupLegend() {
  document.getElementById("fault-legend").hidden = !(DATA.faults.referee.length || DATA.faults.agent.length);
  const legend = document.getElementById("behaviour-legend");
  const counts = new Array(RUN.labels.length).fill(0);
  for (let i = 0; i < RUN.steps; i++) counts[RUN.label[i]]++;
  RUN.labels.forEach((label, index) => {
    if (!counts[index]) return;
    const item = document.createElement("li");
    const swatch = document.createElement("span"); swatch.className = "swatch"; swatch.style.background = RUN.colours[index];
    const share = 100 * counts[index] / RUN.steps;
    item.append(swatch, document.createTextNode(`${label} (${share >= 1 ? share.toFixed(0) + "%" : "<1%"})`));
    legend.append(item);
  });
}
