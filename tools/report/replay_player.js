// pitch replay player: plays the episodes of the JSON in #pitch-replay-data (replay_html.cpp)
// on the canvas #field. No network, no library: it opens from disk. Tests drive it through
// window.pitchReplay (seek, state, stats, markers, toPixel).
"use strict";
(function () {
  const t0 = performance.now();
  const data = JSON.parse(document.getElementById("pitch-replay-data").textContent);

  function bytes(b64) {
    const s = atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out;
  }
  function ints(b64, width) {
    if (!b64) return null;
    const b = bytes(b64);
    const v = new DataView(b.buffer);
    const n = b.length / width;
    const out = new Int32Array(n);
    for (let i = 0; i < n; ++i)
      out[i] = width === 4 ? v.getInt32(4 * i, true) : width === 2 ? v.getInt16(2 * i, true) : v.getInt8(i);
    return out;
  }

  const q = data.q, hq = data.hq, nr = data.robots.length;
  // Episodes decoded once into plain arrays of metres and radians.
  const episodes = data.episodes.map(function (e) {
    const d = ints(e.ticks, 4), b = ints(e.ball, 2), p = ints(e.poses, 2);
    const ticks = new Float64Array(e.n);
    let t = 0;
    for (let i = 0; i < e.n; ++i) ticks[i] = t += d[i];
    const ball = new Float64Array(2 * e.n), poses = new Float64Array(3 * nr * e.n);
    for (let i = 0; i < 2 * e.n; ++i) ball[i] = b[i] * q;
    for (let i = 0; i < 3 * nr * e.n; ++i) poses[i] = (i % 3 === 2 ? hq : q) * p[i];
    return {
      episode: e.episode, caption: e.caption, n: e.n, ticks: ticks, ball: ball, poses: poses,
      possession: ints(e.possession, 1), holder: ints(e.holder, 1),
      events: e.events.map(function (x) { return { row: x[0], tick: ticks[x[0]], kind: x[1], team: x[2] }; }),
    };
  });
  const ghostInts = ints(data.ghost, 2);
  const ghost = [];
  if (ghostInts) for (let i = 0; i + 1 < ghostInts.length; i += 2) ghost.push([ghostInts[i] * q, ghostInts[i + 1] * q]);

  // The PNGs' view: world rectangle [x0, x1] x [y0, y1] onto w x h pixels, y up.
  const view = data.view;
  const sx = view.w / (view.x1 - view.x0), sy = view.h / (view.y1 - view.y0);
  function px(x) { return (x - view.x0) * sx; }
  function py(y) { return (view.y1 - y) * sy; }

  const canvas = document.getElementById("field");
  const ctx = canvas.getContext("2d");

  // The field, drawn once as field_scene draws it (render/scene_builders.cpp).
  const fieldLayer = document.createElement("canvas");
  fieldLayer.width = view.w;
  fieldLayer.height = view.h;
  (function drawField() {
    const g = fieldLayer.getContext("2d"), f = data.field, c = data.colors;
    const hl = f.length / 2, hw = f.width / 2, gw = f.goal_width / 2, gd = f.goal_depth, t = f.wall;
    function rect(x0, y0, x1, y1, color) {
      g.fillStyle = color;
      g.fillRect(px(x0), py(y1), px(x1) - px(x0), py(y0) - py(y1));
    }
    function line(points, color, width, closed) {
      g.strokeStyle = color;
      g.lineWidth = width;
      g.lineJoin = "round";
      g.lineCap = "round";
      g.beginPath();
      points.forEach(function (p, i) { (i ? g.lineTo : g.moveTo).call(g, px(p[0]), py(p[1])); });
      if (closed) g.closePath();
      g.stroke();
    }
    g.fillStyle = c.background;
    g.fillRect(0, 0, view.w, view.h);
    rect(-hl - t, hw, hl + t, hw + t, c.walls);
    rect(-hl - t, -hw - t, hl + t, -hw, c.walls);
    rect(-hl - t, -hw, -hl, hw, c.walls);
    rect(hl, -hw, hl + t, hw, c.walls);
    rect(-hl - gd - t, -gw - t, -hl, gw + t, c.walls);
    rect(hl, -gw - t, hl + gd + t, gw + t, c.walls);
    rect(-hl - gd, -gw, -hl, gw, c.home_goal);
    rect(hl, -gw, hl + gd, gw, c.away_goal);
    rect(-hl, -hw, hl, hw, c.grass);
    if (data.grid) {
      const cols = data.grid.cols, rows = data.grid.rows;
      for (let i = 0; i <= cols; ++i) {
        const x = -hl + (i * f.length) / cols;
        line([[x, -hw], [x, hw]], c.grid, f.grid_px, false);
      }
      for (let i = 0; i <= rows; ++i) {
        const y = -hw + (i * f.width) / rows;
        line([[-hl, y], [hl, y]], c.grid, f.grid_px, false);
      }
    }
    line([[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]], c.lines, f.line_px, true);
    line([[0, -hw], [0, hw]], c.lines, f.line_px, false);
    g.strokeStyle = c.lines;
    g.lineWidth = f.line_px;
    g.beginPath();
    g.arc(px(0), py(0), f.centre_circle * sx, 0, 2 * Math.PI);
    g.stroke();
    g.fillStyle = c.lines;
    g.beginPath();
    g.arc(px(0), py(0), Math.max(1, 0.02 * sx), 0, 2 * Math.PI);
    g.fill();
  })();

  // Player state.
  const st = { episode: 0, row: 0, playing: false, speed: 1, clockTick: 0 };
  const stats = { framesDrawn: 0, fps: 0, loadMs: 0, scriptMs: 0, frameTimes: [] };
  const trailRows = Math.max(1, Math.round(2.0 / data.dt / Math.max(1, (episodes[0] && episodes[0].n > 1 ? episodes[0].ticks[1] - episodes[0].ticks[0] : 1))));

  function ep() { return episodes[st.episode]; }
  function pose(e, r, i) { const k = 3 * (i * nr + r); return [e.poses[k], e.poses[k + 1], e.poses[k + 2]]; }
  function rowAtTick(e, tick) {
    let lo = 0, hi = e.n - 1;
    if (tick <= e.ticks[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (e.ticks[mid] <= tick) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function score(e, row) {
    const s = [0, 0];
    e.events.forEach(function (x) { if (x.kind === "goal" && x.row <= row) s[x.team]++; });
    return s;
  }
  function areaOf(x, y) {
    const f = data.field, g = data.grid;
    const c = Math.floor(((x + f.length / 2) / f.length) * g.cols), r = Math.floor(((y + f.width / 2) / f.width) * g.rows);
    return [Math.min(g.cols - 1, Math.max(0, c)), Math.min(g.rows - 1, Math.max(0, r))];
  }

  function draw() {
    const e = ep(), i = st.row;
    ctx.drawImage(fieldLayer, 0, 0);
    if (data.kind === "ball_finding" && data.grid) {
      // The agent's area now, then the greedy path as a ghost, then the path so far.
      const f = data.field, g = data.grid, a = pose(e, 0, i), cell = areaOf(a[0], a[1]);
      const cw = f.length / g.cols, ch = f.width / g.rows;
      const x0 = -f.length / 2 + cell[0] * cw, y0 = -f.width / 2 + cell[1] * ch;
      ctx.fillStyle = "rgba(240,228,66,0.35)";
      ctx.fillRect(px(x0), py(y0 + ch), cw * sx, ch * sy);
      if (ghost.length > 1) {
        ctx.save();
        ctx.setLineDash([6, 5]);
        ctx.globalAlpha = 0.55;
        ctx.strokeStyle = data.colors.ghost;
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ghost.forEach(function (p, k) { (k ? ctx.lineTo : ctx.moveTo).call(ctx, px(p[0]), py(p[1])); });
        ctx.stroke();
        ctx.restore();
      }
      ctx.strokeStyle = "rgba(230,159,0,0.9)";
      ctx.lineWidth = 2.5;
      ctx.lineJoin = "round";
      ctx.beginPath();
      for (let k = 0; k <= i; ++k) { const p = pose(e, 0, k); (k ? ctx.lineTo : ctx.moveTo).call(ctx, px(p[0]), py(p[1])); }
      ctx.stroke();
    } else {
      // Fading trails: the last two seconds, older segments fainter.
      const from = Math.max(0, i - trailRows);
      ctx.lineWidth = 2;
      ctx.lineCap = "round";
      for (let r = 0; r <= nr; ++r) {
        ctx.strokeStyle = r < nr ? data.robots[r].color : "#ffffff";
        for (let k = from + 1; k <= i; ++k) {
          ctx.globalAlpha = 0.08 + (0.6 * (k - from)) / (i - from + 1);
          const a = r < nr ? pose(e, r, k - 1) : [e.ball[2 * k - 2], e.ball[2 * k - 1]];
          const b = r < nr ? pose(e, r, k) : [e.ball[2 * k], e.ball[2 * k + 1]];
          ctx.beginPath();
          ctx.moveTo(px(a[0]), py(a[1]));
          ctx.lineTo(px(b[0]), py(b[1]));
          ctx.stroke();
        }
      }
      ctx.globalAlpha = 1;
    }
    const holder = e.holder ? e.holder[i] : -1;
    for (let r = 0; r < nr; ++r) {
      const p = pose(e, r, i), s = data.robots[r].size;
      ctx.save();
      ctx.translate(px(p[0]), py(p[1]));
      ctx.rotate(-p[2]);
      if (r === holder) {  // the possession holder: a ring around the body
        ctx.strokeStyle = "#f0e442";
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.arc(0, 0, 0.8 * s * sx, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.fillStyle = data.robots[r].color;
      ctx.strokeStyle = "#111111";
      ctx.lineWidth = 1.5;
      ctx.fillRect((-s / 2) * sx, (-s / 2) * sy, s * sx, s * sy);
      ctx.strokeRect((-s / 2) * sx, (-s / 2) * sy, s * sx, s * sy);
      if (data.robots[r].dribbler) {  // the dribbler: a dark bar along the front face
        ctx.fillStyle = "#111111";
        ctx.fillRect((s / 2 - s / 6) * sx, (-0.4 * s) * sy, (s / 6) * sx, 0.8 * s * sy);
      }
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(0, 0);
      ctx.lineTo((s / 2) * sx, 0);
      ctx.stroke();
      ctx.restore();
      ctx.fillStyle = "#ffffff";
      ctx.font = "11px sans-serif";
      ctx.textAlign = "center";
      ctx.fillText(data.robots[r].id, px(p[0]), py(p[1]) - 0.75 * s * sy - 3);
    }
    const bx = e.ball[2 * i], by = e.ball[2 * i + 1];
    ctx.fillStyle = "#ffffff";
    ctx.strokeStyle = "#111111";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(px(bx), py(by), Math.max(2, data.ball_radius * sx), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();

    // The page around the canvas.
    const tick = e.ticks[i];
    document.getElementById("clock").textContent =
      "t = " + (tick * data.dt).toFixed(2) + " s (tick " + tick + ", row " + (i + 1) + "/" + e.n + ")";
    const sc = score(e, i);
    document.getElementById("score").textContent = data.kind === "ball_finding" || data.kind === "keepaway" ? "" : "home " + sc[0] + " : " + sc[1] + " away";
    const pos = e.possession ? e.possession[i] : -2;
    document.getElementById("possession").textContent =
      pos === -2 ? (data.kind === "ball_finding" || data.kind === "keepaway" ? "" : "possession not recorded")
        : pos < 0 ? "loose ball" : "possession: " + (pos === 0 ? "home" : "away") + (holder >= 0 ? " (" + data.robots[holder].id + ")" : "");
    document.getElementById("scrub").value = i;
    const now = performance.now();
    stats.framesDrawn++;
    stats.frameTimes.push(now);
    while (stats.frameTimes.length && stats.frameTimes[0] < now - 1000) stats.frameTimes.shift();
    stats.fps = stats.frameTimes.length;
    document.getElementById("fps").textContent = stats.fps + " frames/s drawn";
  }

  // Controls.
  const scrub = document.getElementById("scrub"), markers = document.getElementById("markers");
  const picker = document.getElementById("episode"), playButton = document.getElementById("play");
  episodes.forEach(function (e, k) {
    const o = document.createElement("option");
    o.value = k;
    // Keepaway plays each kick-off twice (learned, hand-coded keepers): its caption tells them apart.
    o.textContent = data.kind === "keepaway" ? e.caption : e.episode ? "episode " + e.episode : "simulation";
    picker.appendChild(o);
  });
  document.getElementById("title").textContent = data.title;
  document.getElementById("legend").textContent = data.kind === "ball_finding"
    ? "orange: the agent and its path so far; dashed blue: the greedy path after training; yellow: the agent's area"
    : data.kind === "keepaway"
    ? "blue: keepers, orange: takers (the region is not drawn); marks on the scrub bar: the passes and the steal that ended the episode; trails: the last 2 s"
    : "blue: home, orange: away; yellow ring: the robot with the ball (the possessing team's robot nearest the ball when only the team is recorded); trails: the last 2 s";

  function showEpisode(k) {
    st.episode = k;
    const e = ep();
    picker.value = String(k);
    scrub.max = String(Math.max(0, e.n - 1));
    document.getElementById("caption").textContent = e.caption;
    markers.textContent = "";
    e.events.forEach(function (x) {
      const m = document.createElement("span");
      m.className = "marker " + x.kind + " team" + x.team;
      m.dataset.kind = x.kind;
      m.dataset.team = String(x.team);
      m.dataset.tick = String(x.tick);
      m.dataset.row = String(x.row);
      m.title = x.kind + " (" + (x.team === 0 ? "home" : "away") + ") at tick " + x.tick;
      m.textContent = x.kind === "goal" ? "\u25CF" : x.kind === "steal" ? "\u25B2" : "";
      m.style.left = (e.n > 1 ? (100 * x.row) / (e.n - 1) : 0) + "%";
      markers.appendChild(m);
    });
  }
  function setRow(row) {
    st.row = Math.max(0, Math.min(ep().n - 1, row));
    st.clockTick = ep().ticks[st.row];
    draw();
  }
  function seek(episode, tick) {
    let k = episodes.findIndex(function (e) { return e.episode === Number(episode); });
    if (k < 0) k = 0;
    if (k !== st.episode || markers.childElementCount === 0) showEpisode(k);
    setRow(rowAtTick(ep(), Number(tick)));
    return state();
  }
  function state() {
    const e = ep(), i = st.row;
    const robots = [];
    for (let r = 0; r < nr; ++r) { const p = pose(e, r, i); robots.push({ id: data.robots[r].id, team: data.robots[r].team, x: p[0], y: p[1], heading: p[2] }); }
    return {
      episode: e.episode, episodes: episodes.map(function (x) { return x.episode; }), row: i, rows: e.n,
      tick: e.ticks[i], playing: st.playing, speed: st.speed, score: score(e, i),
      ball: { x: e.ball[2 * i], y: e.ball[2 * i + 1] }, robots: robots,
      possession: e.possession ? e.possession[i] : null, holder: e.holder ? e.holder[i] : null,
    };
  }
  function link() {
    return location.href.split("#")[0] + "#episode=" + ep().episode + "&tick=" + ep().ticks[st.row];
  }
  function copyLink() {
    const url = link();
    history.replaceState(null, "", url);
    const done = function () { document.getElementById("copied").textContent = " copied"; };
    if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(url).then(done, function () {});
    return url;
  }
  function play(on) {
    st.playing = on === undefined ? !st.playing : on;
    if (st.playing && st.row >= ep().n - 1) setRow(0);
    st.clockTick = ep().ticks[st.row];
    playButton.textContent = st.playing ? "pause" : "play";
  }
  function setSpeed(s) {
    st.speed = s;
    document.getElementById("speed").value = String(s);
  }
  const speeds = [0.25, 0.5, 1, 2, 4, 8];

  let last = null;
  function frame(now) {
    if (st.playing) {
      const e = ep();
      if (last !== null) st.clockTick += ((now - last) / 1000 / data.dt) * st.speed;
      const row = rowAtTick(e, st.clockTick);
      if (row >= e.n - 1) { st.row = e.n - 1; play(false); }
      else st.row = row;
      draw();
    }
    last = now;
    requestAnimationFrame(frame);
  }

  // Buttons and menus give the focus back, so that space and the arrows stay the player's keys.
  document.querySelectorAll("button, select").forEach(function (el) {
    el.addEventListener(el.tagName === "SELECT" ? "change" : "click", function () { el.blur(); });
  });
  playButton.addEventListener("click", function () { play(); });
  document.getElementById("back").addEventListener("click", function () { play(false); setRow(st.row - 1); });
  document.getElementById("forward").addEventListener("click", function () { play(false); setRow(st.row + 1); });
  document.getElementById("speed").addEventListener("change", function (ev) { setSpeed(Number(ev.target.value)); });
  picker.addEventListener("change", function () { play(false); showEpisode(Number(picker.value)); setRow(0); });
  scrub.addEventListener("input", function () { play(false); setRow(Number(scrub.value)); });
  document.getElementById("link").addEventListener("click", function (ev) { ev.preventDefault(); copyLink(); });
  document.addEventListener("keydown", function (ev) {
    if (ev.target && ev.target.tagName === "SELECT") return;
    if (ev.key === " ") { ev.preventDefault(); play(); }
    else if (ev.key === "ArrowLeft") { ev.preventDefault(); play(false); setRow(st.row - 1); }
    else if (ev.key === "ArrowRight") { ev.preventDefault(); play(false); setRow(st.row + 1); }
    else if (ev.key === "[" || ev.key === "]") {
      const k = speeds.indexOf(st.speed) + (ev.key === "]" ? 1 : -1);
      setSpeed(speeds[Math.max(0, Math.min(speeds.length - 1, k))]);
    } else if (ev.key === "l" || ev.key === "L") copyLink();
  });
  function fromFragment() {
    const h = new URLSearchParams(location.hash.replace(/^#/, ""));
    if (h.has("episode") || h.has("tick")) {
      play(false);
      seek(h.has("episode") ? h.get("episode") : episodes[0].episode, h.has("tick") ? h.get("tick") : 0);
      return true;
    }
    return false;
  }
  window.addEventListener("hashchange", fromFragment);

  showEpisode(0);
  if (!fromFragment()) setRow(0);
  stats.loadMs = performance.now();  // since navigation start: the page is ready
  stats.scriptMs = stats.loadMs - t0;
  requestAnimationFrame(frame);

  window.pitchReplay = {
    seek: seek, state: state, markers: function () { return ep().events.map(function (x) { return { kind: x.kind, team: x.team, tick: x.tick, row: x.row }; }); },
    play: function () { play(true); return state(); }, pause: function () { play(false); return state(); },
    setSpeed: setSpeed, link: link,
    stats: function () { return { framesDrawn: stats.framesDrawn, fps: stats.fps, loadMs: stats.loadMs, scriptMs: stats.scriptMs }; },
    toPixel: function (x, y) { return [px(x), py(y)]; }, view: view,
  };
})();
