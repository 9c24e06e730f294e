// cocarry live page: plain JavaScript, no build step, nothing fetched from elsewhere.
"use strict";

const params = new URLSearchParams(window.location.search);
const token = params.get("token");
const state = {
  ws: null, role: "spectator", scene: null, frame: null, history: [],
  keys: new Set(), padKeys: new Set(), padUsed: false, padLost: false,
  inputPeriod: 0.1, lastSent: "", frames: 0, fpsWindowStart: performance.now(), fps: 0,
};
window.cocarry = state; // for tests and curious users

const $ = (id) => document.getElementById(id);
const HISTORY_S = 20;

function showMessage(text) {
  $("message").textContent = text;
  $("message").hidden = !text;
}

function connect() {
  const proto = window.location.protocol === "https:" ? "wss:" : "ws:";
  // The token in the address lets the controlling page use the slot kept for it.
  const query = token ? `?token=${encodeURIComponent(token)}` : "";
  const ws = new WebSocket(`${proto}//${window.location.host}/ws${query}`);
  state.ws = ws;
  let opened = false;
  ws.onopen = () => {
    opened = true;
    $("connection").textContent = "connected";
    $("connection").className = "badge on";
    showMessage("");
    if (token) send({ type: "hello", token });
  };
  ws.onclose = (event) => {
    $("connection").textContent = opened ? "disconnected" : "refused";
    $("connection").className = "badge off";
    setRole("spectator");
    showMessage(opened
      ? `Disconnected from the server (code ${event.code}); the robot stops. Reconnecting...`
      : "The server refused this page (too many pages open, or opened from another address). Retrying...");
    setTimeout(connect, 1000);
  };
  ws.onmessage = (event) => handle(JSON.parse(event.data));
}

function send(message) {
  if (state.ws && state.ws.readyState === WebSocket.OPEN) state.ws.send(JSON.stringify(message));
}

function setRole(role) {
  state.role = role;
  $("role-badge").textContent = role;
  $("role-badge").className = role === "controller" ? "badge on" : "badge";
  for (const el of document.querySelectorAll("#controls button, #controls select")) {
    el.disabled = role !== "controller";
  }
}

function handle(message) {
  if (message.type === "welcome") {
    setRole(message.role);
    state.scene = message.scene;
    state.inputPeriod = message.input_period_s;
    const select = $("scenario");
    select.innerHTML = "";
    for (const name of message.scenarios) {
      const option = document.createElement("option");
      option.value = option.textContent = name;
      select.appendChild(option);
    }
  } else if (message.type === "scene") {
    state.scene = message.scene;
    state.history = [];
  } else if (message.type === "frame") {
    onFrame(message);
  } else if (message.type === "demoted") {
    setRole("spectator");
    $("errors").textContent = message.reason;
    showMessage(`You are now a spectator: ${message.reason}.`);
  } else if (message.type === "error") {
    $("errors").textContent = `server: ${message.reason}`;
  }
}

function onFrame(frame) {
  if (state.frame && frame.t < state.frame.t) state.history = [];
  state.frame = frame;
  state.frames += 1;
  const now = performance.now();
  if (now - state.fpsWindowStart >= 1000) {
    state.fps = (state.frames * 1000) / (now - state.fpsWindowStart);
    state.frames = 0;
    state.fpsWindowStart = now;
  }
  const last = state.history[state.history.length - 1];
  if (!last || frame.t > last.t) state.history.push(frame);
  while (state.history.length && state.history[0].t < frame.t - HISTORY_S) state.history.shift();
  $("scenario").value = frame.scenario;
  $("mode").value = frame.mode;
}

// -- input ---------------------------------------------------------------------------------

const KEY_NAMES = new Set(["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight"]);

function keyName(event) {
  return event.key.length === 1 ? event.key.toLowerCase() : event.key;
}

