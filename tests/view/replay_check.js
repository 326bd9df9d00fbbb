// Opens an episode's replay.html in Debian's Chromium (headless, driven by puppeteer-core over
// the DevTools protocol) and checks it against the episode directory it was made from:
//   node replay_check.js PAGE.html EPISODE_DIR EXPECTED.png ACTUAL.png [--bench]
// - robot poses in #replay-state at several trajectory sample times (reached through the URL
//   hash #t=SECONDS, the slider and the arrow keys) equal trajectories.csv exactly;
// - messages_total equals the number of records in messages.jsonl;
// - no console error, no page error, no request other than the file itself;
// - a screenshot of the arena at a fixed time matches EXPECTED.png within a tolerance
//   (UPDATE_EXPECTED=1 writes it first; EXPECTED '-' skips the comparison);
// - with --bench: the load time and the frame rate while playing at 16x, printed.
// Exit 0 when all holds, 1 with the reasons.
'use strict';
const fs = require('fs');
const path = require('path');
const puppeteer = require('puppeteer-core');

const [pagePath, dir, expectedPng, actualPng, benchFlag] = process.argv.slice(2);
const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); };

function trajectories() {
  const rows = fs.readFileSync(path.join(dir, 'trajectories.csv'), 'utf8').trim().split('\n').slice(1);
  const byRobot = {};
  for (const line of rows) {
    const [t, robot, x, y, yaw] = line.split(',').map(Number);
    (byRobot[robot] = byRobot[robot] || []).push({ t, x, y, yaw });
  }
  return byRobot;
}

async function state(page) {
  return JSON.parse(await page.$eval('#replay-state', (e) => e.textContent));
}

// Seeks through the hash and checks every robot's pose against its sample at that time.
async function checkPosesAt(page, byRobot, t, how) {
  if (how === 'hash') await page.evaluate((s) => { location.hash = '#t=' + s; }, String(t));
  else await page.evaluate((s) => { const el = document.getElementById('slider'); el.value = s; el.dispatchEvent(new Event('input')); }, String(t));
  await page.waitForFunction((s) => JSON.parse(document.getElementById('replay-state').textContent).t === s, { timeout: 5000 }, t);
  const st = await state(page);
  for (const [robot, samples] of Object.entries(byRobot)) {
    const want = samples.find((s) => s.t === t);
    if (!want) continue;  // this robot has no sample at exactly t
    const got = st.robots.find((r) => r.index === Number(robot));
    check(got && got.x === want.x && got.y === want.y && got.yaw === want.yaw,
          `${how} t=${t} r${robot}: page ${JSON.stringify(got)} != csv ${JSON.stringify(want)}`);
  }
}

// Share of pixels whose largest channel difference exceeds 48 (decoded by the browser).
async function pixelDifference(page, a, b) {
  return page.evaluate(async (ua, ub) => {
    const load = (u) => new Promise((ok, no) => { const i = new Image(); i.onload = () => ok(i); i.onerror = no; i.src = u; });
    const [ia, ib] = await Promise.all([load(ua), load(ub)]);
    if (ia.width !== ib.width || ia.height !== ib.height) return 1;
    const px = (img) => { const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
      const x = c.getContext('2d'); x.drawImage(img, 0, 0); return x.getImageData(0, 0, c.width, c.height).data; };
    const da = px(ia), db = px(ib);
    let bad = 0;
    for (let k = 0; k < da.length; k += 4) {
      const d = Math.max(Math.abs(da[k] - db[k]), Math.abs(da[k + 1] - db[k + 1]), Math.abs(da[k + 2] - db[k + 2]));
      if (d > 48) ++bad;
    }
    return bad / (da.length / 4);
  }, 'data:image/png;base64,' + fs.readFileSync(a).toString('base64'), 'data:image/png;base64,' + fs.readFileSync(b).toString('base64'));
}

async function main() {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--allow-file-access-from-files'],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 900 });
    const url = 'file://' + path.resolve(pagePath);
    page.on('console', (m) => { if (m.type() === 'error') failures.push('console error: ' + m.text()); });
    page.on('pageerror', (e) => failures.push('page error: ' + e.message));
    page.on('request', (r) => { if (!r.url().startsWith(url) && !r.url().startsWith('data:')) failures.push('request to ' + r.url()); });
    const t0 = Date.now();
    await page.goto(url + '#t=0', { waitUntil: 'load' });
    await page.waitForFunction(() => document.getElementById('replay-state').textContent.length > 0, { timeout: 20000 });
    const loadWallMs = Date.now() - t0;
    const loadMs = await page.evaluate(() => window.replay.loadMs);

    const lines = fs.readFileSync(path.join(dir, 'messages.jsonl'), 'utf8').split('\n').filter((l) => l.length > 0);
    check((await state(page)).messages_total === lines.length, `messages_total != ${lines.length} records of messages.jsonl`);

    const byRobot = trajectories();
    const times = byRobot[0].map((s) => s.t);
    const picks = [0, Math.floor(times.length / 3), Math.floor(2 * times.length / 3), times.length - 1].map((k) => times[k]);
    for (const t of picks) await checkPosesAt(page, byRobot, t, 'hash');
    await checkPosesAt(page, byRobot, times[Math.floor(times.length / 2)], 'slider');
    // Keys: right arrow steps one second, space plays.
    await checkPosesAt(page, byRobot, picks[1], 'hash');
    await page.focus('body');
    await page.keyboard.press('ArrowRight');
    check(Math.abs((await state(page)).t - Math.min(picks[1] + 1, (await page.evaluate(() => window.replay.tEnd)))) < 1e-9, 'ArrowRight did not step 1 s');

    // The screenshot at a fixed time (a third of the run), trails on; the slider, since the
    // hash still names that time and setting it again would not seek.
    await checkPosesAt(page, byRobot, picks[1], 'slider');
    const arena = await page.$('#arena');
    await arena.screenshot({ path: actualPng });
    let diff = null;
    if (expectedPng !== '-') {  // '-': no expected image for this episode
      if (process.env.UPDATE_EXPECTED === '1') fs.copyFileSync(actualPng, expectedPng);
      diff = await pixelDifference(page, actualPng, expectedPng);
      check(diff < 0.01, `screenshot differs from ${path.basename(expectedPng)} in ${(diff * 100).toFixed(2)}% of pixels (tolerance 1%)`);
    }

    let bench = null;
    if (benchFlag === '--bench') {
      await page.evaluate(() => { window.replay.seek(0); window.replay.setSpeed(16); });
      const f0 = await page.evaluate(() => window.replay.frames());
      await page.evaluate(() => window.replay.play());
      const w0 = Date.now();
      await new Promise((r) => setTimeout(r, 3000));
      const f1 = await page.evaluate(() => { window.replay.pause(); return window.replay.frames(); });
      bench = { load_ms_in_page: Math.round(loadMs), load_ms_wall: loadWallMs,
                fps_playing_16x: +((f1 - f0 - 1) / ((Date.now() - w0) / 1000)).toFixed(1) };
    }
    await page.evaluate(() => window.replay.seek(window.replay.tEnd));
    const end = await state(page);
    console.log(JSON.stringify({ poses_checked_at: picks, messages: lines.length, screenshot_diff: diff, bench, end }));
  } finally {
    await browser.close();
  }
  if (failures.length) { console.error('replay check failed:\n  ' + failures.join('\n  ')); process.exit(1); }
}

main().catch((e) => { console.error('replay check failed: ' + (e && e.stack || e)); process.exit(1); });
