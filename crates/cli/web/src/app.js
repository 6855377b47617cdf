// The page of `liquidsim view`: a three.js view of one run directory's frames (particles, surface
// mesh, solids, domain, boundary particles, ray trees), a timeline, the rendered image and uPlot
// charts of stats.csv. It reads the server's API (crates/cli/src/view.rs documents the binary
// layouts) and polls the frame list, so frames written while `simulate` runs appear.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { VertexNormalsHelper } from 'three/examples/jsm/helpers/VertexNormalsHelper.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';

const $ = (id) => document.getElementById(id);

// State the page shows; also read by the browser test through `window.viewer`.
const viewer = {
  scene: null,
  frames: [], meshes: new Set(), images: new Set(), statsRows: -1,
  index: -1, frame: null, time: null,
  total: 0, shown: 0, loadMs: null, loading: false, ready: false,
  stats: null, plots: [], error: '',
  solidHolders: [],
};
window.viewer = viewer;

function setError(msg) {
  viewer.error = msg || '';
  $('error').textContent = viewer.error;
}

async function getJson(url) {
  const r = await fetch(url, { cache: 'no-store' });
  const body = await r.json().catch(() => ({ error: `${url}: HTTP ${r.status}` }));
  if (!r.ok) throw new Error(body.error || `${url}: HTTP ${r.status}`);
  return body;
}

async function getBinary(url) {
  const r = await fetch(url, { cache: 'no-store' });
  if (!r.ok) {
    const body = await r.json().catch(() => ({}));
    throw new Error(body.error || `${url}: HTTP ${r.status}`);
  }
  return r.arrayBuffer();
}

// ---------------------------------------------------------------- three.js scene
const canvas = $('canvas');
// A live run redraws for every step it shows: no multisampling and one pixel per CSS pixel,
// so a software-rendered page keeps up.
const liveMode = Boolean((document.querySelector('meta[name="liquidsim-token"]') || {}).content);
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !liveMode, preserveDrawingBuffer: true });
renderer.setPixelRatio(liveMode ? 1 : Math.min(window.devicePixelRatio, 2));
renderer.setClearColor(0x14161b);
const scene3 = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(45, 1, 0.005, 200);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.addEventListener('change', () => requestRender());
scene3.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));
const headlight = new THREE.DirectionalLight(0xffffff, 1.6);
camera.add(headlight);
headlight.position.set(0.3, 0.6, 1);
scene3.add(camera);

const groups = {
  solids: new THREE.Group(), particles: new THREE.Group(), mesh: new THREE.Group(),
  droplets: new THREE.Group(), boundary: new THREE.Group(), rays: new THREE.Group(), nozzles: new THREE.Group(),
};
Object.values(groups).forEach((g) => scene3.add(g));
viewer.groups = groups;

let renderQueued = false;
function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    resize();
    renderer.render(scene3, camera);
  });
}

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  const size = renderer.getSize(new THREE.Vector2());
  if (size.x !== w || size.y !== h) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  pointUniforms.scale.value = renderer.getDrawingBufferSize(new THREE.Vector2()).y
    / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
}
window.addEventListener('resize', requestRender);

// Particles: positions, speeds and fluid ids straight from the binary frame, coloured in the
// shader (by fluid or by speed) so the toggle costs nothing and 1 M points need no JS loop.
const pointUniforms = {
  size: { value: 0.01 }, scale: { value: 500 }, bySpeed: { value: 0 }, maxSpeed: { value: 1 },
  colours: { value: Array.from({ length: 8 }, () => new THREE.Color(0x4080ff)) },
};
const pointMaterial = new THREE.ShaderMaterial({
  uniforms: pointUniforms,
  vertexShader: `
    attribute float speed;
    attribute float fluid;
    uniform float size, scale, bySpeed, maxSpeed;
    uniform vec3 colours[8];
    varying vec3 vColour;
    vec3 ramp(float t) {  // dark blue -> cyan -> yellow -> red
      t = clamp(t, 0.0, 1.0);
      return clamp(vec3(1.5 * t - 0.2, sin(3.1416 * t), 1.0 - 1.6 * t) + vec3(0.0, 0.0, 0.15 * (1.0 - t)), 0.0, 1.0);
    }
    void main() {
      vec4 mv = modelViewMatrix * vec4(position, 1.0);
      gl_Position = projectionMatrix * mv;
      gl_PointSize = max(2.0, size * scale / -mv.z);
      vColour = bySpeed > 0.5 ? ramp(speed / maxSpeed) : colours[int(mod(fluid, 8.0))];
    }`,
  fragmentShader: `
    varying vec3 vColour;
    void main() {
      vec2 d = gl_PointCoord * 2.0 - 1.0;
      float r2 = dot(d, d);
      if (r2 > 1.0) discard;
      float shade = 0.55 + 0.45 * sqrt(1.0 - r2);
      gl_FragColor = vec4(vColour * shade, 1.0);
    }`,
});

