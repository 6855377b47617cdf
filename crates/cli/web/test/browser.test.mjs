// `liquidsim view` in a real browser: Debian's headless Chromium driven through the DevTools
// protocol (Node's own WebSocket, no npm package). Makes a small run with the real binary, serves
// it, and checks what a person would see: the fluid on the canvas, the timeline and the plots,
// a pixel's ray tree, the camera table, live frames (a corrupt one shown as an error) and that
// nothing outside the run directory is served. A second test times a 1 M-particle frame.
//
// Run: node --experimental-websocket --test crates/cli/web/test/browser.test.mjs
//      (after `cargo build --release`; LIQUIDSIM_BIN and CHROMIUM override the paths)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { BIN, CHROMIUM, rawGet, repo, sleep, startBrowser, startViewer } from './cdp.mjs';

// Counts canvas pixels of the given colour's hue (any shade) and distinct colours, in the page.
const CANVAS_PIXELS = (rgb) => `(() => {
  const gl = document.getElementById('canvas');
  const c = document.createElement('canvas');
  c.width = gl.width; c.height = gl.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(gl, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  const want = ${JSON.stringify(rgb)};
  const top = Math.max(...want);
  const ratio = want.map((x) => x / top);
  let fluid = 0; const seen = new Set();
  for (let i = 0; i < d.length; i += 4) {
    seen.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    const m = Math.max(d[i], d[i + 1], d[i + 2]);
    if (m < 60) continue;
    if (Math.abs(d[i] / m - ratio[0]) < 0.1 && Math.abs(d[i + 1] / m - ratio[1]) < 0.1
        && Math.abs(d[i + 2] / m - ratio[2]) < 0.1) fluid++;
  }
  return { fluid, colours: seen.size, pixels: d.length / 4 };
})()`;

