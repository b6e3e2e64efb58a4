// fairway replay: draws the run's samples on a canvas. The data are inline
// (window.REPLAY); nothing is fetched. window.replay is the page's API for
// tests: seek(t), state(), errors.
"use strict";
(function () {
  const errors = [];
  window.addEventListener("error", (e) => errors.push(String(e.message)));
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    errors.push(args.map(String).join(" "));
    consoleError(...args);
  };
  const D = window.REPLAY;
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const $ = (id) => document.getElementById(id);
  const frames = D.frames;
  let frame = 0;
  let playing = false;
  let colourBy = D.two_way ? "direction" : "length";
  // Meetings stay marked this long after they happen, s.
  const MEETING_MARK_S = 300;
  let simTime = frames.length ? frames[0][0] : 0;
  // View: plane metres to pixels.
  let scale = 1, offX = 0, offY = 0;

  function bounds() {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const bank of D.banks) for (const [x, y] of bank) {
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
    return [x0, y0, x1, y1];
  }
  function fit() {
    const [x0, y0, x1, y1] = bounds();
    const w = canvas.width, h = canvas.height;
    scale = 0.95 * Math.min(w / Math.max(x1 - x0, 1), h / Math.max(y1 - y0, 1));
    offX = w / 2 - scale * (x0 + x1) / 2;
    offY = h / 2 + scale * (y0 + y1) / 2;
  }
  const px = (x, y) => [offX + scale * x, offY - scale * y];

  function resize() {
    canvas.width = window.innerWidth;
    canvas.height = Math.max(200, window.innerHeight - $("controls").offsetHeight);
    fit();
    draw();
  }

  function colour(ship, spec) {
    if (ship[0] === 2) return "hsl(140, 60%, 30%)"; // a crossing ferry
    if (colourBy === "direction") return ship[0] === 0 ? "hsl(210, 70%, 40%)" : "hsl(25, 85%, 48%)";
    const [lo, hi] = colourBy === "length" ? D.lpp_range_m : D.speed_range_kn;
    const v = colourBy === "length" ? spec[0] : ship[5] / 10;
    const f = hi > lo ? Math.min(1, Math.max(0, (v - lo) / (hi - lo))) : 0.5;
    return `hsl(${Math.round(240 - 240 * f)}, 75%, 45%)`;
  }

  function draw() {
    ctx.fillStyle = "#d8d2c4";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    // Water between the banks.
    ctx.beginPath();
    const ring = D.banks[0].concat(D.banks[1].slice().reverse());
    ring.forEach(([x, y], i) => { const [u, v] = px(x, y); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); });
    ctx.closePath();
    ctx.fillStyle = "#cfe3f2";
    ctx.fill();
    ctx.strokeStyle = "#4a5a66";
    ctx.lineWidth = 1.5;
    for (const bank of D.banks) {
      ctx.beginPath();
      bank.forEach(([x, y], i) => { const [u, v] = px(x, y); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); });
      ctx.stroke();
    }
    ctx.save();
    ctx.setLineDash([6, 4]);
    ctx.strokeStyle = "#7f8c8d";
    ctx.lineWidth = 1;
    for (const line of D.clearance) {
      ctx.beginPath();
      line.forEach(([x, y], i) => { const [u, v] = px(x, y); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); });
      ctx.stroke();
    }
    ctx.restore();
    // The divider of a two-way fairway.
    ctx.save();
    ctx.setLineDash([14, 6]);
    ctx.strokeStyle = "#34495e";
    ctx.lineWidth = 1.2;
    for (const line of D.dividers) {
      ctx.beginPath();
      line.forEach(([x, y], i) => { const [u, v] = px(x, y); i ? ctx.lineTo(u, v) : ctx.moveTo(u, v); });
      ctx.stroke();
    }
    ctx.restore();
    // Each one-way section's ends: green where a direction may enter.
    const t = frames.length ? frames[frame][0] : 0;
    D.one_way.forEach((w) => {
      const state = turnAt(w, t);
      for (const [line, side] of [[w.from, 0], [w.to, 1]]) {
        ctx.strokeStyle = state === side ? "#27ae60" : "#e74c3c";
        ctx.lineWidth = 4;
        const [a, b] = [px(...line[0]), px(...line[1])];
        ctx.beginPath(); ctx.moveTo(...a); ctx.lineTo(...b); ctx.stroke();
      }
    });
    ctx.strokeStyle = "#c0392b";
    ctx.lineWidth = 2;
    for (const g of D.gates) {
      const [a, b] = [px(...g.line[0]), px(...g.line[1])];
      ctx.beginPath(); ctx.moveTo(...a); ctx.lineTo(...b); ctx.stroke();
    }
    if (!frames.length) return;
    for (const ship of frames[frame][1]) {
      const spec = D.ships[ship[0] + ":" + ship[1]];
      const [u, v] = px(ship[2] / 10, ship[3] / 10);
      const psi = ship[4] / 1000;
      ctx.save();
      ctx.translate(u, v);
      ctx.rotate(-psi);
      // The blocking area: the half ellipse behind the bow.
      ctx.beginPath();
      ctx.ellipse(0, 0, spec[3] * scale, spec[4] * scale, 0, Math.PI / 2, 3 * Math.PI / 2);
      ctx.closePath();
      const c = colour(ship, spec);
      ctx.fillStyle = "rgba(230, 126, 34, 0.15)";
      ctx.strokeStyle = c;
      ctx.lineWidth = 1;
      ctx.fill();
      ctx.stroke();
      // The hull, behind the bow; at least 2 px so that it shows.
      const l = Math.max(2, spec[1] * scale), b = Math.max(2, spec[2] * scale);
      ctx.fillStyle = c;
      ctx.fillRect(-l, -b / 2, l, b);
      ctx.restore();
    }
    // The meetings of the last MEETING_MARK_S, fading with age.
    for (let i = meetingsUpTo(t) - 1; i >= 0 && D.meetings[i][0] > t - MEETING_MARK_S; i--) {
      const [tm, x, y] = D.meetings[i];
      const [u, v] = px(x / 10, y / 10);
      ctx.strokeStyle = `rgba(142, 68, 173, ${(1 - (t - tm) / MEETING_MARK_S).toFixed(3)})`;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(u, v, 6, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  // The meetings at or before time t (they are in time order).
  function meetingsUpTo(t) {
    let lo = 0, hi = D.meetings.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (D.meetings[mid][0] <= t) lo = mid + 1; else hi = mid; }
    return lo;
  }

  // Who has one-way section w at time t: 0 down, 1 up, 2 nobody (clearing).
  function turnAt(w, t) {
    for (const [t0, t1, state] of w.turns) if (t0 <= t && t < t1) return state;
    return w.turns.length ? w.turns[w.turns.length - 1][2] : 0;
  }

  // Crossings at gate g up to time t (each gate's times are sorted).
  function crossings(g, t) {
    const times = D.gates[g].times_s;
    let lo = 0, hi = times.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (times[mid] <= t) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function clock(t) {
    const s = Math.floor(t), h = Math.floor(s / 3600), m = Math.floor(s / 60) % 60;
    return `${h}:${String(m).padStart(2, "0")}:${String(s % 60).padStart(2, "0")}`;
  }

  function update() {
    const t = frames.length ? frames[frame][0] : 0;
    $("clock").textContent = clock(t);
    $("time").textContent = t.toFixed(0);
    $("ships").textContent = frames.length ? frames[frame][1].length : 0;
    $("slider").value = frame;
    const [w0, w1] = D.window_s;
    $("gates").innerHTML = D.gates.map((g, i) => {
      const n = crossings(i, t);
      const inWindow = n - crossings(i, Math.min(t, w0));
      const span = Math.min(t, w1) - w0;
      const flow = span > 0 ? (3600 * (crossings(i, Math.min(t, w1)) - crossings(i, w0)) / span).toFixed(1) : "–";
      return `<span class="gate">${g.label}: <b id="gate-${i}">${n}</b> crossings, ` +
        `${inWindow} in the window, ${flow} ships/h so far</span>`;
    }).join(" ");
    $("meetings").textContent = D.two_way ? `meetings so far ${meetingsUpTo(t)}` : "";
    $("one-way").textContent = D.one_way.map((w) => {
      const state = turnAt(w, t);
      return `${w.label}: ${["down ships' turn", "up ships' turn", "clearing"][state]}`;
    }).join("; ");
    draw();
  }

  function seek(t) {
    let lo = 0, hi = frames.length - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (frames[mid][0] <= t + 1e-9) lo = mid; else hi = mid - 1; }
    frame = Math.max(0, lo);
    simTime = frames.length ? frames[frame][0] : 0;
    update();
    return state();
  }

  function state() {
    const t = frames.length ? frames[frame][0] : 0;
    return {
      t_s: t,
      ships: frames.length ? frames[frame][1].length : 0,
      ferries: frames.length ? frames[frame][1].filter((s) => s[0] === 2).length : 0,
      crossings: D.gates.map((_, i) => crossings(i, t)),
      shown_ships: Number($("ships").textContent),
      shown_crossings: D.gates.map((_, i) => Number($("gate-" + i).textContent)),
      meetings: meetingsUpTo(t),
      one_way: D.one_way.map((w) => turnAt(w, t)),
      shown_one_way: $("one-way").textContent,
    };
  }

  let last = null;
  function tick(now) {
    if (playing && frames.length) {
      if (last !== null) simTime += (now - last) / 1000 * Number($("speed").value);
      if (simTime >= frames[frames.length - 1][0]) { simTime = frames[frames.length - 1][0]; playing = false; $("play").textContent = "Play"; }
      const before = frame;
      while (frame + 1 < frames.length && frames[frame + 1][0] <= simTime) frame++;
      if (frame !== before) update();
    }
    last = now;
    requestAnimationFrame(tick);
  }

  $("play").addEventListener("click", () => {
    playing = !playing;
    $("play").textContent = playing ? "Pause" : "Play";
    if (playing && frames.length && frame === frames.length - 1) { frame = 0; simTime = frames[0][0]; }
  });
  $("slider").max = Math.max(0, frames.length - 1);
  $("slider").addEventListener("input", (e) => { frame = Number(e.target.value); simTime = frames[frame][0]; update(); });
  $("colour").addEventListener("change", (e) => { colourBy = e.target.value; draw(); });
  $("fit").addEventListener("click", () => { fit(); draw(); });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const k = Math.exp(-e.deltaY * 0.0015);
    offX = e.offsetX - k * (e.offsetX - offX);
    offY = e.offsetY - k * (e.offsetY - offY);
    scale *= k;
    draw();
  }, { passive: false });
  let drag = null;
  canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", (e) => {
    if (!drag) return;
    offX += e.clientX - drag[0]; offY += e.clientY - drag[1];
    drag = [e.clientX, e.clientY];
    draw();
  });
  window.addEventListener("resize", resize);
  $("title").textContent = D.title;
  $("colour").value = colourBy;
  // Centres the view on plane (x, y) m, `width_m` across the canvas.
  function view(x, y, width_m) {
    scale = canvas.width / width_m;
    offX = canvas.width / 2 - scale * x;
    offY = canvas.height / 2 + scale * y;
    draw();
  }
  window.replay = { seek, state, view, errors };
  resize();
  update();
  requestAnimationFrame(tick);
})();
