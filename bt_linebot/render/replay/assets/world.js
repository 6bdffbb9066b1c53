// world.js: the track to scale, the trail coloured by behaviour, the robot and its sensors (canvas).
// The track and the full faint trail are drawn once per size into layers; per frame only the new
// stretch of trail and the robot are drawn.

const STYLE = {
  floor: "#34383d", paint: "#f4f4f4", grid: "rgba(200,208,216,0.30)", gridMinor: "rgba(200,208,216,0.10)",
  startLine: "#ffc21a", gap: "#ff5a5a", mark: "#34d3ff", obstacle: "#c97a35", obstacleEdge: "#6b3a12",
  body: "#5cff8d", bodyFill: "rgba(92,255,141,0.25)", sensorLit: "#ffe600", sensorDark: "#3b3b3b",
  raySeen: "#ff4040", rayClear: "rgba(255,157,157,0.45)",
};

const WORLD = DATA.world;
const ROBOT = WORLD.robot;

const view = { scale: 1, ox: 0, oy: 0, width: 0, height: 0, dpr: 1 };
const canvas = document.getElementById("world");
const ctx = canvas.getContext("2d");
let trackLayer = null, faintLayer = null, trailLayer = null, trailUntil = 0;
const drawn = { tick: -1, x: NaN, y: NaN, heading: NaN, frames: 0 };

function px(x, y) {
  return [view.ox + (x - WORLD.view[0]) * view.scale, view.oy + (WORLD.view[3] - y) * view.scale];
}

function layer() {
  const c = document.createElement("canvas");
  c.width = Math.max(1, Math.round(view.width * view.dpr));
  c.height = Math.max(1, Math.round(view.height * view.dpr));
  const g = c.getContext("2d");
  g.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
  return [c, g];
}

function ringPath(g, rings) {
  for (const ring of rings) {
    for (let i = 0; i < ring.length; i += 2) {
      const [u, v] = px(ring[i], ring[i + 1]);
      if (i === 0) g.moveTo(u, v); else g.lineTo(u, v);
    }
    g.closePath();
  }
}

function fillPolygons(g, polygons, fill) {
  g.beginPath();
  for (const rings of polygons) ringPath(g, rings);
  g.fillStyle = fill;
  g.fill("evenodd");
}

function hatch(g) {
  const tile = document.createElement("canvas");
  tile.width = tile.height = 8;
  const t = tile.getContext("2d");
  t.fillStyle = STYLE.obstacle; t.fillRect(0, 0, 8, 8);
  t.strokeStyle = STYLE.obstacleEdge; t.lineWidth = 1.2;
  t.beginPath(); t.moveTo(0, 8); t.lineTo(8, 0); t.moveTo(-2, 2); t.lineTo(2, -2); t.moveTo(6, 10); t.lineTo(10, 6); t.stroke();
  return g.createPattern(tile, "repeat");
}

function gridStep(extent) {
  for (let decade = 1; ; decade *= 10) {
    for (const m of [1, 2, 5]) if (extent / (m * decade) <= 40) return m * decade;
  }
}

function drawTrack() {
  const [c, g] = layer();
  g.fillStyle = STYLE.floor; g.fillRect(0, 0, view.width, view.height);
  const [xmin, xmax, ymin, ymax] = WORLD.view;
  const major = gridStep(Math.max(xmax - xmin, ymax - ymin));
  for (const [step, colour] of [[major / 4, STYLE.gridMinor], [major, STYLE.grid]]) {
    g.beginPath();
    for (let x = Math.ceil(xmin / step) * step; x <= xmax; x += step) { const [u] = px(x, 0); g.moveTo(u, px(0, ymin)[1]); g.lineTo(u, px(0, ymax)[1]); }
    for (let y = Math.ceil(ymin / step) * step; y <= ymax; y += step) { const [, v] = px(0, y); g.moveTo(px(xmin, 0)[0], v); g.lineTo(px(xmax, 0)[0], v); }
    g.strokeStyle = colour; g.lineWidth = 1; g.stroke();
  }
  fillPolygons(g, WORLD.paint, STYLE.paint);
  fillPolygons(g, WORLD.start_line, STYLE.startLine);
  g.lineWidth = 1.5; g.strokeStyle = STYLE.mark;
  for (const mark of WORLD.marks) { g.beginPath(); for (const rings of mark) ringPath(g, rings); g.stroke(); }
  g.setLineDash([6, 4]); g.strokeStyle = STYLE.gap; g.lineWidth = 2;
  for (const gap of WORLD.gaps) {
    g.beginPath();
    for (let i = 0; i < gap.length; i += 2) { const [u, v] = px(gap[i], gap[i + 1]); if (i === 0) g.moveTo(u, v); else g.lineTo(u, v); }
    g.stroke();
  }
  g.setLineDash([]);
  const pattern = hatch(g);
  for (const obstacle of WORLD.obstacles) {
    g.beginPath(); for (const rings of obstacle) ringPath(g, rings);
    g.fillStyle = pattern; g.fill("evenodd"); g.strokeStyle = STYLE.obstacleEdge; g.lineWidth = 1.2; g.stroke();
  }
  g.fillStyle = "rgba(255,255,255,0.75)"; g.font = "11px system-ui, sans-serif";
  g.fillText(`grid ${major} m`, 8, view.height - 8);
  return c;
}

