// Builds the replay page template: bundles src/main.js with three.js (esbuild) and inlines the
// bundle into src/page.html, so the page `trispace view` fills works offline from disk.
//   node build.mjs OUT.html [NODE_MODULES_DIR]
// NODE_MODULES_DIR (default: viewer/node_modules) is where `npm ci` put the packages; the build
// runs it in the build tree, so the source tree stays clean.
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const [out, nodeModules = join(here, "node_modules")] = process.argv.slice(2);
if (!out) {
  console.error("usage: node build.mjs OUT.html [NODE_MODULES_DIR]");
  process.exit(2);
}
const { build } = createRequire(join(resolve(nodeModules), "..", "package.json"))("esbuild");

const result = await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  minify: true,
  format: "iife",
  target: "es2020",
  nodePaths: [nodeModules],
  legalComments: "eof", // three.js's MIT notice stays in the page
  write: false,
  logLevel: "warning",
});
// Inside <script>, "</script" would end the element; "<\/script" means the same to JavaScript.
const script = result.outputFiles[0].text.replace(/<\/script/gi, "<\\/script");
const marker = "__TRISPACE_REPLAY_DATA__";
if (script.includes(marker)) throw new Error(`the bundle contains ${marker}; trispace view would fill it`);
const page = readFileSync(join(here, "src", "page.html"), "utf8");
const slot = "<!--TRISPACE_SCRIPT-->";
if (!page.includes(slot)) throw new Error(`src/page.html has no ${slot}`);
writeFileSync(out, page.split(slot).join(`<script>${script}</script>`));
console.log(`viewer: wrote ${out} (${(script.length / 1024).toFixed(0)} kB of script)`);
