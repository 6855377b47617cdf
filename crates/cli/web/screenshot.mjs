// Takes the README's picture of the viewer: serves RUN_DIR with `liquidsim view`, opens it in
// headless Chromium, shows frame FRAME with the ray tree of the rendered image's pixel X,Y and
// writes a screenshot of the page.
//
//   node --experimental-websocket crates/cli/web/screenshot.mjs RUN_DIR OUT.png [FRAME [X,Y]]
import fs from 'node:fs';
import { screenshot, startBrowser, startViewer } from './test/cdp.mjs';

const [run, out, frameArg = '0', pixelArg] = process.argv.slice(2);
if (!run || !out) {
  console.error('usage: screenshot.mjs RUN_DIR OUT.png [FRAME [X,Y]]');
  process.exit(2);
}
const { child: server, url } = await startViewer(run);
let browser = null;
try {
  browser = await startBrowser();
  await browser.page('Page.navigate', { url });
  await browser.waitFor('window.viewer && viewer.ready && viewer.frame != null && viewer.plotRows > 0', 'the first frame');
  await browser.evaluate(`(() => {
    document.getElementById('t-follow').checked = false;
    const i = viewer.frames.indexOf(${Number(frameArg)});
    const s = document.getElementById('scrub');
    s.value = i < 0 ? viewer.frames.length - 1 : i;
    s.dispatchEvent(new Event('input'));
  })()`);
  await browser.waitFor(`viewer.frame === ${Number(frameArg)} && !viewer.loading`, `frame ${frameArg}`);
  if (pixelArg) {
    const [x, y] = pixelArg.split(',').map(Number);
    await browser.waitFor("document.getElementById('image').complete && document.getElementById('image').naturalWidth > 0", 'the image');
    await browser.evaluate(`(() => {
      const img = document.getElementById('image');
      const r = img.getBoundingClientRect();
      img.dispatchEvent(new MouseEvent('click', { bubbles: true,
        clientX: r.left + r.width * (${x} + 0.5) / img.naturalWidth,
        clientY: r.top + r.height * (${y} + 0.5) / img.naturalHeight }));
    })()`);
    await browser.waitFor('viewer.trace', 'the ray tree');
  }
  await screenshot(browser, out);
} finally {
  server.kill('SIGINT');
  if (browser) await browser.close();
}
