// timeline.js: the scrubber (behaviour strip, event markers, cursor), play / pause, speed, stepping,
// going to a typed time, and the keyboard.

const state = { tick: 0, playing: false, speed: 1, clock: 0, lastFrame: null };
const timebar = document.getElementById("timebar");
const strip = document.getElementById("strip");
const markers = document.getElementById("markers");
const cursor = document.getElementById("cursor");
const playButton = document.getElementById("play");
const speedSelect = document.getElementById("speed");
const clockText = document.getElementById("clock");
const lastTick = Math.max(RUN.steps - 1, 0);
const duration = RUN.steps ? RUN.t[lastTick] - RUN.t[0] : 0;

const MARKER_TEXT = { lap: "", turn: "", stop: "", collision: "\u00d7", off_track: "!", stall: "\u2016",
  time_limit: "\u231b", reversal: "\u21ba", other: "?" };

function fraction(tick) {
  return duration > 0 ? (RUN.t[tick] - RUN.t[0]) / duration : 0;
}

function drawStrip() {
  const rect = strip.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  strip.width = Math.max(1, Math.round(rect.width * dpr)); strip.height = Math.max(1, Math.round(rect.height * dpr));
  const g = strip.getContext("2d");
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = "#e4e7eb"; g.fillRect(0, 0, rect.width, rect.height);
  let i = 0;
  while (i < RUN.steps) {
    let j = i;
    while (j < RUN.steps && RUN.label[j] === RUN.label[i]) j++;
    const x0 = fraction(i) * rect.width, x1 = fraction(Math.min(j, lastTick)) * rect.width;
    g.fillStyle = RUN.colours[RUN.label[i]] || "#1f77b4";
    g.fillRect(x0, 0, Math.max(x1 - x0, 1), rect.height);
    i = j;
  }
  // When faults acted (a dark red band at the bottom) and when the agent believed something broken
  // (an orange band at the top): the two views side by side.
  const band = Math.max(3, rect.height / 5);
  const span = (faults, colour, y) => {
    g.fillStyle = colour;
    for (const fault of faults) {
      for (const [t0, t1] of fault.active) {
        const x0 = duration > 0 ? (t0 - RUN.t[0]) / duration * rect.width : 0;
        const x1 = duration > 0 ? (t1 - RUN.t[0]) / duration * rect.width : rect.width;
        g.fillRect(x0, y, Math.max(x1 - x0, 1), band);
      }
    }
  };
  span(DATA.faults.referee, "#8b0000", rect.height - band);
  span(DATA.faults.agent, "#ff8c00", 0);
  const titles = [...DATA.faults.referee.map((f) => `fault: ${f.label}`),
    ...DATA.faults.agent.map((f) => `believed: ${f.label} from ${fmt(f.active[0][0], 2)} s`)];
  strip.title = titles.join("\n");
}

function setupMarkers() {
  DATA.events.forEach((event, index) => {
    const marker = document.createElement("button");
    marker.type = "button";
    marker.className = `marker ${event.kind}` + (event.failure ? " failure" : "") + (event.ending ? " ending" : "");
    marker.textContent = event.ending ? "\u2691" : MARKER_TEXT[event.kind] || "";
    marker.title = `${event.time.toFixed(2)} s: ${event.what} (${event.criterion})` +
      (event.ending ? " \u2014 the failure that ended the run" : "");
    marker.dataset.event = String(index);
    marker.dataset.tick = String(event.tick);
    marker.style.left = `${100 * fraction(event.tick)}%`;
    marker.addEventListener("pointerdown", (e) => e.stopPropagation());
    marker.addEventListener("click", (e) => { e.stopPropagation(); pause(); seek(event.tick); });
    markers.append(marker);
  });
}

function seekToPointer(event) {
  const rect = timebar.getBoundingClientRect();
  const f = Math.min(Math.max((event.clientX - rect.left) / rect.width, 0), 1);
  seek(tickAtTime(RUN.t[0] + f * duration));
}

function setupTimebar() {
  timebar.setAttribute("aria-valuemax", fmt(duration, 2));
  timebar.addEventListener("pointerdown", (event) => {
    pause();
    timebar.setPointerCapture(event.pointerId);
    seekToPointer(event);
    const move = (e) => seekToPointer(e);
    const up = () => { timebar.removeEventListener("pointermove", move); timebar.removeEventListener("pointerup", up); };
    timebar.addEventListener("pointermove", move);
    timebar.addEventListener("pointerup", up);
  });
}

function setupControls() {
  playButton.addEventListener("click", () => (state.playing ? pause() : play()));
  document.getElementById("step-back").addEventListener("click", () => { pause(); seek(state.tick - 1); });
  document.getElementById("step-forward").addEventListener("click", () => { pause(); seek(state.tick + 1); });
  speedSelect.addEventListener("change", () => { state.speed = Number(speedSelect.value); timebar.focus(); });
  // After a click the keys belong to the replay again (space on a focused button would click it too).
  for (const button of document.querySelectorAll(".controls button")) {
    button.addEventListener("click", () => timebar.focus({ preventScroll: true }));
  }
  const input = document.getElementById("goto");
  document.getElementById("goto-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const time = Number(input.value.replace(",", "."));
    if (input.value.trim() === "" || !Number.isFinite(time)) { input.setCustomValidity("a time in seconds"); input.reportValidity(); return; }
    input.setCustomValidity("");
    pause(); seek(tickAtTime(time));
  });
  document.addEventListener("keydown", (event) => {
    if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
    const second = Math.max(1, Math.round(1 / RUN.dt));
    const step = event.shiftKey ? second : 1;
    if (event.key === " ") { event.preventDefault(); state.playing ? pause() : play(); }
    else if (event.key === "ArrowLeft") { event.preventDefault(); pause(); seek(state.tick - step); }
    else if (event.key === "ArrowRight") { event.preventDefault(); pause(); seek(state.tick + step); }
    else if (event.key === "Home") { event.preventDefault(); pause(); seek(0); }
    else if (event.key === "End") { event.preventDefault(); pause(); seek(lastTick); }
  });
}

function play() {
  if (RUN.steps === 0) return;
  if (state.tick >= lastTick) seek(0);
  state.playing = true; state.clock = RUN.t[state.tick]; state.lastFrame = null;
  playButton.innerHTML = "&#10074;&#10074; pause";
  requestAnimationFrame(advance);
}

function pause() {
  state.playing = false;
  playButton.innerHTML = "&#9654; play";
}

function advance(now) {
  if (!state.playing) return;
  if (state.lastFrame !== null) {
    state.clock += (now - state.lastFrame) / 1000 * state.speed;
    const tick = tickAtTime(state.clock);
    if (tick !== state.tick) show(tick);
    if (tick >= lastTick) { pause(); return; }
  }
  state.lastFrame = now;
  requestAnimationFrame(advance);
}

function seek(tick) {
  show(clampTick(tick));
  state.clock = RUN.t[state.tick] || 0;
}

function drawTimeline(tick) {
  cursor.style.left = `${100 * fraction(tick)}%`;
  timebar.setAttribute("aria-valuenow", fmt(RUN.t[tick], 2));
  clockText.textContent = `t = ${fmt(RUN.t[tick], 2)} s / ${fmt(RUN.t[lastTick], 2)} s   tick ${tick} of ${lastTick}`;
}