window.addEventListener("keydown", (event) => {
  if (event.target instanceof HTMLSelectElement) return;
  if (KEY_NAMES.has(event.key)) event.preventDefault();
  state.keys.add(keyName(event));
  state.padLost = false; // the person switched to the keyboard
  sendInput(false);
});
window.addEventListener("keyup", (event) => {
  state.keys.delete(keyName(event));
  sendInput(false);
});
window.addEventListener("blur", () => { state.keys.clear(); sendInput(false); });
window.addEventListener("gamepaddisconnected", () => {
  if (state.padUsed) state.padLost = true; // the input in use is gone: the robot stops
  state.padKeys.clear();
  sendInput(false);
});
window.addEventListener("gamepadconnected", () => { state.padLost = false; });

function pollGamepad() {
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  const pressed = new Set();
  for (const pad of pads) {
    if (!pad) continue;
    pad.buttons.forEach((button, index) => { if (button.pressed) pressed.add(`pad:${index}`); });
  }
  if (pressed.size) { state.padUsed = true; state.padLost = false; }
  const changed = pressed.size !== state.padKeys.size || [...pressed].some((k) => !state.padKeys.has(k));
  state.padKeys = pressed;
  if (changed) sendInput(false);
}

function sendInput(heartbeat) {
  if (state.role !== "controller") return;
  const keys = [...state.keys, ...state.padKeys].slice(0, 16);
  const message = { type: "input", keys, connected: !state.padLost };
  const text = JSON.stringify(message);
  if (!heartbeat && text === state.lastSent) return;
  state.lastSent = text;
  send(message);
}

setInterval(() => sendInput(true), 100);

// -- controls ------------------------------------------------------------------------------

const command = (action, value) => send(value === undefined ? { type: "command", action } : { type: "command", action, value });
$("start").onclick = () => command("start");
$("pause").onclick = () => command("pause");
$("reset").onclick = () => command("reset");
$("take-lead").onclick = () => command("take_lead");
$("give-lead").onclick = () => command("give_lead");
$("scenario").onchange = (event) => command("set_scenario", event.target.value);
$("mode").onchange = (event) => command("set_mode", event.target.value);
for (const el of document.querySelectorAll("#controls button")) {
  el.addEventListener("keydown", (event) => { if (event.key === " " || event.key === "Enter") event.preventDefault(); });
}

// -- drawing -------------------------------------------------------------------------------

function worldTransform(canvas, bounds) {
  const [xmin, ymin, xmax, ymax] = bounds;
  const scale = Math.min(canvas.width / (xmax - xmin), canvas.height / (ymax - ymin)) * 0.95;
  const ox = (canvas.width - scale * (xmax - xmin)) / 2;
  const oy = (canvas.height - scale * (ymax - ymin)) / 2;
  return { scale, px: (x) => ox + (x - xmin) * scale, py: (y) => canvas.height - oy - (y - ymin) * scale };
}

function drawPose(ctx, T, pose, color, radius) {
  const x = T.px(pose.x), y = T.py(pose.y);
  ctx.fillStyle = color;
  ctx.beginPath();
  ctx.arc(x, y, radius * T.scale, 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = "#000";
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + Math.cos(pose.yaw) * radius * 1.6 * T.scale, y - Math.sin(pose.yaw) * radius * 1.6 * T.scale);
  ctx.stroke();
}

function drawRect(ctx, T, pose, length, width, fill) {
  ctx.save();
  ctx.translate(T.px(pose.x), T.py(pose.y));
  ctx.rotate(-pose.yaw);
  ctx.fillStyle = fill;
  ctx.strokeStyle = "#5d4037";
  ctx.fillRect(-length * T.scale / 2, -width * T.scale / 2, length * T.scale, width * T.scale);
  ctx.strokeRect(-length * T.scale / 2, -width * T.scale / 2, length * T.scale, width * T.scale);
  ctx.restore();
}

