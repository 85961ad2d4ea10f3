// Training from the page: the person's touch, what they show and their guiding hand reach
// a body's CTL.touch (six tactile channels), CTL.show (four features) and CTL.guide (eight
// joint targets, eight weights) as the trainer's do — a `pulse`
// module spawned for the gesture and connected to the port, removed when it is over.
import { act, say } from './main.js';
import { lastRobotTime } from './clock.js';
import { note } from './timeline.js';

export const JOINTS = ['ShA', 'ShB', 'ShC', 'El', 'WrA', 'WrB', 'Paddle', 'Thumb'];  // CTL.guide's order (STATE.arm, STATE.hand)
const GROUPS = { hand: [6, 7], arm: [0, 1, 2, 3, 4, 5], all: [0, 1, 2, 3, 4, 5, 6, 7] };
export const CHANNELS = ['thumb_inner', 'thumb_outer', 'finger_inner', 'finger_outer', 'paddle_inner', 'paddle_outer'];
let shown = '', serial = 0;

const hasIn = (m, port, width) => m.ports.some((p) => p.direction === 'in' && p.name === port && p.type.endsWith(`Vector[${width}]`));

// The gesture: values on `body`:`port` for `seconds`, then zeros; the pulse exits after.
export async function gesture(body, port, values, seconds) {
  const what = { 'CTL.touch': 'touch', 'CTL.show': 'show', 'CTL.guide': 'guide' }[port];
  const name = `page/${what}-${Date.now().toString(36)}-${serial++}`;
  if (!(await act('spawn', 'pulse', name, 'values=' + values.join(','), 'for_s=' + seconds))) return false;
  if (!(await act('connect', `${name}:STATE.out`, `${body}:${port}`))) {
    await act('exit', name);
    return false;
  }
  say(`${{ touch: 'touching', show: 'showing', guide: 'guiding' }[what]} ${body} for ${seconds} s`, true);
  note(lastRobotTime(), 'person', `${what} ${values.join(',')}`);
  setTimeout(() => act('exit', name), (seconds + 1) * 1000);
  return true;
}

export function renderTrain(box, modules) {
  const bodies = modules.filter((m) => hasIn(m, 'CTL.touch', 6));
  const key = bodies.map((m) => m.name + hasIn(m, 'CTL.show', 4) + hasIn(m, 'CTL.guide', 16)).join('|');
  if (key === shown) return;
  shown = key;
  if (!bodies.length) {
    box.innerHTML = '<p class="hint">No body with CTL.touch here (the stand-in body has it: <code>cog node --robot --body kinematic</code>).</p>';
    return;
  }
  box.innerHTML = bodies.map((m) => `<div class="row" data-body="${m.name}"><b>${m.name}</b>
      <button class="squeeze" title="channels thumb_inner and finger_inner at 1.0 for 0.5 s: a reward">squeeze the hand</button>
      <select class="channel">${CHANNELS.map((c, i) => `<option value="${i}"${i === 3 ? ' selected' : ''}>${c}</option>`).join('')}</select>
      <button class="tap" title="one channel at 0.6 for 0.3 s: a cue">tap</button>
      ${hasIn(m, 'CTL.show', 4) ? '<br>show features <input class="features" value="1,0,0,1" size="10"> <button class="show">show a toy</button>' : ''}
      ${hasIn(m, 'CTL.guide', 16) ? `<div class="guide">${JOINTS.map((j, i) => `<label title="${j} target (rad)">${j}
        <input type="range" class="joint" data-joint="${i}" min="-1.2" max="1.2" step="0.05" value="0"><output>0</output></label>`).join('')}
        <select class="group"><option value="hand">the hand</option><option value="arm">the arm</option><option value="all">all joints</option></select>
        <button class="guide-go" title="a guiding hand pulls the chosen joints to the sliders' targets for 3 s">guide</button></div>` : ''}</div>`).join('');
  for (const row of box.querySelectorAll('[data-body]')) {
    const body = row.dataset.body;
    row.querySelector('.squeeze').onclick = () => gesture(body, 'CTL.touch', [1, 0, 1, 0, 0, 0], 0.5);
    row.querySelector('.tap').onclick = () => {
      const v = [0, 0, 0, 0, 0, 0];
      v[Number(row.querySelector('.channel').value)] = 0.6;
      gesture(body, 'CTL.touch', v, 0.3);
    };
    for (const r of row.querySelectorAll('input.joint')) r.oninput = () => { r.nextElementSibling.textContent = r.value; };
    const go = row.querySelector('.guide-go');
    if (go) go.onclick = () => {
      const targets = [...row.querySelectorAll('input.joint')].map((r) => Number(r.value));
      const weights = JOINTS.map((_, i) => (GROUPS[row.querySelector('.group').value].includes(i) ? 1 : 0));
      gesture(body, 'CTL.guide', [...targets, ...weights], 3.0);
    };
    const show = row.querySelector('.show');
    if (show) show.onclick = () => gesture(body, 'CTL.show', row.querySelector('.features').value.split(',').map(Number), 1.0);
  }
}
