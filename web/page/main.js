// The page: sok space live (graph, a module's panel, plots of port streams, the model
// registry) and what a person can do to it (lesions, connections, training, checkpoints),
// all through the node's API (web/api.hpp), i.e. the control requests of `cog sok`.
import { get, sok, setToken } from './api.js';
import { makeGraph } from './graph.js';
import { plot } from './plots.js';
import { renderTrain } from './train.js';
import { lastRobotTime, refreshClock, setupClock } from './clock.js';
import { observePhase, observeRegistry, renderTimeline } from './timeline.js';

const $ = (id) => document.getElementById(id);
let modules = [], selected = null, registry = null, panelKey = '';

export function say(text, ok) {
  const r = $('result');
  r.textContent = text;
  r.className = ok ? 'ok' : 'error';
}

// Runs `cog sok ARGS` and says what the node answered.
export async function act(...args) {
  try {
    const r = await sok(...args);
    say(r.text || 'done', true);
    refresh();
    return r;
  } catch (e) {
    say(e.message, false);
    return null;
  }
}

const graph = makeGraph($('graph'), (name) => select(name));
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

async function select(name) {
  selected = name;
  await showPanel();
}

function registryEntries(name) {
  if (!registry) return [];
  const out = [];
  for (const family of ['movers', 'controllers', 'actors', 'triggers'])
    for (const e of registry[family]) if (e.name === name) out.push({ family, ...e });
  return out;
}

async function showPanel() {
  const panel = $('panel');
  if (!selected) return;
  let m;
  try {
    m = await get('/api/module?name=' + encodeURIComponent(selected));
  } catch (e) {
    panel.innerHTML = `<p class="hint">${esc(selected)}: ${esc(e.message)}</p>`;
    return;
  }
  const conns = (p) => m.connections.filter((c) => (p.direction === 'in' ? c.dst : c.src) === `${m.name}:${p.name}`)
    .map((c) => (p.direction === 'in' ? '← ' + c.src : '→ ' + c.dst)).join('<br>');
  const ports = m.ports.map((p) => `<tr><td>${p.direction}</td><td>${esc(p.name)}</td><td>${esc(p.type)}${p.arbitrator ? ' [' + esc(p.arbitrator) + ']' : ''}</td>
    <td class="conns">${conns(p)}</td><td><button class="plot-port" data-port="${esc(m.name + ':' + p.name)}" title="plot this port's stream">▶</button></td></tr>`).join('');
  const params = Object.entries(m.params).map(([k, v]) => `${esc(k)}=${esc(String(v).slice(0, 80))}`).join(' ');
  const pm = m.param_memory == null ? '(empty)' : JSON.stringify(m.param_memory, null, 1).slice(0, 4000);
  const key = JSON.stringify([m, registryEntries(m.name)]);
  if (key === panelKey) return;  // unchanged: keep the buttons under the pointer
  panelKey = key;
  const models = registryEntries(m.name).map((e) => `<pre>${esc(e.family)}: ${esc(JSON.stringify(e, null, 1))}</pre>`).join('');
  panel.innerHTML = `<h2 id="panel-name">${esc(m.name)}</h2>
    <table><tr><th>kind</th><td>${esc(m.kind)}</td><th>state</th><td id="panel-state">${esc(m.state)}</td></tr>
    <tr><th>node</th><td>${esc(m.node || '(this node)')}</td><th>restarts</th><td id="panel-restarts">${m.restarts}</td></tr>
    <tr><th>status</th><td colspan="3">${esc(m.status)}</td></tr>
    ${m.last_exit ? `<tr><th>last exit</th><td colspan="3">${esc(m.last_exit)}</td></tr>` : ''}
    ${params ? `<tr><th>params</th><td colspan="3">${params}</td></tr>` : ''}</table>
    <div class="row lesion">
      <button data-verb="kill">kill</button><button data-verb="kill" data-flag="--hold">kill &amp; hold</button>
      <button data-verb="resume">resume</button><button data-verb="suspend">suspend</button>
      <button data-verb="kill" data-flag="--shell">kill shell</button><button data-verb="exit">exit</button></div>
    <h2>ports</h2><table>${ports}</table>
    <h2>parameter memory (${m.param_bytes} bytes)</h2><pre>${esc(pm)}</pre>${models ? '<h2>pamet\'s model</h2>' + models : ''}`;
  for (const b of panel.querySelectorAll('.lesion button'))
    b.onclick = () => act(...[b.dataset.verb, m.name, ...(b.dataset.flag ? [b.dataset.flag] : [])]);
  for (const b of panel.querySelectorAll('.plot-port')) b.onclick = () => plot($('plots'), b.dataset.port);
}

function renderList() {
  const counts = {};
  for (const m of modules) counts[m.state] = (counts[m.state] || 0) + 1;
  $('summary').textContent = `${modules.length} modules · ` + Object.entries(counts).map(([s, n]) => `${n} ${s}`).join(', ');
}

