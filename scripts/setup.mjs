#!/usr/bin/env node
// Installs only what is missing for building, serving and testing sanwalk, then builds the wasm
// kernel if wasm/pkg or wasm/pkg-replay is missing or older than its sources. Idempotent: fast when all is there.
// Deterministic: npm packages come from package-lock.json by `npm ci` (never a lock rewrite),
// cargo tools at pinned versions. Uses Node built-ins only, because it runs before `npm ci`.
//
//   node scripts/setup.mjs          what `npm start` / `npm run build` need
//   node scripts/setup.mjs --test   also the browsers and the CJK font for the e2e tests
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { findChromium, findFirefox, missingBrowser } from './browsers.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const forTests = process.argv.includes('--test');
const WASM_BINDGEN_VERSION = '0.2.130';
const WASM_PACK_VERSION = '0.15.1';

// cargo installs into ~/.cargo/bin; a fresh shell may not have it on PATH yet.
const cargoBin = path.join(process.env.CARGO_HOME ?? path.join(process.env.HOME ?? '/root', '.cargo'), 'bin');
if (!(process.env.PATH ?? '').split(path.delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${path.delimiter}${process.env.PATH ?? ''}`;
}

const started = Date.now();
function log(message) {
  console.log(`[setup] ${message}`);
}

/** Runs a command with inherited output (so long steps show their own progress). `usually`:
 *  how long the step usually takes, said before it starts (measured on a 2-core machine). */
function run(cmd, args, options = {}, usually = '') {
  if (usually) log(`${usually}`);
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
  // node_modules is what `npm ci` made of this very lock: its hash is kept beside it. A change to
  // package.json alone (a script) does not reinstall; a dependency changed there without the lock
  // makes `npm ci` stop with npm's own message, which is what should happen.
  const lock = path.join(root, 'package-lock.json');
  const stamp = path.join(root, 'node_modules', '.sanwalk-lock-sha256');
  const hash = createHash('sha256').update(fs.readFileSync(lock)).digest('hex');
  let installed = '';
  try {
    installed = fs.readFileSync(stamp, 'utf8').trim();
  } catch {
    // no stamp: not installed by this set-up (or not at all)
  }
  if (installed === hash && fs.existsSync(path.join(root, 'node_modules', 'vite'))) {
    log('node_modules: up to date with package-lock.json');
    return;
  }
  // `npm ci` installs exactly package-lock.json and never rewrites it (`npm install` may).
  run('npm', ['ci', '--no-audit', '--no-fund'], {}, 'node_modules: missing or not from this package-lock.json; npm ci from the lock, usually ~15 s');
  fs.writeFileSync(stamp, `${hash}\n`);
}

function ensureRustTarget() {
  const installed = capture('rustup', ['target', 'list', '--installed']);
  if (installed === null) throw new Error('rustup not found: install Rust from the rustup toolchain first');
  if (installed.split('\n').includes('wasm32-unknown-unknown')) {
    log('rust target wasm32-unknown-unknown: installed');
    return;
  }
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown'], {}, 'rust target wasm32-unknown-unknown: missing; adding it, usually ~20 s');
}

function ensureRustComponents() {
  for (const [component, probe] of [
    ['rustfmt', ['fmt', '--version']],
    ['clippy', ['clippy', '--version']],
  ]) {
    if (capture('cargo', probe) !== null) continue;
    run('rustup', ['component', 'add', component], {}, `rust component ${component}: missing; adding it, usually ~10 s`);
  }
}

function ensureCargoTool(tool, version, installArgs, usually) {
  const found = capture(tool, ['--version']);
  if (found?.split(/\s+/).includes(version)) {
    log(`${tool} ${version}: installed`);
    return;
  }
  run('cargo', ['install', ...installArgs], {}, `${tool}: ${found ?? 'missing'}; compiling ${installArgs[0]} ${version} from source, ${usually}`);
}

/** Debian packages can be installed here: root, with apt-get. */
function canApt() {
  return process.getuid?.() === 0 && capture('apt-get', ['--version']) !== null;
}

let aptUpdated = false;
/** Installs Debian packages (once `apt-get update` has run in this set-up). */
function aptInstall(packages, usually) {
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  if (!aptUpdated) run('apt-get', ['update'], { env }, 'apt-get update, usually ~5 s');
  aptUpdated = true;
  run('apt-get', ['install', '-y', '--no-install-recommends', ...packages], { env }, `installing ${packages.join(', ')} from Debian, ${usually}`);
}

async function ensureChromium() {
  let found = await findChromium();
  if (found.path) {
    log(`chromium: ${found.path} (${found.from})`);
    return;
  }
  if (!canApt()) throw new Error(missingBrowser('Chromium', found.tried, 'Set CHROMIUM_PATH to a Chromium or Chrome binary (or run set-up as root on Debian to install it).'));
  aptInstall(['chromium'], 'usually ~20 s');
  found = await findChromium();
  if (!found.path) throw new Error(missingBrowser('Chromium', found.tried, 'apt-get installed chromium but it is not where expected; set CHROMIUM_PATH.'));
  log(`chromium: ${found.path}`);
}

function ensureFirefox() {
  let found = findFirefox();
  if (found.path) {
    log(`firefox: ${found.path} (${found.from})`);
    return;
  }
  if (!canApt()) throw new Error(missingBrowser('Firefox', found.tried, 'Set FIREFOX_PATH to a Firefox binary (or run set-up as root on Debian to install firefox-esr).'));
  aptInstall(['firefox-esr'], 'usually ~20 s');
  found = findFirefox();
  if (!found.path) throw new Error(missingBrowser('Firefox', found.tried, 'apt-get installed firefox-esr but it is not where expected; set FIREFOX_PATH.'));
  log(`firefox: ${found.path}`);
}

/** A font with Japanese glyphs, so Japanese pages and screenshots show text, not boxes. */
function ensureCjkFont() {
  const fonts = capture('fc-list', [':lang=ja', 'family']);
  if (fonts) {
    log(`CJK font: ${fonts.split('\n')[0]}`);
    return;
  }
  if (!canApt()) {
    log('CJK font: none found and not root, so not installed; the Japanese glyph test will fail until one is (Debian: fonts-noto-cjk)');
    return;
  }
  aptInstall(['fonts-noto-cjk'], 'about 60 MB, usually ~15 s');
}

/** The newest of `files` in `dir`'s build, or 0 if one is missing. */
function builtAt(dir, files) {
  return fs.existsSync(dir) ? Math.min(...files.map((f) => mtime(path.join(dir, f)))) : 0;
}

/**
 * The kernel's two wasm builds from wasm/bindings: the whole kernel (wasm/pkg, with its JS glue
 * and types) and the replay kernel (wasm/pkg-replay, built without the `evolve` feature: what the
 * first screen shows a walk with). The replay kernel's imports are a subset of the whole one's,
 * so the same glue drives both (web/evolve/worker/worker.ts; tests/unit/replay-kernel.test.ts).
 */
function ensureKernel() {
  const wasmDir = path.join(root, 'wasm');
  if (!fs.existsSync(path.join(wasmDir, 'bindings', 'Cargo.toml'))) {
    throw new Error('wasm/bindings/Cargo.toml not found: the kernel crate is missing');
  }
  const builds = [
    { dir: 'pkg', files: ['sanwalk_wasm.js', 'sanwalk_wasm_bg.wasm'], extra: [] },
    { dir: 'pkg-replay', files: ['sanwalk_wasm_bg.wasm'], extra: ['--', '--no-default-features'] },
  ];
  const sources = newestUnder(wasmDir, new Set([...builds.map((b) => path.join(wasmDir, b.dir)), path.join(wasmDir, 'target')]));
  for (const { dir, files, extra } of builds) {
    const built = builtAt(path.join(wasmDir, dir), files);
    if (built > 0 && built >= sources) {
      log(`kernel wasm/${dir}: up to date`);
      continue;
    }
    log(built === 0 ? `kernel wasm/${dir}: missing, building` : `kernel wasm/${dir}: older than wasm/ sources, rebuilding`);
    run(
      'wasm-pack',
      ['build', 'wasm/bindings', '--target', 'web', '--mode', 'no-install', '--release', '--out-dir', `../${dir}`, ...extra],
      {},
      built === 0 ? 'first kernel build, usually ~1 min (later ones ~10 s)' : 'usually ~10-30 s',
    );
  }
}

try {
  ensureNodeModules();
  ensureRustTarget();
  if (forTests) ensureRustComponents();
  // wasm-bindgen-cli fails to install with --locked here, so it is installed without.
  // On a fresh 2-core machine these two compiles took ~4.5 min together (`cargo install`).
  ensureCargoTool('wasm-bindgen', WASM_BINDGEN_VERSION, ['wasm-bindgen-cli', '--version', WASM_BINDGEN_VERSION], 'usually ~3 min');
  ensureCargoTool('wasm-pack', WASM_PACK_VERSION, ['wasm-pack', '--version', WASM_PACK_VERSION, '--locked'], 'usually ~2 min');
  if (forTests) {
    await ensureChromium();
    ensureFirefox();
    ensureCjkFont();
  }
  ensureKernel();
  log(`ready in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (error) {
  console.error(`[setup] FAILED: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
}
