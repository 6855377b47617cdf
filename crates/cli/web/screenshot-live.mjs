// Takes the README's picture of a live run: `liquidsim view --live SCENE` in headless Chromium,
// the solver run for STEPS steps and paused, one setting highlighted; writes a screenshot.
//
//   node --experimental-websocket crates/cli/web/screenshot-live.mjs SCENE OUT.png [STEPS]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { screenshot, startBrowser, startViewer } from './test/cdp.mjs';

const [scene, out, stepsArg = '400'] = process.argv.slice(2);
if (!scene || !out) {
  console.error('usage: screenshot-live.mjs SCENE OUT.png [STEPS]');
  process.exit(2);
}
const steps = Number(stepsArg);
const run = fs.mkdtempSync(path.join(os.tmpdir(), 'liquidsim-live-shot-'));
const { child: server, url } = await startViewer(scene, ['--live', '--paused', '-o', run]);
let browser = null;
try {
  browser = await startBrowser();
  await browser.page('Page.navigate', { url });
  await browser.waitFor('window.viewer && viewer.live && viewer.liveUpdates > 0', 'the live page', 30000);
  await browser.evaluate(`fetch('/api/live/step', { method: 'POST', body: JSON.stringify({ steps: ${steps} }),
    headers: { 'X-LiquidSim-Token': document.querySelector('meta[name="liquidsim-token"]').content } })`);
  await browser.waitFor(`viewer.live.step >= ${steps} && viewer.live.paused`, `${steps} steps`, 600000);
  const seen = await browser.evaluate('viewer.liveUpdates');
  await browser.waitFor(`viewer.liveUpdates > ${seen + 1}`, 'the newest particles');
  await browser.evaluate(`(() => {
    const row = [...document.getElementById('settings').rows].find((r) => r.dataset.key.endsWith('linear_viscosity'));
    if (row) row.click();
  })()`);
  await screenshot(browser, out);
} finally {
  server.kill('SIGINT');
  if (browser) await browser.close();
  fs.rmSync(run, { recursive: true, force: true });
}
