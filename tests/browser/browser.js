// Shared helpers of the browser tests: the headless Chromium (PITCH_CHROMIUM, driven by
// playwright-core from NODE_PATH), pages watched for console errors and network requests, the
// runs' CSV files, and the PNGs' view computed independently of the page (render::fit_view).
"use strict";
const fs = require("node:fs");
const path = require("node:path");
const { pathToFileURL } = require("node:url");
const { chromium } = require("playwright-core");

const runs = process.env.PITCH_BROWSER_RUNS;
const shots = process.env.PITCH_BROWSER_SHOTS;
if (!runs || !shots) throw new Error("PITCH_BROWSER_RUNS and PITCH_BROWSER_SHOTS must be set (ctest sets them)");
fs.mkdirSync(shots, { recursive: true });

async function launch() {
  return chromium.launch({
    executablePath: process.env.PITCH_CHROMIUM || "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu"],
  });
}

/// A page of `browser` whose console errors, page errors and requests are collected.
async function watchedPage(browser) {
  const page = await browser.newPage({ viewport: { width: 1000, height: 800 } });
  const log = { errors: [], requests: [] };
  page.on("console", (m) => { if (m.type() === "error") log.errors.push(m.text()); });
  page.on("pageerror", (e) => log.errors.push(String(e)));
  page.on("request", (r) => log.requests.push(r.url()));
  page.on("requestfailed", (r) => log.errors.push("request failed: " + r.url()));
  return { page, log };
}

/// Opens a replay page (a file, optional fragment) and waits for its API.
async function openReplay(page, file, fragment) {
  await page.goto(pathToFileURL(file).href + (fragment ? "#" + fragment : ""));
  await page.waitForFunction(() => window.pitchReplay !== undefined);
}

/// A numeric CSV with a header: { names, rows: [[...]], col(name) }.
function readCsv(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split("\n");
  const names = lines[0].split(",");
  const rows = lines.slice(1).map((l) => l.split(",").map((c) => (c === "none" ? 0 : Number(c))));
  return { names, rows, col: (n) => { const i = names.indexOf(n); if (i < 0) throw new Error(file + ": no column " + n); return i; } };
}

/// The replay's embedded data (field sizes, view size) as the page carries it.
async function replayData(page) {
  return page.evaluate(() => JSON.parse(document.getElementById("pitch-replay-data").textContent));
}

/// World -> canvas pixel as render::fit_view maps field_scene's rectangle (margin 10 px),
/// computed here from the field's sizes, not by the page.
function fieldView(field, w, h) {
  const hl = field.length / 2, hw = field.width / 2, t = field.wall;
  const outer = hl + Math.max(field.goal_depth, 0) + t;
  const lo = [-outer, -hw - t], hi = [outer, hw + t];
  const margin = 10;
  const scale = Math.min((w - 2 * margin) / (hi[0] - lo[0]), (h - 2 * margin) / (hi[1] - lo[1]));
  const cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2;
  const x0 = cx - w / 2 / scale, y1 = cy + h / 2 / scale;
  return { scale, toPixel: (x, y) => [(x - x0) * scale, (y1 - y) * scale] };
}

/// RGBA of canvas pixels at integer points [[x, y], ...].
async function canvasPixels(page, points) {
  return page.evaluate((pts) => {
    const c = document.getElementById("field").getContext("2d");
    return pts.map(([x, y]) => Array.from(c.getImageData(Math.round(x), Math.round(y), 1, 1).data));
  }, points);
}

function hex(rgb) { return [(rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255]; }
function near(px, rgb, tol = 12) { const c = hex(rgb); return [0, 1, 2].every((i) => Math.abs(px[i] - c[i]) <= tol); }

/// The team colours the PNGs use (tools/report/confrontation_render.cpp) and ball finding's agent.
const TEAM_RGB = [0x0072b2, 0xd55e00];

async function shot(page, name) {
  const file = path.join(shots, name + ".png");
  await page.screenshot({ path: file });
  return file;
}

module.exports = { runs, shots, launch, watchedPage, openReplay, readCsv, replayData, fieldView, canvasPixels, near, hex, TEAM_RGB, shot };
