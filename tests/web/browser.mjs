// Shared set-up of the browser tests: Debian's chromium driven headless by
// playwright-core (installed by scripts/setup.sh), the topocover binary, and
// folders, all from the environment CTest gives (tests/CMakeLists.txt).
import { createRequire } from "node:module";
import { execFileSync, spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";

function need(name) {
  const v = process.env[name];
  if (!v) throw new Error(`${name} is not set (run through ctest)`);
  return v;
}

export const binary = need("TOPOCOVER_BINARY");
export const datasets = need("TOPOCOVER_DATASETS_DIR");
export const out = need("TOPOCOVER_TEST_OUT");
export const screenshots = process.env.TOPOCOVER_SCREENSHOT_DIR || out;
fs.mkdirSync(out, { recursive: true });

export async function launch() {
  const modules = need("TOPOCOVER_NODE_MODULES");
  let chromium;
  try {
    ({ chromium } = createRequire(path.join(modules, "x.js"))("playwright-core"));
  } catch (e) {
    throw new Error(`playwright-core not found under ${modules}: run scripts/setup.sh (${e.message})`);
  }
  // No network here: keep chromium from trying to reach its services.
  return chromium.launch({
    executablePath: need("TOPOCOVER_CHROMIUM"),
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
}

// Opens a page and fails the test on any error the page throws.
export async function open(browser, url, viewport = { width: 1600, height: 820 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  page.pageErrors = errors;
  return page;
}

// Runs topocover; returns { status, stdout, stderr } without throwing.
export function topocover(args, options = {}) {
  try {
    const stdout = execFileSync(binary, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"], ...options });
    return { status: 0, stdout, stderr: "" };
  } catch (e) {
    return { status: e.status, stdout: e.stdout || "", stderr: e.stderr || "" };
  }
}

// Starts `topocover ... --serve --port 0` and resolves with its URL and process.
export function serve(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, [...args, "--serve", "--port", "0"], { stdio: ["ignore", "pipe", "pipe"] });
    let text = "";
    const timer = setTimeout(() => { child.kill("SIGKILL"); reject(new Error("no URL printed: " + text)); }, 20000);
    child.stdout.on("data", (d) => {
      text += d;
      const m = text.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) { clearTimeout(timer); resolve({ url: m[0], child }); }
    });
    child.on("exit", (code) => { clearTimeout(timer); reject(new Error(`exited ${code}: ${text}`)); });
  });
}

export function stop(child) {
  return new Promise((resolve) => {
    child.removeAllListeners("exit");
    child.on("exit", (code, signal) => resolve({ code, signal }));
    child.kill("SIGINT");
  });
}
