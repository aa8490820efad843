// The Khronos glTF validator (npm gltf-validator) on a GLB: prints the counts and every error
// and warning, exits 1 when there is any error or warning, 77 when the file is missing.
// node tests/browser/validate_glb.mjs FILE.glb --modules DIR/node_modules
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const file = process.argv[2];
const modules = process.argv[process.argv.indexOf('--modules') + 1];
if (!file || !fs.existsSync(file)) {
  console.log(`SKIPPED: no GLB at ${file}`);
  process.exit(77);
}
const require = createRequire(path.join(path.resolve(modules), 'x.js'));
const validator = require('gltf-validator');
const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { maxIssues: 500 });
const i = report.issues;
console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
for (const m of i.messages.filter((m) => m.severity <= 1)) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
const info = report.info || {};
console.log(`  ${info.totalVertexCount ?? '?'} vertices, ${info.drawCallCount ?? '?'} draw calls, ${info.hasTextures ? 'textured' : 'untextured'}`);
process.exit(i.numErrors === 0 && i.numWarnings === 0 ? 0 : 1);
