// Bundles the studio page into static files: node build.mjs OUT_DIR.
// esbuild resolves three.js and its addons from node_modules (package-lock.json pins them) into
// OUT_DIR/assets/studio-HASH.js and .css; index.html is written last, naming them, so a half-done
// build never serves a page whose assets are missing. No network is touched.
import * as esbuild from 'esbuild';
import fs from 'node:fs';
import path from 'node:path';

const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT_DIR');
  process.exit(2);
}
const here = path.dirname(new URL(import.meta.url).pathname);
fs.rmSync(path.join(out, 'assets'), { recursive: true, force: true });
fs.mkdirSync(path.join(out, 'assets'), { recursive: true });

const result = await esbuild.build({
  entryPoints: [path.join(here, 'src/main.js'), path.join(here, 'src/style.css')],
  bundle: true,
  minify: true,
  sourcemap: 'linked',
  format: 'esm',
  target: ['es2022'],
  outdir: path.join(out, 'assets'),
  entryNames: 'studio-[name]-[hash]',
  legalComments: 'linked',
  metafile: true,
  logLevel: 'warning',
});

const names = { js: '', css: '' };
for (const [file, info] of Object.entries(result.metafile.outputs)) {
  if (!info.entryPoint) continue;
  const base = path.basename(file);
  if (base.endsWith('.js')) names.js = base;
  if (base.endsWith('.css')) names.css = base;
}
if (!names.js || !names.css) {
  console.error('build.mjs: esbuild produced no bundle');
  process.exit(1);
}
const html = fs
  .readFileSync(path.join(here, 'src/index.html'), 'utf8')
  .replace('%SCRIPT%', `assets/${names.js}`)
  .replace('%STYLE%', `assets/${names.css}`);
const tmp = path.join(out, 'index.html.tmp');
fs.writeFileSync(tmp, html);
fs.renameSync(tmp, path.join(out, 'index.html'));
console.log(`studio page: ${path.join(out, 'index.html')} (${names.js}, ${names.css})`);
