// Browser tests of replay.html (pitch render --html) in headless Chromium: the page loads from
// disk with no errors and no network, draws the robots where trajectories/ says they are, seeks,
// plays, opens at the URL fragment's moment, and marks the recorded goals and steals.
"use strict";
const test = require("node:test");
const assert = require("node:assert/strict");
const path = require("node:path");
const fs = require("node:fs");
const B = require("./browser.js");

const replays = {
  team: { dir: "team1", kind: "confrontation" },
  shoot: { dir: "shoot", kind: "shoot" },
  ball_finding: { dir: "bf1", kind: "ball_finding" },
  simulate: { dir: "sim", kind: "simulate" },
};
const pageOf = (name) => path.join(B.runs, replays[name].dir, "images", "replay.html");

/// The recorded rows of one episode as { ticks, robots: [[x, y, heading] per robot] per row,
/// teams } from the run's own files (not from the page).
function recorded(name, episode) {
  const dir = path.join(B.runs, replays[name].dir);
  if (name === "ball_finding") {
    const f = B.readCsv(path.join(dir, "trajectories", "episode_" + String(episode).padStart(4, "0") + ".csv"));
    return {
      ticks: f.rows.map((r) => r[f.col("tick")]),
      robots: f.rows.map((r) => [[r[f.col("agent_x")], r[f.col("agent_y")], r[f.col("agent_heading")]]]),
      teams: [1], // drawn in the away colour, as the PNGs draw the agent
      csv: f,
    };
  }
  const file = name === "simulate" ? path.join(dir, "snapshots.csv")
    : path.join(dir, "trajectories", "episode_" + String(episode).padStart(4, "0") + "_team.csv");
  const f = B.readCsv(file);
  let n = 0;
  while (f.names.includes("r" + n + "_x")) ++n;
  const teams = [];
  for (let k = 0; k < n; ++k) teams.push(name === "simulate" ? f.rows[0][f.col("r" + k + "_team")] : k < n / 2 ? 0 : 1);
  return {
    ticks: f.rows.map((r) => r[f.col("tick")]),
    robots: f.rows.map((r) => Array.from({ length: n }, (_, k) => [r[f.col("r" + k + "_x")], r[f.col("r" + k + "_y")], r[f.col("r" + k + "_heading")]])),
    teams,
    csv: f,
  };
}

/// Checks that every robot of row `row` is drawn in its team's colour at its recorded place: a
/// point inside its body, a quarter of its side behind its centre (clear of the heading line).
async function assertRobotsDrawn(page, rec, row, label) {
  const data = await B.replayData(page);
  const view = B.fieldView(data.field, data.view.w, data.view.h);
  const points = rec.robots[row].map(([x, y, h], k) => {
    const s = data.robots[k].size / 4;
    return view.toPixel(x - s * Math.cos(h), y - s * Math.sin(h));
  });
  const px = await B.canvasPixels(page, points);
  px.forEach((p, k) => {
    assert.ok(B.near(p, B.TEAM_RGB[rec.teams[k]]),
      `${label}: robot r${k} at row ${row} (tick ${rec.ticks[row]}, pixel ${points[k].map(Math.round)}): drawn ${p}, expected ${B.hex(B.TEAM_RGB[rec.teams[k]])}`);
  });
}

let browser;
test.before(async () => { browser = await B.launch(); });
test.after(async () => { if (browser) await browser.close(); });

