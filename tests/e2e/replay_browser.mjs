// The replay viewer in a real browser (docs/viewer.md): Debian's chromium, headless with
// software WebGL, driven by playwright-core, opens RUN/replay/index.html from the file system.
//   node replay_browser.mjs MODULES_DIR REPLAY_DIR SHOTS_DIR           the checks
//   node replay_browser.mjs MODULES_DIR REPLAY_DIR SHOTS_DIR --long LONG_REPLAY_DIR
//                                          the checks, and the plots of a replay of several
//                                          chunks with several frames per pixel column
//   node replay_browser.mjs MODULES_DIR REPLAY_DIR SHOTS_DIR --time    the load time, then a
//                                                                      seek to 70 % and its picture
// Checks: no console errors; the scene canvas is not blank; two times give two pictures; the
// plots, heat maps and modes timeline are drawn; the plots hold the whole run from the first
// frame, with a cursor at the time shown; the play button advances the time; the address's
// ?t= opens at a time (clamped, a bad one ignored with a warning) and ?play=1 plays; space
// plays and pauses; the paused page's address holds its time.
// Screenshots go to SHOTS_DIR. Prints "replay_browser: N passed, M failed".
import { createRequire } from 'node:module';
import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, replay, shots, mode, longReplay] = process.argv.slice(2);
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
  console.log('FAIL: the browser test took more than 200 s');
  browser.close().finally(() => process.exit(1));
}, 200000);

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

// a plot canvas's lines: the share of its pixel columns with a coloured (not grey) pixel below
// the names' band, and where the cursor is (the first column that is light grey from top to
// bottom), as a share of the width, or -1
async function plotLines(page, selector) {
  return page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const top = Math.ceil(14 * c.height / c.clientHeight);
    let coloured = 0, cursor = -1;
    for (let x = 0; x < c.width; ++x) {
      let lines = 0, light = 0;
      for (let y = 0; y < c.height; ++y) {
        const i = 4 * (y * c.width + x);
        const hi = Math.max(d[i], d[i + 1], d[i + 2]), lo = Math.min(d[i], d[i + 1], d[i + 2]);
        if (y >= top && hi - lo > 40) ++lines;
        if (lo > 190 && hi - lo < 20) ++light;
      }
      if (lines > 0) ++coloured;
      if (cursor < 0 && light > 0.9 * c.height) cursor = x;
    }
    return { coloured: coloured / c.width, cursor: cursor < 0 ? -1 : cursor / c.width };
  }, selector);
}

const plotIds = ['plot-sensors', 'plot-motors', 'plot-brain'];

// each plot holds the whole run, its cursor at `share` of the width (within two frames)
async function wholeRun(page, share, frames, when) {
  for (const id of plotIds) {
    const s = await plotLines(page, '#' + id);
    check(s.coloured > 0.9, `${when}: ${id} holds the whole run (lines in ${(100 * s.coloured).toFixed(1)} % of its columns)`);
    check(s.cursor >= 0 && Math.abs(s.cursor - share) < 2 / frames + 0.01,
          `${when}: ${id}'s cursor is at ${(100 * share).toFixed(1)} % of the width (${(100 * s.cursor).toFixed(1)} %)`);
  }
}

// the time the label shows, s
async function labelTime(page) {
  const m = /t = (-?[0-9.]+) s/.exec(await page.textContent('#time'));
  return m ? Number(m[1]) : NaN;
}

// a page on the replay (or another), with the address's query; console errors and warnings are
// kept
async function open(query, address = url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  const errors = [], warnings = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
    if (m.type() === 'warning') warnings.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(address + query);
  await page.waitForFunction(() => window.replayReady === true, null, { timeout: 60000 });
  return { page, errors, warnings };
}

