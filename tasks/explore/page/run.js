// ruda explore: the run page. Reads window.RUDA_DATA (data.js): the summary, the progress
// curves, and the archive as a scatter whose marks show an elite's numbers on hover and its
// video (or the command that renders it) on click; each elite's pose, duty factors and body
// orientation (elite_details.js, window.RUDA_DETAILS) load once the scatter is drawn.
"use strict";
(function () {
  // a POSIX shell word that is the text itself (engine/util/text_quoting.h's shell_quoted)
  const shellQuoted = t => /^[A-Za-z0-9_@%+=:,.\/-]+$/.test(String(t)) ? String(t) : "'" + String(t).replace(/'/g, "'\\''") + "'";
  const D = window.RUDA_DATA, C = window.RudaCharts, E = D.elites, N = E.count;
  const $ = id => document.getElementById(id);
  const VIRIDIS = [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142], [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37]];
  const BINS = 64, SIZE = 560, PAD = 14, MARK = 4, HIT = 7, CELL = 8;

  // the header and the summary's figures
  document.title = "ruda explorer: " + D.name;
  $("title").textContent = D.name + " (" + D.task + ", " + D.variant + ")";
  if (D.back_link) { $("back").href = D.back_link; $("back").hidden = false; }
  const first = ["task_score", "container_score", "archive_size", "evaluations", "evals_per_s", "wall_s", "buffer_size", "threshold", "iterations", "seed", "engine"];
  // nested figures (the QD metrics per grid) flattened to "qd metrics: grids duty factor
  // coverage"; long texts (their definitions) listed below the figures
  const flat = [], texts = [];
  (function walk(o, path) {
    for (const k of Object.keys(o)) {
      const v = o[k], name = path.concat(k);
      if (v && typeof v === "object" && !Array.isArray(v)) { if (k !== "build") walk(v, name); }
      else if (typeof v === "string" && v.length > 40) texts.push([name, v]);
      else flat.push([name, v]);
    }
  })(D.summary, []);
  const rank = n => { const i = first.indexOf(n.join(".")); return i < 0 ? first.length : i; };
  flat.sort((a, b) => rank(a[0]) - rank(b[0]));
  // "qd_metrics.grids.duty_factor.coverage" reads "duty factor coverage (QD)"
  const label = n => n.filter(k => k !== "qd_metrics" && k !== "grids").map(k => k.replace(/_/g, " ")).join(" ") + (n[0] === "qd_metrics" ? " (QD)" : "");
  for (const [k, v] of flat) {
    const div = C.el("div");
    div.appendChild(C.el("b", label(k)));
    div.appendChild(document.createTextNode(C.fmt(v)));
    $("summary").appendChild(div);
  }
  if (texts.length) {
    const d = C.el("details");
    d.appendChild(C.el("summary", "definitions"));
    for (const [k, v] of texts) { const p = C.el("p"); p.append(C.el("b", label(k) + ": "), v); d.appendChild(p); }
    $("summary").after(d);
  }

  // the scatter's frame: the projection's bounds with a margin
  let xlo = Infinity, xhi = -Infinity, ylo = Infinity, yhi = -Infinity;
  for (let i = 0; i < N; i++) {
    const x = E.x[i], y = E.y[i];
    if (x === null || y === null) continue;
    if (x < xlo) xlo = x; if (x > xhi) xhi = x; if (y < ylo) ylo = y; if (y > yhi) yhi = y;
  }
  if (!(xhi > xlo)) { xlo -= 1; xhi += 1; }
  if (!(yhi > ylo)) { ylo -= 1; yhi += 1; }
  const [canvas, g] = C.canvas(SIZE, SIZE);
  canvas.id = "scatter";
  $("scatter").replaceWith(canvas);
  const sx = x => PAD + (x - xlo) / (xhi - xlo) * (SIZE - 2 * PAD);
  const sy = y => SIZE - PAD - (y - ylo) / (yhi - ylo) * (SIZE - 2 * PAD);
  const px = new Float32Array(N), py = new Float32Array(N);
  for (let i = 0; i < N; i++) { px[i] = E.x[i] === null ? NaN : sx(E.x[i]); py[i] = E.y[i] === null ? NaN : sy(E.y[i]); }
  $("axes").textContent = "x: " + D.projection.x_label + ", y: " + D.projection.y_label +
    (D.projection.method === "pca" ? " (of the " + D.projection.descriptor_dimension + "-D descriptor)" : "") +
    "; ringed: in the relevance buffer; square: has a video";

  // spatial grid for hit-testing: cell -> the rows whose mark lies in it
  const GW = Math.ceil(SIZE / CELL), grid = new Map();
  for (let i = 0; i < N; i++) {
    if (!isFinite(px[i]) || !isFinite(py[i])) continue;
    const key = Math.floor(py[i] / CELL) * GW + Math.floor(px[i] / CELL);
    if (!grid.has(key)) grid.set(key, []);
    grid.get(key).push(i);
  }
  // the row whose mark is nearest (x, y) in canvas pixels, within HIT; -1 for none. ties: the
  // mark drawn last (the higher row: marks of a colour bin are drawn in row order)
  function hitTest(x, y) {
    let best = -1, bestD = HIT * HIT;
    const cx = Math.floor(x / CELL), cy = Math.floor(y / CELL), r = Math.ceil(HIT / CELL);
    for (let gy = cy - r; gy <= cy + r; gy++) for (let gx = cx - r; gx <= cx + r; gx++) {
      if (gx < 0 || gy < 0 || gx >= GW) continue;
      const rows = grid.get(gy * GW + gx);
      if (!rows) continue;
      for (const i of rows) {
        const d = (px[i] - x) ** 2 + (py[i] - y) ** 2;
        if (d < bestD || (d === bestD && i > best)) { bestD = d; best = i; }
      }
    }
    return best;
  }

  // colour: viridis over the chosen value's range; grey without a value
  function colourOf(t) {
    const f = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1), k = Math.min(VIRIDIS.length - 2, Math.floor(f)), u = f - k;
    const c = VIRIDIS[k].map((v, j) => Math.round(v + u * (VIRIDIS[k + 1][j] - v)));
    return "rgb(" + c.join(",") + ")";
  }
  let colourBy = "task_score", selected = -1;
  function draw() {
    const values = E[colourBy];
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < N; i++) { const v = values[i]; if (v !== null) { if (v < lo) lo = v; if (v > hi) hi = v; } }
    const span = hi > lo ? hi - lo : 1;
    // marks grouped by colour bin: one fill style per bin, not per mark
    const bins = Array.from({ length: BINS + 1 }, () => []);
    for (let i = 0; i < N; i++) {
      const v = values[i];
      bins[v === null ? BINS : Math.min(BINS - 1, Math.floor((v - lo) / span * BINS))].push(i);
    }
    g.clearRect(0, 0, SIZE, SIZE);
    let marks = 0, buffered = 0;
    bins.forEach((rows, b) => {
      g.fillStyle = b === BINS ? "#bbb" : colourOf((b + 0.5) / BINS);
      g.beginPath();
      for (const i of rows) {
        if (!isFinite(px[i]) || !isFinite(py[i])) continue;
        g.rect(px[i] - MARK / 2, py[i] - MARK / 2, MARK, MARK);
        marks++;
      }
      g.fill();
    });
    // buffer members ringed, elites with a video boxed, the selected one marked
    g.strokeStyle = "#000"; g.lineWidth = 1; g.beginPath();
    for (let i = 0; i < N; i++) if (E.in_buffer[i] && isFinite(px[i])) { g.moveTo(px[i] + 4, py[i]); g.arc(px[i], py[i], 4, 0, 2 * Math.PI); buffered++; }
    g.stroke();
    g.strokeStyle = "#d62728"; g.lineWidth = 1.5; g.beginPath();
    for (const r of Object.keys(D.videos)) { const i = +r; g.rect(px[i] - 5, py[i] - 5, 10, 10); }
    g.stroke();
    if (selected >= 0) { g.strokeStyle = "#000"; g.lineWidth = 2; g.beginPath(); g.arc(px[selected], py[selected], 8, 0, 2 * Math.PI); g.stroke(); }
    canvas.dataset.marks = marks;
    canvas.dataset.bufferMarks = buffered;
    $("legend").textContent = "";
    if (hi >= lo) {
      const low = C.el("span"), box = C.el("i"), high = C.el("span"), box2 = C.el("i");
      box.style.background = colourOf(0); box2.style.background = colourOf(1);
      low.append(box, colourBy.replace("_", " ") + " " + C.fmt(lo));
      high.append(box2, C.fmt(hi));
      $("legend").append(low, high);
    } else {
      $("legend").textContent = "no " + colourBy.replace("_", " ") + " (" + D.variant + " has none): grey";
    }
  }
  document.querySelectorAll("input[name=colour]").forEach(r => r.addEventListener("change", e => { colourBy = e.target.value; draw(); }));

  // one elite's numbers
  const POSE = ["x", "y", "z", "roll", "pitch", "yaw"];
  let X = null;  // window.RUDA_DETAILS once loaded
  function eliteLines(i) {
    return [["elite", i + " (id " + E.id[i] + ")"], [D.task + " score", C.fmt(E.task_score[i])], ["fitness", E.fitness[i] === null ? "none" : C.fmt(E.fitness[i])],
      ["final pose", X ? POSE.map((k, j) => k + " " + C.fmt(X.final_pose[6 * i + j])).join(", ") + ", up_z " + C.fmt(X.up_z[i]) : "loading"], ["buffer", E.in_buffer[i] ? "relevant" : "-"]];
  }
  const tip = $("tooltip");
  canvas.addEventListener("mousemove", ev => {
    const b = canvas.getBoundingClientRect(), i = hitTest(ev.clientX - b.left, ev.clientY - b.top);
    if (i < 0) { tip.hidden = true; return; }
    tip.textContent = "";
    for (const [k, v] of eliteLines(i)) { const d = C.el("div"); d.append(C.el("b", k + ": "), v); tip.appendChild(d); }
    tip.style.left = (px[i] + 12) + "px"; tip.style.top = (py[i] + 12) + "px"; tip.hidden = false;
  });
  canvas.addEventListener("mouseleave", () => { tip.hidden = true; });
  canvas.addEventListener("click", ev => {
    const b = canvas.getBoundingClientRect(), i = hitTest(ev.clientX - b.left, ev.clientY - b.top);
    if (i >= 0) showElite(i);
  });

  // bars of six values in [0, 1]: the legs' duty factors, the body orientation's fractions
  function bars(title, values, labels) {
    const W = 200, H = 110, [c, q] = C.canvas(W, H);
    q.font = "11px system-ui, sans-serif"; q.fillStyle = "#222"; q.fillText(title, 4, 12);
    values.forEach((v, k) => {
      const h = Math.max(0, Math.min(1, v)) * (H - 40), x = 8 + k * 31;
      q.fillStyle = "#1f77b4"; q.fillRect(x, H - 22 - h, 22, h);
      q.fillStyle = "#444"; q.fillText(labels[k], x + 2, H - 8);
    });
    c.title = values.map((v, k) => labels[k] + " " + C.fmt(v)).join(", ");
    return c;
  }
  // the final pose from above: where it ended (x, y) and which way it faces (yaw)
  function topView(i) {
    const W = 130, H = 110, [c, q] = C.canvas(W, H), x = X.final_pose[6 * i], y = X.final_pose[6 * i + 1], yaw = X.final_pose[6 * i + 5];
    const s = 25, ox = W / 2, oy = H / 2 + 6;
    q.font = "11px system-ui, sans-serif"; q.fillStyle = "#222"; q.fillText("final pose, top view", 4, 12);
    q.strokeStyle = "#ccc"; q.beginPath(); q.moveTo(4, oy); q.lineTo(W - 4, oy); q.moveTo(ox, 18); q.lineTo(ox, H - 4); q.stroke();
    const ex = ox + x * s, ey = oy - y * s;
    q.strokeStyle = "#d62728"; q.fillStyle = "#d62728"; q.lineWidth = 2; q.beginPath(); q.moveTo(ox, oy); q.lineTo(ex, ey); q.stroke();
    q.beginPath(); q.arc(ex, ey, 3, 0, 2 * Math.PI); q.fill();
    q.beginPath(); q.moveTo(ex, ey); q.lineTo(ex + 12 * Math.cos(yaw), ey - 12 * Math.sin(yaw)); q.strokeStyle = "#000"; q.stroke();
    c.title = "1 m = " + s + " px; black: heading (yaw)";
    return c;
  }

  // the clicked elite: video (or the command that renders it) beside its numbers
  function showElite(i) {
    selected = i;
    draw();
    const panel = $("elite");
    panel.textContent = "";
    panel.dataset.row = i;
    panel.appendChild(C.el("h3", "elite " + i));
    const video = D.videos[String(i)];
    if (video) {
      const v = document.createElement("video");
      v.src = video; v.controls = true; v.muted = true; v.loop = true; v.autoplay = true; v.playsInline = true;
      v.id = "elite-video";
      panel.appendChild(v);
    } else {
      const p = C.el("p", "No video of this elite" + (D.video_note ? " (" + D.video_note + ")" : "") + ". Render it with ");
      p.appendChild(C.el("code", "ruda render --run " + shellQuoted(D.run_dir) + " --select index:" + i));
      panel.appendChild(p);
    }
    panel.appendChild(C.table(["", ""], eliteLines(i)));
    if (!X) return;  // drawn again when the details arrive
    const row = C.el("div", null, "bars");
    row.append(topView(i),
      bars("duty factor per leg", X.duty_factor.slice(6 * i, 6 * i + 6), ["L1", "L2", "L3", "R1", "R2", "R3"]),
      bars("body orientation", X.body_orientation.slice(6 * i, 6 * i + 6), ["r+", "r-", "p+", "p-", "y+", "y-"]));
    panel.appendChild(row);
  }

  // the progress curves: every numeric column of progress.csv against the iteration, the
  // scores and sizes first
  const P = D.progress, it = P.columns.iteration || P.columns[P.names[0]];
  const order = ["task_score", "container_score", "archive_size", "qd_score", "coverage", "max_fitness", "mean_fitness", "fitness_max", "fitness_mean", "train_loss", "validation_loss", "buffer_size", "threshold", "evals_per_s"];
  // a column goes with the first name it is or starts (qd_score_duty_factor with qd_score)
  const place = n => { const i = order.findIndex(o => n === o || n.startsWith(o + "_")); return i < 0 ? order.length : i; };
  const names = P.names.filter(n => n !== "iteration").map((n, k) => [place(n), k, n]).sort((a, b) => a[0] - b[0] || a[1] - b[1]).map(e => e[2]);
  for (const n of names) {
    if (!P.columns[n].some(v => v !== null)) continue;
    C.line($("curves"), { title: n.replace(/_/g, " "), x: it, series: [{ name: n, y: P.columns[n] }], xLabel: "iteration" });
  }

  $("video-note").textContent = Object.keys(D.videos).length
    ? Object.keys(D.videos).length + " elites have a video (boxed in red): the best by task score and the buffer's best."
    : "No videos on this page: " + (D.video_note || "none rendered") + ".";
  draw();

  // what the browser test asks: a mark's position on screen, the hit test, the load times (ms
  // from navigation start: the scatter drawn, then painted; the details loaded)
  const api = window.RUDA_EXPLORER = {
    marks: () => +canvas.dataset.marks,
    markPosition: i => { const b = canvas.getBoundingClientRect(); return { x: b.left + px[i], y: b.top + py[i] }; },
    hitTest: (x, y) => { const b = canvas.getBoundingClientRect(); return hitTest(x - b.left, y - b.top); },
    showElite,
    drawnMs: performance.now(), paintedMs: null, readyMs: null
  };
  requestAnimationFrame(() => requestAnimationFrame(() => {
    api.paintedMs = performance.now();
    document.body.dataset.loadMs = api.paintedMs.toFixed(1);
    // then the elites' details
    const script = document.createElement("script");
    script.src = "elite_details.js";
    script.onload = () => {
      X = window.RUDA_DETAILS;
      if (selected >= 0) showElite(selected);
      api.readyMs = performance.now();
      document.body.dataset.ready = "1";
    };
    script.onerror = () => console.error("cannot load elite_details.js");
    document.body.appendChild(script);
  }));
})();