function renderRegistry() {
  const box = $('registry');
  if (!registry) return;
  const table = (family, cols) => {
    const rows = registry[family].map((e) => '<tr>' + cols.map((c) => `<td>${esc(typeof e[c] === 'object' ? JSON.stringify(e[c]) : e[c])}</td>`).join('') + '</tr>').join('');
    return `<div><h2>${family} (<span data-count="${family}">${registry[family].length}</span>)</h2><table><tr>${cols.map((c) => `<th>${c}</th>`).join('')}</tr>${rows}</table></div>`;
  };
  box.innerHTML = table('movers', ['name', 'mover', 'state', 'axes', 'r2']) + table('controllers', ['name', 'state', 'movers']) +
    table('actors', ['name', 'state', 'goal', 'active', 'activations']) + table('triggers', ['name', 'stimulus', 'actor', 'lag_s', 'firings']);
}

let busy = false;
export async function refresh() {
  if (busy) return;
  busy = true;
  try {
    modules = (await get('/api/ls')).modules;
    graph.update(modules);
    renderList();
    await refreshClock();
    renderTrain($('train'), modules);
    await renderLesson();
    renderTimeline($('timeline'), lastRobotTime());
    if (selected) await showPanel();
  } catch (e) {
    $('summary').textContent = 'the node does not answer: ' + e.message;
  } finally {
    busy = false;
  }
}

// A trainer module playing a lesson: its progress (parameter memory) under Train.
async function renderLesson() {
  const trainers = modules.filter((m) => m.kind === 'trainer');
  const box = $('lesson');
  if (!trainers.length) { box.textContent = ''; return; }
  const parts = [];
  for (const t of trainers) {
    try {
      const m = await get('/api/module?name=' + encodeURIComponent(t.name));
      const pm = m.param_memory || {};
      if (pm.progress) observePhase(lastRobotTime(), pm.progress.phase_name);
      if (pm.result) observePhase(lastRobotTime(), 'done');
      parts.push(`${t.name}: ` + JSON.stringify(pm.result ? { done: pm.result } : pm.progress || {}).slice(0, 600));
    } catch (e) { parts.push(`${t.name}: ${e.message}`); }
  }
  box.textContent = parts.join('\n');
}

async function refreshRegistry() {
  try {
    registry = await get('/api/registry');
    observeRegistry(lastRobotTime(), registry);
    renderRegistry();
  } catch (e) { /* a node without pamet answers an empty registry; a lost node shows in the summary */ }
}

async function access() {
  const a = await get('/api/access');
  $('token-box').hidden = !a.token_required;
  $('access').textContent = a.changes ? '' : a.token_required ? 'changes need the access token' : a.why;
  $('access').className = a.changes ? '' : 'refused';
}

const hash = new URLSearchParams(location.hash.slice(1));
if (hash.get('token')) { setToken(hash.get('token')); history.replaceState(null, '', location.pathname); }
$('token').onchange = (e) => { setToken(e.target.value); access(); };
$('connect').onclick = () => act('connect', $('conn-src').value.trim(), $('conn-dst').value.trim());
$('disconnect').onclick = () => act('disconnect', $('conn-src').value.trim(), $('conn-dst').value.trim());
$('dump').onclick = async () => { await act('dump', ...($('db').value.trim() ? ['--db', $('db').value.trim()] : [])); refreshCheckpoints(); };
$('restore').onclick = () => act('restore', ...($('db').value.trim() ? ['--db', $('db').value.trim()] : []),
  ...($('ckpt-id').value.trim() ? ['--id', $('ckpt-id').value.trim()] : []));

// The checkpoints in the node's db (GET /api/checkpoints); a click picks one to restore.
async function refreshCheckpoints() {
  const box = $('checkpoints');
  try {
    const c = await get('/api/checkpoints');
    box.innerHTML = c.checkpoints.length ? '<table><tr><th>id</th><th>robot time</th><th>modules</th><th>note</th></tr>' +
      c.checkpoints.slice().reverse().map((k) => `<tr data-id="${k.id}"><td>${k.id}</td><td>${k.robot_time_s.toFixed(1)} s</td><td>${k.modules}</td><td>${esc(k.note)}</td></tr>`).join('') + '</table>'
      : `<p class="hint">${esc(c.text)}</p>`;
    for (const tr of box.querySelectorAll('tr[data-id]')) tr.onclick = () => { $('ckpt-id').value = tr.dataset.id; };
  } catch (e) {
    box.innerHTML = `<p class="hint">${esc(e.message)}</p>`;  // no db yet: nothing dumped
  }
}
window.cogPage = { select, plot: (ref) => plot($('plots'), ref), graph };
setupClock();
access();
refresh();
refreshRegistry();
refreshCheckpoints();
// Reading costs the node: LS once a second, the registry (FIND with parameter memory)
// every 5 s, nothing while the tab is hidden.
setInterval(() => { if (!document.hidden) refresh(); }, 1000);
setInterval(() => { if (!document.hidden) { refreshRegistry(); refreshCheckpoints(); } }, 5000);