function showParticles(buf) {
  const dv = new DataView(buf);
  if (buf.byteLength < 16) throw new Error('particle frame: short answer');
  const total = dv.getUint32(0, true), n = dv.getUint32(4, true), time = dv.getFloat64(8, true);
  if (buf.byteLength !== 16 + n * 18) throw new Error('particle frame: wrong length');
  const pos = new Float32Array(buf, 16, n * 3);
  const speed = new Float32Array(buf, 16 + n * 12, n);
  const fluid = new Uint16Array(buf, 16 + n * 16, n);
  let maxSpeed = 1e-6;
  for (let i = 0; i < n; i++) if (speed[i] > maxSpeed) maxSpeed = speed[i];
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('speed', new THREE.BufferAttribute(speed, 1));
  g.setAttribute('fluid', new THREE.BufferAttribute(fluid, 1));
  g.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1e6);
  pointUniforms.maxSpeed.value = maxSpeed;
  clearGroup(groups.particles);
  groups.particles.add(new THREE.Points(g, pointMaterial));
  viewer.total = total; viewer.shown = n; viewer.time = time; viewer.maxSpeed = maxSpeed;
}

function clearGroup(g) {
  for (const c of [...g.children]) {
    g.remove(c);
    c.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
  }
}

const meshMaterial = new THREE.MeshStandardMaterial({
  color: 0x60a0ff, roughness: 0.25, metalness: 0.0, transparent: true, opacity: 0.8, side: THREE.DoubleSide,
});
// Droplets (clusters too small to mesh): one instanced sphere each, in its fluid's colour.
const dropletMaterial = new THREE.MeshStandardMaterial({
  color: 0xffffff, roughness: 0.25, metalness: 0.0, transparent: true, opacity: 0.8,
});
function showDroplets(buf, at) {
  const d = new DataView(buf).getUint32(at, true);
  if (buf.byteLength !== at + 4 + d * 20) throw new Error('mesh: wrong length');
  viewer.meshDroplets = d;
  if (!d) return;
  const f = new Float32Array(buf, at + 4, d * 4), ids = new Uint32Array(buf, at + 4 + d * 16, d);
  const m = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 16, 12), dropletMaterial, d);
  const place = new THREE.Matrix4(), c = new THREE.Color();
  const fluids = viewer.scene ? viewer.scene.fluids : [];
  for (let i = 0; i < d; i++) {
    const r = f[4 * i + 3];
    place.makeScale(r, r, r).setPosition(f[4 * i], f[4 * i + 1], f[4 * i + 2]);
    m.setMatrixAt(i, place);
    c.setRGB(...(fluids[ids[i]] ? fluids[ids[i]].colour : [0.38, 0.63, 1.0]));
    m.setColorAt(i, c);
  }
  groups.droplets.add(m);
}

function showMesh(buf) {
  clearGroup(groups.mesh);
  clearGroup(groups.droplets);
  viewer.meshDroplets = 0;
  if (!buf) return;
  const dv = new DataView(buf);
  const v = dv.getUint32(0, true), t = dv.getUint32(4, true);
  if (buf.byteLength < 12 + v * 24 + t * 12) throw new Error('mesh: wrong length');
  showDroplets(buf, 8 + v * 24 + t * 12);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(buf, 8, v * 3), 3));
  g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(buf, 8 + v * 12, v * 3), 3));
  g.setIndex(new THREE.BufferAttribute(new Uint32Array(buf, 8 + v * 24, t * 3), 1));
  const m = new THREE.Mesh(g, meshMaterial);
  groups.mesh.add(m);
  if ($('t-normals').checked) {
    const len = (viewer.scene ? viewer.scene.fluids[0].spacing : 0.01) * 1.5;
    groups.mesh.add(new VertexNormalsHelper(m, len, 0xffd040));
  }
  viewer.meshVertices = v;
  viewer.meshTriangles = t;
}

