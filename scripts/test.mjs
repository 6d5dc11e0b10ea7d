#!/usr/bin/env node
// `npm test` (after scripts/setup.mjs): every suite in order, then one closing line
// `N passed, N failed` summed over all of them. Counts come from cargo's `test result:` lines
// and vitest's JSON reports; a check without its own test count (fmt, clippy, tsc, the build)
// counts as one test. Exits non-zero if anything failed.
//
//   node scripts/test.mjs [--only rust|lint|unit|e2e ...]   one or some parts (npm run test:rust, …)
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const resultsDir = path.join(root, 'test-results');
fs.mkdirSync(resultsDir, { recursive: true });
const manifest = ['--manifest-path', 'wasm/Cargo.toml'];
const npx = path.join(root, 'node_modules', '.bin');

const summary = [];
// Each failed test by name with its first message line, printed again in the summary: CI keeps
// only the last lines of a run, and the name is what a failure is fixed from.
const failures = [];
let passed = 0;
let failed = 0;

/** Runs a command, echoing its output live, and returns { code, output }. */
function run(cmd, args, env = {}) {
  console.log(`\n=== $ ${cmd} ${args.join(' ')}`);
  return new Promise((resolve) => {
    const child = spawn(cmd, args, { cwd: root, env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (d) => {
      output += d;
      process.stdout.write(d);
    });
    child.stderr.on('data', (d) => {
      output += d;
      process.stderr.write(d);
    });
    child.on('error', (e) => resolve({ code: 127, output: `${output}\n${e.message}` }));
    child.on('close', (code) => resolve({ code: code ?? 1, output }));
  });
}

function firstLine(text) {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: vitest's messages carry ANSI colours
  const plain = String(text ?? '').replace(/\x1b\[[0-9;]*m/g, '');
  return (
    plain
      .split('\n')
      .find((l) => l.trim() !== '')
      ?.trim()
      .slice(0, 300) ?? '(no message)'
  );
}

function record(name, p, f) {
  passed += p;
  failed += f;
  summary.push(`${f > 0 ? 'FAIL' : 'ok  '} ${name}: ${p} passed, ${f} failed`);
}

async function check(name, cmd, args) {
  const { code } = await run(cmd, args);
  record(name, code === 0 ? 1 : 0, code === 0 ? 0 : 1);
  return code === 0;
}

async function cargoTest() {
  const { code, output } = await run('cargo', ['test', '--release', '--workspace', '--no-fail-fast', ...manifest]);
  let p = 0;
  let f = 0;
  for (const m of output.matchAll(/test result: \w+\. (\d+) passed; (\d+) failed/g)) {
    p += Number(m[1]);
    f += Number(m[2]);
  }
  // A compile error prints no result line: count it as a failure, never as nothing.
  if (code !== 0 && f === 0) f = 1;
  record('cargo test', p, f);
}

async function vitest(name, config, jsonName) {
  const json = path.join(resultsDir, jsonName);
  fs.rmSync(json, { force: true });
  const { code } = await run(path.join(npx, 'vitest'), ['run', '--config', config, '--reporter=default', '--reporter=json', `--outputFile.json=${json}`]);
  let p = 0;
  let f = 0;
  try {
    const report = JSON.parse(fs.readFileSync(json, 'utf8'));
    p = report.numPassedTests ?? 0;
    f = (report.numFailedTests ?? 0) + (report.numRuntimeErrorTestSuites ?? 0);
    // A file that failed to load has no failed tests but is a failed suite.
    for (const suite of report.testResults ?? []) {
      const file = path.relative(root, suite.name ?? '');
      if (suite.status === 'failed' && (suite.assertionResults ?? []).length === 0) {
        f += 1;
        failures.push(`${file}: ${firstLine(suite.message)}`);
      }
      for (const test of suite.assertionResults ?? []) {
        if (test.status === 'failed') failures.push(`${file} › ${test.fullName}: ${firstLine(test.failureMessages?.[0])}`);
      }
    }
  } catch {
    // No report at all: vitest itself could not run.
  }
  if (code !== 0 && f === 0) f = 1;
  if (code === 0 && p === 0) f += 1; // a suite that ran no test is a failure, not a pass
  record(name, p, f);
}

const PARTS = ['rust', 'lint', 'unit', 'e2e'];
const only = process.argv.flatMap((a, i, all) => (all[i - 1] === '--only' ? a.split(',') : []));
for (const part of only) {
  if (!PARTS.includes(part)) {
    console.error(`unknown part "${part}" (parts: ${PARTS.join(', ')})`);
    process.exit(2);
  }
}
const want = (part) => only.length === 0 || only.includes(part);

const started = Date.now();
if (want('rust')) {
  await check('cargo fmt --check', 'cargo', ['fmt', '--all', '--check', ...manifest]);
  await check('cargo clippy', 'cargo', ['clippy', '--workspace', '--all-targets', ...manifest, '--', '-D', 'warnings']);
  // The replay kernel's build (the bindings without `evolve`, the kernel without `feet`).
  await check('cargo clippy (replay kernel)', 'cargo', ['clippy', '-p', 'sanwalk-wasm', '--no-default-features', '--lib', ...manifest, '--', '-D', 'warnings']);
  await cargoTest();
}
if (want('lint')) {
  await check('biome check (lint and format: web, tests, scripts)', path.join(npx, 'biome'), ['check', '--error-on-warnings', '.']);
  await check('tsc --noEmit (strict)', path.join(npx, 'tsc'), ['--noEmit', '-p', 'tsconfig.json']);
  // No import cycle among web/'s modules, and no copied block over web/ and wasm/ (duplication
  // above .jscpd.json's threshold fails; the kernel's logic lives once, in Rust).
  await check('madge --circular (web/)', path.join(npx, 'madge'), ['--circular', '--extensions', 'ts', '--ts-config', 'tsconfig.json', 'web/']);
  await check('jscpd (copy-paste: web/, wasm/)', path.join(npx, 'jscpd'), ['--config', '.jscpd.json', 'web', 'wasm']);
  // No function in web/ over 120 lines (a long closure hides its parts' jobs and state).
  await check('function length (web/, at most 120 lines)', process.execPath, ['scripts/function-length.mjs']);
}
if (want('unit')) await vitest('vitest unit', 'vitest.config.ts', 'unit.json');
if (want('e2e')) {
  const built = await check('vite build', path.join(npx, 'vite'), ['build', '--logLevel', 'warn']);
  if (built) await vitest('vitest e2e (Chromium and Firefox)', 'vitest.e2e.config.ts', 'e2e.json');
  else record('vitest e2e: not run, the build failed', 0, 1);
}

console.log('\n=== summary');
for (const line of summary) console.log(line);
for (const line of failures) console.log(`  failed: ${line}`);
console.log(`(${((Date.now() - started) / 1000).toFixed(0)} s)`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
