// The trispace replay page: draws the frames `trispace view` embedded (script#trispace-data) with
// three.js. Geometry is computed by the library (src/io/replay.cpp); this file only draws it.
// What the colours mean: docs/viewer.md.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { Line2 } from "three/examples/jsm/lines/Line2.js";
import { LineGeometry } from "three/examples/jsm/lines/LineGeometry.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";

// ---------------------------------------------------------------------------------------------
// Colours (docs/viewer.md lists them; keep the two in step)

const NEAR = 0.05; // within 5% of the force range from a bound: slack-near or saturation-near
const COLOURS = {
  slack: new THREE.Color("#1565ff"),
  mid: [new THREE.Color("#2ca02c"), new THREE.Color("#e6c200"), new THREE.Color("#ff7f0e")],
  saturated: new THREE.Color("#e0102f"),
  unknown: new THREE.Color("#9aa3ad"),
  link: new THREE.Color("#4a5568"),
  linkFailed: new THREE.Color("#c62828"),
  joint: new THREE.Color("#ffb000"),
  attachment: new THREE.Color("#222222"),
  reference: new THREE.Color("#111111"),
  failure: new THREE.Color("#ff0000"),
  closest: new THREE.Color("#c000c0"),
};
const RUN_COLOURS = { run: "#1f77b4", before: "#d62728", after: "#1f77b4" };

// The colour of a cable at force f with bounds [lo, hi].
function tensionColour(f, lo, hi, out) {
  if (f === null || !Number.isFinite(f)) return out.copy(COLOURS.unknown);
  const range = hi - lo;
  const u = range > 0 ? (f - lo) / range : 0.5;
  if (u <= NEAR) return out.copy(COLOURS.slack);
  if (u >= 1 - NEAR) return out.copy(COLOURS.saturated);
  const v = (u - NEAR) / (1 - 2 * NEAR);
  const [a, b, c] = COLOURS.mid;
  return v < 0.5 ? out.copy(a).lerp(b, v * 2) : out.copy(b).lerp(c, v * 2 - 1);
}

function tensionCss(f, lo, hi) {
  return "#" + tensionColour(f, lo, hi, new THREE.Color()).getHexString();
}

// ---------------------------------------------------------------------------------------------
// Data

const data = JSON.parse(document.getElementById("trispace-data").textContent);
const runs = data.runs;
const tEnd = Math.max(...runs.map((r) => r.t[r.t.length - 1]));

function frameAt(run, time) {
  const t = run.t;
  let lo = 0;
  let hi = t.length - 1;
  if (time >= t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

function vec(flat, index, out) {
  return out.set(flat[3 * index], flat[3 * index + 1], flat[3 * index + 2]);
}

function unionBox() {
  const box = new THREE.Box3();
  for (const r of runs) {
    box.expandByPoint(new THREE.Vector3(...r.box.min));
    box.expandByPoint(new THREE.Vector3(...r.box.max));
  }
  box.expandByPoint(new THREE.Vector3(0, 0, 0)); // the base frame
  return box;
}

// ---------------------------------------------------------------------------------------------
// Scene: one per run (side by side draws two), sharing one camera

THREE.Object3D.DEFAULT_UP.set(0, 0, 1); // models are z-up (gravity along -z)
const box = unionBox();
const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.1);
const centre = box.getCenter(new THREE.Vector3());
const Y = new THREE.Vector3(0, 1, 0);
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16, 1);
const unitSphere = new THREE.SphereGeometry(1, 20, 14);

function placeCylinder(mesh, a, b, radius) {
  const d = new THREE.Vector3().subVectors(b, a);
  const length = d.length();
  mesh.visible = length > 1e-9;
  if (!mesh.visible) return;
  mesh.position.addVectors(a, b).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(Y, d.divideScalar(length));
  mesh.scale.set(radius, length, radius);
}

// Paths as screen-space lines a few pixels wide (WebGL draws plain lines one pixel wide).
const lineMaterials = [];
function line(points, options) {
  const geometry = new LineGeometry();
  geometry.setPositions(points);
  const material = new LineMaterial(options);
  lineMaterials.push(material);
  const object = new Line2(geometry, material);
  object.computeLineDistances();
  return object;
}

