// The dashboard's page: one HTML document with its script; everything it shows comes from /api.
#include "apps/dashboard_page.h"

namespace cogil {

const char* dashboard_page() {
  return R"HTML(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>cogil</title>
<style>
body{font:14px sans-serif;margin:1em 2em;color:#222}h1{font-size:20px}h2{font-size:16px;margin:1.2em 0 .4em}
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}
.row{display:flex;gap:2em;flex-wrap:wrap}.ok{color:#080}.bad{color:#b00}#message{font-weight:bold}
input[type=text]{width:28em}
</style></head><body>
<h1>cogil: imitation learning with cognitive control</h1>
<div id="status"></div>
<div class="row">
 <div><h2>Behavior library (LTM)</h2><table id="library"></table></div>
 <div><h2>Behavior graph</h2><svg id="graph" width="420" height="320"></svg></div>
</div>
<h2>Command</h2>
<form id="form"><input type="text" id="command" value="push the box to the right">
<button>plan</button></form>
<p id="message"></p><div id="attempts"></div>
<div class="row">
 <div><h2>Internal rehearsal (top view)</h2><svg id="irs" width="480" height="340"></svg></div>
 <div><h2>Camera</h2><img id="view" src="/api/view.png" width="480" alt="camera view"></div>
</div>
<script>
const $ = id => document.getElementById(id);
const get = path => fetch(path).then(r => r.json().then(j => { if (!r.ok) throw j.error; return j; }));
const svg = (tag, attrs, text) => { const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]); if (text) e.textContent = text; return e; };
function library(j) {
  $('library').innerHTML = '<tr><th>id</th><th>name</th><th>pre</th><th>internal</th><th>post</th></tr>' +
    j.behaviors.map(b => `<tr><td>${b.id}</td><td>${b.name}</td><td>${b.pre}</td><td>${b.internal}</td><td>${b.post}</td></tr>`).join('');
}
function graph(j) {
  const g = $('graph'), n = j.nodes.length, at = {};
  g.innerHTML = '';
  j.nodes.forEach((name, i) => { const a = 2 * Math.PI * i / n - Math.PI / 2;
    at[name] = [210 + 140 * Math.cos(a), 160 + 120 * Math.sin(a)]; });
  for (const [a, b] of j.edges) g.append(svg('line', {x1: at[a][0], y1: at[a][1], x2: at[b][0], y2: at[b][1], stroke: '#999'}));
  for (const name of j.nodes) { g.append(svg('circle', {cx: at[name][0], cy: at[name][1], r: 5, fill: '#36c'}));
    g.append(svg('text', {x: at[name][0] + 7, y: at[name][1] - 6, 'font-size': 12}, name)); }
}
// Base frame to the top view: x (forward) up the screen, y (left) to the left.
const sx = y => 240 - y * 2, sy = x => 300 - x * 2;
function box(b, fill) {
  const [x, y] = b.position, [dx, dy] = b.size;
  return svg('rect', {x: sx(y + dy / 2), y: sy(x + dx / 2), width: dy * 2, height: dx * 2, fill, 'fill-opacity': .7});
}
function irs(plan) {
  const g = $('irs'); g.innerHTML = '';
  g.append(svg('rect', {x: sx(120), y: sy(105), width: 480, height: 100 * 2, fill: '#eee'}));
  g.append(svg('rect', {x: sx(25), y: sy(5), width: 100, height: 20 * 2, fill: '#bbb'}));  // the body
  for (const o of plan.scene.objects) g.append(box(o, o.color || 'gold'));
  for (const o of plan.scene.obstacles || []) g.append(box(o, o.color || 'steelblue'));
  for (const a of plan.attempts) {
    const path = (plan.hand_paths || {})[a.arm] || [];
    const ok = a.verdict === 'ok';
    g.append(svg('polyline', {points: path.map(p => sx(p[1]) + ',' + sy(p[0])).join(' '),
      fill: 'none', stroke: ok ? '#080' : '#b00', 'stroke-width': 2}));
    if (!ok && a.via_point !== undefined && path[a.via_point])
      g.append(svg('circle', {cx: sx(path[a.via_point][1]), cy: sy(path[a.via_point][0]), r: 6, fill: 'none', stroke: '#000'}));
  }
}
function plan(e) {
  if (e) e.preventDefault();
  get('/api/plan?command=' + encodeURIComponent($('command').value)).then(p => {
    $('message').textContent = p.message + ' (decision: ' + p.decision + ')';
    $('attempts').innerHTML = p.attempts.map(a => `<div class="${a.verdict === 'ok' ? 'ok' : 'bad'}">${a.arm} arm: ${a.verdict}` +
      (a.via_point !== undefined ? ` at via point ${a.via_point}` : '') + '</div>').join('');
    irs(p);
  }).catch(err => { $('message').textContent = 'error: ' + err; $('attempts').innerHTML = ''; });
}
get('/api/status').then(s => $('status').textContent =
  `library ${s.library} (${s.behaviors} behaviors) - scene ${s.scene} - robot ${s.robot}`);
get('/api/library').then(library);
get('/api/graph').then(graph);
$('form').onsubmit = plan;
plan();
</script></body></html>
)HTML";
}

}  // namespace cogil
