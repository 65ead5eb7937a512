// main.js preloads the lesson page's modules from the list in lesson_modules.js: the list
// must be exactly lesson_page.js's import graph, or a module is fetched late (or for nothing).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { LESSON_MODULES, LESSON_INDEX } from '../../public/js/lessons/lesson_modules.js';

const site = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../public');

function importGraph(file, seen = new Set()) {
  if (seen.has(file)) return seen;
  seen.add(file);
  if (file.includes(`${path.sep}vendor${path.sep}`)) return seen;  // the bundle imports nothing of ours
  for (const m of fs.readFileSync(file, 'utf8').matchAll(/^\s*(?:import|export)\s[^'"]*?from\s+'([^']+)'/gm))
    importGraph(path.resolve(path.dirname(file), m[1]), seen);
  return seen;
}

test('the preloaded lesson modules are the lesson page\'s import graph', () => {
  const graph = [...importGraph(path.join(site, 'js/lessons/lesson_page.js'))].map((f) => path.relative(site, f).split(path.sep).join('/'));
  assert.deepEqual([...LESSON_MODULES].sort(), graph.sort());
  assert.ok(fs.existsSync(path.join(site, '..', LESSON_INDEX)), 'the index the catalogue reads first');
});
