// Times flubber building its interpolator and producing 60 keyframe path strings against the
// whole svgmorph process doing the same job (parse both files, morph, write 60 keyframes), on
// the same shapes. Run through tools/flubber-compare.sh.
"use strict";
const { execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");

const [bin, dir, ...rest] = process.argv.slice(2);
const counts = rest.join(" ").split(/\s+/).filter(Boolean).map(Number);
const KEYFRAMES = 60;
const RUNS = 5;

function ring(n, radius) {
  const pts = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    const r = radius(a);
    pts.push([100 + r * Math.cos(a), 100 + r * Math.sin(a)]);
  }
  return pts;
}

function svg(pts) {
  const d = "M" + pts.map((p) => p[0].toFixed(4) + " " + p[1].toFixed(4)).join(" L") + " Z";
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"><path d="${d}"/></svg>`;
}

function ms(t0) {
  return Number(process.hrtime.bigint() - t0) / 1e6;
}

// flubber in a fresh process, as a page or a build step would run it once; `cold` is that
// first run (with the JIT warming up), `warm` the best of the runs after it in one process.
function timeFlubber(aFile, bFile) {
  const script = `
    const flubber = require("flubber");
    const fs = require("fs");
    const ring = (f) => JSON.parse(fs.readFileSync(f, "utf8"));
    const a = ring(${JSON.stringify(aFile)}), b = ring(${JSON.stringify(bFile)});
    const times = [];
    let bytes = 0;
    for (let run = 0; run < ${RUNS + 1}; run++) {
      const t0 = process.hrtime.bigint();
      const f = flubber.interpolate(a, b, { string: true });
      bytes = 0;
      for (let k = 0; k < ${KEYFRAMES}; k++) bytes += f(k / ${KEYFRAMES - 1}).length;
      times.push(Number(process.hrtime.bigint() - t0) / 1e6);
    }
    console.log(JSON.stringify({ cold: times[0], warm: Math.min(...times.slice(1)), bytes }));
  `;
  return JSON.parse(execFileSync("node", ["-e", script], { encoding: "utf8" }));
}

function timeSvgmorph(aSvg, bSvg, out, n) {
  const args = [aSvg, bSvg, "-o", out, "--points", String(n), "--keyframes", String(KEYFRAMES), "-q"];
  const times = [];
  for (let run = 0; run < RUNS; run++) {
    const t0 = process.hrtime.bigint();
    execFileSync(bin, args);
    times.push(ms(t0));
  }
  return { best: Math.min(...times), bytes: fs.statSync(out).size };
}

const rows = [];
for (const n of counts) {
  const disc = ring(n, () => 50);
  const star = ring(n, (a) => 50 + 22 * Math.sin(5 * a + 0.3));
  const f = (name) => path.join(dir, `${name}-${n}`);
  fs.writeFileSync(f("disc") + ".json", JSON.stringify(disc));
  fs.writeFileSync(f("star") + ".json", JSON.stringify(star));
  fs.writeFileSync(f("disc") + ".svg", svg(disc));
  fs.writeFileSync(f("star") + ".svg", svg(star));
  const fl = timeFlubber(f("disc") + ".json", f("star") + ".json");
  const sm = timeSvgmorph(f("disc") + ".svg", f("star") + ".svg", f("morph") + ".svg", n);
  rows.push({ n, fl, sm });
}

console.log("vertices  flubber cold ms  flubber warm ms  svgmorph process ms  ratio cold  ratio warm  svgmorph bytes  flubber bytes");
for (const { n, fl, sm } of rows) {
  console.log(
    [
      String(n).padStart(8),
      fl.cold.toFixed(1).padStart(16),
      fl.warm.toFixed(1).padStart(16),
      sm.best.toFixed(1).padStart(20),
      (fl.cold / sm.best).toFixed(1).padStart(11),
      (fl.warm / sm.best).toFixed(1).padStart(11),
      String(sm.bytes).padStart(15),
      String(fl.bytes).padStart(14),
    ].join(" ")
  );
}
for (let i = 1; i < rows.length; i++) {
  const g = rows[i].n / rows[i - 1].n;
  const c = rows[i].sm.best / rows[i - 1].sm.best;
  const nlogn = (rows[i].n * Math.log(rows[i].n)) / (rows[i - 1].n * Math.log(rows[i - 1].n));
  console.log(
    `svgmorph ${rows[i - 1].n} -> ${rows[i].n} vertices (x${g}): time x${c.toFixed(2)} (N log N would be x${nlogn.toFixed(2)})`
  );
}