function buildSolids(s) {
  const d = s.domain;
  const dmin = new THREE.Vector3(...d.min), dmax = new THREE.Vector3(...d.max);
  const box = new THREE.Box3(dmin, dmax);
  groups.solids.add(new THREE.Box3Helper(box, 0x8090a0));
  const extent = dmax.clone().sub(dmin).length();
  for (const solid of s.solids) {
    const sh = solid.shape;
    const mat = new THREE.MeshStandardMaterial({
      color: new THREE.Color(...solid.colour), roughness: 0.8, side: THREE.DoubleSide,
      transparent: true, opacity: solid.visible ? 0.55 : 0.2,
    });
    let obj = null;
    if (sh.kind === 'half_space') {
      const n = new THREE.Vector3(...sh.normal);
      obj = new THREE.Mesh(new THREE.PlaneGeometry(extent * 1.5, extent * 1.5), mat);
      obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
      const c = box.getCenter(new THREE.Vector3());
      const p = new THREE.Vector3(...sh.point);
      obj.position.copy(c.sub(n.clone().multiplyScalar(c.clone().sub(p).dot(n))));
    } else if (sh.kind === 'box') {
      const a = new THREE.Vector3(...sh.min), b = new THREE.Vector3(...sh.max);
      obj = new THREE.Mesh(new THREE.BoxGeometry(b.x - a.x, b.y - a.y, b.z - a.z), mat);
      obj.position.copy(a.add(b).multiplyScalar(0.5));
    } else if (sh.kind === 'sphere') {
      obj = new THREE.Mesh(new THREE.SphereGeometry(sh.radius, 48, 24), mat);
      obj.position.set(...sh.center);
    } else if (sh.kind === 'capsule') {
      const a = new THREE.Vector3(...sh.a), b = new THREE.Vector3(...sh.b);
      const axis = b.clone().sub(a);
      obj = new THREE.Mesh(new THREE.CapsuleGeometry(sh.radius, axis.length(), 8, 24), mat);
      obj.position.copy(a.add(b).multiplyScalar(0.5));
      if (axis.length() > 0) obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
    } else if (sh.kind === 'mesh') {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(sh.positions), 3));
      g.setIndex(sh.triangles);
      if (sh.smooth) g.computeVertexNormals();
      obj = new THREE.Mesh(sh.smooth ? g : g.toNonIndexed(), mat);
      if (!sh.smooth) obj.geometry.computeVertexNormals();
    } else if (sh.kind === 'plate') {
      const u = new THREE.Vector3(...sh.u), v = new THREE.Vector3(...sh.v);
      const w = u.clone().cross(v).normalize();
      obj = new THREE.Mesh(new THREE.BoxGeometry(2 * u.length(), 2 * v.length(), sh.thickness), mat);
      obj.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(u.clone().normalize(), v.clone().normalize(), w));
      obj.position.set(...sh.center);
    }
    // The shape is the rest pose; a moving solid's holder takes its pose at each frame.
    const holder = new THREE.Group();
    if (obj) holder.add(obj);
    groups.solids.add(holder);
    viewer.solidHolders.push(holder);
  }
}

// Moves each solid's holder to its pose at frame n (`/api/frame/n/poses`).
function showPoses(p) {
  if (!p) return;
  p.poses.forEach((pose, i) => {
    const h = viewer.solidHolders[i];
    if (!h) return;
    h.quaternion.set(...pose.rotation);
    h.position.set(...pose.translation);
  });
}

// ---------------------------------------------------------------- cameras
function setRenderCamera() {
  const c = viewer.scene.camera;
  camera.position.set(...c.position);
  camera.up.set(...c.up).normalize();
  camera.fov = c.fov_y;
  camera.updateProjectionMatrix();
  controls.target.set(...c.target);
  controls.update();
  requestRender();
}

const fmt = (x) => {
  const s = (Math.round(x * 10000) / 10000).toString();
  return s.includes('.') || s.includes('e') ? s : `${s}.0`;
};
const vec = (v) => `[${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)}]`;
function cameraToml() {
  return `[camera]\nposition = ${vec(camera.position)}\ntarget = ${vec(controls.target)}\n`
    + `up = ${vec(camera.up)}\nfov_y = ${fmt(camera.fov)}\n`;
}
function showCameraToml() {
  const pre = $('camtoml');
  pre.textContent = cameraToml();
  pre.hidden = false;
  viewer.cameraToml = pre.textContent;
  if (navigator.clipboard) navigator.clipboard.writeText(pre.textContent).catch(() => {});
}

// ---------------------------------------------------------------- frames and timeline
let wanted = -1;
async function showIndex(i) {
  if (!viewer.frames.length) return;
  i = Math.max(0, Math.min(viewer.frames.length - 1, i));
  wanted = i;
  $('scrub').value = i;
  if (viewer.loading) return; // the loop below picks up `wanted`
  viewer.loading = true;
  try {
    while (wanted !== viewer.index || viewer.reload) {
      viewer.reload = false;
      const idx = wanted, n = viewer.frames[idx];
      const t0 = performance.now();
      $('frame-label').textContent = `frame ${n} …`;
      try {
        const moving = viewer.scene.solids.some((sol) => sol.moving);
        const [pbuf, mbuf, poses] = await Promise.all([
          getBinary(`/api/frame/${n}/particles`),
          viewer.meshes.has(n) ? getBinary(`/api/frame/${n}/mesh`) : Promise.resolve(null),
          moving ? getJson(`/api/frame/${n}/poses`) : Promise.resolve(null),
        ]);
        showPoses(poses);
        viewer.fetchMs = performance.now() - t0;
        showParticles(pbuf);
        showMesh(mbuf);
        setError('');
      } catch (e) {
        clearGroup(groups.particles);
        clearGroup(groups.mesh);
        clearGroup(groups.droplets);
        viewer.total = 0; viewer.shown = 0;
        setError(String(e.message || e));
      }
      viewer.index = idx; viewer.frame = n;
      showImage(n);
      await drawnFrame();
      viewer.loadMs = performance.now() - t0;
      updateLabels();
      redrawPlots();
    }
  } finally {
    viewer.loading = false;
    viewer.ready = true;
  }
}

