#!/usr/bin/env node
// `npm run test:soak` (not in CI): builds once, then runs the whole e2e suite N times in a row
// (default 10, `--runs N`) and reports how many runs passed with no failed test. A suite that
// needs no retry passes N of N.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const bin = path.join(root, 'node_modules', '.bin');
const at = process.argv.indexOf('--runs');
const runs = at > 0 ? Number(process.argv[at + 1]) : 10;
if (!Number.isInteger(runs) || runs < 1) {
  console.error('--runs takes a whole number >= 1');
  process.exit(2);
}
const resultsDir = path.join(root, 'test-results', 'soak');
fs.mkdirSync(resultsDir, { recursive: true });

function run(cmd, args) {
  return new Promise((resolve) => {
    const child = spawn(cmd, args, { cwd: root, stdio: 'inherit' });
    child.on('error', () => resolve(127));
    child.on('close', (code) => resolve(code ?? 1));
  });
}

if ((await run(path.join(bin, 'vite'), ['build', '--logLevel', 'warn'])) !== 0) {
  console.error('[soak] the build failed');
  process.exit(1);
}
const lines = [];
let good = 0;
for (let i = 1; i <= runs; i++) {
  const json = path.join(resultsDir, `run-${i}.json`);
  fs.rmSync(json, { force: true });
  const t0 = Date.now();
  console.log(`\n[soak] run ${i} of ${runs}`);
  const code = await run(path.join(bin, 'vitest'), ['run', '--config', 'vitest.e2e.config.ts', '--reporter=dot', '--reporter=json', `--outputFile.json=${json}`]);
  let passed = 0;
  let failed = 0;
  const names = [];
  try {
    const report = JSON.parse(fs.readFileSync(json, 'utf8'));
    passed = report.numPassedTests ?? 0;
    failed = report.numFailedTests ?? 0;
    for (const suite of report.testResults ?? []) {
      for (const t of suite.assertionResults ?? []) if (t.status === 'failed') names.push(t.fullName ?? t.title);
    }
  } catch {
    failed = Math.max(failed, 1);
  }
  const ok = code === 0 && failed === 0 && passed > 0;
  if (ok) good++;
  const line = `run ${i}: ${ok ? 'pass' : 'FAIL'}, ${passed} passed, ${failed} failed, ${((Date.now() - t0) / 1000).toFixed(0)} s${names.length ? ` (${names.join('; ')})` : ''}`;
  lines.push(line);
  console.log(`[soak] ${line}`);
}
console.log('\n[soak] summary');
for (const line of lines) console.log(`[soak] ${line}`);
console.log(`[soak] ${good}/${runs} runs passed`);
process.exit(good === runs ? 0 : 1);
