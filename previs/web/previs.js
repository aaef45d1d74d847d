// The previsualiser's page: files in, the library's WebAssembly module (spotlight-previs)
// loads, compiles and lights them, WebGL draws what it returns. No lighting is computed here.
// Everything a file holds (names, messages) reaches the page as textContent only.
'use strict';
const T0 = performance.now();

const OP = { ADD_FILE: 1, LOAD: 2, RENDER: 3, AIM_AT: 4, BUILD_RS: 5, SAVED_MAP: 6, COST: 7, POSITIONS: 8, DESCRIBE: 9 };
const $ = (id) => document.getElementById(id);
const enc = new TextEncoder();
const dec = new TextDecoder();

const state = {
  ex: null, scene: null, map: null, info: null, positions: new Float32Array(0),
  frame: null, loadMs: 0, frameMs: 0, renderMs: 0, drag: null,
  cam: { yaw: -0.6, pitch: 0.55, dist: 16, target: [0, 0, 1] },
};

// ---- the module ----------------------------------------------------------------------------
function call(op, input) {
  const ex = state.ex;
  const bytes = typeof input === 'string' ? enc.encode(input) : input;
  const p = ex.previs_input(bytes.length);
  new Uint8Array(ex.memory.buffer, p, bytes.length).set(bytes);
  const rc = ex.previs_call(op);
  const out = new Uint8Array(ex.memory.buffer, ex.previs_output(), ex.previs_output_len()).slice();
  return { ok: rc === 0, out };
}
const text = (r) => dec.decode(r.out);

function addFile(name, bytes) {
  const nameBytes = enc.encode(name);
  const input = new Uint8Array(nameBytes.length + 1 + bytes.length);
  input.set(nameBytes, 0);
  input.set(bytes, nameBytes.length + 1);
  const r = call(OP.ADD_FILE, input);
  if (!r.ok) throw new Error(text(r));
  return text(r);
}

// Loads the current scene and map; on an error shows it and keeps what was shown.
function load(scene, map) {
  const t0 = performance.now();
  const r = call(OP.LOAD, [scene, map, $('unit').value, $('scale').value].join('\n'));
  state.loadCallMs = performance.now() - t0;
  if (!r.ok) { showError(text(r)); return false; }
  showError('');
  state.scene = scene; state.map = map;
  state.info = JSON.parse(text(r));
  const pos = call(OP.POSITIONS, '').out;
  state.positions = new Float32Array(pos.buffer, pos.byteOffset, pos.length / 4);
  frameCamera();
  refresh();
  state.loadMs = performance.now() - t0;
  return true;
}

function showError(message) { $('error').textContent = message; }

// Lights every LED in the chosen tier and output curve (the module's work) and draws.
function relight() {
  const n = state.positions.length / 3;
  const t0 = performance.now();
  const r = call(OP.RENDER, new Uint8Array([+$('tier').value, +$('gamma').value]));
  if (!r.ok) { showError(text(r)); return; }
  const b = r.out.buffer;
  state.frame = {
    raw: new Uint32Array(b, 0, 3 * n),
    error: new Float32Array(b, 12 * n, n),
    bytes: new Uint8Array(b, 16 * n, 3 * n),
  };
  state.renderMs = performance.now() - t0;
  uploadColours();
  draw();
  state.frameMs = performance.now() - t0;
  showFrame();
}

