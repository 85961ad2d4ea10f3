// Bundles the page (web/page) with esbuild into OUTDIR: node build.mjs NODE_MODULES OUTDIR.
// Everything it needs is bundled or copied: the node serves OUTDIR offline.
import { createRequire } from 'node:module';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const [nodeModules, outdir] = process.argv.slice(2);
if (!nodeModules || !outdir) {
  console.error('usage: node build.mjs NODE_MODULES OUTDIR');
  process.exit(2);
}
const require = createRequire(join(nodeModules, 'noop.js'));
const esbuild = require('esbuild');
const here = join(dirname(fileURLToPath(import.meta.url)), 'page');
mkdirSync(outdir, { recursive: true });
await esbuild.build({
  entryPoints: [join(here, 'main.js')],
  bundle: true,
  minify: true,
  sourcemap: false,
  format: 'iife',
  target: ['chrome100', 'firefox100'],
  nodePaths: [nodeModules],
  outfile: join(outdir, 'page.js'),
  logLevel: 'warning',
});
copyFileSync(join(here, 'index.html'), join(outdir, 'index.html'));
copyFileSync(join(here, 'style.css'), join(outdir, 'style.css'));
copyFileSync(join(nodeModules, 'uplot', 'dist', 'uPlot.min.css'), join(outdir, 'uPlot.min.css'));
