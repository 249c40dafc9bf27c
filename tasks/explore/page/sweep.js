// ruda explore: the sweep page. Reads window.RUDA_DATA (data.js): the claims (ruda reproduce),
// the runs with links to their pages, the per-group curves, and ruda analyze's report, tables
// and figures.
"use strict";
(function () {
  const D = window.RUDA_DATA, C = window.RudaCharts;
  const $ = id => document.getElementById(id);
  document.title = "ruda explorer: " + D.name;
  $("title").textContent = D.name + " (" + D.runs.length + " runs)";

  // the claims and their statuses
  if (D.claims) {
    $("claims-section").hidden = false;
    $("claims").appendChild(C.table(["claim", "what the paper says", "p (weakest pair)", "p Holm", "threshold", "status", "pairs as claimed", "seeds needed"],
      D.claims.map(c => [c.id, c.text, c.p === null || c.p === undefined ? "-" : c.p, c.p_adjusted === null || c.p_adjusted === undefined ? "-" : c.p_adjusted,
        c.threshold, C.el("span", c.status, "status-" + String(c.status).replace(/ /g, "-")),
        c.pairs ? c.pairs_as_claimed + " of " + c.pairs : "-", c.seeds_needed])));
  }

  // the runs, each linking to its page
  $("runs").appendChild(C.table(["run", "task", "variant", "seed", "task score", "container score", "archive size", ""],
    D.runs.map(r => {
      let name = r.name;
      if (r.page) { name = C.el("a", r.name); name.href = r.page; }
      return [name, r.task, r.variant, r.seed, r.task_score, r.container_score, r.archive_size, r.note];
    })));

  // per-group curves: per task, one chart per metric (columns METRIC_median, _q25, _q75), a line
  // per variant
  const tasks = [...new Set(D.curves.map(c => c.task))];
  for (const task of tasks) {
    const groups = D.curves.filter(c => c.task === task);
    const metrics = [...new Set(groups.flatMap(g => Object.keys(g.columns).filter(k => k.endsWith("_median")).map(k => k.slice(0, -7))))];
    const box = C.el("div", null, "curves");
    $("curves").appendChild(C.el("h3", task));
    $("curves").appendChild(box);
    for (const m of metrics) {
      const xs = [...new Set(groups.flatMap(g => g.columns.iteration || []))].sort((a, b) => a - b);
      const series = groups.filter(g => g.columns[m + "_median"]).map(g => {
        const at = new Map((g.columns.iteration || []).map((x, i) => [x, i]));
        const pick = col => xs.map(x => (at.has(x) && g.columns[col] ? g.columns[col][at.get(x)] : null));
        const s = { name: g.variant, y: pick(m + "_median") };
        if (g.columns[m + "_q25"] && g.columns[m + "_q75"]) s.band = [pick(m + "_q25"), pick(m + "_q75")];
        return s;
      });
      C.line(box, { title: task + ": " + m.replace(/_/g, " "), x: xs, series, xLabel: "iteration", width: 360, height: 200 });
    }
  }
  if (!tasks.length) $("curves").appendChild(C.el("p", "no curves (run ruda analyze on this folder)", "note"));

  // the analysis report (markdown: headings, tables, figures, paragraphs, code), then its CSVs.
  // A link or an image must be a relative path to a file of this page's own folder: no scheme
  // (javascript:, http:), no absolute path, no way up, no control character; others are text
  function localPath(href) {
    const h = href.trim();
    if (/^[a-zA-Z][a-zA-Z0-9+.-]*:/.test(h) || /^[\/\\]/.test(h) || /[\u0000-\u001f\u007f]/.test(h)) return null;
    if (h.split(/[\/\\]/).some(s => s === "..")) return null;
    return h;
  }
  function inline(text, parent) {
    // **bold**, `code`, [text](link); everything else as text
    const re = /\*\*([^*]+)\*\*|`([^`]+)`|\[([^\]]+)\]\(([^)]+)\)/g;
    let at = 0, m;
    while ((m = re.exec(text))) {
      parent.appendChild(document.createTextNode(text.slice(at, m.index)));
      if (m[1] !== undefined) parent.appendChild(C.el("b", m[1]));
      else if (m[2] !== undefined) parent.appendChild(C.el("code", m[2]));
      else if (localPath(m[4]) !== null) { const a = C.el("a", m[3]); a.href = localPath(m[4]); parent.appendChild(a); }
      else parent.appendChild(document.createTextNode(m[3] + " (" + m[4] + ")"));
      at = re.lastIndex;
    }
    parent.appendChild(document.createTextNode(text.slice(at)));
    return parent;
  }
  function markdown(md, into) {
    const lines = md.split("\n");
    for (let k = 0; k < lines.length;) {
      const line = lines[k];
      let m;
      if (line.startsWith("```")) {
        const body = [];
        for (k++; k < lines.length && !lines[k].startsWith("```"); k++) body.push(lines[k]);
        k++;
        into.appendChild(C.el("pre", body.join("\n")));
      } else if ((m = /^(#{1,4})\s+(.*)$/.exec(line))) {
        into.appendChild(inline(m[2], C.el("h" + Math.min(6, m[1].length + 1))));
        k++;
      } else if ((m = /^!\[([^\]]*)\]\(([^)]+)\)\s*$/.exec(line))) {
        if (localPath(m[2]) !== null) {
          const img = document.createElement("img");
          img.alt = m[1]; img.src = localPath(m[2]); img.loading = "lazy";
          into.appendChild(img);
        } else {
          into.appendChild(C.el("p", "[image not shown: " + m[2] + "]", "note"));
        }
        k++;
      } else if (line.startsWith("|")) {
        const rows = [];
        for (; k < lines.length && lines[k].startsWith("|"); k++) {
          if (/^\|[\s|:-]+\|?\s*$/.test(lines[k])) continue;
          rows.push(lines[k].replace(/^\||\|\s*$/g, "").split("|").map(s => s.trim()));
        }
        const t = C.el("table"), cells = (r, tag) => { const tr = C.el("tr"); r.forEach(v => tr.appendChild(inline(v, C.el(tag)))); return tr; };
        if (rows.length) t.appendChild(cells(rows[0], "th"));
        rows.slice(1).forEach(r => t.appendChild(cells(r, "td")));
        into.appendChild(t);
      } else if (line.trim() === "") {
        k++;
      } else {
        const para = [];
        for (; k < lines.length && lines[k].trim() !== "" && !/^(#|\||```|!\[)/.test(lines[k]); k++) para.push(lines[k].replace(/^>\s?/, ""));
        into.appendChild(inline(para.join(" "), C.el("p")));
      }
    }
  }
  if (D.report_md) markdown(D.report_md, $("report"));
  else {
    $("report").appendChild(C.el("p", "No analysis/report.md: run ruda analyze on this folder for the tables and figures.", "note"));
    if (D.figures.length) {
      const f = C.el("div", null, "figures");
      D.figures.forEach(n => { const img = document.createElement("img"); img.src = "figures/" + n; img.alt = n; f.appendChild(img); });
      $("report").appendChild(f);
    }
  }
  for (const [name, csv] of [["final.csv: every run's final metrics", D.final], ["stats.csv: every comparison", D.stats]]) {
    if (!csv) continue;
    const d = C.el("details"), wrap = C.el("div", null, "scroll");
    d.appendChild(C.el("summary", name + " (" + csv.rows.length + " rows)"));
    wrap.appendChild(C.table(csv.columns, csv.rows));
    d.appendChild(wrap);
    $("report").appendChild(d);
  }

  window.RUDA_EXPLORER = { runs: D.runs.length, loadMs: performance.now() };
  document.body.dataset.loadMs = window.RUDA_EXPLORER.loadMs.toFixed(1);
  document.body.dataset.ready = "1";
})();
