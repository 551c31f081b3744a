// Plays svgmorph's outputs in headless Chromium and compares what the browser shows with
// svgmorph's own frames (rendered with resvg from the morph itself):
//   - the Lottie file (`-o anim.json`) in lottie-web's SVG renderer, at the frame of each instant;
//   - the HTML preview (`-o preview.html`), its slider moved to each instant (and its play,
//     pause and loop controls tried);
//   - the animated SVG (`-o anim.svg`), paused and set to each instant (SMIL).
// For every instant it prints the intersection over union of the pixels each image inks
// (darker than half-way to white) and how far their colours differ where both ink (the mean
// of 0-255 channels over white), and fails when an IoU is under the threshold or a colour
// is off by more than 12.
//
//   node tools/browser/check.mjs SVGMORPH FROM.svg TO.svg OUTDIR [--min IOU] [-- OPTIONS...]
//
// Needs Chromium (/usr/bin/chromium, or $CHROMIUM) and `npm ci` in tools/browser.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const all = process.argv.slice(2);
const dashes = all.indexOf('--');
const args = dashes < 0 ? all : all.slice(0, dashes);
// Options after `--` go to every svgmorph run (for example `--pair order`).
const extra = dashes < 0 ? [] : all.slice(dashes + 1);
const flag = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const minIou = Number(flag('--min', '0.97'));
if (args.length !== 4) {
  console.error(
    'usage: node tools/browser/check.mjs SVGMORPH FROM.svg TO.svg OUTDIR [--min IOU] [-- OPTIONS...]'
  );
  process.exit(2);
}
const [bin, from, to, outArg] = args;
const out = resolve(outArg);
mkdirSync(out, { recursive: true });

// svgmorph's outputs, and its own frames at the same settings (60 keyframes, 2 s, 60 fps).
const SIZE = 256;
const KEYFRAMES = 60;
const run = (...more) =>
  execFileSync(bin, [from, to, '-q', ...extra, ...more], { stdio: 'inherit' });
run('-o', join(out, 'anim.json'));
run('-o', join(out, 'preview.html'));
run('-o', join(out, 'anim.svg'));
run('--frames', join(out, 'frames'), '--size', `${SIZE}x${SIZE}`);

// The frames compared: the first, the last and three between (frame i is at wall time
// i / (KEYFRAMES - 1)).
const picked = [0, 15, 29, 44, KEYFRAMES - 1];

// Ink: a pixel over white darker than half-way (any fill colour of svgmorph's inputs that is
// not near white).
function ink(png) {
  const mask = new Uint8Array(png.width * png.height);
  for (let i = 0; i < mask.length; i++) {
    const a = png.data[4 * i + 3] / 255;
    let lum = 0;
    for (let c = 0; c < 3; c++) lum += (png.data[4 * i + c] / 255) * a + (1 - a);
    mask[i] = lum / 3 < 0.5 ? 1 : 0;
  }
  return mask;
}
// The viewBox as it is fitted and centred in the square: a Lottie composition is the
// viewBox and clips there, while the other two show what a shape has outside it in the
// margins, so only the viewBox is compared.
const [, , vbw, vbh] = readFileSync(join(out, 'anim.svg'), 'utf8')
  .match(/viewBox="([^"]+)"/)[1]
  .split(/[\s,]+/)
  .map(Number);
const fit = Math.min(SIZE / vbw, SIZE / vbh);
const [x0, y0] = [(SIZE - vbw * fit) / 2, (SIZE - vbh * fit) / 2];
const inside = (i) => {
  const [x, y] = [i % SIZE + 0.5, Math.floor(i / SIZE) + 0.5];
  return x >= x0 + 1 && x <= SIZE - x0 - 1 && y >= y0 + 1 && y <= SIZE - y0 - 1;
};
function iou(a, b) {
  let both = 0;
  let either = 0;
  for (let i = 0; i < a.length; i++) {
    if (!inside(i)) continue;
    both += a[i] & b[i];
    either += a[i] | b[i];
  }
  return either === 0 ? 1 : both / either;
}
// The mean difference of colour (0 to 255 a channel, over white) where both images ink.
function colourGap(a, b, ma, mb) {
  let sum = 0;
  let count = 0;
  for (let i = 0; i < ma.length; i++) {
    if (!inside(i) || !(ma[i] & mb[i])) continue;
    for (let c = 0; c < 3; c++) {
      const over = (png, k) => png.data[4 * k + c] * (png.data[4 * k + 3] / 255) + 255 * (1 - png.data[4 * k + 3] / 255);
      sum += Math.abs(over(a, i) - over(b, i));
    }
    count += 3;
  }
  return count === 0 ? 0 : sum / count;
}
const MAX_COLOUR_GAP = 12;
const ownPng = picked.map((i) =>
  PNG.sync.read(readFileSync(join(out, 'frames', `frame-${String(i).padStart(4, '0')}.png`)))
);
const own = ownPng.map(ink);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: [
    '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
  ],
});
const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
const results = [];
async function compare(kind, shoot) {
  for (const [k, i] of picked.entries()) {
    const x = i / (KEYFRAMES - 1);
    const shot = await shoot(x);
    writeFileSync(join(out, `${kind}-${String(i).padStart(4, '0')}.png`), shot);
    const png = PNG.sync.read(shot);
    const mask = ink(png);
    const score = iou(mask, own[k]);
    const gap = colourGap(png, ownPng[k], mask, own[k]);
    results.push({ kind, frame: i, score: gap > MAX_COLOUR_GAP ? 0 : score });
    console.log(
      `${kind} frame ${i} (wall time ${x.toFixed(3)}): IoU ${score.toFixed(4)}, colour off by ${gap.toFixed(1)}`
    );
  }
}
const box = { x: 0, y: 0, width: SIZE, height: SIZE };

