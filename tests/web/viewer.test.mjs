// The run viewer in a real browser: statistics equal run.json's, the inspector lists
// a clicked cell's nodes and their edges, replay moves the robot and the numbers.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { datasets, launch, open, out, screenshots, serve, stop, topocover } from "./browser.mjs";

const runDir = path.join(out, "viewer-run");
let browser, page, run;

const COMPASS = ["E", "NE", "N", "NW", "W", "SW", "S", "SE"];
const text = async (sel) => (await page.textContent(sel)).trim();

// Where on the page a cell's centre is drawn in a canvas of the viewer.
async function cellPoint(selector, i, j) {
  const box = await page.locator(selector).boundingBox();
  const { width: W, height: H } = run.world;
  return { x: box.x + (i + 0.5) * box.width / W, y: box.y + (H - j - 0.5) * box.height / H };
}

before(async () => {
  const r = topocover(["sim", "--env", path.join(datasets, "environments", "split_merge.env"), "--out", runDir]);
  assert.equal(r.status, 0, r.stderr);
  run = JSON.parse(fs.readFileSync(path.join(runDir, "run.json"), "utf8"));
  browser = await launch();
  page = await open(browser, "file://" + path.join(runDir, "report.html"));
});
after(async () => { await browser?.close(); });

test("the statistics shown are run.json's", async () => {
  assert.equal(+(await text("#never")), run.visits.never);
  assert.equal(+(await text("#once")), run.visits.once);
  assert.equal(+(await text("#twice")), run.visits.twice);
  assert.equal(+(await text("#more")), run.visits.more);
  assert.equal(await text("#C"), (100 * run.C).toFixed(2) + "%");
  assert.equal(await text("#L0"), run.L0.toFixed(4));
  assert.equal(await text("#L"), run.L.toFixed(4));
  assert.equal(+(await text("#stat-steps")), run.steps);
  assert.equal(await text("#state"), "done");
  await page.screenshot({ path: path.join(screenshots, "viewer.png") });
});

test("the run metrics shown are run.json's, and C(t) is its curve", async () => {
  const shown = await page.$$eval("#metrics [data-key]", (els) =>
    els.map((e) => ({ key: e.dataset.key, value: e.dataset.value, text: e.textContent.trim() })));
  const at = (key) => key.split(".").reduce((v, k) => (v == null ? undefined : v[k]), run);
  for (const key of ["C", "L", "path_length", "transit_path", "overlap_ratio", "turns",
                     "strips", "controller.travels", "time_to_coverage.90"]) {
    const s = shown.find((x) => x.key === key);
    assert.ok(s, `${key} is not shown`);
    assert.equal(Number(s.value), at(key), key);
  }
  // Printed to its digits: C as a percentage, counts whole.
  assert.equal(shown.find((x) => x.key === "C").text, (100 * run.C).toFixed(2) + "%");
  assert.equal(shown.find((x) => x.key === "strips").text, String(run.strips));
  const y = await page.evaluate(() => Array.from(document.getElementById("coverage-over-time").chart.data[1]));
  assert.equal(y.length, run.coverage_curve.length);
  assert.ok(Math.abs(y.at(-1) - 100 * run.C) < 1e-9);
});

test("a click on a cell of the map view lists its nodes and their edges", async () => {
  // The cell of the node with the most edges.
  const degree = new Map();
  for (const e of run.map.edges) for (const id of [e.source, e.target]) degree.set(id, (degree.get(id) || 0) + 1);
  const byId = new Map(run.map.nodes.map((n) => [n.id, n]));
  const busiest = [...degree.entries()].sort((a, b) => b[1] - a[1])[0][0];
  const cell = [Math.round(byId.get(busiest).x), Math.round(byId.get(busiest).y)];
  const inCell = run.map.nodes.filter((n) => Math.round(n.x) === cell[0] && Math.round(n.y) === cell[1]);
  const p = await cellPoint("#map", cell[0], cell[1]);
  await page.mouse.click(p.x, p.y);
  assert.match(await text("#inspector > div"), new RegExp(`^cell \\(${cell[0]}, ${cell[1]}\\): ${inCell.length} node`));
  const shown = await page.$$eval("#inspector .node", (ds) => ds.map((d) => ({
    tag: +d.dataset.tag, head: d.firstChild.textContent,
    edges: [...d.querySelectorAll("li.edge")].map((li) => li.textContent).sort() })));
  assert.deepEqual(shown.map((s) => s.tag), inCell.map((n) => n.tag).sort((a, b) => a - b));
  for (const s of shown) {
    const node = run.map.nodes.find((n) => n.tag === s.tag);
    assert.equal(s.head, `node ${node.tag} (${node.kind})`);
    const expected = run.map.edges.filter((e) => e.source === node.id || e.target === node.id).map((e) => {
      const o = byId.get(e.source === node.id ? e.target : e.source);
      const dir = o.x === node.x && o.y === node.y ? "here"
          : COMPASS[((Math.round(Math.atan2(o.y - node.y, o.x - node.x) / (Math.PI / 4)) % 8) + 8) % 8];
      return `to node ${o.tag}, ${dir}, ${e.kind}`;
    }).sort();
    assert.deepEqual(s.edges, expected);
  }
  assert.ok(shown.some((s) => s.edges.length > 0));
});