function drawView() {
  const canvas = $("view");
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const scene = state.scene, frame = state.frame;
  if (!scene) return;
  const T = worldTransform(canvas, scene.bounds);
  ctx.strokeStyle = "#e0e0e0";
  ctx.lineWidth = 1;
  for (let gx = Math.ceil(scene.bounds[0]); gx <= scene.bounds[2]; gx++) {
    ctx.beginPath(); ctx.moveTo(T.px(gx), T.py(scene.bounds[1])); ctx.lineTo(T.px(gx), T.py(scene.bounds[3])); ctx.stroke();
  }
  for (let gy = Math.ceil(scene.bounds[1]); gy <= scene.bounds[3]; gy++) {
    ctx.beginPath(); ctx.moveTo(T.px(scene.bounds[0]), T.py(gy)); ctx.lineTo(T.px(scene.bounds[2]), T.py(gy)); ctx.stroke();
  }
  ctx.strokeStyle = "#37474f";
  ctx.lineWidth = 4;
  for (const [x1, y1, x2, y2] of scene.walls) {
    ctx.beginPath(); ctx.moveTo(T.px(x1), T.py(y1)); ctx.lineTo(T.px(x2), T.py(y2)); ctx.stroke();
  }
  ctx.lineWidth = 1;
  if (scene.goal) {
    const [gx0, gy0, gx1, gy1] = scene.goal;
    ctx.fillStyle = frame && frame.in_goal ? "rgba(46,125,50,0.25)" : "rgba(46,125,50,0.10)";
    ctx.strokeStyle = "#2e7d32";
    ctx.setLineDash([6, 4]);
    ctx.fillRect(T.px(gx0), T.py(gy1), (gx1 - gx0) * T.scale, (gy1 - gy0) * T.scale);
    ctx.strokeRect(T.px(gx0), T.py(gy1), (gx1 - gx0) * T.scale, (gy1 - gy0) * T.scale);
    ctx.setLineDash([]);
    ctx.fillStyle = "#2e7d32";
    ctx.fillText("goal", T.px(gx0) + 4, T.py(gy1) + 12);
  }
  for (const door of scene.doors || []) {
    ctx.fillStyle = "#81c784";
    ctx.beginPath(); ctx.arc(T.px(door.x), T.py(door.y), 4, 0, 2 * Math.PI); ctx.fill();
  }
  if (!frame) return;
  const trail = state.history;
  ctx.strokeStyle = "#90a4ae";
  ctx.beginPath();
  trail.forEach((f, i) => (i ? ctx.lineTo(T.px(f.table.x), T.py(f.table.y)) : ctx.moveTo(T.px(f.table.x), T.py(f.table.y))));
  ctx.stroke();
  for (const [x, y, yaw, side] of frame.footsteps || []) {
    drawRect(ctx, T, { x, y, yaw }, 0.24, 0.13, side === "left" ? "rgba(21,101,192,0.25)" : "rgba(21,101,192,0.45)");
  }
  drawRect(ctx, T, frame.table, scene.table.length, scene.table.width,
    frame.collision ? "rgba(198,40,40,0.85)" : "rgba(188,143,105,0.8)");
  drawPose(ctx, T, frame.human, "#ef6c00", 0.2);
  drawPose(ctx, T, frame.robot, "#1565c0", 0.22);
  if (frame.collision) {
    ctx.fillStyle = "#c62828";
    ctx.font = "bold 16px sans-serif";
    ctx.fillText("COLLISION with a wall", 10, 22);
    ctx.font = "10px sans-serif";
  }
  if (!frame.engaged) {
    ctx.fillStyle = "rgba(255,255,255,0.8)";
    ctx.fillRect(0, canvas.height - 34, canvas.width, 34);
    ctx.fillStyle = "#37474f";
    ctx.font = "14px sans-serif";
    ctx.fillText(`Start-up: the robot weighs the table, hold still (${frame.startup_left_s.toFixed(1)} s left)`, 10, canvas.height - 12);
    ctx.font = "10px sans-serif";
  }
}

