// The evaluation's report.html in a real browser: every number shown is
// metrics.json's (the value it names, shown to the precision printed), every figure
// has its caption and legend and an image that loads, the charts plot metrics.json's
// C(t) and the track's lost frames, and the inputs are listed.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { datasets, launch, open, out, screenshots, topocover } from "./browser.mjs";

const dir = path.join(out, "evaluation-report");
let browser, page, metrics;

// The value at "a.b.0" of an object, or undefined.
function at(object, key) {
  let v = object;
  for (const part of key.split(".")) {
    if (v === null || v === undefined) return undefined;
    v = Array.isArray(v) ? v[Number(part)] : v[part];
  }
  return v;
}

before(async () => {
  const trial = path.join(datasets, "trials", "box_cylinder");
  const arena = path.join(datasets, "arenas", "khepera_box_cylinder.env");
  const floor = path.join(dir, "floor.yml");
  const video = path.join(dir, "trial.avi");
  fs.mkdirSync(dir, { recursive: true });
  for (const args of [
    ["calibrate", "floor", "--points", path.join(datasets, "overhead-arena", "calibrationPoints.xml"), "--out", floor],
    // An arm hides the robot for 2 s: lost frames for the page to show.
    ["render", "--truth", path.join(trial, "truth.csv"), "--floor", floor, "--fps", "10",
     "--background", path.join(datasets, "overhead-arena", "background.png"), "--arena", arena,
     "--arm-start", "100", "--arm", "2", "--out", video],
    ["evaluate", video, "--floor", floor, "--arena", arena, "--log", path.join(trial, "trial.jsonl"),
     "--out", path.join(dir, "evaluation")],
  ]) {
    const r = topocover(args);
    assert.equal(r.status, 0, `topocover ${args[0]}: ${r.stderr}`);
  }
  metrics = JSON.parse(fs.readFileSync(path.join(dir, "evaluation", "metrics.json"), "utf8"));
  browser = await launch();
  page = await open(browser, "file://" + path.join(dir, "evaluation", "report.html"),
                    { width: 1400, height: 900 });
});
after(async () => { await browser?.close(); });

test("every number on the page is metrics.json's", async () => {
  const shown = await page.$$eval("[data-key]", (els) =>
    els.map((e) => ({ key: e.dataset.key, value: e.dataset.value, text: e.textContent.trim() })));
  assert.ok(shown.length >= 25, `only ${shown.length} numbers on the page`);
  for (const { key, value, text } of shown) {
    const truth = at(metrics, key);
    if (value === undefined) {
      assert.equal(truth, null, `${key}: shown as "${text}" but metrics.json has ${truth}`);
      continue;
    }
    assert.equal(Number(value), truth, `${key}: data-value ${value}, metrics.json ${truth}`);
    // The text is the value to the precision it is printed with.
    const m = text.replace(/,/g, "").match(/^(-?\d+(?:\.(\d+))?)\s*(%?)/);
    assert.ok(m, `${key}: "${text}" does not start with a number`);
    const printed = Number(m[1]) / (m[3] ? 100 : 1);
    const step = 10 ** -(m[2] ? m[2].length : 0) / (m[3] ? 100 : 1);
    assert.ok(Math.abs(printed - truth) <= step / 2 + 1e-12,
              `${key}: shown as "${text}", metrics.json has ${truth}`);
  }
  for (const key of ["C", "C_interval.0", "C_interval.1", "L", "L_interval.0", "L_interval.1",
                     "L0", "path_length_mm", "minimal_path_mm", "encoder_path_mm", "turns",
                     "rotation_rad", "overlap_ratio", "lost"]) {
    assert.ok(shown.some((s) => s.key === key), `${key} is not on the page`);
  }
});

test("every figure has an image that loads, a caption and a legend", async () => {
  const figures = await page.$$eval("figure[data-figure]", (els) => els.map((f) => ({
    id: f.dataset.figure,
    loaded: f.querySelector("img").complete && f.querySelector("img").naturalWidth > 0,
    caption: f.querySelector("figcaption")?.textContent.trim() || "",
    legend: f.querySelectorAll("ul.legend li").length,
  })));
  assert.deepEqual(figures.map((f) => f.id).sort(),
                   ["appearance-composite", "disagreement", "frame", "heat-map", "path-composite"]);
  for (const f of figures) {
    assert.ok(f.loaded, `${f.id}: its image does not load`);
    assert.ok(f.caption.length > 20, `${f.id}: no caption`);
    assert.ok(f.legend >= 3, `${f.id}: a legend of ${f.legend} entries`);
  }
  const heat = figures.find((f) => f.id === "heat-map");
  assert.ok(heat.legend >= 8, "the heat map's legend names the passes and the uncovered floor");
});

test("the charts plot metrics.json's C(t) and the lost frames", async () => {
  assert.equal(await page.getAttribute("body", "data-charts"), "2");
  const coverage = await page.evaluate(() => {
    const c = document.getElementById("coverage-over-time").chart;
    return { x: Array.from(c.data[0]), y: Array.from(c.data[1]) };
  });
  const curve = metrics.coverage_curve;
  assert.equal(coverage.x.length, curve.length);
  for (let k = 0; k < curve.length; ++k) {
    assert.equal(coverage.x[k], curve[k][0]);
    assert.ok(Math.abs(coverage.y[k] - 100 * curve[k][1]) < 1e-9);
  }
  assert.ok(Math.abs(coverage.y.at(-1) - 100 * metrics.C) < 1e-9, "C(t) ends at C");
  const track = await page.evaluate(() => {
    const c = document.getElementById("tracking-confidence").chart;
    return { frames: c.data[0].length, lost: Array.from(c.data[2]).filter((v) => v !== null && v !== undefined).length };
  });
  assert.equal(track.frames, metrics.frames);
  assert.ok(metrics.lost > 0, "the arm hid the robot in some frames");
  assert.equal(track.lost, metrics.lost);
});

test("the inputs are listed, with the suite's version", async () => {
  const inputs = await page.$$eval("[data-input]", (els) =>
    Object.fromEntries(els.map((e) => [e.dataset.input, e.textContent])));
  assert.equal(inputs.video, metrics.inputs.video);
  assert.equal(inputs.arena, metrics.inputs.arena);
  assert.equal(inputs.log, metrics.inputs.log);
  assert.match(await page.textContent("body"), new RegExp(`topocover ${metrics.suite_version}`));
  const links = await page.$$eval("ul.files a", (as) => as.map((a) => a.getAttribute("href")));
  for (const f of links) assert.ok(fs.existsSync(path.join(dir, "evaluation", f)), `${f} is not written`);
  assert.deepEqual(page.pageErrors, []);
  await page.screenshot({ path: path.join(screenshots, "evaluation_report.png"), fullPage: true });
});
