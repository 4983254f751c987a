// The live view of a coroute mission: the map, the UAV's energy and the timeline, redrawn at
// every snapshot the manager pushes (server-sent events on /events; /state.json as a fallback).
"use strict";
const SVG = "http://www.w3.org/2000/svg";
const MAP = document.getElementById("map");
const SIZE = 600, PAD = 30;
let mission = null, frame = null;

function el(tag, attrs, parent) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
function clear(id) { const g = document.getElementById(id); while (g.firstChild) g.removeChild(g.firstChild); return g; }

function fit(nodes) {
  const xs = nodes.map(n => n.x), ys = nodes.map(n => n.y);
  const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const s = (SIZE - 2 * PAD) / Math.max(x1 - x0, y1 - y0, 1e-9);
  const ox = PAD + ((SIZE - 2 * PAD) - s * (x1 - x0)) / 2, oy = PAD + ((SIZE - 2 * PAD) - s * (y1 - y0)) / 2;
  // y grows north in the mission's local metres, down on the screen
  return { x: x => ox + s * (x - x0), y: y => SIZE - (oy + s * (y - y0)) };
}

function drawMap(nodes) {
  frame = fit(nodes);
  const at = Object.fromEntries(nodes.map(n => [n.id, n]));
  const roads = clear("roads");
  for (const [a, b] of mission.roads)
    el("line", { class: "road", x1: frame.x(at[a].x), y1: frame.y(at[a].y), x2: frame.x(at[b].x), y2: frame.y(at[b].y) }, roads);
}

function drawNodes(state) {
  const g = clear("nodes");
  const served = new Set(state.served), inserted = new Set(state.inserted);
  for (const n of state.nodes) {
    const x = frame.x(n.x), y = frame.y(n.y);
    if (n.type === "aoi") {
      const cls = "aoi " + (served.has(n.id) ? "served" : "pending") + (inserted.has(n.id) ? " inserted" : "");
      el("circle", { class: cls, cx: x, cy: y, r: 8, "data-id": n.id }, g);
    } else if (n.type === "rnp") {
      el("rect", { class: "rnp", x: x - 6, y: y - 6, width: 12, height: 12, "data-id": n.id }, g);
    } else {
      el("circle", { class: "road-node", cx: x, cy: y, r: 3 }, g);
    }
    if (n.type !== "road") el("text", { class: "label-text", x: x + 9, y: y - 9 }, g).textContent = n.id;
  }
}

function drawVehicles(state) {
  const g = clear("vehicles"), plan = clear("plan"), tr = clear("tracks");
  for (const v of ["ugv", "uav"]) {
    const s = state.vehicles[v];
    if (!s) continue;
    const p = s.truth || [s.x, s.y];
    const x = frame.x(p[0]), y = frame.y(p[1]);
    const trail = state.trails[v].map(q => frame.x(q[1]) + "," + frame.y(q[2]));
    el("polyline", { class: "track-" + v, points: trail.concat([x + "," + y]).join(" ") }, tr);
    const rest = state.plans[v].map(a => [frame.x(a.x), frame.y(a.y)]);
    if (rest.length) el("polyline", { class: "plan-" + v, points: [[x, y], ...rest].map(q => q.join(",")).join(" ") }, plan);
    if (v === "uav") {
      const r = s.airborne ? 10 : 6;
      el("path", { id: "uav", d: `M ${x} ${y - r} L ${x + r} ${y + r} L ${x - r} ${y + r} Z`, "data-x": p[0], "data-y": p[1] }, g);
    } else {
      el("rect", { id: "ugv", x: x - 9, y: y - 7, width: 18, height: 14, rx: 2, "data-x": p[0], "data-y": p[1] }, g);
    }
  }
}

