#!/usr/bin/env node
// No function in web/ longer than MAX_LINES lines: a long closure hides its parts'
// jobs and state from whoever reads it. Every function counts from its first line to its last,
// nested ones included in their outer function, so a 400-line closure cannot pass as many small
// inner functions. Uses TypeScript's own parser (no type checking: fast).
//
//   node scripts/function-length.mjs [--max N] [--list]   exits 1 and names each function over N
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const arg = (name) => process.argv[process.argv.indexOf(name) + 1];
export const MAX_LINES = process.argv.includes('--max') ? Number(arg('--max')) : 120;

/** Every function in a source text with its name and its length in lines. */
export function functionLengths(text, file = 'x.ts') {
  const source = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const out = [];
  const line = (pos) => source.getLineAndCharacterOfPosition(pos).line + 1;
  const nameOf = (node) => {
    if (node.name && ts.isIdentifier(node.name)) return node.name.text;
    if (node.name) return node.name.getText(source);
    if (ts.isConstructorDeclaration(node)) return 'constructor';
    const parent = node.parent;
    if (parent && ts.isVariableDeclaration(parent) && ts.isIdentifier(parent.name)) return parent.name.text;
    if (parent && ts.isPropertyAssignment(parent)) return parent.name.getText(source);
    return '(anonymous)';
  };
  const visit = (node) => {
    if (ts.isFunctionLike(node) && 'body' in node && node.body) {
      const start = line(node.getStart(source));
      const end = line(node.getEnd());
      out.push({ name: nameOf(node), line: start, lines: end - start + 1 });
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return out;
}

function sources(dir, out = []) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) sources(p, out);
    else if (/\.ts$/.test(e.name)) out.push(p);
  }
  return out;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const all = [];
  for (const file of sources(path.join(root, 'web'))) {
    const rel = path.relative(root, file).split(path.sep).join('/');
    for (const f of functionLengths(fs.readFileSync(file, 'utf8'), rel)) all.push({ ...f, file: rel });
  }
  all.sort((a, b) => b.lines - a.lines);
  const long = all.filter((f) => f.lines > MAX_LINES);
  if (process.argv.includes('--list')) for (const f of all.slice(0, 20)) console.log(`${String(f.lines).padStart(4)} ${f.file}:${f.line} ${f.name}`);
  for (const f of long) console.error(`${f.file}:${f.line} ${f.name} is ${f.lines} lines (at most ${MAX_LINES})`);
  console.log(`${all.length} functions in web/, the longest ${all[0]?.lines ?? 0} lines (${all[0]?.file}:${all[0]?.line} ${all[0]?.name}); ${long.length} over ${MAX_LINES}`);
  process.exit(long.length > 0 ? 1 : 0);
}
