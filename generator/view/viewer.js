// eomc view: the scene of a model (bodies, elements, axes), its modes animated and its runs
// played, drawn with three.js. Embedded into the HTML that `eomc view` writes (view_html.cpp),
// imported by the page's loader with `three` and OrbitControls resolved to the inlined copies.
// State in the URL hash makes a frame reproducible: #case=NAME&mode=N&t=T&paused&ex=E&plot=COL
// (modes: t in periods of the mode; runs: t in seconds).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const palette = [0x4e79a7, 0xf28e2b, 0x59a14f, 0xb07aa1, 0x76b7b2, 0xedc948, 0xff9da7, 0x9c755f, 0xbab0ac, 0xe15759];
const elementColour = { spring: 0x2f6fdf, spring_damper: 0x2f6fdf, damper: 0x555555, contact: 0x1f9d55, beam: 0x8a5a2b, beam2: 0x8a5a2b, torsion: 0x9b3fbf };

function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function parseHash() {
  const h = {};
  for (const part of window.location.hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const [k, v] = part.split('=');
    h[decodeURIComponent(k)] = v === undefined ? true : decodeURIComponent(v);
  }
  return h;
}

const fmt = (x, d = 4) => (Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(2) : x.toFixed(d).replace(/\.?0+$/, '') || '0');

// A coil along +Y from 0 to 1 (scaled per frame to the spring's ends), radius 1.
function coilGeometry() {
  const turns = 8, n = 240, pts = [];
  for (let i = 0; i <= n; ++i) {
    const s = i / n, a = 2 * Math.PI * turns * s;
    const r = s < 0.06 || s > 0.94 ? 0.0 : 1.0;  // straight leads at both ends
    pts.push(new THREE.Vector3(r * Math.cos(a), s, r * Math.sin(a)));
  }
  return new THREE.TubeGeometry(new THREE.CatmullRomCurve3(pts), 400, 0.09, 6, false);
}