// Resolves after the next frame has been drawn (so a load time includes the first draw).
function drawnFrame() {
  return new Promise((resolve) => {
    requestRender();
    requestAnimationFrame(() => { renderer.getContext().finish(); resolve(); });
  });
}

function updateLabels() {
  const n = viewer.frame;
  $('frame-label').textContent = `frame ${n}`;
  const t = viewer.time != null ? `t = ${viewer.time.toFixed(3)} s · ` : '';
  $('frame-info').textContent = `${t}${viewer.total.toLocaleString('en')} particles`
    + (viewer.meshes.has(n) ? ` · mesh ${(viewer.meshTriangles || 0).toLocaleString('en')} triangles` : '')
    + (viewer.meshes.has(n) && viewer.meshDroplets ? `, ${viewer.meshDroplets.toLocaleString('en')} droplets` : '')
    + (viewer.loadMs != null ? ` · loaded in ${Math.round(viewer.loadMs)} ms` : '');
  $('notice').textContent = viewer.shown < viewer.total
    ? `decimated for display: showing ${viewer.shown.toLocaleString('en')} of ${viewer.total.toLocaleString('en')} particles (every ${Math.ceil(viewer.total / viewer.shown)}th)`
    : '';
}

function showImage(n) {
  const img = $('image');
  $('pixel-mark').style.display = 'none';
  if (viewer.images.has(n)) {
    img.src = `/api/frame/${n}/image?v=${Date.now()}`;
    $('image-wrap').style.display = '';
    $('image-none').style.display = 'none';
  } else {
    img.removeAttribute('src');
    $('image-wrap').style.display = 'none';
    $('image-none').style.display = '';
  }
}

let playTimer = null;
function setPlaying(on) {
  if (playTimer) { clearInterval(playTimer); playTimer = null; }
  $('b-play').textContent = on ? '❚❚ pause' : '▶ play';
  viewer.playing = on;
  if (!on) return;
  const fps = Math.max(1, Math.min(120, Number($('fps').value) || 24));
  playTimer = setInterval(() => {
    if (viewer.loading) return; // never queue frames faster than they load
    const next = viewer.index + 1 >= viewer.frames.length ? 0 : viewer.index + 1;
    showIndex(next);
  }, 1000 / fps);
}

async function pollFrames() {
  try {
    const list = await getJson('/api/frames');
    const grew = list.frames.length > viewer.frames.length;
    const atEnd = viewer.index === viewer.frames.length - 1;
    const meshes = new Set(list.meshes), images = new Set(list.images);
    const cur = viewer.frame;
    const changed = cur != null && (meshes.has(cur) !== viewer.meshes.has(cur) || images.has(cur) !== viewer.images.has(cur));
    viewer.frames = list.frames; viewer.meshes = meshes; viewer.images = images;
    $('scrub').max = Math.max(0, list.frames.length - 1);
    if (list.stats_rows !== viewer.statsRows) {
      viewer.statsRows = list.stats_rows;
      loadStats();
    }
    if (viewer.live && $('t-follow').checked) { /* the live stream shows the solver */ }
    else if (viewer.index < 0 && list.frames.length) showIndex(0);
    else if (grew && atEnd && $('t-follow').checked && !viewer.playing) showIndex(list.frames.length - 1);
    else if (changed) { viewer.reload = true; showIndex(viewer.index); }
    if (!list.frames.length) $('frame-label').textContent = 'no frame yet (waiting for simulate)';
  } catch (e) {
    setError(`lost the server: ${e.message || e}`);
  }
}

// ---------------------------------------------------------------- stats plots
const PLOTS = [
  { title: 'density error', cols: ['mean_density_error', 'max_density_error'], log: true },
  { title: 'kinetic energy (J)', cols: ['kinetic_energy'] },
  { title: 'wall time per frame by phase (s)',
    cols: ['wall_neighbours', 'wall_external', 'wall_viscosity', 'wall_springs', 'wall_relaxation', 'wall_collisions', 'wall_total'] },
  { title: 'particles', cols: ['particles'] },
];
const COLOURS = ['#4aa3ff', '#ff8a3d', '#6dd36d', '#d56bd5', '#f0d050', '#50d0d0', '#ffffff'];