// Trail segments i..j-1 (point i to point i+1), grouped into one stroke per run of one behaviour.
function strokeTrail(g, from, to, width) {
  g.lineWidth = width; g.lineCap = "round"; g.lineJoin = "round";
  let i = from;
  while (i < to) {
    const label = RUN.label[i];
    let j = i;
    g.beginPath();
    let [u, v] = px(RUN.x[i], RUN.y[i]); g.moveTo(u, v);
    while (j < to && RUN.label[j] === label) { [u, v] = px(RUN.x[j + 1], RUN.y[j + 1]); g.lineTo(u, v); j++; }
    g.strokeStyle = RUN.colours[label] || "#1f77b4";
    g.stroke();
    i = j;
  }
}

function resizeWorld() {
  const rect = canvas.getBoundingClientRect();
  view.dpr = window.devicePixelRatio || 1;
  view.width = Math.max(1, rect.width); view.height = Math.max(1, rect.height);
  canvas.width = Math.round(view.width * view.dpr); canvas.height = Math.round(view.height * view.dpr);
  const [xmin, xmax, ymin, ymax] = WORLD.view;
  view.scale = Math.min(view.width / (xmax - xmin), view.height / (ymax - ymin));
  view.ox = (view.width - (xmax - xmin) * view.scale) / 2;
  view.oy = (view.height - (ymax - ymin) * view.scale) / 2;
  trackLayer = drawTrack();
  let g;
  [faintLayer, g] = layer();
  g.globalAlpha = 0.22; strokeTrail(g, 0, RUN.steps - 1, 1.5);
  [trailLayer] = layer(); trailUntil = 0;
  drawn.tick = -1;
}

function drawMarkersOnTrack(tick) {
  for (const event of DATA.events) {
    if (event.tick > tick) continue;
    const [u, v] = px(event.x, event.y);
    ctx.beginPath();
    const r = event.ending ? 7 : 5;
    ctx.arc(u, v, r, 0, 2 * Math.PI);
    ctx.fillStyle = MARKER_COLOURS[event.kind] || "#ff9f1a";
    ctx.fill();
    ctx.lineWidth = event.failure ? 2.5 : 1; ctx.strokeStyle = event.failure ? "#b00020" : "#000";
    ctx.stroke();
  }
}

const MARKER_COLOURS = { lap: "#ffe14d", turn: "#40e0ff", stop: "#ffffff", collision: "#ff1f1f", off_track: "#ff9f1a" };

function drawRobot(tick) {
  const x = RUN.x[tick], y = RUN.y[tick], h = RUN.heading[tick];
  const c = Math.cos(h), s = Math.sin(h);
  const [u, v] = px(x, y);
  const r = ROBOT.body_radius * view.scale;
  // Ranger rays from the body's edge, each as long as it measured (whole cm).
  ctx.font = "11px system-ui, sans-serif"; ctx.lineWidth = 2;
  for (let k = 0; k < 3; k++) {
    const a = h + ROBOT.ranger_angles[k] * Math.PI / 180;
    const reading = RUN.ranges[3 * tick + k];
    const seen = reading / 100 < ROBOT.ranger_max - 1e-6;
    const [u0, v0] = px(x + ROBOT.body_radius * Math.cos(a), y + ROBOT.body_radius * Math.sin(a));
    const reach = ROBOT.body_radius + reading / 100;
    const [u1, v1] = px(x + reach * Math.cos(a), y + reach * Math.sin(a));
    ctx.beginPath(); ctx.moveTo(u0, v0); ctx.lineTo(u1, v1);
    ctx.strokeStyle = seen ? STYLE.raySeen : STYLE.rayClear; ctx.stroke();
    ctx.fillStyle = seen ? "#ffd0d0" : "rgba(255,208,208,0.6)";
    ctx.fillText(`${reading} cm`, u1 + 3, v1 - 3);
  }
  ctx.beginPath(); ctx.arc(u, v, r, 0, 2 * Math.PI);
  ctx.fillStyle = STYLE.bodyFill; ctx.fill();
  ctx.lineWidth = 2; ctx.strokeStyle = STYLE.body; ctx.stroke();
  const [un, vn] = px(x + c * ROBOT.body_radius, y + s * ROBOT.body_radius);
  ctx.beginPath(); ctx.moveTo(u, v); ctx.lineTo(un, vn); ctx.stroke();
  const bits = RUN.line[tick];
  const dot = Math.max(2.5, 0.006 * view.scale);
  ROBOT.sensor_offsets.forEach((lateral, k) => {
    const [us, vs] = px(x + ROBOT.sensor_ahead * c - lateral * s, y + ROBOT.sensor_ahead * s + lateral * c);
    ctx.beginPath(); ctx.arc(us, vs, dot, 0, 2 * Math.PI);
    ctx.fillStyle = (bits >> k) & 1 ? STYLE.sensorLit : STYLE.sensorDark; ctx.fill();
    ctx.lineWidth = 1; ctx.strokeStyle = "#000"; ctx.stroke();
  });
  Object.assign(drawn, { tick, x, y, heading: h, u, v });
}

function drawWorld(tick) {
  if (RUN.steps === 0) return;
  const g = trailLayer.getContext("2d");
  if (tick < trailUntil) {
    g.setTransform(1, 0, 0, 1, 0, 0); g.clearRect(0, 0, trailLayer.width, trailLayer.height);
    g.setTransform(view.dpr, 0, 0, view.dpr, 0, 0); trailUntil = 0;
  }
  if (tick > trailUntil) { strokeTrail(g, trailUntil, tick, 3); trailUntil = tick; }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(trackLayer, 0, 0); ctx.drawImage(faintLayer, 0, 0); ctx.drawImage(trailLayer, 0, 0);
  ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
  drawMarkersOnTrack(tick);
  drawRobot(tick);
  drawn.frames++;
}
