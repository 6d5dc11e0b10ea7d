// Runs `sanwalk replay CODE`, the reference a share link's numbers must equal.
import { execFileSync } from 'node:child_process';
import path from 'node:path';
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
  const out = execFileSync(
    'cargo',
    ['run', '--quiet', '--release', '--manifest-path', path.join(ROOT, 'wasm', 'Cargo.toml'), '--bin', 'sanwalk', '--', 'replay', code],
    { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], timeout: 900_000 },
  );
  return JSON.parse(out.trim()) as CliReplay;
}