async function loadStats() {
  let text;
  try {
    const r = await fetch('/api/stats', { cache: 'no-store' });
    if (!r.ok) return;
    text = await r.text();
  } catch { return; }
  const lines = text.trim().split('\n');
  const head = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number)).filter((r) => r.length === head.length);
  const col = (name) => rows.map((r) => r[head.indexOf(name)]);
  viewer.stats = { head, rows, time: col('time'), frame: col('frame') };
  const plots = $('plots');
  const width = (plots.clientWidth || 360) - 4;
  viewer.plots.forEach((p) => p.destroy());
  plots.innerHTML = '';
  viewer.plots = PLOTS.map((spec) => {
    const el = document.createElement('div');
    el.className = 'plot';
    plots.appendChild(el);
    const data = [viewer.stats.time, ...spec.cols.map((c) => col(c).map((v) => (spec.log && v <= 0 ? null : v)))];
    return new uPlot({
      title: spec.title, width, height: 140,
      legend: { live: false },
      scales: { x: { time: false }, y: spec.log ? { distr: 3 } : {} },
      axes: [{ stroke: '#aab', grid: { stroke: '#2a2e37' } },
        { stroke: '#aab', grid: { stroke: '#2a2e37' }, size: 60,
          values: (u, vals) => vals.map((v) => (v == null ? '' : Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-2) ? v.toExponential(0) : String(+v.toPrecision(3)))) }],
      series: [{ label: 't' }, ...spec.cols.map((c, i) => ({
        label: c.replace('wall_', '').replace('_density_error', ''), stroke: COLOURS[i % COLOURS.length], width: 1.5,
      }))],
      hooks: { draw: [drawMarker] },
    }, data, el);
  });
  viewer.plotRows = rows.length;
}

// A vertical line at the current frame's time on every plot.
function drawMarker(u) {
  const t = viewer.time;
  if (t == null) return;
  const x = u.valToPos(t, 'x', true);
  const ctx = u.ctx;
  ctx.save();
  ctx.strokeStyle = '#ff4080';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(x, u.bbox.top);
  ctx.lineTo(x, u.bbox.top + u.bbox.height);
  ctx.stroke();
  ctx.restore();
  viewer.markerTime = t;
}
function redrawPlots() { viewer.plots.forEach((p) => p.redraw(false)); }

// ---------------------------------------------------------------- boundary particles
let boundaryLoaded = false;
async function toggleBoundary(on) {
  groups.boundary.visible = on;
  if (on && !boundaryLoaded) {
    boundaryLoaded = true;
    try {
      $('notice').textContent = 'building boundary particles…';
      const buf = await getBinary('/api/boundary');
      const n = new DataView(buf).getUint32(0, true);
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(buf, 4, n * 3), 3));
      const size = viewer.scene.fluids[0].spacing * 0.5;
      groups.boundary.add(new THREE.Points(g, new THREE.PointsMaterial({ color: 0xb0b0b8, size, sizeAttenuation: true })));
      viewer.boundaryCount = n;
      updateLabels();
      if (n === 0) $('notice').textContent = 'this scene has no boundary particles';
    } catch (e) {
      boundaryLoaded = false;
      setError(String(e.message || e));
    }
  }
  requestRender();
}

// ---------------------------------------------------------------- ray trees
const RAY_COLOURS = { primary: 0xffffff, reflected: 0x40e0ff, refracted: 0xff50d0, shadow: 0xffd040 };
async function tracePixel(ev) {
  const img = $('image');
  const r = img.getBoundingClientRect();
  const x = Math.floor((ev.clientX - r.left) * img.naturalWidth / r.width);
  const y = Math.floor((ev.clientY - r.top) * img.naturalHeight / r.height);
  const mark = $('pixel-mark');
  mark.style.left = `${ev.clientX - r.left}px`;
  mark.style.top = `${ev.clientY - r.top}px`;
  mark.style.display = 'block';
  $('trace-info').textContent = `tracing pixel (${x}, ${y})…`;
  try {
    const t = await getJson(`/api/frame/${viewer.frame}/trace?x=${x}&y=${y}`);
    drawRays(t);
    const counts = {};
    t.rays.forEach((ray) => { counts[ray.kind] = (counts[ray.kind] || 0) + 1; });
    const c = t.colour ? `colour (${t.colour.map((v) => v.toFixed(3)).join(', ')})` : 'no valid sample';
    $('trace-info').textContent = `pixel (${x}, ${y}), ${t.spp} spp: ${c}; `
      + Object.entries(counts).map(([k, v]) => `${v} ${k}`).join(', ');
    viewer.trace = t;
  } catch (e) {
    $('trace-info').textContent = String(e.message || e);
  }
}