function drawEnergy(state) {
  const s = state.vehicles.uav;
  if (!s || s.energy_j === null) return;
  const pct = 100 * s.energy_j / state.battery_j;
  document.getElementById("energy-pct").textContent = pct.toFixed(0) + " %";
  document.getElementById("energy-bar").style.width = pct.toFixed(1) + "%";
  document.getElementById("energy-reserve").style.left = (100 * (1 - state.usable_j / state.battery_j)).toFixed(1) + "%";
  const history = state.trails.uav.filter(q => q[3] !== null).map(q => [q[0], 100 * q[3] / state.battery_j]);
  history.push([state.t, pct]);
  const plot = clear("energy-plot");
  const t0 = Math.min(0, history[0][0]), t1 = Math.max(state.t, t0 + 1);
  const pts = history.map(([t, e]) => `${400 * (t - t0) / (t1 - t0)},${120 - 1.1 * e}`);
  const reserve = 120 - 1.1 * 100 * (1 - state.usable_j / state.battery_j);
  el("line", { x1: 0, x2: 400, y1: reserve, y2: reserve, stroke: "#e53935", "stroke-dasharray": "4 3" }, plot);
  el("polyline", { points: pts.join(" "), fill: "none", stroke: "#1e88e5", "stroke-width": 1.5 }, plot);
  const u = state.vehicles.ugv;
  document.getElementById("ugv-state").textContent = u ? (u.phase + (u.ins_id ? " (ins_id " + u.ins_id + ")" : "")) : "-";
}

const COLORS = { takeoff_from_UGV: "#8e24aa", move_to_location: "#1e88e5", land_on_UGV: "#e53935",
  allow_takeoff_from_UGV: "#ab47bc", allow_land_on_UGV: "#ef5350", emergency_land: "#000", recover_UAV: "#000" };

function drawTimeline(state) {
  const g = clear("timeline");
  const t1 = Math.max(state.t, 1);
  const X = t => 40 + 355 * t / t1;
  const lanes = { uav: 30, ugv: 80 };
  for (const [v, y] of Object.entries(lanes)) el("text", { x: 2, y: y + 12, class: "label-text" }, g).textContent = v.toUpperCase();
  for (const a of state.actions) {
    if (a.status !== "done") continue;
    const y = lanes[a.vehicle];
    el("rect", { x: X(a.start_s), y: y, width: Math.max(1, X(a.end_s) - X(a.start_s)), height: 18,
      fill: COLORS[a.type] || "#999", opacity: a.type === "move_to_location" ? 0.55 : 0.9 }, g);
  }
  for (const e of state.events) {
    if (e.changed || e.kind === "resolve" || e.kind === "targets") {
      const x = X(e.time_s);
      el("line", { x1: x, x2: x, y1: 10, y2: 140, stroke: e.kind === "targets" ? "#8e24aa" : "#ff6f00", "stroke-width": 1.5 }, g);
    }
  }
  el("line", { x1: X(state.t), x2: X(state.t), y1: 0, y2: 150, stroke: "#263238", "stroke-dasharray": "2 2" }, g);
  el("text", { x: 40, y: 145, class: "label-text" }, g).textContent = "0 s";
  el("text", { x: 355, y: 145, class: "label-text" }, g).textContent = t1.toFixed(0) + " s";
}

function drawStatus(state) {
  document.getElementById("title").textContent = "coroute mission " + state.mission;
  document.getElementById("clock").textContent = state.t.toFixed(1) + " s";
  document.getElementById("sortie").textContent = state.sortie + (state.airborne_sortie ? " (in the air)" : "");
  const total = state.served.length + state.pending.length;
  document.getElementById("served").textContent = state.served.length + " / " + total;
  document.getElementById("inserted").textContent = state.inserted.length;
  document.getElementById("replans").textContent = state.replans + " (" + state.resolves + " re-solves)";
  document.getElementById("version").textContent = state.version;
  document.getElementById("outcome").textContent = state.outcome ?
    state.outcome + (state.mission_time_s !== null ? " in " + state.mission_time_s.toFixed(1) + " s" : "") : "";
  const list = document.getElementById("events");
  while (list.firstChild) list.removeChild(list.firstChild);
  for (const e of state.events.slice().reverse().slice(0, 30)) {
    const li = document.createElement("li");
    li.textContent = e.time_s.toFixed(1) + " s  " + e.kind + (e.vehicle ? " " + e.vehicle : "") +
      (e.ins_id ? " #" + e.ins_id : "") + (e.changed ? " (changed)" : "");
    list.appendChild(li);
  }
}

function render(state) {
  if (!mission || !state.nodes) return;
  drawMap(state.nodes);
  drawNodes(state);
  drawVehicles(state);
  drawEnergy(state);
  drawTimeline(state);
  drawStatus(state);
  document.body.dataset.t = state.t;
}

async function start() {
  mission = await (await fetch("map.json")).json();
  const first = await (await fetch("state.json")).json();
  if (first.nodes) render(first);
  const events = new EventSource("events");
  events.onmessage = m => render(JSON.parse(m.data));
}
start();
