// `liquidsim view --live` in a real browser (headless Chromium over the DevTools protocol, as
// browser.test.mjs): the page pauses and single-steps the solver, a viscosity typed into its
// field shows in the next frame's row of stats.csv, the arrow key moves the nozzle, "Save to
// scene" writes exactly the changed keys into the scene file, and a POST from another origin
// is refused. A second test streams a 30 k-particle run and reports the updates per second.
//
// Run: node --experimental-websocket --test crates/cli/web/test/live.test.mjs
//      (after `cargo build --release`; LIQUIDSIM_BIN and CHROMIUM override the paths)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { BIN, CHROMIUM, repo, sleep, startBrowser, startViewer } from './cdp.mjs';

// A tank of 1 000 particles with a nozzle above it: 20 frames of 40 steps.
const TANK = fs.readFileSync(path.join(repo, 'crates/cli/tests/data/live_tank.toml'), 'utf8');

/** A raw HTTP request (Node's fetch would not send our Origin). */
function rawRequest(url, head, body = '') {
  const { hostname, port } = new URL(url);
  return new Promise((resolve, reject) => {
    const s = net.connect(Number(port), hostname, () => {
      s.write(`${head}\r\nContent-Length: ${Buffer.byteLength(body)}\r\nConnection: close\r\n\r\n${body}`);
    });
    let data = '';
    s.on('data', (d) => { data += d; });
    s.on('end', () => resolve({ status: Number(data.split(' ')[1]), body: data.slice(data.indexOf('\r\n\r\n') + 4) }));
    s.on('error', reject);
  });
}

// The physics columns of stats.csv (the wall-clock ones differ from run to run).
const physics = (run) => fs.readFileSync(path.join(run, 'stats.csv'), 'utf8').trim().split('\n')
  .map((l) => l.split(',').slice(0, 9).join(','));