class RunScene {
  constructor(run) {
    this.run = run;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color("#eef1f5");
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, -1.5, 2.5).multiplyScalar(size);
    this.scene.add(sun);
    this.addFrameAndFloor();

    const linkRadius = 0.012 * size;
    this.linkRadius = linkRadius;
    this.cableRadius = 0.0035 * size;
    this.linkMaterial = new THREE.MeshStandardMaterial({ color: COLOURS.link, roughness: 0.6 });
    const jointMaterial = new THREE.MeshStandardMaterial({ color: COLOURS.joint, roughness: 0.4 });
    const attachmentMaterial = new THREE.MeshStandardMaterial({ color: COLOURS.attachment });
    this.links = run.links.map(() => this.add(new THREE.Mesh(unitCylinder, this.linkMaterial)));
    this.joints = run.links.map(() => {
      const m = this.add(new THREE.Mesh(unitSphere, jointMaterial));
      m.scale.setScalar(linkRadius * 1.6);
      return m;
    });
    this.attachments = [];
    this.cables = run.cables.map((cable) => {
      const segments = [];
      for (let s = 0; s + 1 < cable.links.length; ++s)
        segments.push(this.add(new THREE.Mesh(unitCylinder, new THREE.MeshStandardMaterial({ roughness: 0.5 }))));
      for (let a = 0; a < cable.links.length; ++a) {
        const m = this.add(new THREE.Mesh(unitSphere, attachmentMaterial));
        m.scale.setScalar(this.cableRadius * 1.8);
        this.attachments.push(m);
      }
      return segments;
    });

    // The paths of every operational point: the reference dashed, the actual one drawn up to now.
    this.paths = run.paths.map((p) => {
      const reference = this.add(line(p.reference, {
        color: COLOURS.reference, linewidth: 1.5, dashed: true, dashSize: 0.01 * size, gapSize: 0.007 * size }));
      const actual = this.add(line(p.actual, { color: RUN_COLOURS[run.label], linewidth: 2.5 }));
      const tip = this.add(new THREE.Mesh(unitSphere, new THREE.MeshStandardMaterial({ color: RUN_COLOURS[run.label] })));
      tip.scale.setScalar(linkRadius * 1.1);
      const target = this.add(new THREE.Mesh(new THREE.TorusGeometry(1, 0.18, 8, 24),
        new THREE.MeshBasicMaterial({ color: COLOURS.reference })));
      target.scale.setScalar(linkRadius * 1.4);
      return { data: p, reference, actual, tip, target };
    });

    // The closest cable-link pair now: a short line between its two closest points.
    if (run.closest.length) {
      this.closest = this.add(new THREE.Mesh(unitCylinder, new THREE.MeshBasicMaterial({ color: COLOURS.closest })));
      this.closestEnds = [0, 1].map(() => {
        const m = this.add(new THREE.Mesh(unitSphere, new THREE.MeshBasicMaterial({ color: COLOURS.closest })));
        m.scale.setScalar(this.cableRadius * 1.6);
        return m;
      });
    }