function drawPlot(canvasId, series, colors, labels) {
  const canvas = $(canvasId);
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const h = state.history;
  if (h.length < 2) return;
  const t0 = h[h.length - 1].t - HISTORY_S;
  let lo = -0.1, hi = 0.1;
  for (const f of h) for (const s of series) { const v = s(f); if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }
  const pad = 0.1 * (hi - lo);
  lo -= pad; hi += pad;
  const px = (t) => ((t - t0) / HISTORY_S) * canvas.width;
  const py = (v) => canvas.height - ((v - lo) / (hi - lo)) * canvas.height;
  ctx.strokeStyle = "#bbb";
  ctx.beginPath(); ctx.moveTo(0, py(0)); ctx.lineTo(canvas.width, py(0)); ctx.stroke();
  series.forEach((s, k) => {
    ctx.strokeStyle = colors[k];
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    h.forEach((f, i) => (i ? ctx.lineTo(px(f.t), py(s(f))) : ctx.moveTo(px(f.t), py(s(f)))));
    ctx.stroke();
    ctx.fillStyle = colors[k];
    ctx.fillText(labels[k], 6 + 110 * k, 12);
  });
  ctx.fillStyle = "#555";
  ctx.fillText(hi.toFixed(2), canvas.width - 40, 12);
  ctx.fillText(lo.toFixed(2), canvas.width - 40, canvas.height - 4);
}

function bar(id, value, full) {
  const el = $(id);
  const fraction = Math.max(-1, Math.min(1, value / full));
  el.style.left = fraction >= 0 ? "50%" : `${50 + 50 * fraction}%`;
  el.style.width = `${50 * Math.abs(fraction)}%`;
}

function updateText() {
  const f = state.frame;
  if (!f) return;
  $("time").textContent = f.t.toFixed(2);
  $("primitive").textContent = f.primitive;
  $("role").textContent = f.role;
  $("leader").textContent = f.leader;
  $("input-state").textContent = f.input_connected ? "connected" : `lost (${f.input_loss_reason})`;
  $("pressed").textContent = f.pressed.length ? f.pressed.join(" ") : "-";
  $("robot-force").textContent = f.force_robot_frontal.toFixed(1);
  $("human-force").textContent = f.force_human_frontal.toFixed(1);
  bar("robot-bar", f.force_robot_frontal, 40);
  bar("human-bar", f.force_human_frontal, 40);
  $("intention").textContent = f.intention;
  $("collisions").textContent = String(f.collisions);
  $("goal-state").textContent = f.in_goal ? "table in the goal" : "not yet";
  $("safety").textContent = SAFETY_MODES[String(f.safety_mode)] || "off";
  $("log-state").textContent = f.log_error ? `NOT LOGGED: ${f.log_error}` : "no error";
  $("human-intent").textContent = f.human_intent;
  const loop = f.loop || {};
  if (loop.budget_mean !== undefined) {
    $("loop-stats").textContent = `loop budget used: mean ${(100 * loop.budget_mean).toFixed(1)} %, p99 ${(100 * loop.budget_p99).toFixed(1)} %; frames received: ${state.fps.toFixed(1)} /s; ${f.running ? "running" : "paused"}`;
  }
}

const SAFETY_MODES = {
  "-1": "start-up", "0": "engaged", "1": "yielding (force limit)", "2": "holding (sensor or grasp lost)", "3": "safe stop (legs)",
};

function render() {
  pollGamepad();
  drawView();
  drawPlot("force-plot", [(f) => f.force_robot_frontal, (f) => f.force_passive_frontal], ["#1565c0", "#9e9e9e"], ["robot force", "passive -B dX"]);
  drawPlot("velocity-plot", [(f) => f.velocity_frontal, (f) => f.velocity_desired_frontal], ["#2e7d32", "#ef6c00"], ["dX", "dXd"]);
  updateText();
  requestAnimationFrame(render);
}

setRole("spectator");
connect();
requestAnimationFrame(render);