function refresh() {
  relight();
  const tier = new Uint8Array([+$('tier').value]);
  const cost = JSON.parse(text(call(OP.COST, tier)));
  $('cost').textContent = cost.row === null
    ? 'the f64 reference runs on no MCU'
    : `${state.info.lights.length} lights × ${state.info.leds} LEDs, ${cost.row}:\n` +
      `Cortex-M0: ${cost.m0PerLightPoint} cycles/light-point → ${fmt(cost.m0Cycles)} cycles/frame ` +
      `(${cost.m0Ms16MHz.toFixed(2)} ms at 16 MHz)\n` +
      `Cortex-M4F: ${cost.m4fPerLightPoint} instructions/light-point → ${fmt(cost.m4fInstructions)} ` +
      `/frame (${cost.m4fMs64MHz.toFixed(2)} ms at 64 MHz)`;
  $('buildrs').textContent = text(call(OP.BUILD_RS, tier));
  const lights = $('lights'); lights.replaceChildren();
  state.info.lights.forEach((l, i) => {
    const li = document.createElement('li');
    li.textContent = `${i}: ${l.name === null ? '(no name)' : l.name} at ${l.origin}`;
    lights.appendChild(li);
  });
  const warnings = $('warnings'); warnings.replaceChildren();
  for (const w of state.info.warnings) {
    const li = document.createElement('li'); li.textContent = w; warnings.appendChild(li);
  }
  $('files-now').textContent = `${state.scene} + ${state.map} (${state.info.unit})`;
}

const fmt = (v) => Math.round(v).toLocaleString('en');

function showFrame() {
  const f = state.frame; let max = 0;
  for (const e of f.error) max = Math.max(max, e);
  const aims = state.info.aims.length ? `\nre-aimed (--aim): ${state.info.aims.join(' ')}` : '';
  $('frame').textContent = `${state.info.leds} LEDs in ${state.info.runs} runs, ${state.info.lights.length} lights\n` +
    `lit in ${state.renderMs.toFixed(2)} ms, frame ${state.frameMs.toFixed(2)} ms; ` +
    `max |tier − reference| = ${max.toFixed(2)} q${aims}`;
}

// ---- WebGL ---------------------------------------------------------------------------------
const canvas = $('gl');
const gl = canvas.getContext('webgl', { preserveDrawingBuffer: true, antialias: true });
const T1 = performance.now();
if (!gl) document.addEventListener('DOMContentLoaded', () => showError('WebGL is not available: the levels are computed, not drawn'));
const VS = `attribute vec3 p; attribute vec3 c; uniform mat4 m; uniform float s; varying vec3 v;
  void main() { gl_Position = m * vec4(p, 1.0); gl_PointSize = s; v = c; }`;
const FS = `precision mediump float; varying vec3 v; uniform float round;
  void main() { if (round > 0.5 && length(gl_PointCoord - 0.5) > 0.5) discard; gl_FragColor = vec4(v, 1.0); }`;
function shader(type, src) {
  if (!gl) return null;
  const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s); return s;
}
let prog = null, loc = null, buf = null;
if (gl) {
  prog = gl.createProgram();
  gl.attachShader(prog, shader(gl.VERTEX_SHADER, VS));
  gl.attachShader(prog, shader(gl.FRAGMENT_SHADER, FS));
  gl.linkProgram(prog);
  loc = { p: gl.getAttribLocation(prog, 'p'), c: gl.getAttribLocation(prog, 'c'),
    m: gl.getUniformLocation(prog, 'm'), s: gl.getUniformLocation(prog, 's'), round: gl.getUniformLocation(prog, 'round') };
  buf = { pos: gl.createBuffer(), lit: gl.createBuffer(), err: gl.createBuffer(), lp: gl.createBuffer(), lc: gl.createBuffer() };
}

function uploadColours() {
  if (!gl) return;
  const f = state.frame, n = f.error.length;
  const lit = new Float32Array(3 * n), err = new Float32Array(3 * n);
  for (let i = 0; i < 3 * n; i++) lit[i] = f.bytes[i] / 255;
  for (let i = 0; i < n; i++) {
    const e = f.error[i];
    const t = Math.min(1, e / 4);
    const c = e <= 0.5 ? [0.15, 0.35, 0.15] : [t, 1 - Math.abs(2 * t - 1) * 0.6, 1 - t];
    err.set(c, 3 * i);
  }
  gl.bindBuffer(gl.ARRAY_BUFFER, buf.pos); gl.bufferData(gl.ARRAY_BUFFER, state.positions, gl.STATIC_DRAW);
  gl.bindBuffer(gl.ARRAY_BUFFER, buf.lit); gl.bufferData(gl.ARRAY_BUFFER, lit, gl.DYNAMIC_DRAW);
  gl.bindBuffer(gl.ARRAY_BUFFER, buf.err); gl.bufferData(gl.ARRAY_BUFFER, err, gl.DYNAMIC_DRAW);
}

