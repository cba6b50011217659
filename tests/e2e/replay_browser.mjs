// The replay viewer in a real browser (docs/viewer.md): Debian's chromium, headless with
// software WebGL, driven by playwright-core, opens RUN/replay/index.html from the file system.
//   node replay_browser.mjs MODULES_DIR REPLAY_DIR SHOTS_DIR           the checks
//   node replay_browser.mjs MODULES_DIR REPLAY_DIR SHOTS_DIR --time    the load time, then a
//                                                                      seek to 70 % and its picture
// Checks: no console errors; the scene canvas is not blank; two times give two pictures; the
// plots, heat maps and modes timeline are drawn; the play button advances the time.
// Screenshots go to SHOTS_DIR. Prints "replay_browser: N passed, M failed".
import { createRequire } from 'node:module';
import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, replay, shots, mode] = process.argv.slice(2);
const chromiumPath = process.env.PLAYFUL_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromiumPath)) {
  console.log(`FAIL: ${chromiumPath} not found (scripts/install-deps.sh installs chromium)`);
  process.exit(1);
}
const require = createRequire(path.join(path.resolve(modules), 'noop.js'));
let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch (e) {
  console.log(`FAIL: playwright-core not found in ${modules} (scripts/install-web.sh installs it)`);
  process.exit(1);
}
mkdirSync(shots, { recursive: true });

let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) ++passed; else ++failed;
  console.log(`${ok ? 'ok' : 'FAIL'}: ${what}`);
}

// the browser is closed whatever happens, and killed if it hangs
const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--ignore-gpu-blocklist'],
});
const killer = setTimeout(() => {
  console.log('FAIL: the browser test took more than 120 s');
  browser.close().finally(() => process.exit(1));
}, 120000);

// pixel statistics of a canvas, read back through a 2-D canvas: mean and standard deviation of
// the grey level, the share of pixels unlike the corner one, and a 32 x 32 grey thumbnail
async function stats(page, selector) {
  return page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, t.width, t.height).data;
    let sum = 0, sq = 0, unlike = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const v = (d[i] + d[i + 1] + d[i + 2]) / 3;
      sum += v; sq += v * v;
      if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 30) ++unlike;
    }
    const thumb = [];
    for (let y = 0; y < 32; ++y)
      for (let x = 0; x < 32; ++x) {
        const i = 4 * (Math.floor((y + 0.5) * t.height / 32) * t.width + Math.floor((x + 0.5) * t.width / 32));
        thumb.push((d[i] + d[i + 1] + d[i + 2]) / 3);
      }
    const mean = sum / n;
    return { mean, std: Math.sqrt(Math.max(0, sq / n - mean * mean)), unlike: unlike / n, thumb };
  }, selector);
}

try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const url = pathToFileURL(path.resolve(replay, 'index.html')).href;
  const started = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.replayReady === true, null, { timeout: 60000 });
  const loadSeconds = (Date.now() - started) / 1000;
  const timings = await page.evaluate(() => window.replayTimings);
  console.log(`replay_browser: loaded in ${loadSeconds.toFixed(2)} s (in the page, ms: ` +
              Object.entries(timings).map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ') + ')');
  if (mode === '--time') {
    const seekStarted = Date.now();
    const m = await page.evaluate(() => window.replayManifest);
    await page.evaluate((t) => window.replaySeek(t), (m.frames - 1) / m.fps * 0.7);
    console.log(`replay_browser: a seek to 70 % drawn in ${((Date.now() - seekStarted) / 1000).toFixed(2)} s`);
    await page.screenshot({ path: path.join(shots, 'at_70_percent.png') });
    check(errors.length === 0, `no console errors (${errors.join(' | ')})`);
  } else {
    const m = await page.evaluate(() => window.replayManifest);
    const duration = (m.frames - 1) / m.fps;
    await page.screenshot({ path: path.join(shots, 'viewer.png') });
    const first = await stats(page, '#scene');
    check(first.std > 8 && first.unlike > 0.05,
          `the scene is not blank (grey std ${first.std.toFixed(1)}, ${(100 * first.unlike).toFixed(1)} % unlike the corner)`);
    // two times, two pictures: the start, where the dog is put down, and the end
    await page.evaluate((t) => window.replaySeek(t), 0);
    const a = await stats(page, '#scene');
    await page.screenshot({ path: path.join(shots, 'at_start.png') });
    await page.evaluate((t) => window.replaySeek(t), duration);
    const b = await stats(page, '#scene');
    await page.screenshot({ path: path.join(shots, 'at_end.png') });
    const diff = a.thumb.reduce((s, v, i) => s + Math.abs(v - b.thumb[i]), 0) / a.thumb.length;
    check(diff > 2, `two times give two pictures (mean thumbnail difference ${diff.toFixed(2)} grey levels)`);
    const label = await page.textContent('#time');
    check(label.includes(`frame ${m.frames - 1}`), `the time label shows the last frame ('${label}')`);
    // plots, heat maps, modes
    for (const id of ['plot-sensors', 'plot-motors', 'plot-brain']) {
      const s = await stats(page, '#' + id);
      check(s.unlike > 0.005, `${id} is drawn (${(100 * s.unlike).toFixed(2)} % of its pixels)`);
    }
    check(m.matrices.length === 2, `two matrices (${m.matrices.map((x) => x.name).join(', ')})`);
    for (let k = 0; k < m.matrices.length; ++k) {
      const s = await stats(page, '#heat-' + k);
      check(s.unlike > 0.2 && s.std > 5, `heat map ${m.matrices[k].name} is drawn (${(100 * s.unlike).toFixed(1)} %)`);
    }
    if (m.modes.length) {
      const s = await stats(page, '#modes');
      check(s.std > 1 || s.mean > 60, `the modes timeline is drawn (${m.modes.length} windows)`);
    }
    // play runs the clock
    await page.evaluate((t) => window.replaySeek(t), 0);
    await page.click('#play');
    await page.waitForTimeout(800);
    await page.click('#play');
    const playedTo = await page.evaluate(() => window.replayTime());
    check(playedTo > 0.1, `play advanced the time to ${playedTo.toFixed(2)} s`);
    // the orbit camera draws another picture
    await page.selectOption('#camera', 'orbit');
    await page.evaluate((t) => window.replaySeek(t), duration);
    const orbit = await stats(page, '#scene');
    const od = orbit.thumb.reduce((s, v, i) => s + Math.abs(v - b.thumb[i]), 0) / b.thumb.length;
    check(od > 2, `the orbit camera shows another view (difference ${od.toFixed(2)})`);
    await page.screenshot({ path: path.join(shots, 'orbit.png') });
    check(errors.length === 0, `no console errors (${errors.join(' | ')})`);
  }
} catch (e) {
  check(false, String(e));
} finally {
  clearTimeout(killer);
  await browser.close();
}
console.log(`replay_browser: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