function drawRays(t) {
  clearGroup(groups.rays);
  const d = viewer.scene.domain;
  const far = new THREE.Vector3(...d.max).sub(new THREE.Vector3(...d.min)).length();
  const pts = [], cols = [];
  for (const ray of t.rays) {
    const o = new THREE.Vector3(...ray.origin);
    const e = ray.hit ? new THREE.Vector3(...ray.hit.point)
      : o.clone().add(new THREE.Vector3(...ray.dir).multiplyScalar(far));
    const c = new THREE.Color(RAY_COLOURS[ray.kind] || 0xffffff);
    pts.push(o.x, o.y, o.z, e.x, e.y, e.z);
    cols.push(c.r, c.g, c.b, c.r, c.g, c.b);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(cols, 3));
  groups.rays.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false })));
  groups.rays.renderOrder = 10;
  requestRender();
}

// ---------------------------------------------------------------- wiring
function wire() {
  $('b-prev').onclick = () => { setPlaying(false); showIndex(viewer.index - 1); };
  $('b-next').onclick = () => { setPlaying(false); showIndex(viewer.index + 1); };
  $('b-play').onclick = () => setPlaying(!viewer.playing);
  $('fps').onchange = () => { if (viewer.playing) setPlaying(true); };
  $('scrub').oninput = () => { if (viewer.live) $('t-follow').checked = false; showIndex(Number($('scrub').value)); };
  $('b-rendercam').onclick = setRenderCamera;
  $('b-camtoml').onclick = showCameraToml;
  $('image').onclick = tracePixel;
  const vis = (id, g) => { $(id).onchange = () => { groups[g].visible = $(id).checked; requestRender(); }; };
  vis('t-particles', 'particles'); vis('t-mesh', 'mesh');
  $('t-mesh').addEventListener('change', () => { groups.droplets.visible = $('t-mesh').checked; }); vis('t-solids', 'solids'); vis('t-rays', 'rays');
  $('t-speed').onchange = () => { pointUniforms.bySpeed.value = $('t-speed').checked ? 1 : 0; legend(); requestRender(); };
  $('t-wire').onchange = () => { meshMaterial.wireframe = $('t-wire').checked; requestRender(); };
  $('t-normals').onchange = () => { viewer.reload = true; showIndex(viewer.index); };
  $('t-boundary').onchange = () => toggleBoundary($('t-boundary').checked);
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type === 'number') return;
    if (e.key === 'c') showCameraToml();
    else if (e.key === ' ') { e.preventDefault(); setPlaying(!viewer.playing); }
    else if (e.key === 'ArrowRight') { setPlaying(false); showIndex(viewer.index + 1); }
    else if (e.key === 'ArrowLeft') { setPlaying(false); showIndex(viewer.index - 1); }
  });
}

function legend() {
  const el = $('legend');
  if ($('t-speed').checked) {
    el.textContent = `speed 0 … ${(viewer.maxSpeed || 0).toFixed(2)} m/s (blue → red)`;
    return;
  }
  el.innerHTML = '';
  viewer.scene.fluids.forEach((f) => {
    const sw = document.createElement('span');
    sw.className = 'sw';
    sw.style.background = `rgb(${f.colour.map((c) => Math.round(c * 255)).join(',')})`;
    el.appendChild(sw);
    el.appendChild(document.createTextNode(f.name));
  });
}


// ---------------------------------------------------------------- live solver (`view --live`)
// The solver runs in the server: the page streams its newest particles as fast as it can draw
// them, polls its status, and sends changes as POSTs with the run's token (the server refuses
// any other).
const token = (document.querySelector('meta[name="liquidsim-token"]') || {}).content || '';
Object.assign(viewer, { live: null, liveUpdates: 0, liveRate: 0, liveError: '', highlight: null, nozzle: null });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function post(what, body = {}) {
  try {
    const r = await fetch(`/api/live/${what}`, {
      method: 'POST', cache: 'no-store', body: JSON.stringify(body),
      headers: { 'Content-Type': 'application/json', 'X-LiquidSim-Token': token },
    });
    const v = await r.json().catch(() => ({ error: `HTTP ${r.status}` }));
    viewer.liveError = r.ok ? '' : (v.error || `HTTP ${r.status}`);
    $('live-msg').textContent = viewer.liveError;
    if (r.ok && v.step !== undefined) showStatus(v);
    return r.ok ? v : null;
  } catch (e) {
    viewer.liveError = String(e.message || e);
    $('live-msg').textContent = viewer.liveError;
    return null;
  }
}

// A number as TOML: integers where the setting is one, else always with a point or exponent.
function tomlNumber(x, integer) {
  if (integer) return String(Math.round(x));
  return Number.isInteger(x) ? x.toFixed(1) : String(x);
}
function tomlValue(v, integer) {
  return Array.isArray(v) ? `[${v.map((x) => tomlNumber(x, false)).join(', ')}]` : tomlNumber(v, integer);
}
const isInteger = (key) => key.endsWith('particles_per_step');

function setValue(key, value) {
  return post('set', { key, value: tomlValue(value, isInteger(key)) });
}