for (const name of Object.keys(replays)) {
  test(`${name}: loads from a file URL with no console error and no network request`, async () => {
    const { page, log } = await B.watchedPage(browser);
    await B.openReplay(page, pageOf(name));
    await page.evaluate(() => window.pitchReplay.seek(window.pitchReplay.state().episode, 0));
    await B.shot(page, `replay_${name}_tick0`);
    assert.deepEqual(log.errors, []);
    const href = require("node:url").pathToFileURL(pageOf(name)).href;
    assert.deepEqual(log.requests, [href], "the page itself is the only request");
    await page.close();
  });

  test(`${name}: at tick 0 every robot is drawn where the recorded files say it starts`, async () => {
    const { page } = await B.watchedPage(browser);
    await B.openReplay(page, pageOf(name));
    const st = await page.evaluate(() => window.pitchReplay.state());
    for (const episode of st.episodes) {
      const rec = recorded(name, episode);
      await page.evaluate((e) => window.pitchReplay.seek(e, 0), episode);
      await assertRobotsDrawn(page, rec, 0, `${name} episode ${episode}`);
    }
    await page.close();
  });

  test(`${name}: after a seek the robots drawn are that tick's row`, async () => {
    const { page } = await B.watchedPage(browser);
    await B.openReplay(page, pageOf(name));
    const st = await page.evaluate(() => window.pitchReplay.state());
    const episode = st.episodes[st.episodes.length - 1];
    const rec = recorded(name, episode);
    for (const share of [0.37, 0.81, 1]) {
      const row = Math.min(rec.ticks.length - 1, Math.floor(share * (rec.ticks.length - 1)));
      const after = await page.evaluate(([e, t]) => window.pitchReplay.seek(e, t), [episode, rec.ticks[row]]);
      assert.equal(after.tick, rec.ticks[row]);
      assert.equal(after.row, row);
      await assertRobotsDrawn(page, rec, row, `${name} episode ${episode} after seek`);
    }
    await B.shot(page, `replay_${name}_seek_end`);
    await page.close();
  });
}

test("team: play advances the ticks; space pauses; arrows step one row", async () => {
  const { page, log } = await B.watchedPage(browser);
  await B.openReplay(page, pageOf("team"));
  const start = await page.evaluate(() => window.pitchReplay.seek(window.pitchReplay.state().episode, 0));
  assert.equal(start.playing, false);
  await page.evaluate(() => { window.pitchReplay.setSpeed(8); window.pitchReplay.play(); });
  await page.waitForFunction(() => window.pitchReplay.state().tick > 60);
  await page.keyboard.press("Space");
  const paused = await page.evaluate(() => window.pitchReplay.state());
  assert.equal(paused.playing, false);
  assert.ok(paused.row > 0);
  await page.keyboard.press("ArrowRight");
  assert.equal((await page.evaluate(() => window.pitchReplay.state())).row, paused.row + 1);
  await page.keyboard.press("ArrowLeft");
  await page.keyboard.press("ArrowLeft");
  assert.equal((await page.evaluate(() => window.pitchReplay.state())).row, paused.row - 1);
  // The play button, then space: the button does not keep the key (one toggle, not two).
  await page.click("#play");
  assert.equal((await page.evaluate(() => window.pitchReplay.state())).playing, true);
  await page.keyboard.press("Space");
  assert.equal((await page.evaluate(() => window.pitchReplay.state())).playing, false);
  const s = await page.evaluate(() => window.pitchReplay.stats());
  assert.ok(s.framesDrawn > 1, "frames were drawn while playing");
  await B.shot(page, "replay_team_played");
  assert.deepEqual(log.errors, []);
  await page.close();
});

test("team: the URL fragment opens at that episode and tick", async () => {
  const { page } = await B.watchedPage(browser);
  const episodes = fs.readdirSync(path.join(B.runs, "team1", "trajectories")).map((f) => /^episode_(\d+)_team\.csv$/.exec(f)).filter(Boolean).map((m) => Number(m[1])).sort((a, b) => a - b);
  const episode = episodes[episodes.length - 1];
  const rec = recorded("team", episode);
  const row = Math.floor(rec.ticks.length / 2);
  // A tick between two recorded rows opens at the row before it.
  await B.openReplay(page, pageOf("team"), `episode=${episode}&tick=${rec.ticks[row] + 1}`);
  const st = await page.evaluate(() => window.pitchReplay.state());
  assert.equal(st.episode, episode);
  assert.equal(st.tick, rec.ticks[row]);
  assert.equal(st.playing, false);
  await assertRobotsDrawn(page, rec, row, "fragment");
  // The page's own link names the same moment.
  const link = await page.evaluate(() => window.pitchReplay.link());
  assert.match(link, new RegExp(`#episode=${episode}&tick=${rec.ticks[row]}$`));
  await B.shot(page, "replay_team_fragment");
  await page.close();
});

