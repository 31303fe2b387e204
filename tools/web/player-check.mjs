// Drives the exported web player in Debian's chromium (headless, WebGL through SwiftShader) with
// npm playwright-core (pinned; it downloads no browser). Prints one JSON report on stdout:
// console errors, morph weights and a canvas screenshot at each asked time, what one second of
// playing does to the audio clock and the face, and optionally a render-rate measurement.
//   node tools/web/player-check.mjs URL OUTDIR [--bench N] T1 T2 ...
import { chromium } from 'playwright-core';
import path from 'node:path';

const [url, outDir, ...rest] = process.argv.slice(2);
let benchFrames = 0;
const times = [];
for (let i = 0; i < rest.length; i++) {
  if (rest[i] === '--bench') benchFrames = Number(rest[++i]);
  else times.push(Number(rest[i]));
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--enable-unsafe-swiftshader',
    '--use-angle=swiftshader',
    '--autoplay-policy=no-user-gesture-required',
  ],
});
const report = { consoleErrors: [], shots: [] };
try {
  const page = await browser.newPage({ viewport: { width: 700, height: 760 } });
  page.on('console', (m) => { if (m.type() === 'error') report.consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => report.consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => report.consoleErrors.push('request failed: ' + r.url()));
  page.on('response', (r) => { if (r.status() >= 400) report.consoleErrors.push(r.status() + ' ' + r.url()); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60000 });
  report.webgl = await page.evaluate(() => {
    const gl = window.mobiface.renderer.getContext();
    const d = gl.getExtension('WEBGL_debug_renderer_info');
    return d ? gl.getParameter(d.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  report.duration = await page.evaluate(() => window.mobiface.audio.duration);
  for (let i = 0; i < times.length; i++) {
    const clock = await page.evaluate((t) => window.mobiface.seekTo(t), times[i]);
    const state = await page.evaluate(() => ({
      shown: window.mobiface.shownTime,
      influences: window.mobiface.influences(),
      mouthGap: window.mobiface.mouthGap(),
      word: document.getElementById('word').textContent,
      emotion: document.getElementById('emotion').textContent,
    }));
    const file = path.join(outDir, `shot-${i}.png`);
    await page.locator('#view').screenshot({ path: file });
    report.shots.push({ asked: times[i], clock, ...state, file });
  }
  // One second of playing: the audio clock moves and the face follows it.
  const before = await page.evaluate(async () => {
    await window.mobiface.seekTo(0.5);
    return { clock: window.mobiface.audio.currentTime, frames: window.mobiface.frames };
  });
  await page.evaluate(() => window.mobiface.audio.play());
  await page.waitForTimeout(1000);
  const after = await page.evaluate(() => {
    const a = window.mobiface.audio;
    a.pause();
    return { clock: a.currentTime, paused: a.paused, frames: window.mobiface.frames };
  });
  await page.evaluate(() => window.mobiface.seekTo(window.mobiface.audio.currentTime));
  const settled = await page.evaluate(() => ({
    clock: window.mobiface.audio.currentTime,
    shown: window.mobiface.shownTime,
    influences: window.mobiface.influences(),
  }));
  report.play = { before, after, settled };
  if (benchFrames > 0) {
    report.bench = await page.evaluate((n) => window.mobiface.bench(n), benchFrames);
  }
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify(report) + '\n');
