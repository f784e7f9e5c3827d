// How long the run viewer takes to open a report and to replay, in Debian's
// chromium driven by playwright-core (docs/viewer.md):
//   node bench/web/viewer_load.mjs REPORT.html [REPORT.html ...]
// Needs TOPOCOVER_NODE_MODULES (build/web-tools/node_modules) and TOPOCOVER_CHROMIUM.
import { createRequire } from "node:module";
import path from "node:path";

const modules = process.env.TOPOCOVER_NODE_MODULES || "build/web-tools/node_modules";
const { chromium } = createRequire(path.resolve(modules, "x.js"))("playwright-core");
const browser = await chromium.launch({
  executablePath: process.env.TOPOCOVER_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
for (const report of process.argv.slice(2)) {
  const page = await browser.newPage({ viewport: { width: 1600, height: 820 } });
  const t0 = Date.now();
  await page.goto("file://" + path.resolve(report));
  await page.waitForSelector('body[data-ready="1"]', { timeout: 60000 });
  const openMs = Date.now() - t0;
  // Replay: 200 frames from the start at 100 trace entries a frame, each frame
  // fully drawn (world, path, map and statistics), timed inside the page.
  const replay = await page.evaluate(async () => {
    const v = window.topocoverViewer;
    v.go(0);
    const times = [];
    for (let f = 1; f <= 200; ++f) {
      const t = performance.now();
      v.go(f * 100);
      await new Promise((r) => requestAnimationFrame(r));
      times.push(performance.now() - t);
    }
    times.sort((a, b) => a - b);
    const t = performance.now();
    v.go(Math.floor(v.index / 2));
    const backMs = performance.now() - t;
    return { median: times[100], p95: times[190], backMs };
  });
  const info = await page.evaluate(() => ({ w: window.topocoverViewer.width, h: window.topocoverViewer.height }));
  console.log(`${report}: ${info.w} x ${info.h} cells; open ${openMs} ms; ` +
              `replay frame median ${replay.median.toFixed(1)} ms, p95 ${replay.p95.toFixed(1)} ms; ` +
              `seek back ${replay.backMs.toFixed(1)} ms`);
  await page.close();
}
await browser.close();
