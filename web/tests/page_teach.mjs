// A person teaches the stand-in robot to point from the page alone (docs/page.md "Teach
// pointing"): a robot node with the lesson of settings tests/lessons/point-page.textproto
// (the learner's fast settings, no trainer rules: its trainer only says the phase), and
// this script as the person, in Debian's chromium. It reads what the page shows — the
// lesson's phase, the hand's posture plotted from body:STATE.hand, the pointing actor's
// AOUT.active once it exists — and acts only through the page's controls: the time scale
// (fast while the robot babbles alone, slower when the person must be quick), squeeze the
// hand when it is at the pointing posture (0.25, -0.25) rad, then tap finger_outer as the
// robot starts pointing and squeeze when it has stopped there (within POINTED). It passes when the trigger exists.
// Minutes of wall time: a slow test (ctest -L slow, make bench), not in make test.
// COG_TEACH_SCALE: the time scale while the robot explores alone (default 10),
// COG_TEACH_PERSON_SCALE: while the person squeezes at the posture (default 3),
// COG_TEACH_CUE_SCALE: while the person taps as the robot starts (default 1: a tap from the
// page takes two requests, and at x3 on a loaded machine it came a second of robot time late).
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { check, env, launch, shoot, startNode, summary } from './harness.mjs';

const FAST = Number(process.env.COG_TEACH_SCALE || 10), PERSON = Number(process.env.COG_TEACH_PERSON_SCALE || 3),
  CUE = Number(process.env.COG_TEACH_CUE_SCALE || 1);