// Floor grid, cones and aim points, as lines and points.
function sceneLines() {
  const p = [], c = [];
  const line = (a, b, col) => { p.push(...a, ...b); c.push(...col, ...col); };
  for (let k = -5; k <= 5; k++) {
    line([k, -5, 0], [k, 5, 0], [0.22, 0.22, 0.22]);
    line([-5, k, 0], [5, k, 0], [0.22, 0.22, 0.22]);
  }
  for (const l of state.info.lights) {
    const col = l.on ? l.color : [0.4, 0.4, 0.4];
    const rim = l.outline;
    for (let k = 0; k < 24; k++) {
      const a = rim.slice(3 * k, 3 * k + 3), b = rim.slice(3 * ((k + 1) % 24), 3 * ((k + 1) % 24) + 3);
      line(a, b, col);
      if (k % 6 === 0) line(l.location, a, col);
    }
    line(l.location, l.aim, [0.8, 0.8, 0.8]);
  }
  return { p: new Float32Array(p), c: new Float32Array(c) };
}

function mat() {
  const { yaw, pitch, dist, target } = state.cam;
  const eye = [target[0] + dist * Math.cos(pitch) * Math.cos(yaw), target[1] + dist * Math.cos(pitch) * Math.sin(yaw),
    target[2] + dist * Math.sin(pitch)];
  const f = norm(sub(target, eye)), s = norm(cross(f, [0, 0, 1])), u = cross(s, f);
  const view = [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
    -dot(s, eye), -dot(u, eye), dot(f, eye), 1];
  const aspect = (canvas.width / 2) / canvas.height, fov = 0.8, near = 0.05, far = 500;
  const t = 1 / Math.tan(fov / 2);
  const proj = [t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, 2 * far * near / (near - far), 0];
  return mul(proj, view);
}
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => { const n = Math.hypot(...a) || 1; return a.map((v) => v / n); };
function mul(a, b) {
  const o = new Array(16).fill(0);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) o[j * 4 + i] += a[k * 4 + i] * b[j * 4 + k];
  return o;
}
function project(m, p) {
  const x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  if (w <= 0) return null;
  const r = canvas.getBoundingClientRect();
  return [(x / w + 1) / 2 * r.width / 2, (1 - y / w) / 2 * r.height];
}

