// What the page's browser tests share: a real `cog node … --http` process, Debian's chromium
// through playwright-core, named checks, screenshots.
// Environment (set by ctest): COG_BIN, CHROMIUM, NODE_MODULES, COG_DOCS, COG_SOURCE_DIR.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';

export const env = (k) => { if (!process.env[k]) throw new Error(`${k} is not set (run through ctest)`); return process.env[k]; };
const require = createRequire(join(env('NODE_MODULES'), 'noop.js'));
const { chromium } = require('playwright-core');

export const launch = () => chromium.launch({ executablePath: env('CHROMIUM'), headless: true, args: ['--no-sandbox'] });

// Screenshots go to build/web/screenshots, or docs/ with COG_UPDATE_DOCS=1.
const shots = process.env.COG_UPDATE_DOCS === '1' ? env('COG_DOCS') : join(process.cwd(), 'web', 'screenshots');
mkdirSync(shots, { recursive: true });
export const shotsDir = () => shots;
// A screenshot after two frames: the graph's canvas is drawn on the next animation frame.
export async function shoot(page, name) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: join(shots, name) });
}

// Starts a node and resolves to { proc, url, out() } once it prints where its page is.
export function startNode(args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(env('COG_BIN'), ['node', '--insecure', '--listen', '127.0.0.1:0', '--http', '127.0.0.1:0', ...args],
      { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error('the node did not start:\n' + out)), 20000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/page on (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve({ proc, url: m[1], out: () => out }); }
    });
    proc.stderr.on('data', (d) => { out += d; });
    proc.on('exit', (code) => reject(new Error(`the node exited (${code}):\n${out}`)));
  });
}

// Named checks: each runs, says ok or FAIL with its time; summary() ends the process.
let failed = 0, passed = 0;
export async function check(name, f) {
  const t0 = Date.now();
  try {
    await f();
    passed++;
    console.log(`ok   ${name} (${Date.now() - t0} ms)`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${name}: ${e.stack || e}`);
  }
}
export function summary() {
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

// `cog sok ARGS` through the node's API, as the page sends it.
export async function sok(url, ...args) {
  const r = await fetch(url + 'api/sok', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ args }) });
  return { status: r.status, body: await r.json() };
}
