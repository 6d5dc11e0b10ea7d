#!/usr/bin/env node
// Installs whatever is missing for building, serving and testing sanwalk, then builds the wasm
// kernel if wasm/pkg is missing or older than its sources. Idempotent: fast when all is there.
// Uses Node built-ins only, because it runs before `npm install`.
//
//   node scripts/setup.mjs          what `npm start` / `npm run build` need
//   node scripts/setup.mjs --test   also Chromium for the e2e tests
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const forTests = process.argv.includes('--test');
const WASM_BINDGEN_VERSION = '0.2.130';
const WASM_PACK_VERSION = '0.15.1';
const CHROMIUM = '/usr/bin/chromium';

// cargo installs into ~/.cargo/bin; a fresh shell may not have it on PATH yet.
const cargoBin = path.join(process.env.CARGO_HOME ?? path.join(process.env.HOME ?? '/root', '.cargo'), 'bin');
if (!(process.env.PATH ?? '').split(path.delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${path.delimiter}${process.env.PATH ?? ''}`;
}

const started = Date.now();
function log(message) {
  console.log(`[setup] ${message}`);
}

/** Runs a command with inherited output (so long steps show their own progress). */
function run(cmd, args, options = {}) {
  log(`$ ${cmd} ${args.join(' ')}`);
  const t0 = Date.now();
  const result = spawnSync(cmd, args, { cwd: root, stdio: 'inherit', ...options });
  if (result.error) throw new Error(`${cmd}: ${result.error.message}`);
  if (result.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${result.status}`);
  log(`  done in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

/** Output of a command, or null if it cannot run. */
function capture(cmd, args) {
  const result = spawnSync(cmd, args, { cwd: root, encoding: 'utf8' });
  if (result.error || result.status !== 0) return null;
  return `${result.stdout}${result.stderr}`.trim();
}

function mtime(file) {
  try {
    return fs.statSync(file).mtimeMs;
  } catch {
    return 0;
  }
}

/** Newest modification time of any file under dir, skipping build outputs. */
function newestUnder(dir, skip) {
  let newest = 0;
  let entries;
  try {
    entries = fs.readdirSync(dir, { withFileTypes: true });
  } catch {
    return 0;
  }
  for (const entry of entries) {
    const full = path.join(dir, entry.name);
    if (skip.has(full)) continue;
    if (entry.isDirectory()) newest = Math.max(newest, newestUnder(full, skip));
    else newest = Math.max(newest, mtime(full));
  }
  return newest;
}

function ensureNodeModules() {
  // npm writes node_modules/.package-lock.json on every install; older than our manifests = stale.
  const marker = path.join(root, 'node_modules', '.package-lock.json');
  const manifests = Math.max(mtime(path.join(root, 'package.json')), mtime(path.join(root, 'package-lock.json')));
  if (mtime(marker) >= manifests && fs.existsSync(path.join(root, 'node_modules', 'vite'))) {
    log('node_modules: up to date');
    return;
  }
  log('node_modules: missing or stale, installing');
  run('npm', ['install', '--no-audit', '--no-fund']);
}

function ensureRustTarget() {
  const installed = capture('rustup', ['target', 'list', '--installed']);
  if (installed === null) throw new Error('rustup not found: install Rust from the rustup toolchain first');
  if (installed.split('\n').includes('wasm32-unknown-unknown')) {
    log('rust target wasm32-unknown-unknown: installed');
    return;
  }
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
}

function ensureRustComponents() {
  for (const [component, probe] of [
    ['rustfmt', ['fmt', '--version']],
    ['clippy', ['clippy', '--version']],
  ]) {
    if (capture('cargo', probe) !== null) continue;
    run('rustup', ['component', 'add', component]);
  }
}

function ensureCargoTool(tool, version, installArgs) {
  const found = capture(tool, ['--version']);
  if (found !== null && found.split(/\s+/).includes(version)) {
    log(`${tool} ${version}: installed`);
    return;
  }
  log(`${tool}: ${found ?? 'missing'}; installing ${version} (compiles from source, several minutes)`);
  run('cargo', ['install', ...installArgs]);
}

function ensureChromium() {
  if (fs.existsSync(CHROMIUM)) {
    log(`chromium: ${CHROMIUM}`);
    return;
  }
  log('chromium: missing, installing from Debian');
  run('apt-get', ['update']);
  run('apt-get', ['install', '-y', 'chromium'], { env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
}

function ensureKernel() {
  const wasmDir = path.join(root, 'wasm');
  const pkgDir = path.join(wasmDir, 'pkg');
  if (!fs.existsSync(path.join(wasmDir, 'bindings', 'Cargo.toml'))) {
    throw new Error('wasm/bindings/Cargo.toml not found: the kernel crate is missing');
  }
  const built = fs.existsSync(pkgDir)
    ? Math.min(...['sanwalk_wasm.js', 'sanwalk_wasm_bg.wasm'].map((f) => mtime(path.join(pkgDir, f))))
    : 0;
  const sources = newestUnder(wasmDir, new Set([pkgDir, path.join(wasmDir, 'target')]));
  if (built > 0 && built >= sources) {
    log('kernel wasm/pkg: up to date');
    return;
  }
  log(built === 0 ? 'kernel wasm/pkg: missing, building' : 'kernel wasm/pkg: older than wasm/ sources, rebuilding');
  run('wasm-pack', ['build', 'wasm/bindings', '--target', 'web', '--mode', 'no-install', '--release', '--out-dir', '../pkg']);
}

try {
  ensureNodeModules();
  ensureRustTarget();
  if (forTests) ensureRustComponents();
  // wasm-bindgen-cli fails to install with --locked here, so it is installed without.
  ensureCargoTool('wasm-bindgen', WASM_BINDGEN_VERSION, ['wasm-bindgen-cli', '--version', WASM_BINDGEN_VERSION]);
  ensureCargoTool('wasm-pack', WASM_PACK_VERSION, ['wasm-pack', '--version', WASM_PACK_VERSION, '--locked']);
  if (forTests) ensureChromium();
  ensureKernel();
  log(`ready in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (error) {
  console.error(`[setup] FAILED: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
}