// Lottie, as lottie-web plays it.
const require = createRequire(import.meta.url);
const lottieJs = require.resolve('lottie-web/build/player/lottie.min.js');
const data = readFileSync(join(out, 'anim.json'), 'utf8');
const lottiePage = join(out, 'lottie.html');
writeFileSync(lottiePage, `<!DOCTYPE html><html><body style="margin:0;background:#fff">
<div id="c" style="width:${SIZE}px;height:${SIZE}px"></div>
<script src="${pathToFileURL(lottieJs)}"></script>
<script>
window.anim = lottie.loadAnimation({ container: document.getElementById('c'), renderer: 'svg',
  loop: false, autoplay: false, animationData: ${data} });
window.anim.addEventListener('DOMLoaded', () => { window.ready = true; });
</script></body></html>`);
await page.goto(pathToFileURL(lottiePage).href);
await page.waitForFunction(() => window.ready === true);
await compare('lottie', async (x) => {
  await page.evaluate((x) => {
    const a = window.anim;
    a.setSubframe(true);
    // The destination is on the last frame shown, totalFrames − 1.
    a.goToAndStop(x * (a.totalFrames - 1), true);
  }, x);
  return page.screenshot({ clip: box });
});

// The HTML preview: it plays on load, Pause stops it, Play goes on, and loop repeats it
// without end; then its slider is moved.
await page.goto(pathToFileURL(join(out, 'preview.html')).href);
const controls = [];
const now = () => page.evaluate(() => {
  const a = document.querySelector('.morph path').getAnimations()[0];
  return {
    time: Number(a.currentTime),
    state: a.playState,
    iterations: a.effect.getTiming().iterations,
    label: document.getElementById('frame').textContent,
    scrub: Number(document.getElementById('scrub').value),
  };
});
await page.waitForTimeout(400);
const playing = await now();
controls.push(['plays on load', playing.state === 'running' && playing.time > 100 && playing.scrub > 0]);
await page.click('#play');
// (A pause takes effect on the next frame.)
await page.waitForTimeout(100);
const paused = await now();
await page.waitForTimeout(300);
const still = await now();
controls.push([
  'Pause stops it',
  paused.state === 'paused' && Math.abs(still.time - paused.time) < 1 && paused.time < playing.time + 400,
]);
await page.click('#play');
await page.waitForTimeout(300);
const resumed = await now();
controls.push(['Play goes on', resumed.state === 'running' && resumed.time > still.time]);
await page.click('#loop');
const looped = await now();
controls.push(['loop repeats without end', looped.iterations === Infinity]);
await page.click('#play');
for (const [what, ok] of controls) {
  console.log(`html controls: ${what}: ${ok ? 'yes' : 'NO'}`);
  if (!ok) results.push({ kind: `html controls (${what})`, frame: 0, score: 0 });
}
const morphBox = await page.locator('svg.morph').boundingBox();
await compare('html', async (x) => {
  await page.evaluate((x) => {
    const s = document.getElementById('scrub');
    s.value = Math.round(x * 1000);
    s.dispatchEvent(new Event('input'));
  }, x);
  // The picture inside the 1-pixel border.
  return page.screenshot({
    clip: { x: morphBox.x + 1, y: morphBox.y + 1, width: SIZE, height: SIZE },
  });
});

// The animated SVG, paused at each instant.
const smil = readFileSync(join(out, 'anim.svg'), 'utf8');
const smilPage = join(out, 'smil.html');
writeFileSync(smilPage, `<!DOCTYPE html><html><body style="margin:0;background:#fff">
${smil}
<script>
const s = document.querySelector('svg');
s.setAttribute('width', '${SIZE}'); s.setAttribute('height', '${SIZE}');
s.style.display = 'block';
s.pauseAnimations();
</script></body></html>`);
await page.goto(pathToFileURL(smilPage).href);
const seconds = Number((smil.match(/dur="([\d.]+)s"/) || [0, 2])[1]);
await compare('smil', async (x) => {
  await page.evaluate((t) => document.querySelector('svg').setCurrentTime(t), x * seconds);
  return page.screenshot({ clip: box });
});
await browser.close();

const worst = results.reduce((w, r) => (r.score < w.score ? r : w));
console.log(`worst: ${worst.kind} frame ${worst.frame}, IoU ${worst.score.toFixed(4)} (at least ${minIou} asked)`);
if (worst.score < minIou) process.exit(1);
