// Bundles the parts of three.js the report's hypothesis browser uses
// (reports/browser_assets/three-entry.js) into one minified classic script,
// node_modules/.coniectura/three-browser.js, that defines the global
// CONIECTURA_THREE. The report inlines it: no module loading from file: (which
// Chromium refuses), no network at view time. three.js is pinned in
// package.json, as is esbuild, so every machine makes the same bytes.
// scripts/node-tools.sh runs it after installing; run it by hand after
// changing the entry: node tools/node/three-bundle.mjs
import { build } from 'esbuild';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const entry = path.join(here, '../../reports/browser_assets/three-entry.js');
const outDir = path.join(here, 'node_modules/.coniectura');
const out = path.join(outDir, 'three-browser.js');
const three = JSON.parse(readFileSync(path.join(here, 'node_modules/three/package.json'), 'utf8'));
const copyright = (readFileSync(path.join(here, 'node_modules/three/LICENSE'), 'utf8')
    .match(/Copyright[^\n]*/) || ['Copyright three.js authors'])[0];

const result = await build({
    entryPoints: [entry],
    absWorkingDir: here,
    nodePaths: [path.join(here, 'node_modules')],
    bundle: true,
    minify: true,
    format: 'iife',
    globalName: 'CONIECTURA_THREE',
    target: 'es2020',
    legalComments: 'none',
    write: false,
    logLevel: 'error',
});
let code = result.outputFiles[0].text;
// Inlined into <script>: the text must not close the element.
if (/<\/script/i.test(code)) throw new Error('the bundle contains </script');
code = `/* three.js ${three.version} (https://threejs.org), MIT License, ${copyright}; ` +
       `bundled by tools/node/three-bundle.mjs */\n` + code;
mkdirSync(outDir, { recursive: true });
writeFileSync(out, code);
console.log(`three-bundle: ${path.relative(process.cwd(), out)} (${code.length} bytes, three ${three.version})`);