    // Where a failed run stopped: a red halo around its last operational point.
    if (!run.success && run.paths.length) {
      const last = run.t.length - 1;
      const halo = this.add(new THREE.Mesh(unitSphere, new THREE.MeshBasicMaterial({
        color: COLOURS.failure, transparent: true, opacity: 0.35, depthWrite: false })));
      vec(run.paths[0].actual, last, halo.position);
      halo.scale.setScalar(linkRadius * 3.2);
    }
  }

  add(object) {
    this.scene.add(object);
    return object;
  }

  addFrameAndFloor() {
    const axes = new THREE.AxesHelper(0.2 * size); // the base frame: x red, y green, z blue
    this.scene.add(axes);
    const step = 10 ** Math.floor(Math.log10(size / 4));
    const extent = Math.ceil((1.6 * size) / step) * step;
    const grid = new THREE.GridHelper(extent, Math.round(extent / step), 0x8a96a3, 0xc5ccd4);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; the floor is x-y
    grid.position.set(centre.x, centre.y, box.min.z - 0.04 * size);
    this.scene.add(grid);
  }

  // Poses the robot at frame i.
  update(i) {
    const run = this.run;
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const n = run.links.length;
    const failedHere = !run.success && i === run.t.length - 1;
    this.linkMaterial.color.copy(failedHere ? COLOURS.linkFailed : COLOURS.link);
    for (let k = 0; k < n; ++k) {
      vec(run.joints, i * n + k, a);
      vec(run.ends, i * n + k, b);
      placeCylinder(this.links[k], a, b, this.linkRadius);
      this.joints[k].position.copy(a);
    }
    const m = run.cables.length;
    let first = 0;
    const perFrame = this.attachments.length;
    run.cables.forEach((cable, c) => {
      const f = run.forces[i * m + c];
      this.cables[c].forEach((segment, s) => {
        vec(run.attachments, i * perFrame + first + s, a);
        vec(run.attachments, i * perFrame + first + s + 1, b);
        placeCylinder(segment, a, b, this.cableRadius);
        tensionColour(f, cable.f_min, cable.f_max, segment.material.color);
      });
      for (let s = 0; s < cable.links.length; ++s)
        vec(run.attachments, i * perFrame + first + s, this.attachments[first + s].position);
      first += cable.links.length;
    });
    if (this.closest) {
      vec(run.closest, 2 * i, a);
      vec(run.closest, 2 * i + 1, b);
      placeCylinder(this.closest, a, b, this.cableRadius * 0.8);
      this.closestEnds[0].position.copy(a);
      this.closestEnds[1].position.copy(b);
    }
    for (const p of this.paths) {
      p.actual.geometry.instanceCount = i; // segments 0 .. i-1: the path up to frame i
      vec(p.data.actual, i, p.tip.position);
      vec(p.data.reference, i, p.target.position);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Renderer, camera, controls

const container = document.getElementById("scene");
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true });
} catch (error) {
  const message = document.getElementById("message");
  message.style.display = "flex";
  message.textContent = "This browser cannot draw WebGL here (" + error.message + "). " +
    "The page needs WebGL: try another browser or enable hardware acceleration.";
  throw error;
}
renderer.setPixelRatio(window.devicePixelRatio || 1);
container.prepend(renderer.domElement);

const camera = new THREE.PerspectiveCamera(40, 1, size * 0.005, size * 50);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
controls.screenSpacePanning = true;

// Look across the reference path's flattest direction, from a little above and aside (the star
// faces you), from as close as lets the whole robot fit a viewport of this aspect.
function frameCamera(aspect) {
  const pathBox = new THREE.Box3();
  for (const r of runs) for (const p of r.paths) for (let i = 0; i < p.reference.length / 3; ++i)
    pathBox.expandByPoint(vec(p.reference, i, new THREE.Vector3()));
  const extent = pathBox.isEmpty() ? new THREE.Vector3(1, 0, 1) : pathBox.getSize(new THREE.Vector3());
  const axis = ["x", "y", "z"].reduce((best, k) => (extent[k] < extent[best] ? k : best), "x");
  const direction = new THREE.Vector3();
  direction[axis] = 1;
  if (axis === "z") direction.add(new THREE.Vector3(0.5, -0.6, 0));
  else direction.add(new THREE.Vector3(axis === "x" ? 0 : 0.6, axis === "y" ? 0 : -0.6, 0.5));
  const half = THREE.MathUtils.degToRad(camera.fov / 2);
  const fit = Math.min(half, Math.atan(Math.tan(half) * aspect));
  camera.position.copy(centre).addScaledVector(direction.normalize(), (0.4 * size) / Math.sin(fit));
  controls.target.copy(centre);
  controls.update();
}

const scenes = runs.map((r) => new RunScene(r));
const labels = runs.map((r) => {
  const div = document.createElement("div");
  div.className = "label";
  div.style.color = RUN_COLOURS[r.label] || "#1f77b4";
  div.textContent = runLabel(r);
  container.append(div);
  return div;
});

