// The e2e tests' static server: a malformed path or a request that is not HTTP at all gets a
// 400 and the server goes on serving.
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { serveStatic, type StaticServer } from '../../scripts/static-server.mjs';

let dir: string;
let server: StaticServer;

beforeAll(async () => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sanwalk-static-'));
  fs.writeFileSync(path.join(dir, 'index.html'), '<!doctype html><title>ok</title>');
  server = await serveStatic(dir, { prefix: '/sub/dir/' });
});

afterAll(async () => {
  await server?.close();
  fs.rmSync(dir, { recursive: true, force: true });
});

/** Sends raw bytes and resolves to the status line of the answer. */
function raw(text: string): Promise<string> {
  const { port } = new URL(server.url);
  return new Promise((resolve, reject) => {
    const socket = net.connect(Number(port), '127.0.0.1', () => socket.write(text));
    let answer = '';
    socket.on('data', (d) => {
      answer += d.toString('latin1');
    });
    socket.on('end', () => resolve(answer.split('\r\n')[0] ?? ''));
    socket.on('error', reject);
  });
}

describe('static server', () => {
  it('serves the index under the sub-path and 404s outside it', async () => {
    expect((await fetch(server.url)).status).toBe(200);
    expect((await fetch(new URL('/elsewhere', server.url))).status).toBe(404);
  });

  it('answers 400 to a malformed path and keeps serving', async () => {
    expect(await raw('GET /sub/dir/%E0%A4%A HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n')).toBe('HTTP/1.1 400 Bad Request');
    expect(server.requests.at(-1)).toEqual({ path: '/sub/dir/%E0%A4%A', status: 400 });
    const ok = await fetch(server.url);
    expect(ok.status).toBe(200);
    expect(await ok.text()).toContain('<title>ok</title>');
  });

  it('answers 400 to bytes that are not HTTP and keeps serving', async () => {
    expect(await raw('\u0000\u0001garbage\r\n\r\n')).toMatch(/^HTTP\/1\.1 400/);
    expect((await fetch(server.url)).status).toBe(200);
  });
});