function resize() {
  const r = canvas.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
  const w = Math.max(2, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
  // Setting a canvas's size, even to the same, reallocates its drawing buffer.
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
}

function draw() {
  if (!state.frame || !gl) return;
  resize();
  const m = mat(), half = canvas.width / 2, n = state.positions.length / 3;
  const lines = sceneLines();
  gl.clearColor(0.07, 0.07, 0.08, 1); gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST); gl.useProgram(prog);
  gl.uniformMatrix4fv(loc.m, false, m);
  const dpr = window.devicePixelRatio || 1;
  const size = Math.max(3, Math.min(12, 900 / Math.sqrt(n + 1))) * dpr;
  for (const [view, colours] of [[0, buf.lit], [1, buf.err]]) {
    gl.viewport(view * half, 0, half, canvas.height);
    gl.uniform1f(loc.round, 0);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf.lp); gl.bufferData(gl.ARRAY_BUFFER, lines.p, gl.DYNAMIC_DRAW);
    gl.vertexAttribPointer(loc.p, 3, gl.FLOAT, false, 0, 0); gl.enableVertexAttribArray(loc.p);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf.lc); gl.bufferData(gl.ARRAY_BUFFER, lines.c, gl.DYNAMIC_DRAW);
    gl.vertexAttribPointer(loc.c, 3, gl.FLOAT, false, 0, 0); gl.enableVertexAttribArray(loc.c);
    gl.drawArrays(gl.LINES, 0, lines.p.length / 3);
    gl.uniform1f(loc.round, 1); gl.uniform1f(loc.s, size);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf.pos); gl.vertexAttribPointer(loc.p, 3, gl.FLOAT, false, 0, 0);
    gl.bindBuffer(gl.ARRAY_BUFFER, colours); gl.vertexAttribPointer(loc.c, 3, gl.FLOAT, false, 0, 0);
    gl.drawArrays(gl.POINTS, 0, n);
    // The aim points, white, on top.
    const aims = new Float32Array(state.info.lights.flatMap((l) => l.aim));
    gl.disable(gl.DEPTH_TEST);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf.lp); gl.bufferData(gl.ARRAY_BUFFER, aims, gl.DYNAMIC_DRAW);
    gl.vertexAttribPointer(loc.p, 3, gl.FLOAT, false, 0, 0);
    gl.disableVertexAttribArray(loc.c); gl.vertexAttrib3f(loc.c, 1, 1, 1);
    gl.uniform1f(loc.s, 11 * dpr);
    gl.drawArrays(gl.POINTS, 0, aims.length / 3);
    gl.enable(gl.DEPTH_TEST);
  }
  labels(m);
}

function labels(m) {
  const box = $('labels'); box.replaceChildren();
  state.info.lights.forEach((l, i) => {
    const at = project(m, l.location);
    if (!at) return;
    const d = document.createElement('div');
    d.className = 'label';
    d.textContent = l.name === null ? `#${i}` : l.name;
    d.style.left = `${at[0]}px`; d.style.top = `${at[1]}px`;
    box.appendChild(d);
  });
}