function runLabel(r) {
  if (r.label === "run") return r.experiment;
  let text = r.label === "before" ? "before learning (θ0)" : "after learning (θ*)";
  if (Number.isFinite(r.P)) text += ", P = " + r.P.toPrecision(4);
  return text;
}

// Which runs are drawn: one, or (learn directories) both side by side.
let shown = runs.length > 1 ? runs.map((_, i) => i) : [0];

function viewportAspect() {
  return container.clientWidth / shown.length / Math.max(1, container.clientHeight);
}

function render() {
  const width = container.clientWidth;
  const height = container.clientHeight;
  renderer.setSize(width, height, false);
  renderer.setScissorTest(true);
  const w = width / shown.length;
  camera.aspect = w / height;
  camera.updateProjectionMatrix();
  labels.forEach((l) => (l.style.display = "none"));
  shown.forEach((index, slot) => {
    renderer.setViewport(slot * w, 0, w, height);
    for (const m of lineMaterials) m.resolution.set(w, height);
    renderer.setScissor(slot * w, 0, w, height);
    renderer.render(scenes[index].scene, camera);
    labels[index].style.display = "block";
    labels[index].style.left = slot * w + 8 + "px";
  });
}

// ---------------------------------------------------------------------------------------------
// Side panel: outcome, mode, readouts, time plots, cable tensions, legend