export function start(root, scene) {
  const hash = parseHash();
  const axisName = ['X', 'Y', 'Z'];
  root.classList.add('eomc-ready');
  const side = el('div', { class: 'eomc-side' });
  const stage = el('div', { class: 'eomc-stage' });
  const plotBox = el('div', { class: 'eomc-plot' });
  const tip = el('div', { class: 'eomc-tip' });
  root.append(side, stage, plotBox, tip);

  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setClearColor(0xf4f5f7);
  stage.appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  const controls = new OrbitControls(camera, renderer.domElement);  // orbit, pan (right drag), zoom (wheel)
  const world = new THREE.Scene();
  world.add(new THREE.HemisphereLight(0xffffff, 0x8088a0, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  world.add(sun);

  let current = null;  // the case's drawn objects and state
  let paused = 'paused' in hash;
  let exaggeration = hash.ex ? parseFloat(hash.ex) : 1;
  let clock = hash.t ? parseFloat(hash.t) : 0;
  let speed = 1;
  let damped = 'damped' in hash;
  let needsRender = true;

  // --- side panel -------------------------------------------------------------------------
  side.append(el('h1', {}, scene.name), el('p', { class: 'eomc-title' }, scene.title));
  const info = el('p', { class: 'eomc-info' });
  side.append(info);
  const caseSelect = el('select', { 'aria-label': 'case' });
  scene.cases.forEach((c, i) => caseSelect.append(el('option', { value: String(i) }, c.name || 'model')));
  if (scene.cases.length > 1) side.append(el('label', {}, 'case '), caseSelect);
  const controlsBox = el('div', { class: 'eomc-controls' });
  const listBox = el('div', { class: 'eomc-list' });
  side.append(controlsBox, listBox);

  function slider(label, min, max, step, value, oninput) {
    const wrap = el('label', { class: 'eomc-slider' }, label + ' ');
    const input = el('input', { type: 'range', min, max, step, value });
    const out = el('span');
    input.addEventListener('input', () => { oninput(parseFloat(input.value), out); needsRender = true; });
    wrap.append(input, out);
    return { wrap, input, out };
  }

  // --- scene objects ----------------------------------------------------------------------
  const coil = coilGeometry();
  const cylinder = new THREE.CylinderGeometry(1, 1, 1, 16).translate(0, 0.5, 0);
  const yAxis = new THREE.Vector3(0, 1, 0);

  function vec(a) { return new THREE.Vector3(a[0], a[1], a[2]); }

  function build(c) {
    const group = new THREE.Group();
    const pickable = [];
    const L = c.scale;
    const bodies = new Map();
    c.bodies.forEach((b, i) => {
      const g = new THREE.Group();
      g.position.copy(vec(b.G));
      const geometry = b.shape === 'box' ? new THREE.BoxGeometry(2, 2, 2) : new THREE.SphereGeometry(1, 32, 16);
      const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: palette[i % palette.length], roughness: 0.6, transparent: true, opacity: 0.78 }));
      mesh.scale.copy(vec(b.half_size));
      mesh.userData.label = `${b.name}${b.description ? ': ' + b.description : ''} (mass ${fmt(b.mass)})`;
      g.add(mesh);
      pickable.push(mesh);
      const dot = new THREE.SphereGeometry(1, 12, 8);
      const gm = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: 0x111111 }));
      gm.scale.setScalar(0.012 * L);
      gm.userData.label = `${b.name}.G`;
      g.add(gm);
      pickable.push(gm);
      for (const p of b.points) {
        const pm = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: 0xd4551c }));
        pm.scale.setScalar(0.009 * L);
        pm.position.copy(vec(p.r));
        pm.userData.label = `${b.name}.${p.name}`;
        g.add(pm);
        pickable.push(pm);
      }
      group.add(g);
      bodies.set(b.name, { body: b, group: g, G: vec(b.G) });
    });
    const elements = c.elements.map((e) => {
      const colour = elementColour[e.kind] ?? 0x444444;
      const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.5 });
      const isCoil = e.kind === 'spring' || e.kind === 'spring_damper' || e.kind === 'contact';
      const mesh = new THREE.Mesh(isCoil ? coil : cylinder, material);
      const radius = (e.kind === 'beam' || e.kind === 'beam2' ? 0.012 : e.kind === 'torsion' ? 0.02 : e.kind === 'damper' ? 0.01 : 0.016) * L;
      mesh.userData = { radius, label: `${e.name} (${e.kind.replace('_', ' + ')}${e.axis >= 0 ? ' along ' + (e.sign < 0 ? '-' : '+') + axisName[e.axis] : ''})` };
      group.add(mesh);
      pickable.push(mesh);
      let inner = null;
      if (e.kind === 'spring_damper') {
        inner = new THREE.Mesh(cylinder, new THREE.MeshStandardMaterial({ color: 0x555555 }));
        inner.userData = { radius: 0.4 * radius };
        group.add(inner);
      }
      let pad = null;
      const ground = e.ends.findIndex((x) => x.body === '');
      if (ground >= 0) {
        pad = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 20), new THREE.MeshStandardMaterial({ color: 0x777777 }));
        pad.scale.set(0.03 * L, 0.004 * L, 0.03 * L);
        pad.quaternion.setFromUnitVectors(yAxis, vec(c.up));
        pad.userData.label = `ground end of ${e.name}${e.ends[ground].input ? ', moved by the road input ' + e.ends[ground].input : ''}`;
        group.add(pad);
        pickable.push(pad);
      }
      return { e, mesh, inner, pad, material, colour };
    });
    // The ground plane across `up`, below everything, and the axes at the origin.
    let low = Infinity;
    const up = vec(c.up);
    for (const b of c.bodies) low = Math.min(low, vec(b.G).dot(up) - Math.max(...b.half_size));
    for (const e of c.elements) for (const x of e.ends) if (x.body === '') low = Math.min(low, vec(x.r).dot(up));
    const grid = new THREE.GridHelper(2 * L, 20, 0xb8bcc6, 0xd6d9e0);
    grid.quaternion.setFromUnitVectors(yAxis, up);
    const centre = new THREE.Vector3();
    let count = 0;
    for (const b of c.bodies) { centre.add(vec(b.G)); ++count; }
    if (count) centre.divideScalar(count);
    grid.position.copy(centre.clone().add(up.clone().multiplyScalar(low - centre.dot(up) - 0.002 * L)));
    group.add(grid);
    const axes = new THREE.AxesHelper(0.2 * L);
    group.add(axes);
    for (let i = 0; i < 3; ++i) {
      const s = label(axisName[i], ['#d62728', '#2ca02c', '#1f5fbf'][i], 0.05 * L);
      const p = [0, 0, 0];
      p[i] = 0.24 * L;
      s.position.copy(vec(p));
      group.add(s);
    }
    world.add(group);
    // The camera: looking at the centre from a corner, up as the model's up.
    const box = new THREE.Box3().setFromObject(group);
    const mid = box.getCenter(new THREE.Vector3());
    camera.up.copy(up);
    const across = Math.abs(up.z) > 0.5 ? new THREE.Vector3(1, -1.6, 0) : Math.abs(up.y) > 0.5 ? new THREE.Vector3(1, 0, 1.6) : new THREE.Vector3(0, 1, 1.6);
    const dir = across.normalize().add(up.clone().multiplyScalar(0.55)).normalize();
    camera.position.copy(mid.clone().add(dir.multiplyScalar(1.9 * L)));
    camera.near = 0.005 * L;
    camera.far = 50 * L;
    camera.updateProjectionMatrix();
    controls.target.copy(mid);
    controls.update();
    sun.position.copy(mid.clone().add(up.clone().multiplyScalar(3 * L)).add(new THREE.Vector3(L, L, 0)));
    return { c, group, bodies, elements, pickable, up };
  }

  function label(text, colour, size) {
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 64;
    const g = canvas.getContext('2d');
    g.fillStyle = colour;
    g.font = 'bold 48px sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 32, 34);
    const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
    s.scale.setScalar(size);
    return s;
  }

  // Body displacements for coordinates q (scaled): G moves by T q, the body turns by R q.
  function pose(q, inputs) {
    const { c, bodies, elements } = current;
    const at = new Map();
    for (const [name, b] of bodies) {
      const u = new THREE.Vector3(), th = new THREE.Vector3();
      for (const m of b.body.motion) {
        const v = q[m.q];
        if (!v) continue;
        u.x += m.t[0] * v; u.y += m.t[1] * v; u.z += m.t[2] * v;
        th.x += m.r[0] * v; th.y += m.r[1] * v; th.z += m.r[2] * v;
      }
      b.group.position.copy(b.G).add(u);
      const angle = th.length();
      if (angle > 0) b.group.quaternion.setFromAxisAngle(th.clone().divideScalar(angle), angle);
      else b.group.quaternion.identity();
      at.set(name, b.group);
    }
    const lifted = current.lifted ?? new Set();
    for (const x of elements) {
      const ends = x.e.ends.map((end) => {
        if (end.body === '') {
          const p = vec(end.r);
          const y = end.input && inputs ? inputs[end.input] ?? 0 : 0;
          if (y && x.e.axis >= 0) p.setComponent(x.e.axis, p.getComponent(x.e.axis) + x.e.sign * y * exaggeration);
          return p;
        }
        const g = at.get(end.body);
        return vec(end.r).applyQuaternion(g.quaternion).add(g.position);
      });
      place(x.mesh, ends[0], ends[1]);
      if (x.inner) place(x.inner, ends[0], ends[1]);
      if (x.pad) x.pad.position.copy(ends[x.e.ends[0].body === '' ? 0 : 1]);
      x.material.color.setHex(lifted.has(x.e.name) ? 0xe02020 : x.colour);
    }
    needsRender = true;
  }

  function place(mesh, a, b) {
    const d = b.clone().sub(a);
    const len = d.length();
    mesh.visible = len > 1e-9;
    if (!mesh.visible) return;
    mesh.position.copy(a);
    mesh.quaternion.setFromUnitVectors(yAxis, d.divideScalar(len));
    mesh.scale.set(mesh.userData.radius, len, mesh.userData.radius);
  }

  // --- modes ------------------------------------------------------------------------------
  let modeIndex = 0;
  function modeAmplitude(c, shape) {
    // Largest drawn motion of the shape: |T v| + |R v| x body size, over the bodies.
    let most = 0;
    for (const b of c.bodies) {
      const u = [0, 0, 0], th = [0, 0, 0];
      for (const m of b.motion) for (let i = 0; i < 3; ++i) { u[i] += m.t[i] * shape[m.q]; th[i] += m.r[i] * shape[m.q]; }
      most = Math.max(most, Math.hypot(...u) + Math.hypot(...th) * Math.max(...b.half_size));
    }
    return most > 0 ? (0.08 * c.scale) / most : 0;
  }
  function dampedOf(c, m) {
    let best = null;
    for (const d of c.damped) if (!d.zero_mode && (!best || Math.abs(d.natural_hz - m.frequency_hz) < Math.abs(best.natural_hz - m.frequency_hz))) best = d;
    return best;
  }

  function showModes(c) {
    const rows = [];
    listBox.append(el('h2', {}, 'undamped modes'));
    const table = el('table', { class: 'eomc-modes' });
    table.append(el('tr', {}, ''));
    table.lastChild.append(el('th', {}, '#'), el('th', {}, 'f (Hz)'), el('th', {}, 'dominant coordinates'));
    c.modes.forEach((m, i) => {
      const tr = el('tr', { 'data-mode': String(i + 1) });
      tr.append(el('td', {}, String(i + 1)), el('td', {}, m.zero_mode ? '0 (zero)' : fmt(m.frequency_hz, 3)),
        el('td', {}, m.dominant.map((d) => `${d[0]} ${d[1] >= 0 ? '+' : ''}${d[1].toFixed(2)}`).join(', ')));
      tr.addEventListener('click', () => { select(i); });
      table.append(tr);
      rows.push(tr);
    });
    listBox.append(table);
    listBox.append(el('h2', {}, 'damped modes'));
    const dt = el('table', { class: 'eomc-damped' });
    dt.append(el('tr'));
    dt.lastChild.append(el('th', {}, 'f_d (Hz)'), el('th', {}, 'zeta'), el('th', {}, 'decay 1/e (s)'));
    for (const d of c.damped) {
      const tr = el('tr');
      tr.append(el('td', {}, d.zero_mode ? '0 (zero)' : fmt(d.damped_hz, 3)), el('td', {}, d.zero_mode ? '-' : fmt(d.damping_ratio, 4)),
        el('td', {}, d.zero_mode || d.re === 0 ? '∞' : fmt(-1 / d.re, 3)));
      dt.append(tr);
    }
    listBox.append(dt);
    const ex = slider('exaggeration', -1, 1, 0.01, Math.log10(exaggeration), (v, out) => { exaggeration = Math.pow(10, v); out.textContent = `×${fmt(exaggeration, 2)}`; });
    ex.out.textContent = `×${fmt(exaggeration, 2)}`;
    const play = el('button', {}, paused ? 'play' : 'pause');
    play.addEventListener('click', () => { paused = !paused; play.textContent = paused ? 'play' : 'pause'; });
    const decay = el('label', {}, ' with decay');
    const box = el('input', { type: 'checkbox' });
    box.checked = damped;
    box.addEventListener('change', () => { damped = box.checked; clock = 0; needsRender = true; });
    decay.prepend(box);
    const phase = el('p', { class: 'eomc-phase' });
    controlsBox.append(play, ex.wrap, decay, phase);
    function select(i) {
      modeIndex = i;
      rows.forEach((r, k) => r.classList.toggle('eomc-selected', k === i));
      needsRender = true;
    }
    select(Math.min(Math.max((parseInt(hash.mode) || 1) - 1, 0), c.modes.length - 1));
    current.update = (dtSeconds) => {
      const m = c.modes[modeIndex];
      if (!m) return;
      if (!paused) clock += dtSeconds / 1.5;  // one period of the shown mode every 1.5 s
      const d = dampedOf(c, m);
      const envelope = damped && d ? Math.exp(-d.damping_ratio * 2 * Math.PI * (clock % 6)) : 1;
      const a = modeAmplitude(c, m.shape) * exaggeration * envelope * Math.sin(2 * Math.PI * clock);
      pose(m.shape.map((v) => v * a), null);
      phase.textContent = `mode ${modeIndex + 1}: ${m.zero_mode ? 'zero mode' : fmt(m.frequency_hz, 3) + ' Hz'}, t = ${clock.toFixed(2)} periods`;
    };
  }

  // --- runs -------------------------------------------------------------------------------
  function showRun(c) {
    const r = c.run;
    const n = r.t.length;
    const t0 = n ? r.t[0] : 0, t1 = n ? r.t[n - 1] : 0;
    if (!hash.t) clock = t0;
    const play = el('button', {}, paused ? 'play' : 'pause');
    play.addEventListener('click', () => { paused = !paused; play.textContent = paused ? 'play' : 'pause'; });
    const time = slider('t', t0, t1, (t1 - t0) / Math.max(n - 1, 1), clock, (v) => { clock = v; });
    const speedSelect = el('select', { 'aria-label': 'speed' });
    for (const s of [0.05, 0.1, 0.25, 0.5, 1, 2]) speedSelect.append(el('option', { value: String(s) }, `×${s}`));
    speedSelect.value = '0.25';
    speed = 0.25;
    speedSelect.addEventListener('change', () => { speed = parseFloat(speedSelect.value); });
    const ex = slider('exaggeration', 0, 2, 0.01, Math.log10(exaggeration), (v, out) => { exaggeration = Math.pow(10, v); out.textContent = `×${fmt(exaggeration, 2)}`; });
    ex.out.textContent = `×${fmt(exaggeration, 2)}`;
    const columnSelect = el('select', { 'aria-label': 'plotted output' });
    const series = r.columns.map((name, k) => ({ name, t: r.rows.map((row) => row[0]), v: r.rows.map((row) => row[k + 1]) }));
    for (const [name, v] of Object.entries(r.inputs)) series.push({ name: `${name} (input)`, t: r.t, v });
    series.forEach((s, k) => columnSelect.append(el('option', { value: String(k) }, s.name)));
    const wanted = hash.plot ?? r.plot[0] ?? r.columns[0];
    columnSelect.value = String(Math.max(0, series.findIndex((s) => s.name === wanted)));
    columnSelect.addEventListener('change', () => { needsRender = true; });
    const readout = el('p', { class: 'eomc-phase' });
    controlsBox.append(play, el('label', {}, ' speed '), speedSelect, time.wrap, ex.wrap, el('label', {}, 'plot '), columnSelect, readout);
    listBox.append(el('h2', {}, `run ${c.name} (${r.method})`));
    if (r.events.length || r.loss.length) {
      listBox.append(el('h2', {}, 'events'));
      const ul = el('ul', { class: 'eomc-events' });
      for (const e of r.events) {
        const li = el('li', {}, `t = ${fmt(e.t, 4)} s: ${e.name}`);
        li.addEventListener('click', () => { clock = e.t; time.input.value = String(clock); needsRender = true; });
        ul.append(li);
      }
      for (const l of r.loss) ul.append(el('li', {}, `${l.contact} off the ground ${fmt(l.from, 4)} to ${fmt(l.to, 4)} s`));
      listBox.append(ul);
    } else {
      listBox.append(el('p', {}, 'no events'));
    }
    // Road profiles: each road input's history as a line through its ground end, along the
    // forward axis (the run has no speed: the whole run spans one model size), moving under it.
    const up = vec(c.up);
    const forward = Math.abs(up.x) > 0.5 ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(1, 0, 0);
    const profiles = [];
    for (const x of current.elements) {
      const end = x.e.ends.find((e) => e.body === '' && e.input && r.inputs[e.input]);
      if (!end || x.e.axis < 0) continue;
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
      const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0x8a6d3b }));
      current.group.add(line);
      profiles.push({ line, end, e: x.e, v: r.inputs[end.input] });
    }
    function drawProfiles() {
      const span = c.scale / (t1 - t0 || 1);
      for (const p of profiles) {
        const a = p.line.geometry.attributes.position;
        for (let k = 0; k < n; ++k) {
          const q = vec(p.end.r).add(forward.clone().multiplyScalar((r.t[k] - clock) * span));
          q.setComponent(p.e.axis, q.getComponent(p.e.axis) + p.e.sign * p.v[k] * exaggeration);
          a.setXYZ(k, q.x, q.y, q.z);
        }
        a.needsUpdate = true;
        p.line.geometry.computeBoundingSphere();
      }
    }
    const canvas = el('canvas');
    plotBox.append(canvas);
    plotBox.style.display = 'block';
    function frameAt(t) {
      let lo = 0, hi = n - 1;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (r.t[mid] <= t) lo = mid; else hi = mid; }
      const w = hi > lo ? Math.min(Math.max((t - r.t[lo]) / (r.t[hi] - r.t[lo]), 0), 1) : 0;
      return { lo, hi, w };
    }
    current.update = (dtSeconds) => {
      if (!n) return;
      if (!paused) { clock += dtSeconds * speed; if (clock > t1) clock = t0; time.input.value = String(clock); }
      const { lo, hi, w } = frameAt(clock);
      const q = r.q[lo].map((v, k) => (v + w * (r.q[hi][k] - v)) * exaggeration);
      const inputs = {};
      for (const [name, v] of Object.entries(r.inputs)) inputs[name] = v[lo] + w * (v[hi] - v[lo]);
      current.lifted = new Set(r.loss.filter((l) => clock >= l.from && clock <= l.to).map((l) => l.contact.replace(/( contact|\.in_contact)$/, '')));
      pose(q, inputs);
      drawProfiles();
      readout.textContent = `t = ${clock.toFixed(3)} s of ${fmt(t1, 3)} s`;
      drawPlot(canvas, series[parseInt(columnSelect.value)] ?? series[0], clock, r, t0, t1);
    };
  }

  function drawPlot(canvas, s, t, r, t0, t1) {
    const w = plotBox.clientWidth, h = plotBox.clientHeight;
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    const g = canvas.getContext('2d');
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, w, h);
    if (!s) return;
    const left = 64, right = 12, top = 22, bottom = 26;
    let lo = Math.min(...s.v), hi = Math.max(...s.v);
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const X = (x) => left + ((x - t0) / (t1 - t0 || 1)) * (w - left - right);
    const Y = (y) => top + (1 - (y - lo) / (hi - lo)) * (h - top - bottom);
    g.fillStyle = 'rgba(224, 32, 32, 0.12)';
    for (const l of r.loss) g.fillRect(X(l.from), top, X(l.to) - X(l.from), h - top - bottom);
    g.strokeStyle = '#999';
    g.strokeRect(left, top, w - left - right, h - top - bottom);
    g.fillStyle = '#333';
    g.font = '12px sans-serif';
    g.fillText(s.name, left, 14);
    g.fillText(fmt(hi, 3), 4, top + 10);
    g.fillText(fmt(lo, 3), 4, h - bottom);
    g.fillText(`${fmt(t0, 3)} s`, left, h - 8);
    g.fillText(`${fmt(t1, 3)} s`, w - right - 40, h - 8);
    g.strokeStyle = '#1f5fbf';
    g.lineWidth = 1.5;
    g.beginPath();
    s.t.forEach((x, k) => (k ? g.lineTo(X(x), Y(s.v[k])) : g.moveTo(X(x), Y(s.v[k]))));
    g.stroke();
    g.setLineDash([4, 3]);
    g.strokeStyle = '#e02020';
    for (const e of r.events) { g.beginPath(); g.moveTo(X(e.t), top); g.lineTo(X(e.t), h - bottom); g.stroke(); }
    g.setLineDash([]);
    g.strokeStyle = '#111';
    g.beginPath();
    g.moveTo(X(t), top);
    g.lineTo(X(t), h - bottom);
    g.stroke();
  }

  // --- cases, hover, the loop ---------------------------------------------------------------
  function show(i) {
    if (current) world.remove(current.group);
    controlsBox.replaceChildren();
    listBox.replaceChildren();
    plotBox.replaceChildren();
    plotBox.style.display = 'none';
    const c = scene.cases[i];
    current = build(c);
    const upAxis = c.up.findIndex((v) => v !== 0);
    info.textContent = `units: ${scene.units || 'not given'} · up: ${c.up[upAxis] < 0 ? '−' : '+'}${axisName[upAxis]} · ${c.bodies.length} bodies, ${c.elements.length} elements, ${c.coordinates.length} coordinates`;
    if (c.modes) showModes(c);
    if (c.run) showRun(c);
    resize();
    needsRender = true;
  }
  caseSelect.addEventListener('change', () => show(parseInt(caseSelect.value)));

  const raycaster = new THREE.Raycaster();
  const pointer = new THREE.Vector2();
  renderer.domElement.addEventListener('pointermove', (ev) => {
    if (!current) return;
    const rect = renderer.domElement.getBoundingClientRect();
    pointer.set(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    const hit = raycaster.intersectObjects(current.pickable, false).find((h) => h.object.visible);
    tip.style.display = hit ? 'block' : 'none';
    if (hit) {
      tip.textContent = hit.object.userData.label;
      tip.style.left = `${ev.clientX - root.getBoundingClientRect().left + 14}px`;
      tip.style.top = `${ev.clientY - root.getBoundingClientRect().top + 10}px`;
    }
  });
  controls.addEventListener('change', () => { needsRender = true; });

  function resize() {
    const w = Math.max(stage.clientWidth, 100), h = Math.max(stage.clientHeight, 100);
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = `${w}px`;
    renderer.domElement.style.height = `${h}px`;
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    needsRender = true;
  }
  window.addEventListener('resize', resize);

  const wantedCase = hash.case !== undefined ? scene.cases.findIndex((c) => c.name === hash.case) : 0;
  caseSelect.value = String(Math.max(wantedCase, 0));
  show(Math.max(wantedCase, 0));
  let last = performance.now();
  let first = true;
  function frame(now) {
    const dt = Math.min((now - last) / 1000, 0.1);
    last = now;
    if (current.update && (!paused || needsRender)) current.update(paused ? 0 : dt);
    if (needsRender || !paused) {
      renderer.render(world, camera);
      needsRender = false;
    }
    if (first) {
      first = false;
      root.dispatchEvent(new CustomEvent('eomc-rendered'));
    }
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}
