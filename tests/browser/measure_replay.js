// Measures a replay page in headless Chromium: its size, the time until the player is ready
// (the page's own stats().loadMs, from navigation start) and the frames drawn per second while
// playing (the page's own counter over the last second), for each recorded episode.
//   NODE_PATH=build/release/tests/browser/node/node_modules node tests/browser/measure_replay.js PAGE
"use strict";
const fs = require("node:fs");
const path = require("node:path");
const { pathToFileURL } = require("node:url");
const { chromium } = require("playwright-core");

(async () => {
  const file = path.resolve(process.argv[2] || "");
  if (!fs.existsSync(file)) throw new Error("usage: measure_replay.js REPLAY.html");
  const browser = await chromium.launch({
    executablePath: process.env.PITCH_CHROMIUM || "/usr/bin/chromium",
    args: ["--no-sandbox"],
  });
  const page = await browser.newPage();
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.pitchReplay !== undefined);
  const load = await page.evaluate(() => window.pitchReplay.stats());
  console.log(`${file}: ${(fs.statSync(file).size / 1e6).toFixed(3)} MB, ready ${load.loadMs.toFixed(0)} ms after navigation start (player script ${load.scriptMs.toFixed(0)} ms)`);
  const episodes = (await page.evaluate(() => window.pitchReplay.state())).episodes;
  for (const e of episodes) {
    await page.evaluate((ep) => { window.pitchReplay.seek(ep, 0); window.pitchReplay.setSpeed(1); window.pitchReplay.play(); }, e);
    await page.waitForTimeout(3000);  // measuring, not asserting: the counter covers the last second
    const s = await page.evaluate(() => ({ ...window.pitchReplay.stats(), ...window.pitchReplay.state() }));
    console.log(`  episode ${e}: ${s.fps} frames drawn in the last second, at tick ${s.tick} of ${s.rows} rows`);
    await page.evaluate(() => window.pitchReplay.pause());
  }
  await browser.close();
})().catch((e) => { console.error(e.message); process.exit(1); });