function frameCamera() {
  const p = state.positions; if (!p.length) return;
  let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  const grow = (x, y, z) => { lo = [Math.min(lo[0], x), Math.min(lo[1], y), Math.min(lo[2], z)]; hi = [Math.max(hi[0], x), Math.max(hi[1], y), Math.max(hi[2], z)]; };
  for (let i = 0; i < p.length; i += 3) grow(p[i], p[i + 1], p[i + 2]);
  for (const l of state.info.lights) grow(...l.location);
  state.cam.target = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  state.cam.dist = Math.max(2, 1.6 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
}

// ---- pointer: orbit, pan, zoom, drag an aim point ------------------------------------------
function handleScreen(i) {
  const at = project(mat(), state.info.lights[i].aim);
  const r = canvas.getBoundingClientRect();
  return at && [r.left + at[0], r.top + at[1]];
}

// The world point under the pointer on the horizontal plane z = z0, or null.
function onPlane(cx, cy, z0) {
  const r = canvas.getBoundingClientRect();
  const x = ((cx - r.left) / (r.width / 2)) * 2 - 1, y = 1 - ((cy - r.top) / r.height) * 2;
  const inv = invert(mat()); if (!inv) return null;
  const un = (v) => { const o = [0, 0, 0, 0]; for (let i = 0; i < 4; i++) for (let k = 0; k < 4; k++) o[i] += inv[k * 4 + i] * v[k]; return [o[0] / o[3], o[1] / o[3], o[2] / o[3]]; };
  const a = un([x, y, -1, 1]), b = un([x, y, 1, 1]), d = sub(b, a);
  if (Math.abs(d[2]) < 1e-9) return null;
  const t = (z0 - a[2]) / d[2];
  return t > 0 ? [a[0] + t * d[0], a[1] + t * d[1], z0] : null;
}
function invert(m) {
  const a = m.slice(), inv = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (let c = 0; c < 4; c++) {
    let p = c; for (let r = c + 1; r < 4; r++) if (Math.abs(a[c * 4 + r]) > Math.abs(a[c * 4 + p])) p = r;
    if (Math.abs(a[c * 4 + p]) < 1e-12) return null;
    for (let k = 0; k < 4; k++) { [a[k * 4 + c], a[k * 4 + p]] = [a[k * 4 + p], a[k * 4 + c]]; [inv[k * 4 + c], inv[k * 4 + p]] = [inv[k * 4 + p], inv[k * 4 + c]]; }
    const d = a[c * 4 + c];
    for (let k = 0; k < 4; k++) { a[k * 4 + c] /= d; inv[k * 4 + c] /= d; }
    for (let r = 0; r < 4; r++) if (r !== c) {
      const f = a[c * 4 + r];
      for (let k = 0; k < 4; k++) { a[k * 4 + r] -= f * a[k * 4 + c]; inv[k * 4 + r] -= f * inv[k * 4 + c]; }
    }
  }
  return inv;
}

canvas.addEventListener('contextmenu', (e) => e.preventDefault());
canvas.addEventListener('pointerdown', (e) => {
  if (!state.info) return;
  canvas.setPointerCapture(e.pointerId);
  let best = -1, bestD = 14;
  state.info.lights.forEach((l, i) => {
    const s = handleScreen(i); if (!s) return;
    const d = Math.hypot(s[0] - e.clientX, s[1] - e.clientY);
    if (d < bestD) { best = i; bestD = d; }
  });
  if (best >= 0 && e.button === 0 && !e.shiftKey) state.drag = { kind: 'aim', light: best, z: state.info.lights[best].aim[2] };
  else state.drag = { kind: e.button === 2 || e.shiftKey ? 'pan' : 'orbit', x: e.clientX, y: e.clientY };
});
canvas.addEventListener('pointermove', (e) => {
  const d = state.drag; if (!d) return;
  if (d.kind === 'aim') {
    const p = onPlane(e.clientX, e.clientY, d.z); if (!p) return;
    const r = call(OP.AIM_AT, `${d.light} ${p[0]} ${p[1]} ${p[2]}`);
    if (!r.ok) { showError(text(r)); return; }
    state.info = JSON.parse(text(r));
    relight();
    $('buildrs').textContent = text(call(OP.BUILD_RS, new Uint8Array([+$('tier').value])));
    return;
  }
  const dx = e.clientX - d.x, dy = e.clientY - d.y; d.x = e.clientX; d.y = e.clientY;
  const c = state.cam;
  if (d.kind === 'orbit') { c.yaw -= dx * 0.008; c.pitch = Math.max(-1.5, Math.min(1.5, c.pitch + dy * 0.008)); }
  else {
    const k = c.dist * 0.0015, s = [-Math.sin(c.yaw), Math.cos(c.yaw), 0];
    const u = [-Math.cos(c.yaw) * Math.sin(c.pitch), -Math.sin(c.yaw) * Math.sin(c.pitch), Math.cos(c.pitch)];
    c.target = c.target.map((v, i) => v - k * dx * s[i] + k * dy * u[i]);
  }
  draw();
});
const end = () => { state.drag = null; };
canvas.addEventListener('pointerup', end);
canvas.addEventListener('pointercancel', end);
canvas.addEventListener('wheel', (e) => { e.preventDefault(); state.cam.dist *= Math.exp(e.deltaY * 0.001); draw(); }, { passive: false });
window.addEventListener('resize', draw);

// ---- files ---------------------------------------------------------------------------------
const SCENE = /\.(wrl|wrz|x3dv|x3dvz|x3d|x3dz|gz)$/i, MAP = /\.(json|csv)$/i;
async function openFiles(list) {
  try { await openFilesNow(list); } catch (e) { showError(String(e)); } finally { state.opened = (state.opened || 0) + 1; }
}
async function openFilesNow(list) {
  const t0 = performance.now();
  let scene = state.scene, map = state.map;
  const notes = [];
  for (const file of list) {
    const bytes = new Uint8Array(await file.arrayBuffer());
    try { const note = addFile(file.name, bytes); if (note) notes.push(note); } catch (e) { showError(e.message); return; }
    if (MAP.test(file.name)) map = file.name;
    else if (SCENE.test(file.name) && scene === state.scene) scene = file.name;
  }
  if (load(scene, map)) {
    state.loadMs = performance.now() - t0;
    for (const n of notes) { const li = document.createElement('li'); li.textContent = `note: ${n}`; $('warnings').prepend(li); }
  }
}
$('files').addEventListener('change', (e) => openFiles([...e.target.files]));
document.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
document.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
document.addEventListener('drop', (e) => { e.preventDefault(); document.body.classList.remove('dragging'); openFiles([...e.dataTransfer.files]); });
for (const id of ['unit', 'scale']) $(id).addEventListener('change', () => state.scene && load(state.scene, state.map));
for (const id of ['tier', 'gamma']) $(id).addEventListener('change', () => state.info && refresh());
$('save').addEventListener('click', () => {
  const r = call(OP.SAVED_MAP, '');
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([r.out], { type: 'application/json' }));
  a.download = state.map.replace(/\.[^.]*$/, '') + '.points.json';
  a.click();
});

