// Live plots of port streams (GET /api/stream, server-sent events): one uPlot per port,
// a series per vector component against robot time, the last 10 s, several at once.
import uPlot from 'uplot';

const WINDOW_S = 10, COLOURS = ['#1565c0', '#c62828', '#2e7d32', '#ef6c00', '#6a1b9a', '#00838f', '#5d4037', '#ad1457'];
const open = new Map();

export function plot(container, ref) {
  if (open.has(ref)) return open.get(ref);
  const box = document.createElement('div');
  box.className = 'plot';
  box.dataset.port = ref;
  box.innerHTML = `<div class="title"><span>${ref}</span><span><span class="count">0</span> msgs <button>×</button></span></div><div class="chart"></div><div class="text"></div>`;
  container.appendChild(box);
  const p = { box, samples: 0, t: [], v: [], u: null, es: null, dirty: false };
  const draw = () => {
    p.dirty = false;
    if (!p.t.length) return;
    if (!p.u) {
      const series = [{ label: 't (s)' }, ...p.v.map((_, i) => ({ label: `[${i}]`, stroke: COLOURS[i % COLOURS.length] }))];
      p.u = new uPlot({ width: 380, height: 160, series, scales: { x: { time: false } }, axes: [{ label: 'robot time (s)' }, {}] },
        [p.t, ...p.v], box.querySelector('.chart'));
    } else {
      p.u.setData([p.t, ...p.v]);
    }
  };
  p.es = new EventSource('/api/stream?port=' + encodeURIComponent(ref));
  p.es.onmessage = (ev) => {
    const s = JSON.parse(ev.data);
    p.samples++;
    box.querySelector('.count').textContent = p.samples;
    if (s.t != null) box.dataset.t = s.t;  // robot time of the last message (tests read it)
    if (s.v) {
      if (p.v.length !== s.v.length) { p.v = s.v.map(() => []); p.t = []; if (p.u) { p.u.destroy(); p.u = null; } }
      p.t.push(s.t);
      s.v.forEach((x, i) => p.v[i].push(x));
      const peak = Math.max(...s.v);
      if (!(Number(box.dataset.peak) >= peak)) box.dataset.peak = peak;  // the largest value seen (tests read it)
      box.dataset.last = JSON.stringify(s.v);
      while (p.t.length && p.t[0] < s.t - WINDOW_S) { p.t.shift(); p.v.forEach((a) => a.shift()); }
      if (!p.dirty) { p.dirty = true; requestAnimationFrame(draw); }
    } else {
      box.querySelector('.text').textContent = (s.t != null ? s.t.toFixed(2) + ' s: ' : '') + s.text;
    }
  };
  p.es.onerror = () => box.classList.add('broken');
  box.querySelector('button').onclick = () => close(ref);
  open.set(ref, p);
  return p;
}

export function close(ref) {
  const p = open.get(ref);
  if (!p) return;
  p.es.close();
  if (p.u) p.u.destroy();
  p.box.remove();
  open.delete(ref);
}
