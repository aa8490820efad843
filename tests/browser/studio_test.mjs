// The studio in a real browser: Debian's chromium driven by playwright-core (no browser is
// downloaded). Starts `generate serve` on a free port, then: types a description and waits for
// the scene, clicks an object and checks the selection panel shows it, runs "put a vase on the
// table" and waits for a vase node in the page's scene graph, undoes it, and checks that a
// screenshot of the view is not blank. Screenshots go to --out for people to look at.
//
// node tests/browser/studio_test.mjs --generate build/bin/generate --modules DIR/node_modules
//     [--kb KB] [--out DIR] [--chromium /usr/bin/chromium]
// Exit codes: 0 passed; 1 failed; 77 skipped (no chromium, no KB).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith('--') ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []),
);
const chromiumPath = args.chromium || '/usr/bin/chromium';
const out = args.out || fs.mkdtempSync(path.join(os.tmpdir(), 'studio-shots-'));
const started = Date.now();
const elapsed = () => `${((Date.now() - started) / 1000).toFixed(1)} s`;
const log = (m) => console.log(`[${elapsed()}] ${m}`);

if (!fs.existsSync(chromiumPath)) {
  console.log(`SKIPPED: no chromium at ${chromiumPath} (scripts/setup.sh installs Debian's)`);
  process.exit(77);
}
if (args.kb && !fs.existsSync(args.kb)) {
  console.log(`SKIPPED: no KB at ${args.kb} (build/bin/kbuild models; build/bin/kbuild build)`);
  process.exit(77);
}
const require = createRequire(path.join(path.resolve(args.modules), 'x.js'));
const { chromium } = require('playwright-core');
fs.mkdirSync(out, { recursive: true });

// --- The server ----------------------------------------------------------------------------
const scenes = fs.mkdtempSync(path.join(os.tmpdir(), 'studio-scenes-'));
const serveArgs = ['serve', '--port', '0', '--scenes', scenes, '-q'];
if (args.kb) serveArgs.push('--kb', args.kb);
const server = spawn(args.generate, serveArgs, { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve, reject) => {
  let text = '';
  server.stdout.on('data', (d) => {
    text += d;
    const m = text.match(/studio: (http:\/\/\S+)/);
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error(`generate serve exited with ${code}`)));
  setTimeout(() => reject(new Error('generate serve did not start in 120 s')), 120000);
});
log(`server at ${url}`);

let browser;
let failed = false;
const check = (ok, what) => {
  if (!ok) throw new Error(`check failed: ${what}`);
  log(`ok: ${what}`);
};

try {
  browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    chromiumSandbox: false,
    args: ['--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('request', (r) => { if (!r.url().startsWith(url) && !r.url().startsWith('blob:') && !r.url().startsWith('data:')) problems.push(`request off the server: ${r.url()}`); });

  await page.goto(url);
  await page.waitForFunction(() => window.studio && window.studio.ready, null, { timeout: 60000 });
  log('page loaded');

  // Describe, and wait for the scene.
  await page.fill('#text', 'There is a living room with a sofa, a coffee table and a lamp.');
  await page.fill('#samples', '2');
  await page.click('#generate');
  await page.waitForFunction(() => window.studio.objectIds().length > 0 && window.studio.idle(), null, { timeout: 180000 });
  const ids = await page.evaluate(() => window.studio.objectIds());
  check(ids.length >= 3, `the scene shows ${ids.length} objects (${ids.join(', ')})`);
  check((await page.locator('.sample').count()) === 2, 'two samples side by side');
  await page.waitForTimeout(800);
  await page.screenshot({ path: path.join(out, 'studio-1-generated.png') });

  // Click an object: the panel shows it.
  let clicked = null;
  for (const id of ids) {
    const p = await page.evaluate((i) => window.studio.screenPointOf(i), id);
    if (!p) continue;
    await page.mouse.click(p.x, p.y);
    clicked = id;
    break;
  }
  check(clicked !== null, `an object to click (${clicked})`);
  await page.waitForFunction(() => !document.getElementById('selection-panel').hidden, null, { timeout: 10000 });
  const shown = await page.textContent('#sel-id');
  check(shown === clicked, `the selection panel shows ${shown}`);
  const category = await page.textContent('#sel-category');
  check(category.length > 0, `with its category (${category})`);
  await page.waitForFunction(() => window.studio.idle(), null, { timeout: 30000 });
  await page.screenshot({ path: path.join(out, 'studio-2-selected.png') });

  // An edit: a vase node appears in the page's scene graph.
  await page.fill('#command', 'put a vase on the table');
  await page.press('#command', 'Enter');
  await page.waitForFunction(() => window.studio.objectIds().some((id) => id.startsWith('vase')) && window.studio.idle(), null, { timeout: 120000 });
  const vase = await page.evaluate(() => {
    const id = window.studio.objectIds().find((i) => i.startsWith('vase'));
    let node = null;
    window.studio.scene.traverse((n) => { if (n.userData.name === id) node = n; });
    return node ? { id, parent: node.parent.userData.name } : null;
  });
  check(vase !== null, `a vase node in the scene graph (${vase && vase.id}, under ${vase && vase.parent})`);
  const answer = await page.textContent('#answers li:last-child');
  check(/vase/.test(answer), `the answer says what was done: ${answer.replace(/\s+/g, ' ').slice(0, 120)}`);
  await page.waitForTimeout(500);
  await page.screenshot({ path: path.join(out, 'studio-3-after-edit.png') });

  // Undo (the shortcut, from the canvas): the vase goes.
  await page.click('#canvas', { position: { x: 5, y: 5 } }).catch(() => {});
  await page.focus('#canvas');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => !window.studio.objectIds().some((id) => id.startsWith('vase')) && window.studio.idle(), null, { timeout: 60000 });
  check(true, 'undo removed the vase');

  // The view is not blank: the screenshot's pixels vary.
  const shot = await page.locator('#canvas').screenshot({ path: path.join(out, 'studio-4-after-undo.png') });
  const stats = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let sum = 0, sum2 = 0, n = 0;
    for (let i = 0; i < d.length; i += 4 * 7) {
      const l = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      sum += l; sum2 += l * l; n++;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    const mean = sum / n;
    return { colours: colours.size, sd: Math.sqrt(sum2 / n - mean * mean) };
  }, shot.toString('base64'));
  check(stats.colours > 50 && stats.sd > 8, `the screenshot is not blank (${stats.colours} colours, luminance sd ${stats.sd.toFixed(1)})`);
  check(problems.length === 0, `no page errors or outside requests${problems.length ? ': ' + problems.join('; ') : ''}`);
  log(`PASSED; screenshots in ${out}`);
} catch (e) {
  failed = true;
  console.error(`FAILED at ${elapsed()}: ${e.message}`);
} finally {
  if (browser) await browser.close();
  const exited = new Promise((resolve) => server.once('exit', resolve));
  server.kill('SIGTERM');
  await Promise.race([exited, new Promise((resolve) => setTimeout(resolve, 10000))]);
  fs.rmSync(scenes, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