/// The events of a team file: goals and steals as recorded, possession changes where the
/// possession column turns to a team without a steal.
function recordedEvents(rec) {
  const f = rec.csv, out = [];
  let last = -1;
  f.rows.forEach((r, i) => {
    const goal = r[f.col("goal_team")], steal = r[f.col("steal_team")], pos = r[f.col("possession_team")];
    if (goal >= 0) out.push({ kind: "goal", team: goal, tick: rec.ticks[i] });
    if (steal >= 0) out.push({ kind: "steal", team: steal, tick: rec.ticks[i] });
    else if (pos >= 0 && pos !== last) out.push({ kind: "possession", team: pos, tick: rec.ticks[i] });
    if (pos >= 0) last = pos;
  });
  const order = { goal: 0, steal: 1, possession: 2 };
  return out.sort((a, b) => a.tick - b.tick || order[a.kind] - order[b.kind]);
}

test("team: the scrub bar's markers are the recorded goals, steals and possession changes", async () => {
  const { page } = await B.watchedPage(browser);
  await B.openReplay(page, pageOf("team"));
  const st = await page.evaluate(() => window.pitchReplay.state());
  let goals = 0, steals = 0;
  for (const episode of st.episodes) {
    await page.evaluate((e) => window.pitchReplay.seek(e, 0), episode);
    const rec = recorded("team", episode);
    const want = recordedEvents(rec);
    const drawn = await page.$$eval("#markers .marker", (ms) => ms.map((m) => ({
      kind: m.dataset.kind, team: Number(m.dataset.team), tick: Number(m.dataset.tick), left: parseFloat(m.style.left),
    })));
    const order = { goal: 0, steal: 1, possession: 2 };
    drawn.sort((a, b) => a.tick - b.tick || order[a.kind] - order[b.kind]);
    assert.deepEqual(drawn.map(({ kind, team, tick }) => ({ kind, team, tick })), want, `episode ${episode}`);
    // Each marker sits at its row's place along the bar.
    for (const m of drawn) {
      const row = rec.ticks.indexOf(m.tick);
      assert.ok(Math.abs(m.left - (100 * row) / (rec.ticks.length - 1)) < 0.01, `marker at tick ${m.tick}`);
    }
    goals += want.filter((e) => e.kind === "goal").length;
    steals += want.filter((e) => e.kind === "steal").length;
    // The score shown at the end is the goals recorded.
    const end = await page.evaluate(([e, t]) => window.pitchReplay.seek(e, t), [episode, rec.ticks[rec.ticks.length - 1]]);
    const byTeam = [0, 1].map((t) => want.filter((e) => e.kind === "goal" && e.team === t).length);
    assert.deepEqual(end.score, byTeam);
  }
  assert.ok(goals + steals > 0, "the test runs record goals or steals to check");
  await B.shot(page, "replay_team_markers");
  await page.close();
});

test("shoot: goals, which the shoot files do not record, are marked where the ball enters a goal", async () => {
  const { page } = await B.watchedPage(browser);
  await B.openReplay(page, pageOf("shoot"));
  const st = await page.evaluate(() => window.pitchReplay.state());
  const data = await B.replayData(page);
  for (const episode of st.episodes) {
    await page.evaluate((e) => window.pitchReplay.seek(e, 0), episode);
    const rec = recorded("shoot", episode), f = rec.csv;
    const want = [];
    let inside = false;
    f.rows.forEach((r, i) => {
      const x = r[f.col("ball_x")], y = r[f.col("ball_y")];
      const inGoal = Math.abs(x) > data.field.length / 2 && Math.abs(y) < data.field.goal_width / 2;
      if (inGoal && !inside) want.push({ kind: "goal", team: x > 0 ? 0 : 1, tick: rec.ticks[i] });
      inside = inGoal;
    });
    const drawn = await page.$$eval("#markers .marker", (ms) => ms.map((m) => ({ kind: m.dataset.kind, team: Number(m.dataset.team), tick: Number(m.dataset.tick) })));
    assert.deepEqual(drawn, want, `episode ${episode}`);
  }
  await page.close();
});
