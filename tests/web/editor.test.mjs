// The environment editor in a real browser: shapes drawn with the mouse export to
// text the C++ parser reads as exactly those shapes (byte for byte its canonical
// form), the cells shown agree with the simulator's, and an import error names its
// line as the C++ parser does.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { datasets, launch, open, out, screenshots, serve, stop, topocover } from "./browser.mjs";

let browser, page;
const dir = path.join(out, "editor");

// The page position of a point in grid units (x east, y north).
async function gridPoint(x, y) {
  const box = await page.locator("#grid").boundingBox();
  const { w, h } = await page.evaluate(() => ({ w: window.topocoverEditor.world.w, h: window.topocoverEditor.world.h }));
  return { x: box.x + x * box.width / w, y: box.y + (h - y) * box.height / h };
}
async function drag(tool, from, to) {
  await page.check(`input[name=tool][value=${tool}]`);
  const a = await gridPoint(...from), b = await gridPoint(...to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2);
  await page.mouse.move(b.x, b.y);
  await page.mouse.up();
}
async function click(tool, at) {
  await page.check(`input[name=tool][value=${tool}]`);
  const p = await gridPoint(...at);
  await page.mouse.click(p.x, p.y);
}
function checkWithCpp(text, name) {
  const file = path.join(dir, name);
  fs.writeFileSync(file, text);
  const r = topocover(["env", name, "--json"], { cwd: dir });
  return { r, json: r.status === 0 ? JSON.parse(r.stdout) : null };
}

before(async () => {
  fs.mkdirSync(dir, { recursive: true });
  const r = topocover(["edit", "--out", path.join(dir, "editor.html")]);
  assert.equal(r.status, 0, r.stderr);
  browser = await launch();
  page = await open(browser, "file://" + path.join(dir, "editor.html"), { width: 1300, height: 800 });
});
after(async () => { await browser?.close(); });

test("a line and a circle drawn with the mouse export as the C++ parser reads them", async () => {
  await drag("line", [10, 10], [30, 20.5]);
  await drag("circle", [25, 35], [30, 35]);
  await page.selectOption("#heading", "E");
  await click("start", [5.3, 5.6]);
  await page.click("#export");
  const text = await page.inputValue("#text");
  const { r, json } = checkWithCpp(text, "drawn.env");
  assert.equal(r.status, 0, r.stderr);
  assert.deepEqual(json.shapes, [
    { type: "line", x0: 10, y0: 10, x1: 30, y1: 20.5 },
    { type: "circle", cx: 25, cy: 35, r: 5 },
  ]);
  assert.deepEqual(json.start, { x: 5, y: 5, heading: "E" });
  assert.equal(json.canonical, text);  // byte for byte the C++ writer's form
  // The cells the page shows are the simulator's.
  const counts = await page.locator("#counts").evaluate((d) => ({ ...d.dataset }));
  assert.equal(+counts.obstacles, json.obstacle_cells);
  assert.equal(+counts.standable, json.standable_cells);
  assert.equal(+counts.reachable, json.reachable_cells);
  await page.screenshot({ path: path.join(screenshots, "editor.png") });
});

test("a click on a shape with the delete tool removes it", async () => {
  await click("delete", [20, 15.25]);  // on the line
  await page.click("#export");
  const { json } = checkWithCpp(await page.inputValue("#text"), "deleted.env");
  assert.deepEqual(json.shapes, [{ type: "circle", cx: 25, cy: 35, r: 5 }]);
});

test("every dataset environment imports with the simulator's cells", async () => {
  for (const f of fs.readdirSync(path.join(datasets, "environments")).filter((f) => f.endsWith(".env"))) {
    const text = fs.readFileSync(path.join(datasets, "environments", f), "utf8");
    await page.fill("#text", text);
    await page.click("#import");
    assert.equal((await page.textContent("#error")).trim(), "", f);
    const r = topocover(["env", path.join(datasets, "environments", f), "--json"]);
    const json = JSON.parse(r.stdout);
    const counts = await page.locator("#counts").evaluate((d) => ({ ...d.dataset }));
    assert.equal(+counts.obstacles, json.obstacle_cells, f);
    assert.equal(+counts.standable, json.standable_cells, f);
    assert.equal(+counts.reachable, json.reachable_cells, f);
    await page.click("#export");
    assert.equal(await page.inputValue("#text"), json.canonical, f);
  }
});

test("an import error names the line, as the C++ parser does", async () => {
  await page.fill("#text", "# a room\nsize 20 20\nline 1 2 3\n");
  await page.click("#import");
  const shown = (await page.textContent("#error")).trim();
  assert.match(shown, /^new\.env:3:/);
  const { r } = checkWithCpp(await page.inputValue("#text"), "new.env");
  assert.equal(r.status, 2);
  assert.equal(shown, r.stderr.trim().replace(/^topocover env: /, ""));
  for (const bad of ["size 20 20\ncircle 5 5 -1\n", "size 20 20\nsquare 1 1\n", "units mm\n",
                     "size 20 20\nstart 5 5 Q\n", "size 20.5 20\n", "size 20 20\nline 1 2 3 4x\n"]) {
    await page.fill("#text", bad);
    await page.click("#import");
    const { r: c } = checkWithCpp(bad, "new.env");
    assert.equal(c.status, 2, bad);
    assert.equal((await page.textContent("#error")).trim(), c.stderr.trim().replace(/^topocover env: /, ""), bad);
  }
  assert.deepEqual(page.pageErrors, []);
});

test("served, the Run button runs the simulator on the drawing", async () => {
  const { url, child } = await serve(["edit", path.join(datasets, "environments", "ring.env")]);
  let stopped = null;
  try {
    const served = await open(browser, url, { width: 1300, height: 800 });
    assert.equal(await served.isVisible("#run"), true);
    const [popup] = await Promise.all([served.waitForEvent("popup"), served.click("#run")]);
    await popup.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
    assert.equal((await popup.textContent("#never")).trim(), "0");
    assert.equal((await popup.textContent("#C")).trim(), "100.00%");
    const bad = await fetch(url + "run", { method: "POST", body: "size 10 10\nline 1\n" });
    assert.equal(bad.status, 400);
    assert.equal(await bad.text(), "ring.env:2:7: 'line' takes 4 arguments (line x0 y0 x1 y1), got 1");
    await served.close();
    stopped = await stop(child);
  } finally {
    if (!stopped) child.kill("SIGKILL");
  }
  assert.equal(stopped.code, 0);
});
