// The page in a real browser: Debian's chromium, headless, driven by playwright-core,
// against a real `cog node --example --http` process. It sees the modules, plots a
// stream, kills a module and watches it restart, and is refused a mismatched connection.
// Screenshots of each view go to build/web/screenshots (to docs/ with COG_UPDATE_DOCS=1).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { check, env, launch, shoot, shotsDir, sok, startNode, summary } from './harness.mjs';

const db = mkdtempSync(join(tmpdir(), 'cog-page-'));
const node = await startNode(['--example', '--db', db]);
const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith(node.url)) errors.push('fetched from outside: ' + r.url()); });
  page.on('requestfailed', (r) => { if (!r.url().includes('/api/stream')) errors.push('request failed: ' + r.url()); });
  await page.goto(node.url);
  // The result line of the last action, emptied before the next (so a wait sees the new one).
  const clearResult = () => page.evaluate(() => { const r = document.getElementById('result'); r.textContent = ''; r.className = ''; });

  await check('the page shows sok space: every module of the example network in the graph', async () => {
    await page.waitForFunction(() => window.cogPage && window.cogPage.graph.cy.nodes().length >= 5, null, { timeout: 10000 });
    const ids = await page.evaluate(() => window.cogPage.graph.cy.nodes().map((n) => n.id()));
    for (const m of ['example/sine', 'example/noise', 'example/smooth', 'example/sum', 'age', 'sub:example']) assert.ok(ids.includes(m), `${m} in ${ids}`);
    assert.match(await page.textContent('#summary'), /5 modules · 5 running/);
    const edges = await page.evaluate(() => window.cogPage.graph.cy.edges().length);
    assert.ok(edges >= 3, `${edges} connections drawn`);
    await shoot(page, 'page-graph.png');
  });

  await check('a click on a module opens its panel: ports, types, parameter memory', async () => {
    const at = await page.evaluate(() => {
      const n = window.cogPage.graph.cy.getElementById('example/sine');
      const box = document.getElementById('graph').getBoundingClientRect();
      const p = n.renderedPosition();
      return { x: box.left + p.x, y: box.top + p.y };
    });
    await page.mouse.click(at.x, at.y);
    await page.waitForSelector('#panel-name:text("example/sine")', { timeout: 5000 });
    const panel = await page.textContent('#panel');
    assert.match(panel, /STATE\.out/);
    assert.match(panel, /cog\.msg\.Vector\[2\]/);
    assert.match(panel, /parameter memory/);
  });

  await check('a port stream is plotted live', async () => {
    await page.click('button.plot-port[data-port="example/sine:STATE.out"]');
    await page.waitForFunction(() => Number(document.querySelector('.plot[data-port="example/sine:STATE.out"] .count')?.textContent) > 25,
      null, { timeout: 10000 });
    assert.ok(await page.$('.plot[data-port="example/sine:STATE.out"] canvas'), 'a uPlot canvas');
    await shoot(page, 'page-plot.png');
  });

  await check('a killed module restarts, and its panel shows the restart', async () => {
    await page.click('.lesion button[data-verb="kill"]:not([data-flag])');
    await page.waitForSelector('#result.ok:text("killed example/sine")', { timeout: 5000 });
    await page.waitForSelector('#panel-restarts:text("1")', { timeout: 10000 });
    await page.waitForSelector('#panel-state:text("running")', { timeout: 10000 });
    // The graph is read once a second: its label follows the panel.
    await page.waitForFunction(() => /↻1/.test(window.cogPage.graph.cy.getElementById('example/sine').data('label') || ''), null, { timeout: 5000 });
    await shoot(page, 'page-module.png');
  });

  await check('kill and hold keeps a module down until it is resumed', async () => {
    await page.click('.lesion button[data-verb="kill"][data-flag="--hold"]');
    await page.waitForSelector('#panel-state:text("held")', { timeout: 10000 });
    await page.waitForFunction(() => window.cogPage.graph.cy.getElementById('example/sine').hasClass('held'), null, { timeout: 5000 });
    await page.click('.lesion button[data-verb="resume"]');
    await page.waitForSelector('#panel-state:text("running")', { timeout: 10000 });
  });

  await check('a checkpoint is dumped from the page, restore is refused over running modules and done once they are gone', async () => {
    await clearResult();
    await page.click('#dump');
    await page.waitForSelector('#result.ok:text("checkpoint")', { timeout: 20000 });
    const id = (await page.textContent('#result')).match(/checkpoint (\d+)/)[1];
    // The node lists its checkpoints; a click on one picks it.
    await page.click(`#checkpoints tr[data-id="${id}"]`, { timeout: 10000 });
    assert.equal(await page.inputValue('#ckpt-id'), id);
    await clearResult();
    await page.click('#restore');
    await page.waitForSelector('#result.error:text("modules already running here")', { timeout: 20000 });
    for (const m of ['example/sine', 'example/noise', 'example/smooth', 'example/sum', 'age']) {
      const r = await sok(node.url, 'exit', m);
      assert.equal(r.status, 200, JSON.stringify(r.body));
    }
    await page.waitForFunction(() => document.getElementById('summary').textContent.startsWith('0 modules'), null, { timeout: 10000 });
    await clearResult();
    await page.click('#restore');
    await page.waitForSelector(`#result.ok:text("restored checkpoint ${id}")`, { timeout: 20000 });
    await page.waitForFunction(() => document.getElementById('summary').textContent.startsWith('5 modules · 5 running'), null, { timeout: 10000 });
  });

  await check('a connection of mismatched types is refused naming both, and nothing is connected', async () => {
    const before = await page.evaluate(() => window.cogPage.graph.cy.edges().length);
    await page.fill('#conn-src', 'example/sine:STATE.out');
    await page.fill('#conn-dst', 'age:CTL.adjust');
    await clearResult();
    await page.click('#connect');
    await page.waitForSelector('#result.error', { timeout: 5000 });
    const text = await page.textContent('#result');
    assert.match(text, /Vector\[2\]/);
    assert.match(text, /Vector\[1\]/);
    const ls = await (await fetch(node.url + 'api/ls')).json();
    assert.ok(!JSON.stringify(ls).includes('"dst":"age:CTL.adjust"'), 'no connection to age:CTL.adjust');
    assert.equal(await page.evaluate(() => window.cogPage.graph.cy.edges().length), before);
  });

  await check('the page loaded nothing from outside and threw nothing', async () => {
    assert.deepEqual(errors, []);
  });

  // The training controls on pamet's stand-in robot: a squeeze from the page reaches the
  // body's CTL.touch beside the lesson's trainer's, and comes out on its STATE.tactile.
  const lesson = join(env('COG_SOURCE_DIR'), 'tests', 'lessons', 'point-learn.textproto');
  const robot = await startNode(['--robot', '--body', 'kinematic', '--lesson', lesson, '--fast', '--time-scale', '2']);
  try {
    await check('a squeeze from the page reaches the stand-in body\'s touch', async () => {
      await page.goto(robot.url);
      await page.waitForSelector('#train [data-body="body"] button.squeeze', { timeout: 30000 });
      // The trainer playing its lesson shows its progress (it is still exploring: no touch of its own yet).
      await page.waitForSelector('#lesson:text("trainer")', { timeout: 30000 });
      await page.evaluate(() => window.cogPage.plot('body:STATE.tactile'));
      await page.click('#train [data-body="body"] button.squeeze');
      await page.waitForSelector('#result.ok:text("touching body")', { timeout: 5000 });
      // The pulse module is in sok space while it acts.
      await page.waitForFunction(() => window.cogPage.graph.cy.nodes().some((n) => n.id().startsWith('page/touch-')), null, { timeout: 5000 });
      const peak = await page.waitForFunction(() => {
        const p = document.querySelector('.plot[data-port="body:STATE.tactile"]');
        return p && p.dataset.peak && Number(p.dataset.peak) >= 1.0 ? Number(p.dataset.peak) : false;
      }, null, { timeout: 10000 });
      // The person's touch and the lesson's trainer's (its noise, under 0.01) add in the body.
      const v = await peak.jsonValue();
      assert.ok(v >= 1 && v <= 1.01, `peak ${v}`);
      await shoot(page, 'page-train.png');
      // The squeeze is on the learning timeline, with the lesson's phase.
      await page.waitForSelector('#timeline li[data-kind="person"]:text("touch 1,0,1,0,0,0")', { timeout: 5000 });
      await page.waitForSelector('#timeline li[data-kind="phase"]', { timeout: 5000 });
      await page.locator('#timeline-box').screenshot({ path: join(shotsDir(), 'page-timeline.png') });
      // And it is gone once the gesture is over.
      await page.waitForFunction(() => !window.cogPage.graph.cy.nodes().some((n) => n.id().startsWith('page/touch-')), null, { timeout: 10000 });
    });
    await check('a toy shown from the page comes out on the stand-in body\'s vision', async () => {
      await page.evaluate(() => window.cogPage.plot('body:STATE.visual'));
      await page.fill('#train [data-body="body"] input.features', '0,0.7,0,0');
      await page.click('#train [data-body="body"] button.show');
      await page.waitForSelector('#result.ok:text("showing body")', { timeout: 5000 });
      await page.waitForFunction(() => Number(document.querySelector('.plot[data-port="body:STATE.visual"]')?.dataset.peak) >= 0.7,
        null, { timeout: 10000 });
    });
    await check('a guiding hand from the page brings the stand-in\'s hand to a posture', async () => {
      await page.evaluate(() => window.cogPage.plot('body:STATE.hand'));
      const slider = async (joint, v) => page.$eval(`#train [data-body="body"] input.joint[data-joint="${joint}"]`,
        (e, x) => { e.value = x; e.dispatchEvent(new Event('input')); }, v);
      await slider(6, '0.25');
      await slider(7, '-0.25');
      await page.selectOption('#train [data-body="body"] select.group', 'hand');
      await page.click('#train [data-body="body"] button.guide-go');
      await page.waitForSelector('#result.ok:text("guiding body")', { timeout: 5000 });
      await page.waitForFunction(() => {
        const p = document.querySelector('.plot[data-port="body:STATE.hand"]');
        const v = p && p.dataset.last ? JSON.parse(p.dataset.last) : null;
        return v && Math.abs(v[0] - 0.25) < 0.08 && Math.abs(v[1] + 0.25) < 0.08;
      }, null, { timeout: 10000 });
      await shoot(page, 'page-guide.png');
    });
    await check('the robot is paused, given a new time scale and run again from the page', async () => {
      await page.waitForSelector('#clock-time[data-scale="2"][data-paused="false"]', { timeout: 5000 });
      await page.click('#clock-run');
      await page.waitForSelector('#clock-time[data-paused="true"]', { timeout: 5000 });
      // Paused: robot time stands still and the body's loop does not step (its stream stops).
      const hand = () => page.evaluate(() => Number(document.querySelector('.plot[data-port="body:STATE.hand"]').dataset.t));
      const t0 = (await (await fetch(robot.url + 'api/clock')).json()).robot_time_s, h0 = await hand();
      await page.waitForTimeout(600);
      const t1 = (await (await fetch(robot.url + 'api/clock')).json()).robot_time_s;
      assert.equal(t1, t0);
      assert.ok(await hand() <= t0 + 1e-9, 'no body step after the pause');
      assert.ok(h0 <= t0 + 1e-9);
      await page.fill('#clock-scale', '4');
      await page.dispatchEvent('#clock-scale', 'change');
      await page.waitForSelector('#clock-time[data-scale="4"]', { timeout: 5000 });
      await page.click('#clock-run');
      await page.waitForSelector('#clock-time[data-paused="false"]', { timeout: 5000 });
      await page.waitForFunction((t) => Number(document.querySelector('.plot[data-port="body:STATE.hand"]').dataset.t) > t + 1, t1, { timeout: 5000 });
      // A bad scale is refused with the node's line, and nothing changes.
      await page.fill('#clock-scale', '500');
      await page.dispatchEvent('#clock-scale', 'change');
      await page.waitForSelector('#result.error:text("(0, 100]")', { timeout: 5000 });
      assert.equal((await (await fetch(robot.url + 'api/clock')).json()).time_scale, 4);
    });
  } finally {
    robot.proc.kill('SIGTERM');
  }
} finally {
  await browser.close();
  node.proc.kill('SIGTERM');
  rmSync(db, { recursive: true, force: true });
}
summary();
