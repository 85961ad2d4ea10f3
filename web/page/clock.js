// Run control: the node's robot time, its time scale and pause (GET /api/clock; changes are
// the words `cog sok clock --scale K`, `--pause`, `--run`).
import { get } from './api.js';
import { act } from './main.js';

const $ = (id) => document.getElementById(id);
let paused = false, robotNow = NaN;

/// The robot time of the last reading (s).
export const lastRobotTime = () => robotNow;

export async function refreshClock() {
  try {
    const c = await get('/api/clock');
    paused = c.paused;
    robotNow = c.robot_time_s;
    $('clock-time').textContent = `robot time ${c.robot_time_s.toFixed(1)} s${c.paused ? ' (paused)' : ''}`;
    $('clock-time').dataset.scale = c.time_scale;
    $('clock-time').dataset.paused = c.paused;
    $('clock-run').textContent = c.paused ? 'run' : 'pause';
    if (document.activeElement !== $('clock-scale')) $('clock-scale').value = c.time_scale;
  } catch (e) {
    $('clock-time').textContent = 'robot time: ' + e.message;
  }
}

async function change(...words) {
  if (await act('clock', ...words)) await refreshClock();
}

export function setupClock() {
  $('clock-run').onclick = () => change(paused ? '--run' : '--pause');
  $('clock-scale').onchange = (e) => change('--scale', String(e.target.value));
}