// Names come from the user's model and experiment files: text, never markup.
const ENTITIES = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" };
const escapeHtml = (text) => String(text).replace(/[&<>"]/g, (c) => ENTITIES[c]);
const fmt = (v, digits = 4) => (v === null || v === undefined || !Number.isFinite(v) ? "–" : v.toPrecision(digits));

document.getElementById("title").textContent = data.title;
document.title = data.title + ": trispace replay";

const outcome = document.getElementById("outcome");
for (const r of runs) {
  const div = document.createElement("div");
  const who = runs.length > 1 ? runLabel(r) + ": " : "";
  if (r.success) {
    div.className = "banner ok";
    div.textContent = `${who}success, ${r.steps} steps (${fmt(r.t[r.t.length - 1], 3)} s)`;
  } else {
    div.className = "banner failed";
    div.textContent = `${who}FAILED at t = ${fmt(r.failure_time, 4)} s: ${r.failure_reason || "no reason given"}` +
      " (red halo: where; the arm turns red at the last frame)";
  }
  outcome.append(div);
}

if (runs.length > 1) {
  const modes = document.getElementById("modes");
  const select = document.createElement("select");
  select.id = "mode";
  for (const [value, text] of [["both", "before and after, side by side"], ["0", "before learning only"],
    ["1", "after learning only"]]) select.add(new Option(text, value));
  select.addEventListener("change", () => {
    shown = select.value === "both" ? runs.map((_, i) => i) : [Number(select.value)];
    frameCamera(viewportAspect());
    update();
  });
  const label = document.createElement("label");
  label.append("show ", select);
  modes.append(label);
}

const seriesKeys = [];
for (const r of runs) for (const s of r.series) if (!seriesKeys.some((k) => k.key === s.key)) seriesKeys.push(s);
const plotsDiv = document.getElementById("plots");
const plots = seriesKeys.map((s) => {
  const head = document.createElement("div");
  head.className = "plotname";
  const name = document.createElement("span");
  name.textContent = s.label + (s.unit ? ` (${s.unit})` : "");
  const value = document.createElement("span");
  head.append(name, value);
  const canvas = document.createElement("canvas");
  canvas.className = "plot";
  canvas.addEventListener("click", (e) => {
    const rect = canvas.getBoundingClientRect();
    setTime(((e.clientX - rect.left) / rect.width) * tEnd);
  });
  plotsDiv.append(head, canvas);
  return { key: s.key, canvas, value };
});

function seriesOf(run, key) {
  return run.series.find((s) => s.key === key);
}

function drawPlot(plot, time) {
  const canvas = plot.canvas;
  const ratio = window.devicePixelRatio || 1;
  canvas.width = canvas.clientWidth * ratio;
  canvas.height = canvas.clientHeight * ratio;
  const g = canvas.getContext("2d");
  g.scale(ratio, ratio);
  const W = canvas.clientWidth;
  const H = canvas.clientHeight;
  let lo = Infinity;
  let hi = -Infinity;
  for (const r of runs) for (const v of seriesOf(r, plot.key)?.values || [])
    if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!Number.isFinite(lo)) return;
  if (lo > 0) lo = 0; // errors and distances from zero
  if (hi - lo < 1e-12) hi = lo + 1;
  const pad = 3;
  const x = (t) => (t / tEnd) * W;
  const y = (v) => H - pad - ((v - lo) / (hi - lo)) * (H - 2 * pad);
  g.fillStyle = "#f6f8fa";
  g.fillRect(0, 0, W, H);
  g.strokeStyle = "#d5dbe3";
  g.beginPath(); g.moveTo(0, y(0)); g.lineTo(W, y(0)); g.stroke();
  for (const r of runs) {
    const s = seriesOf(r, plot.key);
    if (!s) continue;
    g.strokeStyle = RUN_COLOURS[r.label] || "#1f77b4";
    g.lineWidth = 1.3;
    g.beginPath();
    let pen = false;
    s.values.forEach((v, i) => {
      if (v === null) { pen = false; return; }
      if (pen) g.lineTo(x(r.t[i]), y(v)); else g.moveTo(x(r.t[i]), y(v));
      pen = true;
    });
    g.stroke();
    if (!r.success && Number.isFinite(r.failure_time)) {
      g.strokeStyle = "#b00000";
      g.setLineDash([2, 3]);
      g.beginPath(); g.moveTo(x(r.failure_time), 0); g.lineTo(x(r.failure_time), H); g.stroke();
      g.setLineDash([]);
    }
  }
  g.fillStyle = "#5a6573";
  g.font = "10px sans-serif";
  g.fillText(fmt(hi, 3), 2, 10);
  g.fillText(fmt(lo, 3), 2, H - 2);
  g.strokeStyle = "#111";
  g.lineWidth = 1;
  g.beginPath(); g.moveTo(x(time), 0); g.lineTo(x(time), H); g.stroke();
  plot.value.textContent = runs.map((r) => fmt(seriesOf(r, plot.key)?.values[frameAt(r, time)], 3)).join(" | ");
}

function updateNow(time) {
  const rows = [["t (s)", ...runs.map((r) => fmt(r.t[frameAt(r, time)], 4))]];
  for (const s of seriesKeys)
    rows.push([s.label + (s.unit ? ` (${s.unit})` : ""),
      ...runs.map((r) => fmt(seriesOf(r, s.key)?.values[frameAt(r, time)], 4))]);
  rows.push(["closest pair", ...runs.map((r) => {
    const pair = r.closest_pair[frameAt(r, time)];
    return pair ? escapeHtml(`${r.cables[pair[0]].name} – ${r.links[pair[1] - 1].name}`) : "–";
  })]);
  const head = runs.length > 1 ? `<tr><td></td>${runs.map((r) => `<td class="num">${r.label}</td>`).join("")}</tr>` : "";
  document.getElementById("now").innerHTML = head + rows.map((row) =>
    `<tr><td>${row[0]}</td>${row.slice(1).map((v) => `<td class="num">${v}</td>`).join("")}</tr>`).join("");
}

function updateCables(time) {
  const html = [];
  runs[0].cables.forEach((cable, c) => {
    const cells = runs.map((r) => {
      const f = r.forces[frameAt(r, time) * r.cables.length + c];
      const u = Math.min(1, Math.max(0, (f - cable.f_min) / (cable.f_max - cable.f_min || 1)));
      return `<td><div class="forcebar"><span style="width:${(100 * u).toFixed(1)}%;background:${
        tensionCss(f, cable.f_min, cable.f_max)}"></span></div></td><td class="num">${fmt(f, 3)}</td>`;
    });
    html.push(`<tr><td>${escapeHtml(cable.name)}</td>${cells.join("")}</tr>`);
  });
  document.getElementById("cables").innerHTML = html.join("") +
    `<tr><td colspan="${1 + 2 * runs.length}" class="small">N; bar from f_min to f_max (${
      runs[0].cables.map((c) => `${c.f_min}–${c.f_max}`).filter((v, i, a) => a.indexOf(v) === i).join(", ")} N)</td></tr>`;
}

document.getElementById("legend").innerHTML = `
  <div class="scale" style="background:linear-gradient(90deg,${COLOURS.slack.getStyle()} 0 5%,
    ${COLOURS.mid[0].getStyle()} 5%,${COLOURS.mid[1].getStyle()} 50%,${COLOURS.mid[2].getStyle()} 95%,
    ${COLOURS.saturated.getStyle()} 95% 100%)"></div>
  <div class="small" style="display:flex;justify-content:space-between"><span>f_min (slack-near)</span>
    <span>cable tension</span><span>(saturation-near) f_max</span></div>
  <table class="small">
  <tr><td><span class="swatch" style="background:${COLOURS.link.getStyle()}"></span>links,
    <span class="swatch" style="background:${COLOURS.joint.getStyle()};height:8px;width:8px;border-radius:4px"></span>joints</td></tr>
  <tr><td><span class="swatch" style="background:repeating-linear-gradient(90deg,#111 0 4px,transparent 4px 7px)"></span>reference path
    and target ring</td></tr>
  ${runs.map((r) => `<tr><td><span class="swatch" style="background:${RUN_COLOURS[r.label]}"></span>actual path up to now
    (${runs.length > 1 ? r.label : "the operational point"})</td></tr>`).join("")}
  <tr><td><span class="swatch" style="background:${COLOURS.closest.getStyle()}"></span>closest cable-link pair now
    (its two closest points)</td></tr>
  <tr><td><span class="swatch" style="background:${COLOURS.unknown.getStyle()}"></span>cable without a logged force</td></tr>
  <tr><td>base frame: x red, y green, z blue; floor grid ${fmt(10 ** Math.floor(Math.log10(size / 4)), 1)} m</td></tr>
  </table>`;

// ---------------------------------------------------------------------------------------------
// Time: slider, play, speed

const slider = document.getElementById("time");
slider.max = String(tEnd);
slider.step = String(tEnd / 5000);
const clock = document.getElementById("clock");
const playButton = document.getElementById("play");
const speed = document.getElementById("speed");
let time = 0;
let playing = false;
let last = null;

function update() {
  scenes.forEach((s) => s.update(frameAt(s.run, time)));
  clock.textContent = `t = ${time.toFixed(3)} / ${tEnd.toFixed(3)} s`;
  for (const p of plots) drawPlot(p, time);
  updateNow(time);
  updateCables(time);
  render();
}

function setTime(t) {
  time = Math.min(tEnd, Math.max(0, t));
  slider.value = String(time);
  update();
}

function setPlaying(on) {
  playing = on;
  if (on && time >= tEnd) setTime(0);
  playButton.textContent = on ? "❚❚ pause" : "▶ play";
  last = null;
  if (on) requestAnimationFrame(tick);
}

function tick(now) {
  if (!playing) return;
  if (last !== null) setTime(time + ((now - last) / 1000) * Number(speed.value));
  last = now;
  if (time >= tEnd) setPlaying(false);
  else requestAnimationFrame(tick);
}

slider.addEventListener("input", () => setTime(Number(slider.value)));
playButton.addEventListener("click", () => setPlaying(!playing));
window.addEventListener("keydown", (e) => {
  if (e.target.tagName === "SELECT") return;
  const dt = Math.min(...runs.map((r) => (r.t[r.t.length - 1] - r.t[0]) / Math.max(1, r.t.length - 1)));
  if (e.code === "Space") { setPlaying(!playing); e.preventDefault(); }
  if (e.code === "ArrowRight") setTime(time + dt);
  if (e.code === "ArrowLeft") setTime(time - dt);
});
controls.addEventListener("change", render);
window.addEventListener("resize", update);

frameCamera(viewportAspect());
setTime(0);
// For scripts driving the page (the browser tests): the time range and a setter.
window.trispaceReplay = { tEnd, setTime, frames: runs.map((r) => r.t.length) };
document.body.dataset.ready = "1";