test('the viewer shows a run in Chromium: fluid, timeline, plots, ray tree, camera, live frames, no traversal', { timeout: 150000 }, async () => {
  assert.ok(fs.existsSync(BIN), `${BIN} missing: cargo build --release first`);
  assert.ok(fs.existsSync(CHROMIUM), `${CHROMIUM} missing: apt-get install chromium`);
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-view-'));
  const sceneFile = path.join(tmp, 'blob.toml');
  // The bundled green blob, cut to 0.125 s: frames 0..3, 1 237 particles.
  fs.writeFileSync(sceneFile, fs.readFileSync(path.join(repo, 'scenes/green_blob.toml'), 'utf8')
    .replace(/^duration = .*$/m, 'duration = 0.125'));
  const run = path.join(tmp, 'run');
  execFileSync(BIN, ['-q', 'run', sceneFile, '-o', run, '--resolution', '160x120', '--spp', '1'], { stdio: 'inherit' });
  fs.symlinkSync('/etc/passwd', path.join(run, 'outside'));

  const { child: server, url } = await startViewer(run);
  let browser = null;
  try {
    browser = await startBrowser();
    // Only files of the run directory: traversals, encoded traversals, absolute paths, links out.
    const ok = await rawGet(url, '/run/scene.toml');
    assert.equal(ok.status, 200);
    assert.equal(ok.body, fs.readFileSync(path.join(run, 'scene.toml'), 'latin1'));
    for (const bad of ['/../scene.toml', '/run/../blob.toml', '/run/frames/../../blob.toml',
      '/run/%2e%2e/blob.toml', '/run/frames/..%2F..%2Fblob.toml', '/run//etc/passwd',
      '/run/%2Fetc%2Fpasswd', '/etc/passwd', '/run/outside', '/api/frame/..%2f..%2fetc/particles',
      `/run/${encodeURIComponent(sceneFile)}`]) {
      const r = await rawGet(url, bad);
      assert.equal(r.status, 404, `${bad} answered ${r.status}`);
      assert.ok(!r.body.includes('root:'), `${bad} leaked a file`);
    }

    await browser.page('Page.navigate', { url });
    await browser.waitFor('window.viewer && viewer.ready && viewer.frame === 0 && viewer.plotRows === 4', 'frame 0 and the plots');
    const scene = await browser.evaluate('viewer.scene');
    assert.equal(scene.name, 'green_blob');
    const fluid = scene.fluids[0].colour;
    assert.ok(fluid[1] > fluid[0] && fluid[1] > fluid[2], `the slime shows green: ${fluid}`);
    assert.equal(await browser.evaluate('viewer.total'), 1237);
    assert.equal(await browser.evaluate('viewer.shown'), 1237);

    const px = await browser.evaluate(CANVAS_PIXELS(fluid));
    assert.ok(px.colours > 50, `canvas looks blank: ${px.colours} colours`);
    assert.ok(px.fluid > 500, `too few fluid-coloured pixels: ${px.fluid} of ${px.pixels}`);

    // One step: the label, the particles and the plots' marker follow.
    await browser.evaluate("document.getElementById('b-next').click()");
    await browser.waitFor('viewer.frame === 1 && !viewer.loading', 'frame 1');
    assert.equal(await browser.evaluate("document.getElementById('frame-label').textContent"), 'frame 1');
    const stats = await browser.evaluate('viewer.stats.time');
    assert.equal(stats.length, 4);
    const marker = await browser.evaluate('viewer.markerTime');
    assert.ok(Math.abs(marker - stats[1]) < 1e-6, `plot marker at t = ${marker}, frame 1 is at ${stats[1]}`);
    // The marker is drawn where frame 1's time falls on the first plot's axis.
    const markerPixels = await browser.evaluate(`(() => {
      const u = viewer.plots[0];
      const x = Math.round(u.valToPos(viewer.time, 'x', true));
      const d = u.ctx.getImageData(x - 1, u.bbox.top, 3, u.bbox.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] < 110 && d[i + 2] > 90) n++;
      return n;
    })()`);
    assert.ok(markerPixels > 20, `no frame marker on the density plot (${markerPixels} pixels)`);
    // Frame 1's surface mesh is drawn with the triangles the server sent.
    const meshBuf = await fetch(`${url}api/frame/1/mesh`).then((r) => r.arrayBuffer());
    const triangles = new DataView(meshBuf).getUint32(4, true);
    assert.ok(triangles > 100);
    assert.equal(await browser.evaluate('viewer.meshTriangles'), triangles);
    // And its droplets (after the triangles), one instanced sphere each.
    const vertices = new DataView(meshBuf).getUint32(0, true);
    const droplets = new DataView(meshBuf).getUint32(8 + vertices * 24 + triangles * 12, true);
    assert.equal(await browser.evaluate('viewer.meshDroplets'), droplets);
    assert.equal(await browser.evaluate('viewer.groups.droplets.children.length'), droplets ? 1 : 0);
    // Wireframe and normals on their toggles: the surface turns to lines, one normal per vertex.
    const solid = await browser.evaluate(CANVAS_PIXELS(fluid));
    await browser.evaluate("document.getElementById('t-wire').click()");
    await sleep(300);
    assert.equal(await browser.evaluate('viewer.groups.mesh.children[0].material.wireframe'), true);
    const wire = await browser.evaluate(CANVAS_PIXELS(fluid));
    assert.notEqual(wire.fluid, solid.fluid, 'the wireframe looks like the solid surface');
    await browser.evaluate("document.getElementById('t-normals').click()");
    await browser.waitFor('viewer.groups.mesh.children.length === 2 && !viewer.loading', 'the normals');
    assert.equal(await browser.evaluate('viewer.groups.mesh.children[1].geometry.attributes.position.count'),
      2 * await browser.evaluate('viewer.meshVertices'));
    await browser.evaluate("document.getElementById('t-wire').click(); document.getElementById('t-normals').click()");
    await browser.waitFor('viewer.groups.mesh.children.length === 1 && !viewer.loading', 'the normals gone');

    const series = await browser.evaluate('viewer.plots[1].data[1]');
    assert.ok(series[1] > 0, 'kinetic energy of frame 1 is plotted and positive');

    // Speed colouring: the fluid colour gives way to the ramp.
    await browser.evaluate("document.getElementById('t-speed').click()");
    await sleep(300);
    const bySpeed = await browser.evaluate(CANVAS_PIXELS(fluid));
    assert.ok(bySpeed.fluid < px.fluid / 4, `speed colouring left ${bySpeed.fluid} fluid-coloured pixels`);
    await browser.evaluate("document.getElementById('t-speed').click()");

    // Boundary particles on the toggle: the solver's own, for this scene's walls.
    await browser.evaluate("document.getElementById('t-boundary').click()");
    const boundary = await browser.waitFor('viewer.boundaryCount', 'the boundary particles');
    const bBuf = await fetch(`${url}api/boundary`).then((r) => r.arrayBuffer());
    assert.equal(boundary, new DataView(bBuf).getUint32(0, true));
    assert.ok(boundary > 1000, `${boundary} boundary particles`);
    await browser.evaluate("document.getElementById('t-boundary').click()");

    // A pixel of the rendered image: its ray tree starts with primary rays from the camera.
    await browser.waitFor("document.getElementById('image').complete && document.getElementById('image').naturalWidth === 160", 'the rendered image');
    await browser.evaluate(`(() => {
      const img = document.getElementById('image');
      const r = img.getBoundingClientRect();
      img.dispatchEvent(new MouseEvent('click', { clientX: r.left + r.width * 80.5 / 160, clientY: r.top + r.height * 72.5 / 120, bubbles: true }));
    })()`);
    const trace = await browser.waitFor('viewer.trace', 'the ray tree');
    assert.deepEqual(trace.pixel, [80, 72]);
    assert.ok(trace.rays.length >= 2, `ray tree of ${trace.rays.length} rays`);
    const primary = trace.rays[0];
    assert.equal(primary.kind, 'primary');
    scene.camera.position.forEach((c, i) => assert.ok(Math.abs(primary.origin[i] - c) < 1e-4));
    assert.ok(trace.rays.some((r) => r.parent === 0), 'the primary ray has children');

    // The render camera's [camera] table (thesis key c) round-trips the scene's camera.
    await browser.evaluate("document.getElementById('b-rendercam').click()");
    await browser.evaluate("document.getElementById('b-camtoml').click()");
    const toml = await browser.evaluate('viewer.cameraToml');
    assert.match(toml, /^\[camera\]\nposition = \[0\.0, 0\.35, 0\.75\]\ntarget = \[0\.0, 0\.06, 0\.0\]\nup = \[0\.0, 1\.0, 0\.0\]\nfov_y = 40\.0\n$/);

    // Live: a frame that appears while the page is open shows up; a corrupt one is an error on
    // the page, and the server keeps answering.
    await browser.evaluate("(() => { const s = document.getElementById('scrub'); s.value = s.max; s.dispatchEvent(new Event('input')); })()");
    await browser.waitFor('viewer.frame === 3 && !viewer.loading', 'the last frame');
    const good = fs.readFileSync(path.join(run, 'frames/000003.lsf'));
    // Written as simulate writes: to a temporary name, then renamed into place.
    const place = (name, bytes) => {
      const tmpName = path.join(run, 'frames', `.${name}.tmp`);
      fs.writeFileSync(tmpName, bytes);
      fs.renameSync(tmpName, path.join(run, 'frames', name));
    };
    place('000004.lsf', good);
    await browser.waitFor('viewer.frame === 4 && !viewer.loading', 'frame 4 to appear live', 10000);
    assert.equal(await browser.evaluate('viewer.error'), '');
    place('000005.lsf', good.subarray(0, good.length - 100));
    await browser.waitFor('viewer.frame === 5 && !viewer.loading', 'frame 5 to appear live', 10000);
    const error = await browser.evaluate("document.getElementById('error').textContent");
    assert.match(error, /cannot read frame 5/);
    assert.equal(server.exitCode, null, 'the server is still running');
    assert.equal((await rawGet(url, '/api/frames')).status, 200);
    assert.deepEqual(browser.logs.filter((l) => l.startsWith('exception')), []);
  } finally {
    server.kill('SIGINT');
    if (browser) await browser.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('a solid on a scripted path is drawn at its pose at each frame', { timeout: 90000 }, async () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-view-motion-'));
  const sceneFile = path.join(tmp, 'blob.toml');
  // The green blob cut to frames 0..3 (24 fps) and a sphere that slides 0.3 m along x by
  // t = 0.125 s while turning 90° about y.
  fs.writeFileSync(sceneFile, fs.readFileSync(path.join(repo, 'scenes/green_blob.toml'), 'utf8')
    .replace(/^duration = .*$/m, 'duration = 0.125')
    + '\n[[solids]]\nshape = { kind = "sphere", center = [0.2, 0.1, 0.0], radius = 0.04 }\n'
    + 'boundary_particles = false\n'
    + 'motion = [{ t = 0.0 }, { t = 0.125, translate = [0.3, 0.0, 0.0], rotate = { axis = [0, 1, 0], degrees = 90 } }]\n');
  const run = path.join(tmp, 'run');
  execFileSync(BIN, ['-q', 'simulate', sceneFile, '-o', run], { stdio: 'inherit' });
  const { child: server, url } = await startViewer(run);
  let browser = null;
  try {
    browser = await startBrowser();
    await browser.page('Page.navigate', { url });
    await browser.waitFor('window.viewer && viewer.ready && viewer.frame === 0', 'frame 0');
    // The sphere's drawn centre: its mesh's world position under the holder.
    const centre = () => browser.evaluate(`(() => {
      const h = viewer.solidHolders[viewer.solidHolders.length - 1];
      h.updateMatrixWorld(true);
      return h.children[0].getWorldPosition(h.children[0].position.clone()).toArray();
    })()`);
    const near = (a, b, what) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) < 1e-5, `${what}: ${a} vs ${b}`));
    near(await centre(), [0.2, 0.1, 0.0], 'frame 0 at rest');
    await browser.evaluate("(() => { const s = document.getElementById('scrub'); s.value = s.max; s.dispatchEvent(new Event('input')); })()");
    await browser.waitFor('viewer.frame === 3 && !viewer.loading', 'the last frame');
    // At t = 3/24 s = 0.125 s: the whole path, the centre moved by the translation only.
    near(await centre(), [0.5, 0.1, 0.0], 'frame 3 at the end of the path');
    const q = await browser.evaluate('viewer.solidHolders[viewer.solidHolders.length - 1].quaternion.toArray()');
    near(q, [0, Math.SQRT1_2, 0, Math.SQRT1_2], 'turned 90° about y');
    // Still solids stay where they are written.
    near(await browser.evaluate('viewer.solidHolders[0].position.toArray()'), [0, 0, 0], 'a still solid');
    assert.deepEqual(browser.logs.filter((l) => l.startsWith('exception')), []);
  } finally {
    server.kill('SIGINT');
    if (browser) await browser.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('a frame of 1 M particles appears within 2 s', { timeout: 120000 }, async () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-view-big-'));
  const run = path.join(tmp, 'run');
  fs.mkdirSync(path.join(run, 'frames'), { recursive: true });
  fs.copyFileSync(path.join(repo, 'scenes/dam_break.toml'), path.join(run, 'scene.toml'));
  // A 100³ lattice in a 1 m cube, written as PLY and converted by the binary to .lsf.
  const side = 100, n = side ** 3;
  const header = `ply\nformat binary_little_endian 1.0\nelement vertex ${n}\nproperty float x\nproperty float y\nproperty float z\n`
    + 'property float vx\nproperty float vy\nproperty float vz\nproperty ushort fluid_id\nend_header\n';
  const body = Buffer.alloc(n * 26);
  let o = 0;
  for (let i = 0; i < side; i++) for (let j = 0; j < side; j++) for (let k = 0; k < side; k++) {
    for (const v of [i / side, j / side * 0.5, k / side * 0.6 - 0.3, 0, -j / side, 0]) { body.writeFloatLE(v, o); o += 4; }
    body.writeUInt16LE(0, o); o += 2;
  }
  const ply = path.join(tmp, 'big.ply');
  fs.writeFileSync(ply, Buffer.concat([Buffer.from(header), body]));
  execFileSync(BIN, ['convert', ply, path.join(run, 'frames/000000.lsf')], { stdio: 'inherit' });

  const { child: server, url } = await startViewer(run);
  let browser = null;
  try {
    browser = await startBrowser();
    await browser.page('Page.navigate', { url });
    await browser.waitFor('window.viewer && viewer.ready && viewer.frame === 0', 'the 1 M frame', 30000);
    const total = await browser.evaluate('viewer.total');
    const shown = await browser.evaluate('viewer.shown');
    const ms = await browser.evaluate('viewer.loadMs');
    const fetchMs = await browser.evaluate('viewer.fetchMs');
    console.log(`1 M-particle frame: ${shown} of ${total} particles drawn; fetched in ${Math.round(fetchMs)} ms, `
      + `fetched, uploaded and drawn in ${Math.round(ms)} ms`);
    assert.equal(total, n);
    // Fetch, decode, upload and the first draw, timed by the page.
    assert.ok(ms < 2000, `the 1 M frame took ${Math.round(ms)} ms`);
    if (shown < total) {
      assert.match(await browser.evaluate("document.getElementById('notice').textContent"), /decimated/);
    }
  } finally {
    server.kill('SIGINT');
    if (browser) await browser.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});
