// The live monitor of a Khepera trial in a real browser: during an emulated trial (in
// virtual time) the page shows the step advancing; GET /state has the documented
// keys; at the end the page shows the trial's final state, which is the trial's own
// summary. And that the monitor does not hold the trial up: the same trial's commands
// per second with it and a page open, and without it (printed).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import { binary, datasets, launch, out, screenshots } from "./browser.mjs";

const arena = path.join(datasets, "arenas", "khepera_box_cylinder.env");
let browser;

before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

// Starts the emulator in virtual time on a fresh pty and the trial against it;
// resolves with the trial's process, its stderr so far, and a promise of its summary.
async function startTrial(name, extra) {
  const dir = path.join(out, name);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const link = path.join(dir, "kh");
  const emulator = spawn(binary, ["emulate", "--arena", arena, "--lockstep", "--client-timeout", "0.05",
                                  "--baud", "115200", "--link", link, "--truth", path.join(dir, "truth.csv")],
                         { stdio: "ignore" });
  const emulatorDone = new Promise((resolve) => emulator.on("exit", resolve));
  for (let k = 0; k < 200 && !fs.existsSync(link); ++k) await new Promise((r) => setTimeout(r, 25));
  assert.ok(fs.existsSync(link), "the emulator made no pty");
  const trial = spawn(binary, ["khepera", "--port", link, "--baud", "115200", "--timeout", "2",
                               "--retries", "10", "--json", ...extra], { stdio: ["ignore", "pipe", "pipe"] });
  let stdout = "", stderr = "";
  trial.stdout.on("data", (d) => { stdout += d; });
  trial.stderr.on("data", (d) => { stderr += d; });
  const done = new Promise((resolve) => trial.on("close", async (code) => {
    emulator.kill("SIGINT");
    await emulatorDone;  // its truth written whole
    resolve({ code, summary: stdout ? JSON.parse(stdout) : null, stderr });
  }));
  return { trial, done, stderr: () => stderr };
}

test("the page follows the trial as it runs and ends on its summary", async () => {
  const t = await startTrial("monitor-live", ["--monitor-port", "0", "--arena", arena,
                                              "--out", path.join(out, "monitor-live", "run")]);
  let url;
  for (let k = 0; k < 200 && !url; ++k) {
    url = (t.stderr().match(/monitor on (http:\/\/127\.0\.0\.1:\d+\/)/) || [])[1];
    if (!url) await new Promise((r) => setTimeout(r, 10));
  }
  assert.ok(url, "no monitor URL printed: " + t.stderr());
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector("body[data-step]", { timeout: 10000 });
  const first = Number(await page.getAttribute("body", "data-step"));
  const state = await page.evaluate(async () => (await fetch("/state")).json());
  for (const key of ["step", "state", "behaviour", "commands", "retries", "timeouts", "coverage", "map", "path"])
    assert.ok(key in state, `/state has no ${key}`);
  for (const key of ["x", "y", "theta"]) assert.equal(typeof state.pose[key], "number", `pose.${key}`);
  // The step advances while the trial runs.
  await page.waitForFunction((s) => Number(document.body.dataset.step) > s, first, { timeout: 10000 });
  await page.screenshot({ path: path.join(screenshots, "monitor.png") });
  const { code, summary } = await t.done;
  assert.equal(code, 0);
  // The last state the page got is the trial's end.
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("ended"),
                             null, { timeout: 5000 });
  assert.equal(await page.textContent("#status"), "ended: " + summary.reason);
  assert.equal(Number(await page.textContent("#step")), summary.steps);
  assert.equal(Number(await page.textContent("#commands")), summary.commands);
  assert.equal(await page.textContent("#link"), `${summary.retries} / ${summary.timeouts}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test("the trial's report shows its metrics, its link over time and its contacts and bypasses", async () => {
  // The run written by the trial above (--out, --arena).
  const dir = path.join(out, "monitor-live", "run");
  const run = JSON.parse(fs.readFileSync(path.join(dir, "run.json"), "utf8"));
  const page = await browser.newPage({ viewport: { width: 1600, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto("file://" + path.join(dir, "report.html"));
  await page.waitForSelector('body[data-ready="1"]');
  const shown = await page.$$eval("#metrics [data-key]", (els) =>
    els.map((e) => ({ key: e.dataset.key, value: e.dataset.value })));
  const at = (key) => key.split(".").reduce((v, k) => (v == null ? undefined : v[k]), run);
  for (const key of ["C", "L", "path_length_mm", "transit_path_mm", "turns", "strips", "controller.travels"]) {
    const s = shown.find((x) => x.key === key);
    assert.ok(s, `${key} is not shown`);
    assert.equal(Number(s.value), at(key), key);
  }
  assert.equal(run.metrics_source, "odometry");
  // C(t), commands per second, retries and timeouts.
  assert.equal(await page.getAttribute("body", "data-charts"), "3");
  const health = await page.evaluate(() => document.getElementById("link-faults").chart.data);
  assert.deepEqual(Array.from(health[0]), run.link_health.t_s);
  assert.deepEqual(Array.from(health[1]), run.link_health.retries);
  // Every contact and bypass listed, as many bypasses as the trial counted.
  const rows = await page.$$eval("#events tr", (trs) => trs.slice(1).map((tr) => tr.children[1].textContent));
  assert.equal(rows.length, run.events.length);
  assert.equal(rows.filter((k) => k === "bypass").length, run.bypasses);
  assert.ok(run.bypasses >= 1, "the embedded arena's trial passes an obstacle");
  // The floor as the odometry covered it, inlined and written beside the page.
  assert.ok(await page.$eval('figure[data-figure="heat-map"] img', (i) => i.naturalWidth > 0));
  assert.ok(fs.existsSync(path.join(dir, "heat_map.png")));
  assert.deepEqual(errors, []);
  await page.close();
});

test("with the emulator's truth, the report shows its metrics and floor beside the belief", async () => {
  const dir = path.join(out, "monitor-live");
  const truth = path.join(dir, "truth.csv");
  const view = spawnSync(binary, ["view", path.join(dir, "run", "run.json"), "--truth", truth,
                                  "--arena", arena, "--out", path.join(dir, "run", "with_truth.html")],
                         { encoding: "utf8" });
  assert.equal(view.status, 0, view.stderr);
  // The truth's C and L as `topocover metrics` computes them, apart from the page.
  const metrics = spawnSync(binary, ["metrics", "--truth", truth, "--arena", arena, "--json"],
                            { encoding: "utf8" });
  assert.equal(metrics.status, 0, metrics.stderr);
  const m = JSON.parse(metrics.stdout);
  const page = await browser.newPage({ viewport: { width: 1600, height: 900 } });
  await page.goto("file://" + path.join(dir, "run", "with_truth.html"));
  await page.waitForSelector('body[data-ready="1"]');
  const value = async (key) => Number(await page.getAttribute(`#truth-metrics [data-key="${key}"]`, "data-value"));
  assert.equal(await value("truth.C"), m.C);
  assert.equal(await value("truth.L"), m.L);
  assert.equal(await value("truth.turns"), m.turns);
  // The floor the truth covered, and the odometry's, both shown.
  for (const id of ["truth-heat-map", "heat-map"])
    assert.ok(await page.$eval(`figure[data-figure="${id}"] img`, (i) => i.naturalWidth > 0), id);
  await page.screenshot({ path: path.join(screenshots, "trial_report.png"), fullPage: true });
  await page.close();
  // --truth without the arena it ran in is refused.
  const bad = spawnSync(binary, ["view", path.join(dir, "run", "run.json"), "--truth", truth, "--out", "x.html"],
                        { encoding: "utf8" });
  assert.equal(bad.status, 2);
  assert.match(bad.stderr, /--arena/);
});