function buildSettings(list) {
  const table = $('settings');
  table.innerHTML = '';
  list.forEach((s) => {
    const tr = document.createElement('tr');
    tr.dataset.key = s.key;
    const name = document.createElement('td');
    name.textContent = s.key;
    tr.appendChild(name);
    const cell = document.createElement('td');
    const values = Array.isArray(s.value) ? s.value : [s.value];
    values.forEach((_, i) => {
      const input = document.createElement('input');
      input.type = 'number'; input.step = 'any'; input.dataset.i = i;
      input.onchange = () => {
        const inputs = [...tr.querySelectorAll('input')].map((el) => Number(el.value));
        setValue(s.key, Array.isArray(s.value) ? inputs : inputs[0]);
      };
      cell.appendChild(input);
    });
    tr.appendChild(cell);
    tr.onclick = () => highlight(s.key);
    table.appendChild(tr);
  });
  viewer.settingKeys = list.map((s) => s.key).join(' ');
}

function highlight(key) {
  viewer.highlight = key;
  [...$('settings').rows].forEach((r) => r.classList.toggle('hl', r.dataset.key === key));
}

function showStatus(st) {
  viewer.live = st;
  viewer.nozzle = st.emitters.length ? st.emitters[0].position : null;
  if (st.settings.map((s) => s.key).join(' ') !== viewer.settingKeys) buildSettings(st.settings);
  st.settings.forEach((s) => {
    const row = [...$('settings').rows].find((r) => r.dataset.key === s.key);
    if (!row) return;
    const values = Array.isArray(s.value) ? s.value : [s.value];
    row.querySelectorAll('input').forEach((el, i) => {
      if (document.activeElement !== el) el.value = values[i];
    });
  });
  $('l-pause').textContent = st.paused ? '▶ resume' : '❚❚ pause';
  $('live-state').textContent = `step ${st.step} · frame ${st.frame} · t = ${st.time.toFixed(4)} s · `
    + `${st.particles.toLocaleString('en')} particles · ${st.finished ? 'finished' : st.paused ? 'paused' : 'running'}`
    + ` · ${viewer.liveRate.toFixed(1)} updates/s`;
  if (st.error) $('live-msg').textContent = st.error;
  if ($('t-follow').checked) $('frame-label').textContent = `live · frame ${st.frame}`;
  showNozzles(st.emitters);
}

const nozzleMaterial = new THREE.MeshBasicMaterial({ color: 0xff4040 });
function showNozzles(emitters) {
  const key = JSON.stringify(emitters.map((e) => e.position));
  if (key === viewer.nozzleKey) return;
  viewer.nozzleKey = key;
  clearGroup(groups.nozzles);
  emitters.forEach((e) => {
    const m = new THREE.Mesh(new THREE.SphereGeometry((e.spacing || 0.01) * 1.5, 12, 8), nozzleMaterial);
    m.position.set(...e.position);
    groups.nozzles.add(m);
  });
  requestRender();
}

async function pollStatus() {
  for (;;) {
    try { showStatus(await getJson('/api/live/status')); } catch (e) { setError(`lost the server: ${e.message || e}`); }
    await sleep(250);
  }
}

// Draws the solver's newest particles, one request at a time, as fast as they arrive.
async function streamParticles() {
  let count = 0, since = performance.now();
  for (;;) {
    if (!$('t-follow').checked || viewer.playing) { await sleep(100); continue; }
    try {
      showParticles(await getBinary('/api/live/particles'));
      clearGroup(groups.mesh); clearGroup(groups.droplets);
      await drawnFrame();
      viewer.liveUpdates += 1; count += 1;
      viewer.liveStep = viewer.live ? viewer.live.step : null;
    } catch (e) {
      setError(String(e.message || e));
      await sleep(500);
    }
    const now = performance.now();
    if (now - since > 1000) { viewer.liveRate = count * 1000 / (now - since); count = 0; since = now; }
  }
}

function moveNozzle(dx, dy, dz) {
  const st = viewer.live;
  if (!st || !st.emitters.length) return;
  const e = st.emitters[0], d = 2 * (e.spacing || 0.01);
  // Rounded to micrometres, so the scene file gets 0.13, not 0.12999999999999998.
  const p = e.position.map((c, i) => Math.round((c + [dx, dy, dz][i] * d) * 1e6) / 1e6);
  e.position = p;
  setValue('emitters[0].position', p);
}