// The posture the person rewards: within NEAR while teaching it, within POINTED of it when
// the robot points on its own (its goal is where it was squeezed, near but not at it).
const POSTURE = [0.25, -0.25], NEAR = 0.08, POINTED = 0.15, LIMIT_S = Number(process.env.COG_TEACH_LIMIT_S || 1200);
const lesson = join(env('COG_SOURCE_DIR'), 'tests', 'lessons', 'point-page.textproto');
const robot = await startNode(['--robot', '--body', 'kinematic', '--lesson', lesson, '--fast', '--time-scale', String(FAST)]);
const browser = await launch();
const t0 = Date.now();
const log = (what) => console.log(`[${((Date.now() - t0) / 1000).toFixed(0)} s] ${what}`);
const wall = () => (Date.now() - t0) / 1000;
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(robot.url);
  await page.waitForSelector('#train [data-body="body"] button.squeeze', { timeout: 30000 });
  await page.waitForSelector('#lesson:text("point-page")', { timeout: 30000 });
  await page.evaluate(() => window.cogPage.plot('body:STATE.hand'));
  await page.evaluate(() => window.cogPage.plot('body:STATE.tactile'));
  // What the person sees on the page.
  const look = () => page.evaluate(() => {
    const phase = (document.getElementById('lesson').textContent.match(/"phase_name":"([^"]*)"/) || [])[1] || '';
    const plotOf = (port) => document.querySelector(`.plot[data-port="${port}"]`);
    const h = plotOf('body:STATE.hand');
    const actor = [...document.querySelectorAll('.plot')].find((p) => p.dataset.port.endsWith(':AOUT.active'));
    return {
      phase, done: /"done":true|done:/.test(document.getElementById('lesson').textContent),
      hand: h && h.dataset.last ? JSON.parse(h.dataset.last) : null, t: h ? Number(h.dataset.t) : 0,
      actorT: actor && actor.dataset.t ? Number(actor.dataset.t) : null,
      actors: Number(document.querySelector('[data-count="actors"]')?.textContent || 0),
      triggers: Number(document.querySelector('[data-count="triggers"]')?.textContent || 0),
      scale: Number(document.getElementById('clock-time').dataset.scale),
    };
  });
  const setScale = async (k) => {
    await page.fill('#clock-scale', String(k));
    await page.dispatchEvent('#clock-scale', 'change');
    await page.waitForSelector(`#clock-time[data-scale="${k}"]`, { timeout: 5000 });
  };
  const near = (q, d = NEAR) => q && Math.abs(q[0] - POSTURE[0]) < d && Math.abs(q[1] - POSTURE[1]) < d;
  const squeeze = async (t) => {
    await page.click('#train [data-body="body"] button.squeeze');
    counts.squeezes++;
    log(`squeeze ${counts.squeezes} at robot time ${t.toFixed(1)} s (${JSON.stringify(counts)})`);
  };
  const counts = { squeezes: 0, taps: 0, onsets: 0 };

  await check('a person teaches pointing through the page: squeezes, then taps and squeezes, until the trigger exists', async () => {
    let nearSince = null, lastSqueeze = -1e9, lastActorT = null, actorOn = false, watching = false, lastPhase = '';
    for (;;) {
      assert.ok(wall() < LIMIT_S, `not taught within ${LIMIT_S} s of wall time (${JSON.stringify(counts)})`);
      const s = await look();
      if (s.phase !== lastPhase) { log(`phase ${s.phase} at robot time ${s.t.toFixed(0)} s`); lastPhase = s.phase; }
      if (s.triggers >= 1) break;
      if (s.phase === 'explore' || s.phase === 'controllers') {  // the robot babbles alone: let it run fast
        if (s.scale !== FAST) await setScale(FAST);
        await page.waitForTimeout(500);
        continue;
      }
      const k = s.phase === 'cue' ? CUE : PERSON;
      if (s.scale !== k) await setScale(k);
      if (s.phase === 'cue' && !watching) {  // the robot points now: watch it start (its actor's AOUT.active)
        const reg = await (await fetch(robot.url + 'api/registry')).json();
        if (reg.actors.length) {
          await page.evaluate((a) => window.cogPage.plot(a + ':AOUT.active'), reg.actors[0].name);
          watching = true;
          log(`watching ${reg.actors[0].name}`);
        }
      }
      // The actor's stream: messages while it is active; a new one after silence is an onset.
      if (s.actorT != null && s.actorT !== lastActorT) {
        if (!actorOn) {
          actorOn = true;
          counts.onsets++;
          await page.click('#train [data-body="body"] button.tap');  // finger_outer, the default channel
          counts.taps++;
          const late = (await (await fetch(robot.url + 'api/clock')).json()).robot_time_s - s.actorT;
          log(`onset ${counts.onsets} at robot time ${s.actorT.toFixed(1)} s: tapped, ${late.toFixed(2)} s after it`);
        }
        lastActorT = s.actorT;
      } else if (actorOn && s.t - lastActorT > 0.3) {  // it stopped: if it pointed, squeeze
        actorOn = false;
        log(`the action ended at ${lastActorT.toFixed(1)} s, the hand at ${s.hand.map((x) => x.toFixed(3))}`);
        if (near(s.hand, POINTED) && s.t - lastSqueeze > 3.0) {
          await squeeze(s.t);
          lastSqueeze = s.t;
        }
      }
      if (near(s.hand)) nearSince ??= s.t; else nearSince = null;
      if (s.phase === 'squeeze' && nearSince != null && s.t - nearSince >= 0.5 && s.t - lastSqueeze > 3.0) {
        await squeeze(s.t);
        lastSqueeze = s.t;
      }
      await page.waitForTimeout(15);
    }
    log(`taught: ${JSON.stringify(counts)}`);
    const reg = await (await fetch(robot.url + 'api/registry')).json();
    assert.equal(reg.actors.length >= 1, true, JSON.stringify(reg.actors));
    assert.ok(reg.triggers.length >= 1);
    assert.equal(reg.triggers[0].actor, reg.actors[0].name, 'the trigger starts the pointing actor');
    assert.deepEqual(errors, []);
    await shoot(page, 'page-taught.png');
  });
} finally {
  await browser.close();
  robot.proc.kill('SIGTERM');
}
summary();