test("the monitor costs the trial little of its command rate", async () => {
  // Both trials with the browser doing the same: once the trial has started, a new
  // page opens on a page of 127.0.0.1 (a renderer process started, on the two cores
  // the emulator and the trial share); without the monitor a blank page served here,
  // with it the monitor.
  const rate = (s) => s.commands / s.duration_s;
  // One pair of trials: without the monitor (a blank page open) and with it.
  const measure = async () => {
    const blankServer = http.createServer((req, res) => res.end("<p>blank</p>"));
    await new Promise((r) => blankServer.listen(0, "127.0.0.1", r));
    const off = await startTrial("monitor-off", []);
    const blank = await browser.newPage();
    await blank.goto(`http://127.0.0.1:${blankServer.address().port}/`);
    const without = await off.done;
    await blank.close();
    blankServer.close();
    const t = await startTrial("monitor-on", ["--monitor-port", "0"]);
    let url;
    for (let k = 0; k < 200 && !url; ++k) {
      url = (t.stderr().match(/monitor on (http:\/\/127\.0\.0\.1:\d+\/)/) || [])[1];
      if (!url) await new Promise((r) => setTimeout(r, 10));
    }
    const page = await browser.newPage();
    await page.goto(url);
    const withMonitor = await t.done;
    await page.close();
    assert.equal(without.code, 0);
    assert.equal(withMonitor.code, 0);
    // The same trial (virtual time): the same commands.
    assert.equal(withMonitor.summary.commands, without.summary.commands);
    const ratio = rate(withMonitor.summary) / rate(without.summary);
    console.log(`commands per second: ${rate(without.summary).toFixed(0)} without the monitor, ` +
                `${rate(withMonitor.summary).toFixed(0)} with it and a page open (ratio ` +
                `${ratio.toFixed(3)})`);
    return ratio;
  };
  // In virtual time the emulator and the trial keep both cores busy, so the browser's
  // own work and whatever else the host runs show here too (docs/khepera.md, "Live
  // monitor", measures the monitor alone): host load only lowers a pair's ratio, so
  // the best of up to three pairs is the monitor's cost. A trial held up by its
  // monitor would fall far below the bound in every pair.
  let ratio = 0;
  for (let k = 0; k < 3 && !(ratio > 0.5); ++k) ratio = Math.max(ratio, await measure());
  assert.ok(ratio > 0.5, `the monitor and its page took ${(100 * (1 - ratio)).toFixed(1)}% of the command rate`);
});