// Off: the nozzle stops now. On: it starts again where its schedule left off.
function toggleNozzle() {
  const st = viewer.live;
  if (!st || !st.emitters.length) return;
  const e = st.emitters[0];
  const dt = st.settings.find((s) => s.key === 'simulation.time_step').value;
  const pps = st.settings.find((s) => s.key === 'emitters[0].particles_per_step').value;
  if (!viewer.nozzleOff) {
    viewer.nozzleOff = true;
    post('set', { key: 'emitters[0].stop', value: tomlNumber(Math.max(st.time, 1e-9), false) });
  } else {
    viewer.nozzleOff = false;
    const start = Math.max(0, st.time - e.emitted * dt / pps);
    post('set', { key: 'emitters[0].stop', value: tomlNumber(viewer.scene.duration + 1, false) })
      .then(() => post('set', { key: 'emitters[0].start', value: tomlNumber(start, false) }));
  }
}

function nudge(up) {
  const st = viewer.live;
  const s = st && st.settings.find((x) => x.key === viewer.highlight);
  if (!s) return;
  const f = (x) => (x === 0 ? (up ? 0.1 : -0.1) : x * (up ? 1.1 : 1 / 1.1));
  setValue(s.key, Array.isArray(s.value) ? s.value.map(f) : f(s.value));
}

// A ball of the first fluid where the cursor points, on the plane through the orbit centre
// facing the camera, kept inside the domain.
let cursor = null;
canvas.addEventListener('pointermove', (e) => { cursor = e; });
function insertBall() {
  if (!cursor || !viewer.scene) return;
  const r = canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2(((cursor.clientX - r.left) / r.width) * 2 - 1, -((cursor.clientY - r.top) / r.height) * 2 + 1);
  const ray = new THREE.Raycaster();
  ray.setFromCamera(ndc, camera);
  const normal = camera.getWorldDirection(new THREE.Vector3());
  const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, controls.target);
  const hit = ray.ray.intersectPlane(plane, new THREE.Vector3());
  if (!hit) return;
  const s = viewer.scene, radius = 4 * s.fluids[0].spacing;
  const c = hit.toArray().map((x, i) => Math.min(s.domain.max[i] - radius, Math.max(s.domain.min[i] + radius, x)));
  viewer.inserted = c;
  post('insert', { fluid: 0, center: c, radius });
}

function liveKeys(e) {
  if (e.target.tagName === 'INPUT') return false;
  const k = e.key;
  if (k === 'F1') post(viewer.live && viewer.live.paused ? 'resume' : 'pause');
  else if (k === 'F2') post('step', { steps: 1 });
  else if (k === '+' || k === '=') nudge(true);
  else if (k === '-' || k === '−') nudge(false);
  else if (k === 'ArrowLeft') moveNozzle(-1, 0, 0);
  else if (k === 'ArrowRight') moveNozzle(1, 0, 0);
  else if (k === 'ArrowUp') moveNozzle(0, 0, -1);
  else if (k === 'ArrowDown') moveNozzle(0, 0, 1);
  else if (k === 'PageUp') moveNozzle(0, 1, 0);
  else if (k === 'PageDown') moveNozzle(0, -1, 0);
  else if (k === 'e') toggleNozzle();
  else if (k === '*') insertBall();
  else return false;
  e.preventDefault();
  e.stopImmediatePropagation();
  return true;
}

async function startLive() {
  let st;
  try { st = await getJson('/api/live/status'); } catch { return; }
  $('live').hidden = false;
  $('image-wrap').style.display = 'none';
  showStatus(st);
  $('l-pause').onclick = () => post(viewer.live && viewer.live.paused ? 'resume' : 'pause');
  $('l-step').onclick = () => post('step', { steps: 1 });
  $('l-restart').onclick = () => {
    const n = viewer.frames[Number($('scrub').value)];
    if (n !== undefined) post('restart', { frame: n });
    $('t-follow').checked = true;
  };
  $('l-save').onclick = async () => {
    const v = await post('save');
    if (v) $('live-msg').textContent = v.saved.length ? `saved ${v.saved.join(', ')} to ${viewer.live.scene_file}` : 'nothing to save';
    viewer.saved = v;
  };
  window.addEventListener('keydown', liveKeys, { capture: true });
  pollStatus();
  streamParticles();
  viewer.ready = true;
}

async function main() {
  wire();
  try {
    viewer.scene = await getJson('/api/scene');
  } catch (e) {
    setError(`cannot load the scene: ${e.message || e}`);
    return;
  }
  const s = viewer.scene;
  document.title = `${s.name} · LiquidSim viewer`;
  $('scene-name').textContent = s.name;
  $('fps').value = Math.round(s.fps);
  s.fluids.forEach((f, i) => { if (i < 8) pointUniforms.colours.value[i].setRGB(...f.colour); });
  if (s.fluids.length) meshMaterial.color.setRGB(...s.fluids[0].colour);
  pointUniforms.size.value = Math.min(...s.fluids.map((f) => f.spacing));
  buildSolids(s);
  groups.boundary.visible = false;
  legend();
  setRenderCamera();
  await startLive();
  await pollFrames();
  setInterval(pollFrames, 1000);
  if (!viewer.frames.length) viewer.ready = true;
}
main();