test("a cell without nodes says so", async () => {
  const p = await cellPoint("#map", 0, 0);  // the border: an obstacle cell
  await page.mouse.click(p.x, p.y);
  assert.equal(await text("#inspector > div"), "cell (0, 0): no nodes");
  assert.equal(await page.locator("#inspector .node").count(), 0);
});

test("the replay slider moves the step, the robot and the statistics", async () => {
  for (const k of [0, 137, Math.floor(run.trace.length / 2), run.trace.length - 1]) {
    await page.locator("#slider").evaluate((s, v) => { s.value = String(v); s.dispatchEvent(new Event("input")); }, k);
    const t = run.trace[k];
    assert.equal(+(await text("#step")), t.step);
    assert.equal(await text("#robot"), `(${t.x}, ${t.y}) facing ${t.heading}`);
    assert.equal(await text("#state"), t.state);
    assert.equal(await text("#behaviour"), t.behaviour);
    // Reachable cells not yet visited after k entries of the trace.
    const visited = new Set();
    for (let n = 0; n <= k; ++n) visited.add(run.trace[n].x + "," + run.trace[n].y);
    assert.equal(+(await text("#never")), run.cells_reachable - visited.size);
  }
});

test("the map view follows the replay", async () => {
  const seek = (k) => page.locator("#slider").evaluate((s, v) => { s.value = String(v); s.dispatchEvent(new Event("input")); }, k);
  // A node the map gains after the start: absent at the start, listed at the end.
  const later = run.map_events.find((e) => e.op === "add node" && e.step > run.trace[0].step);
  const node = run.map.nodes.find((n) => n.tag === later.tag);
  const p = await cellPoint("#map", Math.round(node.x), Math.round(node.y));
  await seek(0);
  await page.mouse.click(p.x, p.y);
  assert.equal(await page.locator(`#inspector .node[data-tag="${node.tag}"]`).count(), 0);
  await seek(run.trace.length - 1);
  assert.equal(await page.locator(`#inspector .node[data-tag="${node.tag}"]`).count(), 1);
});

test("play advances the replay and pause stops it", async () => {
  await page.locator("#slider").evaluate((s) => { s.value = "0"; s.dispatchEvent(new Event("input")); });
  await page.click("#play");
  await page.waitForFunction(() => window.topocoverViewer.index > 20);
  await page.click("#play");
  const a = await page.evaluate(() => window.topocoverViewer.index);
  await page.waitForTimeout(200);
  assert.equal(await page.evaluate(() => window.topocoverViewer.index), a);
  assert.equal(await text("#play"), "Play");
  assert.deepEqual(page.pageErrors, []);
});

test("--serve serves the same page on 127.0.0.1 and stops on SIGINT", async () => {
  const { url, child } = await serve(["view", path.join(runDir, "run.json")]);
  let stopped = null;
  try {
    const served = await open(browser, url);
    assert.equal((await served.textContent("#never")).trim(), String(run.visits.never));
    await served.close();
    const missing = await fetch(url + "nothing");
    assert.equal(missing.status, 404);
    stopped = await stop(child);
  } finally {
    if (!stopped) child.kill("SIGKILL");
  }
  assert.equal(stopped.code, 0);
});