test('the live page pauses, steps, retunes, moves the nozzle and saves; other origins are refused', { timeout: 120000 }, async () => {
  assert.ok(fs.existsSync(BIN), `${BIN} missing: cargo build --release first`);
  assert.ok(fs.existsSync(CHROMIUM), `${CHROMIUM} missing: apt-get install chromium`);
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-live-'));
  const sceneFile = path.join(tmp, 'tank.toml');
  fs.writeFileSync(sceneFile, TANK);
  // The same scene without changes, for comparison.
  const plain = path.join(tmp, 'plain');
  execFileSync(BIN, ['-q', 'simulate', sceneFile, '-o', plain], { stdio: 'inherit' });
  const run = path.join(tmp, 'run');
  const { child: server, url } = await startViewer(sceneFile, ['--live', '--paused', '-o', run]);
  let browser = null;
  try {
    browser = await startBrowser();
    await browser.page('Page.navigate', { url });
    await browser.waitFor('window.viewer && viewer.ready && viewer.live && viewer.liveUpdates > 0', 'the live page');
    assert.equal(await browser.evaluate('viewer.total'), 1000);
    const step = () => browser.evaluate('viewer.live.step');
    const click = (id) => browser.evaluate(`document.getElementById('${id}').click()`);

    // Paused: the step counter stands still. Running: it moves. Paused again: it stops.
    assert.equal(await step(), 0);
    await sleep(500);
    assert.equal(await step(), 0);
    await click('l-pause');
    await browser.waitFor('viewer.live.step > 20', 'the solver running');
    await click('l-pause');
    await browser.waitFor('viewer.live.paused', 'the pause');
    const s1 = await step();
    await sleep(600);
    assert.equal(await step(), s1, 'the step counter moved while paused');
    // One step is exactly one step.
    await click('l-step');
    await browser.waitFor(`viewer.live.step === ${s1 + 1}`, 'one step');
    await sleep(600);
    assert.equal(await step(), s1 + 1);

    // A viscosity typed into its field: the next frame's statistics differ from the plain run's.
    const frameAt = await browser.evaluate('viewer.live.frame');
    await browser.evaluate(`(() => {
      const row = [...document.getElementById('settings').rows].find((r) => r.dataset.key === 'fluids[0].linear_viscosity');
      const input = row.querySelector('input');
      input.value = '30';
      input.dispatchEvent(new Event('change'));
    })()`);
    await browser.waitFor('viewer.live.changes === 1 && viewer.live.pending === 0', 'the change applied');
    assert.equal(await browser.evaluate('viewer.liveError'), '');
    const timeline = fs.readFileSync(path.join(run, 'timeline.jsonl'), 'utf8').trim().split('\n');
    assert.deepEqual(JSON.parse(timeline[1]), { step: s1 + 1, time: JSON.parse(timeline[1]).time, key: 'fluids[0].linear_viscosity', old: '0.1', new: '30.0' });
    // A value `check` refuses is refused with its message.
    await browser.evaluate(`(() => {
      const row = [...document.getElementById('settings').rows].find((r) => r.dataset.key === 'fluids[0].linear_viscosity');
      const input = row.querySelector('input');
      input.value = '-1';
      input.dispatchEvent(new Event('change'));
    })()`);
    await browser.waitFor("viewer.liveError.includes('fluids[0].linear_viscosity')", 'the refusal');
    await click('l-pause');
    await browser.waitFor(`viewer.live.frame >= ${frameAt + 2}`, 'the next frame');
    await click('l-pause');
    const ours = physics(run), theirs = physics(plain);
    assert.equal(ours[frameAt + 1], theirs[frameAt + 1], `frame ${frameAt}, before the change`);
    assert.notEqual(ours[frameAt + 2], theirs[frameAt + 2], `frame ${frameAt + 1} must show the viscosity`);

    // The arrow key moves the nozzle by two spacings, on the server and on the screen.
    const x0 = await browser.evaluate('viewer.live.emitters[0].position[0]');
    await browser.page('Input.dispatchKeyEvent', { type: 'keyDown', key: 'ArrowLeft', code: 'ArrowLeft', windowsVirtualKeyCode: 37 });
    await browser.page('Input.dispatchKeyEvent', { type: 'keyUp', key: 'ArrowLeft', code: 'ArrowLeft', windowsVirtualKeyCode: 37 });
    await browser.waitFor(`Math.abs(viewer.live.emitters[0].position[0] - ${x0 - 0.02}) < 1e-6 && viewer.live.pending === 0`, 'the nozzle moved');
    await browser.waitFor(`Math.abs(viewer.groups.nozzles.children[0].position.x - ${x0 - 0.02}) < 1e-6`, 'the nozzle drawn moved');

    // Save: exactly the two changed keys differ in the scene file, comments kept.
    await click('l-save');
    await browser.waitFor('viewer.saved', 'the save');
    assert.deepEqual(await browser.evaluate('viewer.saved.saved'), ['fluids[0].linear_viscosity', 'emitters[0].position']);
    const before = TANK.split('\n'), after = fs.readFileSync(sceneFile, 'utf8').split('\n');
    assert.equal(after.length, before.length);
    const diff = before.map((l, i) => [l, after[i]]).filter(([a, b]) => a !== b);
    assert.deepEqual(diff, [
      ['linear_viscosity = 0.1  # thin', 'linear_viscosity = 30.0  # thin'],
      ['position = [0.15, 0.15, 0.1]', `position = [${Math.round((x0 - 0.02) * 1000) / 1000}, 0.15, 0.1]`],
    ]);

    // Another origin: refused (403) whatever it sends; the page's own token and origin work.
    const token = await browser.evaluate("document.querySelector('meta[name=\"liquidsim-token\"]').content");
    const { host } = new URL(url);
    const post = (origin, tok, h = host) => rawRequest(url, `POST /api/live/resume HTTP/1.1\r\nHost: ${h}\r\nOrigin: ${origin}\r\nX-LiquidSim-Token: ${tok}\r\nContent-Type: application/json`, '{}');
    assert.equal((await post('http://evil.example', token)).status, 403);
    assert.equal((await post(`http://${host}`, 'guess')).status, 403);
    assert.equal((await post('http://evil.example', token, 'evil.example')).status, 403);
    // And a real page of another origin (this server under another name) cannot drive it.
    // The server's own count (the page shows the last status it polled, which may lag by a step).
    const status = async () => JSON.parse((await rawRequest(url, `GET /api/live/status HTTP/1.1\r\nHost: ${host}`)).body);
    const stepNow = (await status()).step;
    await sleep(300);
    assert.equal((await status()).step, stepNow, 'a paused solver stepped');
    await browser.page('Page.navigate', { url: url.replace('127.0.0.1', 'localhost') });
    await browser.waitFor('document.readyState === "complete"', 'the other page');
    await browser.evaluate(`fetch('${url}api/live/resume', { method: 'POST', mode: 'no-cors', body: '{}' }).catch(() => {})`);
    await sleep(500);
    const st = await status();
    assert.equal(st.paused, true, 'a page of another origin resumed the solver');
    assert.equal(st.step, stepNow);
    assert.deepEqual(browser.logs.filter((l) => l.startsWith('exception')), []);
  } finally {
    server.kill('SIGINT');
    if (browser) await browser.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('30 k particles stream live while the solver runs', { timeout: 120000 }, async () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-live-30k-'));
  const sceneFile = path.join(tmp, 'dam.toml');
  // A 30 × 30 × 33 column of water (29 700 particles) in a 0.8 m tank.
  fs.writeFileSync(sceneFile, `name = "dam_30k"
[simulation]
duration = 5.0
fps = 30
time_step = 0.0005
domain = { min = [0.0, 0.0, 0.0], max = [0.8, 0.5, 0.33] }
[[fluids]]
name = "water"
spacing = 0.01
[[bodies]]
fluid = "water"
shape = { kind = "box", min = [0.0, 0.0, 0.0], max = [0.3, 0.3, 0.33] }
`);
  const { child: server, url } = await startViewer(sceneFile, ['--live', '--threads', process.env.LIVE_THREADS || '2', '-o', path.join(tmp, 'run')]);
  let browser = null;
  try {
    browser = await startBrowser();
    await browser.page('Page.navigate', { url });
    await browser.waitFor('window.viewer && viewer.live && viewer.liveUpdates > 0', 'the live page', 30000);
    assert.equal(await browser.evaluate('viewer.total'), 29700);
    const [u0, s0] = await browser.evaluate('[viewer.liveUpdates, viewer.live.step]');
    const t0 = Date.now();
    await sleep(5000);
    const [u1, s1] = await browser.evaluate('[viewer.liveUpdates, viewer.live.step]');
    const secs = (Date.now() - t0) / 1000;
    const rate = (u1 - u0) / secs;
    console.log(`30 k particles live: ${rate.toFixed(1)} viewer updates/s, ${((s1 - s0) / secs).toFixed(1)} solver steps/s`);
    assert.ok(s1 > s0, 'the solver did not run');
    assert.ok(u1 > u0, 'the page did not follow the solver');
  } finally {
    server.kill('SIGINT');
    if (browser) await browser.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});
