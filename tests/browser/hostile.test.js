// Browser test of the one escaping rule (tools/report/html.h): hostile text where a name goes --
// a quote that would end an attribute and add an event handler, "<!--" and "<script" that would
// open a comment or a script in the embedded data -- runs no script in report.html (a run
// directory named so, through `pitch report`) nor in a replay page (the title and captions, by
// tests/browser/hostile_replay.cpp, since pitch's loaders refuse such world names), and the
// replay still plays, showing the text as text.
"use strict";
const test = require("node:test");
const assert = require("node:assert/strict");
const path = require("node:path");
const fs = require("node:fs");
const { execFileSync } = require("node:child_process");
const { pathToFileURL } = require("node:url");
const B = require("./browser.js");

const hostile = fs.readFileSync(path.join(B.runs, "hostile_name.txt"), "utf8");

let browser;
test.before(async () => { browser = await B.launch(); });
test.after(async () => { if (browser) await browser.close(); });

/// Whether the page ran any of the hostile text's scripts (each sets window.pwned or the title).
async function ranScript(page) {
  return page.evaluate(() => window.pwned !== undefined || document.title === "1337");
}

test("a hostile run name in report.html runs no script and is shown as text", async () => {
  const { page, log } = await B.watchedPage(browser);
  let dialogs = 0;
  page.on("dialog", (d) => { dialogs++; d.dismiss(); });
  await page.goto(pathToFileURL(path.join(B.runs, "report_hostile", "report.html")).href);
  await page.waitForLoadState("load");
  assert.equal(await ranScript(page), false, "a script of the hostile name ran");
  assert.equal(dialogs, 0);
  const text = await page.evaluate(() => document.body.textContent);
  assert.ok(text.includes(hostile), "the hostile name is on the page as text");
  // Every image is one of the report's own (the name added none).
  const images = await page.$$eval("img", (is) => is.map((i) => i.getAttribute("src").slice(0, 22)));
  for (const src of images) assert.equal(src, "data:image/png;base64,");
  assert.deepEqual(log.errors, []);
  await page.close();
});

test("a hostile title and caption in replay.html run no script and the player still plays", async () => {
  const file = path.join(B.runs, "hostile_replay.html");
  execFileSync(process.env.PITCH_HOSTILE_REPLAY, [path.join(B.runs, "bf1"), hostile, file]);
  const html = fs.readFileSync(file, "utf8");
  const start = html.indexOf('id="pitch-replay-data">') + 'id="pitch-replay-data">'.length;
  const data = html.slice(start, html.indexOf("</script>", start));
  assert.ok(data.length > 100 && !data.includes("<"), "the embedded data holds no '<' at all");
  const { page, log } = await B.watchedPage(browser);
  let dialogs = 0;
  page.on("dialog", (d) => { dialogs++; d.dismiss(); });
  await B.openReplay(page, file);
  assert.equal(await ranScript(page), false, "a script of the hostile title ran");
  assert.equal(dialogs, 0);
  assert.equal(await page.evaluate(() => document.getElementById("title").textContent), hostile);
  const st = await page.evaluate(() => window.pitchReplay.state());
  assert.ok(st.rows > 1, "the player has the recorded rows");
  const end = await page.evaluate((e) => window.pitchReplay.seek(e, 1e9), st.episode);
  assert.equal(end.row, st.rows - 1, "the player seeks to the episode's end");
  assert.deepEqual(log.errors, []);
  await page.close();
});
