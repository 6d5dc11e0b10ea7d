// Runs the native CLI (`sanwalk evolve`), the reference the browser's GA loop must match.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT } from './kernel-node';

/** `cargo run` of the native command: the reference every page-equals-CLI test compares with. */
export const SANWALK = ['run', '--quiet', '--release', '--manifest-path', path.join(ROOT, 'wasm', 'Cargo.toml'), '--bin', 'sanwalk', '--'];

/** Runs `sanwalk ARGS` (building it if needed) and returns what it prints. */
export function sanwalk(args: string[]): string {
  return execFileSync('cargo', [...SANWALK, ...args], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], timeout: 900_000, maxBuffer: 1 << 26 });
}

export interface CliEvolve {
  step: number;
  pop: number;
  gens: number;
  seed: number;
  threads?: number;
  /** A genome code to start from (`--from`). */
  from?: string;
  /** The style targets (`--cadence`, `--knee-lift`). */
  cadence?: number;
  kneeLift?: number;
  /** Favourites at generations, `K:CODE,CODE;K2:CODE` (`--picks`). */
  picks?: string;
}

/** The `code` of the genome `sanwalk evolve` returns for these settings. */
export function cliEvolveCode(args: CliEvolve): string {
  const json = cliEvolveJson(args);
  if (typeof json.code !== 'string') throw new Error('sanwalk evolve wrote no "code" string');
  return json.code;
}

/** Everything `sanwalk evolve --out` writes for these settings (code, metrics, gallery, replay, …). */
export function cliEvolveJson(args: CliEvolve): Record<string, unknown> {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-cli-')), 'evolve.json');
  const cli = [
    'run',
    '--quiet',
    '--release',
    '--manifest-path',
    path.join(ROOT, 'wasm', 'Cargo.toml'),
    '--bin',
    'sanwalk',
    '--',
    'evolve',
    '--step',
    String(args.step),
    '--pop',
    String(args.pop),
    '--gens',
    String(args.gens),
    '--seed',
    String(args.seed),
    '--out',
    out,
  ];
  if (args.threads !== undefined) cli.push('--threads', String(args.threads));
  if (args.from !== undefined) cli.push('--from', args.from);
  if (args.cadence !== undefined) cli.push('--cadence', String(args.cadence));
  if (args.kneeLift !== undefined) cli.push('--knee-lift', String(args.kneeLift));
  if (args.picks !== undefined) cli.push('--picks', args.picks);
  execFileSync('cargo', cli, { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'], timeout: 900_000 });
  return JSON.parse(fs.readFileSync(out, 'utf8')) as Record<string, unknown>;
}
