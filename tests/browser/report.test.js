// Browser test of report.html (pitch report) in headless Chromium: opened from disk, every image
// loads, and the replays of the best and the worst seed of each configuration open and play.
"use strict";
const test = require("node:test");
const assert = require("node:assert/strict");
const path = require("node:path");
const fs = require("node:fs");
const { pathToFileURL } = require("node:url");
const B = require("./browser.js");

const report = path.join(B.runs, "report", "report.html");

let browser;
test.before(async () => { browser = await B.launch(); });
test.after(async () => { if (browser) await browser.close(); });

test("report.html opened from disk has no broken image and no console error", async () => {
  const { page, log } = await B.watchedPage(browser);
  await page.goto(pathToFileURL(report).href);
  const images = await page.$$eval("img", (is) => is.map((i) => ({ alt: i.alt, complete: i.complete, width: i.naturalWidth })));
  assert.ok(images.length > 0, "the report has images");
  for (const i of images) assert.ok(i.complete && i.width > 0, `broken image: ${i.alt}`);
  assert.deepEqual(log.errors, []);
  await page.screenshot({ path: path.join(B.shots, "report.png"), fullPage: false });
  await page.close();
});

test("report.html links a replay of the best and the worst seed of each configuration, each opens from disk", async () => {
  const { page } = await B.watchedPage(browser);
  await page.goto(pathToFileURL(report).href);
  const links = await page.$$eval("a[href]", (as) => as.map((a) => ({ href: a.getAttribute("href"), text: a.textContent })));
  const replays = links.filter((l) => l.text.startsWith("replay: "));
  // Two configurations (ball finding, team play), two seeds each: a best and a worst page each.
  assert.deepEqual(replays.map((l) => l.text.match(/, (best|worst) seed/)[1]).sort(), ["best", "best", "worst", "worst"]);
  for (const l of replays) {
    assert.ok(!/^[a-z]+:/.test(l.href) && !l.href.startsWith("/"), `a relative link: ${l.href}`);
    const file = path.join(path.dirname(report), l.href);
    assert.ok(fs.existsSync(file), `${l.href} exists`);
    const run = /\(run ([^,]+),/.exec(l.text)[1];
    const { page: p, log } = await B.watchedPage(browser);
    await B.openReplay(p, file);
    const st = await p.evaluate(() => window.pitchReplay.state());
    assert.ok(st.rows > 1, `${l.href} has recorded rows`);
    // The page replays the run the link names: its first recorded episode's first ball position.
    const dir = path.join(B.runs, run, "trajectories");
    const first = fs.readdirSync(dir).filter((f) => /^episode_\d+(_team)?\.csv$/.test(f)).sort()[0];
    const csv = B.readCsv(path.join(dir, first));
    const bx = csv.rows[0][csv.col("ball_x")], by = csv.rows[0][csv.col("ball_y")];
    const seek = await p.evaluate((e) => window.pitchReplay.seek(e, 0), Number(/\d+/.exec(first)[0]));
    assert.ok(Math.abs(seek.ball.x - bx) < 0.001 && Math.abs(seek.ball.y - by) < 0.001, `${l.href}: ball of run ${run}`);
    assert.deepEqual(log.errors, []);
    await p.screenshot({ path: path.join(B.shots, "report_" + path.basename(l.href, ".html") + ".png") });
    await p.close();
  }
  await page.close();
});

test("report.html opens with its bottom line, and no table is wider than the page", async () => {
  const { page, log } = await B.watchedPage(browser);
  await page.goto(pathToFileURL(report).href);
  const first = await page.$eval("h2", (h) => h.textContent);
  assert.equal(first, "Bottom line");
  // Every disclosure open, so the widest tables (every figure, every run) are laid out too.
  await page.$$eval("details", (ds) => ds.forEach((d) => { d.open = true; }));
  const m = await page.evaluate(() => ({
    page: document.documentElement.clientWidth,
    scroll: document.documentElement.scrollWidth,
    tables: [...document.querySelectorAll("table")].map((t) => {
      const box = (t.parentElement.classList.contains("scroll") ? t.parentElement : t).getBoundingClientRect();
      return { right: box.right, width: t.scrollWidth };
    }),
  }));
  assert.ok(m.tables.length > 0, "the report has tables");
  assert.ok(m.tables.some((t) => t.width > 0), "tables are laid out");
  assert.ok(m.scroll <= m.page, `the page does not scroll sideways (${m.scroll} > ${m.page})`);
  for (const t of m.tables) assert.ok(t.right <= m.page + 0.5, `a table ends at ${t.right} > ${m.page}`);
  assert.deepEqual(log.errors, []);
  await page.close();
});
