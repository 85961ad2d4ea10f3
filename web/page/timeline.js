// The learning timeline: what happened when, in robot time — the lesson's phases, what
// pamet learned (a model in the registry for the first time), actions taken and triggers
// firing (their counts growing between two readings of the registry), and the person's
// gestures from the page. Drawn as a strip of marks by kind and the latest events listed.
const KINDS = { phase: '#455a64', learned: '#2e7d32', action: '#1565c0', trigger: '#ef6c00', person: '#ad1457' };
const events = [];
let seen = null, lastPhase = '';

export function note(t, kind, text) {
  if (!Number.isFinite(t)) return;
  events.push({ t, kind, text });
  if (events.length > 2000) events.shift();
}

// A new reading of the registry at robot time t: what it adds to the timeline.
export function observeRegistry(t, reg) {
  const now = new Map();
  for (const family of ['movers', 'controllers', 'actors', 'triggers'])
    for (const e of reg[family] || []) now.set(e.name, { family, activations: e.activations || 0, firings: e.firings || 0 });
  if (seen) {
    for (const [name, e] of now) {
      const was = seen.get(name);
      if (!was) note(t, 'learned', `${e.family.replace(/s$/, '')} ${name}`);
      else {
        if (e.activations > was.activations) note(t, 'action', `${name} acted ×${e.activations - was.activations}`);
        if (e.firings > was.firings) note(t, 'trigger', `${name} fired ×${e.firings - was.firings}`);
      }
    }
  }
  seen = now;
}

// The lesson's phase (a trainer's progress) at robot time t.
export function observePhase(t, phase) {
  if (phase && phase !== lastPhase) note(t, 'phase', `phase ${phase}`);
  lastPhase = phase || lastPhase;
}

export function renderTimeline(box, now) {
  if (!events.length) { box.innerHTML = '<p class="hint">Nothing yet: the timeline fills as the robot learns and you teach it.</p>'; return; }
  const t0 = events[0].t, t1 = Math.max(now || 0, events[events.length - 1].t, t0 + 1);
  const x = (t) => (100 * (t - t0) / (t1 - t0)).toFixed(2);
  const rows = Object.keys(KINDS).map((k) => `<div class="lane"><span>${k}</span><div class="marks">${events.filter((e) => e.kind === k)
    .map((e) => `<i style="left:${x(e.t)}%;background:${KINDS[k]}" title="${e.t.toFixed(1)} s: ${e.text}"></i>`).join('')}</div></div>`).join('');
  const last = events.slice(-12).reverse().map((e) => `<li data-kind="${e.kind}"><b style="color:${KINDS[e.kind]}">${e.t.toFixed(1)} s</b> ${e.text}</li>`).join('');
  box.innerHTML = `<div class="axis"><span>${t0.toFixed(0)} s</span><span>robot time</span><span>${t1.toFixed(0)} s</span></div>${rows}<ul>${last}</ul>`;
  box.dataset.events = events.length;
}
