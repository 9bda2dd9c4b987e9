// A static file server for the built viewer, bound to 127.0.0.1 only (never the network).
//
//   node web/serve.mjs [DIR] [PORT]       # DIR defaults to build-web/site, PORT to 8080 (0: any)
//
// Also imported by the browser tests: serve(dir, port) resolves to {server, url}.
import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const kTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',  // needed for WebAssembly.instantiateStreaming
  '.png': 'image/png',
  '.json': 'application/json',
  '.svr': 'application/octet-stream',
  '.csv': 'text/csv',
};

export function serve(dir, port = 0) {
  const root = resolve(dir);
  const server = createServer((req, res) => {
    let path = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
    if (path.endsWith('/')) path += 'index.html';
    const file = normalize(join(root, path));
    if (file !== root && !file.startsWith(root + sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    let st;
    try {
      st = statSync(file);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found: ' + path);
      return;
    }
    if (!st.isFile()) {
      res.writeHead(404).end('not a file');
      return;
    }
    res.writeHead(200, {
      'content-type': kTypes[extname(file).toLowerCase()] || 'application/octet-stream',
      'content-length': st.size,
      'cache-control': 'no-cache',
    });
    createReadStream(file).pipe(res);
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` }));
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] || 'build-web/site';
  const port = Number(process.argv[3] ?? 8080);
  statSync(join(dir, 'index.html'));  // fail early: build the viewer first
  const { url } = await serve(dir, port);
  console.log(`stripview web viewer: ${url}  (serving ${dir} on 127.0.0.1 only; Ctrl-C stops)`);
}
