// The HTML page of the master's status server: self-contained (inline CSS and script, no
// external resources), polls /status.json every 2 s, draws the groups table and the best-so-far
// curve as inline SVG.
#include "gaitswarm/master/status_server.hpp"

namespace gaitswarm::master {

const std::string& StatusServer::page() {
  static const std::string html = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>gaitswarm training status</title>
<style>
body { font-family: sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.3em; }
table { border-collapse: collapse; margin: 0.8em 0; }
td, th { border: 1px solid #bbb; padding: 0.25em 0.7em; text-align: right; }
th { background: #eee; }
td.l, th.l { text-align: left; }
.bad { color: #b00; }
.good { color: #070; }
#curve { border: 1px solid #bbb; background: #fcfcfc; }
#error { color: #b00; }
</style>
</head>
<body>
<h1>gaitswarm training <span id="run">-</span></h1>
<p id="error"></p>
<table id="summary">
<tr><th class="l">state</th><td id="state" class="l">loading</td></tr>
<tr><th class="l">algorithm / objective</th><td id="what" class="l">-</td></tr>
<tr><th class="l">evaluations</th><td><span id="evals">-</span> / <span id="budget">-</span></td></tr>
<tr><th class="l">best fitness</th><td id="best">-</td></tr>
<tr><th class="l">evaluations per second</th><td id="rate">-</td></tr>
<tr><th class="l">elapsed / ETA</th><td><span id="elapsed">-</span> / <span id="eta">-</span></td></tr>
<tr><th class="l">exchanges</th><td id="exchanges">-</td></tr>
</table>
<h2>Groups</h2>
<table id="groups"><thead><tr><th>group</th><th class="l">swap</th><th>agents</th><th>evaluations</th><th>last lbest fitness</th></tr></thead><tbody></tbody></table>
<h2>Best fitness against evaluations</h2>
<svg id="curve" width="640" height="300" viewBox="0 0 640 300"></svg>
<p><a href="status.json">status.json</a> &middot; updated <span id="updated">never</span></p>
<script>
"use strict";
function fmt(x, digits) { return (x === null || x === undefined) ? "-" : Number(x).toFixed(digits); }
function dur(s) {
  if (s === null || s === undefined || !isFinite(s)) return "-";
  s = Math.round(s); const h = Math.floor(s / 3600), m = Math.floor(s % 3600 / 60), r = s % 60;
  return (h ? h + "h" : "") + (h || m ? m + "m" : "") + r + "s";
}
function set(id, text) { document.getElementById(id).textContent = text; }
function drawCurve(points) {
  const svg = document.getElementById("curve");
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  const ns = "http://www.w3.org/2000/svg", W = 640, H = 300, L = 60, R = 10, T = 10, B = 30;
  const add = (tag, attrs, text) => {
    const e = document.createElementNS(ns, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    svg.appendChild(e); return e;
  };
  add("rect", {x: L, y: T, width: W - L - R, height: H - T - B, fill: "none", stroke: "#888"});
  if (!points.length) { add("text", {x: W / 2, y: H / 2, "text-anchor": "middle"}, "no exchange yet"); return; }
  const xs = points.map(p => p[0]), ys = points.map(p => p[1]);
  const x0 = 0, x1 = Math.max(1, Math.max(...xs));
  let y0 = Math.min(...ys), y1 = Math.max(...ys);
  if (y1 - y0 < 1e-12) { y0 -= 1; y1 += 1; }
  const px = x => L + (x - x0) / (x1 - x0) * (W - L - R);
  const py = y => H - B - (y - y0) / (y1 - y0) * (H - T - B);
  add("polyline", {id: "curve-line", fill: "none", stroke: "#c33", "stroke-width": 2,
                   points: points.map(p => px(p[0]).toFixed(1) + "," + py(p[1]).toFixed(1)).join(" ")});
  add("text", {x: L - 4, y: T + 10, "text-anchor": "end", "font-size": 11}, y1.toPrecision(4));
  add("text", {x: L - 4, y: H - B, "text-anchor": "end", "font-size": 11}, y0.toPrecision(4));
  add("text", {x: W - R, y: H - 8, "text-anchor": "end", "font-size": 11}, x1 + " evaluations");
}
function render(s) {
  set("run", s.run_id); set("state", s.state);
  set("what", s.algorithm + " / " + s.objective);
  set("evals", s.evaluations); set("budget", s.max_evaluations);
  set("best", fmt(s.best_fitness, 4)); set("rate", fmt(s.evaluations_per_s, 2));
  set("elapsed", dur(s.elapsed_s)); set("eta", dur(s.eta_s)); set("exchanges", s.exchanges);
  const tbody = document.querySelector("#groups tbody");
  while (tbody.firstChild) tbody.removeChild(tbody.firstChild);
  for (const g of s.groups) {
    const tr = document.createElement("tr");
    const cells = [g.group, g.connected ? "connected " + g.address : "not connected", g.agents,
                   g.evaluations, fmt(g.lbest_fitness, 4)];
    cells.forEach((c, i) => { const td = document.createElement("td"); td.textContent = c;
                              if (i === 1) td.className = "l " + (g.connected ? "good" : "bad"); tr.appendChild(td); });
    tbody.appendChild(tr);
  }
  drawCurve(s.curve);
  set("updated", new Date().toLocaleTimeString());
}
async function poll() {
  try {
    const r = await fetch("status.json", {cache: "no-store"});
    if (!r.ok) throw new Error("HTTP " + r.status);
    render(await r.json());
    set("error", "");
  } catch (e) {
    set("error", "master not answering (" + e.message + "): the run may have finished; showing the last status");
  }
}
poll();
setInterval(poll, 2000);
</script>
</body>
</html>
)HTML";
  return html;
}

}  // namespace gaitswarm::master
