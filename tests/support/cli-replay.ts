// Runs `sanwalk replay CODE`, the reference a share link's numbers must equal.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { SANWALK } from './cli';
import { ROOT } from './kernel-node';

export interface CliReplay {
  distance: number;
  steps: number;
  step_length: number;
  walked: boolean;
  excluded_reason: string | null;
}

/** What `sanwalk replay CODE` prints (one JSON object), default step length and seconds. */
export function cliReplay(code: string): CliReplay {
  const out = execFileSync('cargo', ['run', '--quiet', '--release', '--manifest-path', path.join(ROOT, 'wasm', 'Cargo.toml'), '--bin', 'sanwalk', '--', 'replay', code], {
    cwd: ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
    timeout: 900_000,
  });
  return JSON.parse(out.trim()) as CliReplay;
}

const CARGO = SANWALK;

/** Everything `sanwalk replay CODE --step STEP` prints (the metrics JSON with code and seconds). */
export function cliReplayJson(code: string, step = 0.5): Record<string, unknown> {
  const out = execFileSync('cargo', [...CARGO, 'replay', code, '--step', String(step)], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], timeout: 900_000 });
  return JSON.parse(out.trim()) as Record<string, unknown>;
}

/** The file `sanwalk replay CODE --step STEP --cycle FILE.csv` writes (its default 20 s). */
export function cliCycleCsv(code: string, step = 0.5): string {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-cycle-')), 'cycle.csv');
  execFileSync('cargo', [...CARGO, 'replay', code, '--step', String(step), '--cycle', file], { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'], timeout: 900_000 });
  return fs.readFileSync(file, 'utf8');
}
