// The native CLI's gallery (`sanwalk evolve --out`'s "gallery") and experiment table (`sanwalk
// paper --json`): the references the page's gallery and paper mode must equal.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { SANWALK } from './cli';
import { ROOT } from './kernel-node';
import type { PaperRow } from '../../web/paper/paper';

const CARGO = SANWALK;

export interface CliGalleryWalk {
  code: string;
  metrics: { cadence: number; knee_range: number; step_length: number; fitness: number };
}

/** The gallery `sanwalk evolve` writes for these settings (up to 8 walks, fittest first). */
export function cliGallery(args: { step: number; pop: number; gens: number; seed: number }): CliGalleryWalk[] {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-gallery-')), 'evolve.json');
  execFileSync('cargo', [...CARGO, 'evolve', '--step', String(args.step), '--pop', String(args.pop), '--gens', String(args.gens), '--seed', String(args.seed), '--out', out], {
    cwd: ROOT,
    stdio: ['ignore', 'ignore', 'inherit'],
    timeout: 900_000,
  });
  const json = JSON.parse(fs.readFileSync(out, 'utf8')) as { gallery?: unknown };
  if (!Array.isArray(json.gallery)) throw new Error(`sanwalk evolve wrote no "gallery" array to ${out}`);
  return json.gallery as CliGalleryWalk[];
}

/** A row of `sanwalk paper --json`: the page's paper row has the same fields, and its genome. */
export type CliPaperRow = Omit<PaperRow, 'genome'>;

/** `sanwalk paper --json` rows for a budget (its timing field dropped). */
export function cliPaper(args: { pop: number; gens: number; seed: number }): CliPaperRow[] {
  const text = execFileSync('cargo', [...CARGO, 'paper', '--pop', String(args.pop), '--gens', String(args.gens), '--seed', String(args.seed), '--json'], {
    cwd: ROOT,
    stdio: ['ignore', 'pipe', 'inherit'],
    timeout: 900_000,
    encoding: 'utf8',
  });
  return (JSON.parse(text) as (CliPaperRow & { seconds?: number })[]).map(({ target, step_length, distance, steps, walked, generations_to_walk, code }) => ({
    target,
    step_length,
    distance,
    steps,
    walked,
    generations_to_walk,
    code,
  }));
}
