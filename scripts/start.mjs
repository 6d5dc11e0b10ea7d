// `npm start`: builds the site and serves the production build with Vite's preview server
// (the same files a static host would serve), printing its URL.
import { build, preview } from 'vite';

await build({ logLevel: 'warn' });
const server = await preview({ preview: { host: process.env.HOST ?? '127.0.0.1', port: Number(process.env.PORT ?? 4173) } });
const urls = server.resolvedUrls?.local ?? [];
console.log('');
console.log(`sanwalk is running at: ${urls[0] ?? 'http://127.0.0.1:4173/'}`);
console.log('Press Ctrl+C to stop.');