const url = pathToFileURL(path.resolve(replay, 'index.html')).href;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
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
    await page.waitForFunction(() => window.replayRead() === 1, null, { timeout: 600000, polling: 100 });
    console.log(`replay_browser: the whole run read for the plots ${((Date.now() - started) / 1000).toFixed(2)} s after the navigation`);
    check(errors.length === 0, `no console errors (${errors.join(' | ')})`);
  } else {
    const m = await page.evaluate(() => window.replayManifest);
    const duration = (m.frames - 1) / m.fps;
    await page.screenshot({ path: path.join(shots, 'viewer.png') });
    // at load, at t = 0 and not played: the plots already hold the run
    await wholeRun(page, 0, m.frames, 'at load');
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
    await wholeRun(page, 1, m.frames, 'at the end');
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
    await page.close();

    // ?t=6: the time shown, the plots and their cursor at load, not playing
    const six = await open('?t=6');
    const at6 = await labelTime(six.page);
    check(Math.abs(at6 - 6) < 0.03, `?t=6 opens at t = 6 s (the label says ${at6} s)`);
    await wholeRun(six.page, 6 / duration, m.frames, '?t=6');
    await six.page.screenshot({ path: path.join(shots, 't6.png') });
    await six.page.waitForTimeout(400);
    check(await labelTime(six.page) === at6, '?t=6 does not play');
    const ours = six.warnings.filter((w) => w.startsWith('playful replay'));
    check(six.errors.length === 0 && ours.length === 0,
          `?t=6: no console errors, nor warnings of the page (${six.errors.concat(ours).join(' | ')})`);
    await six.page.close();

    // ?t=2&play=1 plays; space pauses and plays, also with the play button focused; once
    // paused, the address holds the time shown. The clock is window.replayTime (s since the
    // first frame): a frame of software WebGL may take most of a second on a busy machine
    const play = await open('?t=2&play=1');
    const now = () => play.page.evaluate(() => window.replayTime());
    const passes = (t) => play.page.waitForFunction((x) => window.replayTime() > x, t, { timeout: 20000 })
      .then(() => true, () => false);
    const button = () => play.page.textContent('#play');
    const playing = await button() === 'pause';
    check(playing && await passes(2.1), `?t=2&play=1 plays (the button says '${await button()}', at ${await now()} s)`);
    await play.page.keyboard.press('Space');
    const t2 = await now();
    await play.page.waitForTimeout(500);
    const t3 = await now();
    check(t3 === t2 && await button() === 'play', `space pauses (at ${t2} s, 0.5 s later ${t3} s)`);
    await play.page.keyboard.press('Space');
    check(await button() === 'pause' && await passes(t3), `space plays again (to ${await now()} s)`);
    await play.page.focus('#play');
    await play.page.keyboard.press('Space');
    const t5 = await now();
    await play.page.waitForTimeout(500);
    check(await now() === t5 && await button() === 'play',
          `space on the focused play button pauses, once (at ${t5} s, the button says '${await button()}')`);
    await play.page.waitForFunction(() => /[?&]t=/.test(location.search) &&
                                          !/[?&]t=2(&|$)/.test(location.search), null, { timeout: 5000 })
      .catch(() => {});
    const q = new URLSearchParams(await play.page.evaluate(() => location.search));
    const shown = m.start_time + Math.round(t5 * m.fps) / m.fps;
    check(Math.abs(Number(q.get('t')) - shown) < 0.0005 && !q.has('play'),
          `the paused page's address holds its time ('${q.toString()}' at ${shown.toFixed(3)} s)`);
    check(play.errors.length === 0, `?t=2&play=1: no console errors (${play.errors.join(' | ')})`);
    await play.page.close();

    // a bad ?t and ?play are ignored with a warning each; a ?t beyond the run is its end
    const bad = await open('?t=abc&play=yes');
    await bad.page.waitForTimeout(300);
    check(await labelTime(bad.page) === 0 && await bad.page.textContent('#play') === 'play',
          `?t=abc&play=yes opens at 0 s, paused (${await labelTime(bad.page)} s)`);
    check(bad.warnings.some((w) => w.includes('?t=abc')) && bad.warnings.some((w) => w.includes('?play=yes')),
          `?t=abc&play=yes: a warning each (${bad.warnings.join(' | ')})`);
    check(bad.errors.length === 0, `?t=abc: no console errors (${bad.errors.join(' | ')})`);
    await bad.page.close();
    const far = await open('?t=1e6');
    const farLabel = await far.page.textContent('#time');
    check(farLabel.includes(`frame ${m.frames - 1}`), `?t=1e6 opens at the end ('${farLabel}')`);
    await far.page.close();

    // a replay of several chunks, read after the first frame, several frames per pixel column
    if (mode === '--long') {
      const long = await open('?t=30', pathToFileURL(path.resolve(longReplay, 'index.html')).href);
      const lm = await long.page.evaluate(() => window.replayManifest);
      const read = await long.page.waitForFunction(() => window.replayRead() === 1, null,
                                                   { timeout: 60000, polling: 100 })
        .then(() => true, () => false);
      check(read, `the minute's ${lm.chunks} chunks are read for the plots`);
      await long.page.waitForTimeout(200);
      await wholeRun(long.page, 30 / ((lm.frames - 1) / lm.fps), lm.frames, `a minute (${lm.frames} frames), ?t=30`);
      await long.page.screenshot({ path: path.join(shots, 'minute_t30.png') });
      check(long.errors.length === 0, `a minute: no console errors (${long.errors.join(' | ')})`);
      await long.page.close();
    }
  }
} catch (e) {
  check(false, String(e));
} finally {
  clearTimeout(killer);
  await browser.close();
}
console.log(`replay_browser: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
