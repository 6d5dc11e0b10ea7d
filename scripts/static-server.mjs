// A small static file server for dist/ under a sub-path (default /sub/dir/), used by the e2e
// tests and the screenshot script. It is deliberately not Vite's server: the built site must
// work from any plain static host under any path, with no special headers.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
};

/**
 * Serves `root` at `http://127.0.0.1:<port><prefix>`; resolves to { url, close, requests }.
 * `requests` records every request path and status, so tests can assert none failed.
 */
export function serveStatic(root, { prefix = '/sub/dir/', port = 0 } = {}) {
  const base = path.resolve(root);
  const requests = [];
  const server = http.createServer((req, res) => {
    let url;
    let rel = null;
    try {
      url = new URL(req.url ?? '/', 'http://localhost');
      if (url.pathname.startsWith(prefix)) rel = decodeURIComponent(url.pathname.slice(prefix.length)) || 'index.html';
    } catch {
      // A malformed path (`/%E0%A4%A`, a bad URL): say so and keep serving.
      requests.push({ path: req.url ?? '', status: 400 });
      res.writeHead(400, { 'content-type': 'text/plain; charset=utf-8' });
      res.end('bad request');
      return;
    }
    let status = 404;
    let file = null;
    if (rel !== null) {
      const candidate = path.resolve(base, rel);
      if (candidate.startsWith(base + path.sep) || candidate === base) {
        const target = fs.existsSync(candidate) && fs.statSync(candidate).isDirectory() ? path.join(candidate, 'index.html') : candidate;
        if (fs.existsSync(target) && fs.statSync(target).isFile()) {
          file = target;
          status = 200;
        }
      }
    }
    requests.push({ path: url.pathname, status });
    if (!file) {
      res.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' });
      res.end('not found');
      return;
    }
    res.writeHead(200, {
      'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream',
      'cache-control': 'no-store',
    });
    fs.createReadStream(file).pipe(res);
  });
  // A client that sends garbage instead of HTTP gets 400 from Node; it must not end the server.
  server.on('clientError', (_error, socket) => {
    if (socket.writable) socket.end('HTTP/1.1 400 Bad Request\r\nConnection: close\r\n\r\n');
    else socket.destroy();
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, '127.0.0.1', () => {
      const address = server.address();
      const actual = typeof address === 'object' && address ? address.port : port;
      resolve({
        url: `http://127.0.0.1:${actual}${prefix}`,
        requests,
        close: () => new Promise((done) => server.close(() => done(undefined))),
      });
    });
  });
}

// `node scripts/static-server.mjs [dir] [port]` serves a build by hand.
if (import.meta.url === `file://${process.argv[1]}`) {
  const dir = process.argv[2] ?? 'dist';
  const port = Number(process.argv[3] ?? 4173);
  const { url } = await serveStatic(dir, { port });
  console.log(`serving ${dir} at ${url}`);
}