// What the check (previs/check.py) reads and drives.
window.previs = {
  ready: false,
  timings: {},
  snapshot: () => ({ scene: state.scene, map: state.map, unit: $('unit').value, leds: state.info.leds,
    raw: Array.from(state.frame.raw), bytes: Array.from(state.frame.bytes), aims: state.info.aims,
    maxError: state.frame.error.reduce((m, e) => Math.max(m, e), 0),
    error: $('error').textContent, opened: state.opened || 0, loadMs: state.loadMs }),
  handleScreen,
  savedMap: () => text(call(OP.SAVED_MAP, '')),
  buildRs: () => $('buildrs').textContent,
  // A drag's step: re-aim light `i` at its own aim point (the module re-aims every tier and
  // recomputes the reference for the error view), then light and draw.
  benchAim(i, frames) {
    const t = [];
    for (let k = 0; k < frames; k++) {
      const t0 = performance.now(), p = state.info.lights[i].aim;
      const r = call(OP.AIM_AT, `${i} ${p[0]} ${p[1]} ${p[2]}`);
      if (!r.ok) throw new Error(text(r));
      state.info = JSON.parse(text(r));
      relight();
      t.push(performance.now() - t0);
    }
    t.sort((a, b) => a - b);
    return t[t.length >> 1];
  },
  bench(frames) {
    const t = [];
    for (let i = 0; i < frames; i++) { relight(); t.push(state.frameMs); }
    t.sort((a, b) => a - b);
    return { median: t[t.length >> 1], render: state.renderMs };
  },
};

// ---- start: the module, then the demo stage and its map ------------------------------------
(async function start() {
  const t = window.previs.timings;
  t.scriptTop = T0;
  t.webgl = T1;
  t.scriptStart = performance.now();
  const bin = atob(PREVIS_WASM), bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  t.decoded = performance.now();
  const { instance } = await WebAssembly.instantiate(bytes, {});
  state.ex = instance.exports;
  t.instantiated = performance.now();
  for (const [name, body] of Object.entries(PREVIS_DEMO.files)) addFile(name, enc.encode(body));
  $('unit').value = PREVIS_DEMO.unit;
  t.added = performance.now();
  load(PREVIS_DEMO.scene, PREVIS_DEMO.map);
  t.loaded = performance.now();
  t.loadCall = state.loadCallMs;
  t.firstRender = state.renderMs;
  window.previs.loadMs = performance.now();
  window.previs.ready = true;
})().catch((e) => showError(`the module did not start: ${e}`));
