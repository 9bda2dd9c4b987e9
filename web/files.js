// Results files read by slices: a File's bytes in slices of at least a MiB, held in JS up to
// 256 MiB (the least recently used go first), for the C++ readers that ask through
// js_arrived / js_read_at / js_request (web/main.cpp, chain/results_file.hpp's ByteArrival):
// a file larger than the page's memory plays. Put together by web/viewer.js:
//
//   const files = stripviewPage.files(() => M);        // M: the Emscripten module, once made
//   createStripview({ svFiles: files.callbacks, ... });
//   const id = await files.load(file, 'sv_open_svr', 'sv_open_csv');  // throws with the reason
//   files.keepOnly(id); files.release(id);
'use strict';

(window.stripviewPage = window.stripviewPage || {}).files = (module) => {
  const kChunk = 1 << 20;          // each File slice reads at least this much (header, frames ahead)
  const kUrlChunk = 1 << 18;       // a run at a URL: each range request at least this much
  const kWholeLimit = 256 * 1024 * 1024;  // a server without Range: read whole up to this
  const kBudget = 256 * 1024 * 1024;  // bytes of File slices kept in JS memory
  const files = new Map();         // id -> {file, size, chunks: [{offset, bytes, used}], inflight}
  let nextFile = 1, useTick = 0;

  const callbacks = {
    // Whether n bytes at offset (those before the end) are in one slice read already.
    arrived(id, offset, n) {
      const f = files.get(id);
      if (!f || offset >= f.size) return true;  // nothing to read: readAt says how little
      const end = Math.min(f.size, offset + n);
      return f.chunks.some((c) => c.offset <= offset && end <= c.offset + c.bytes.length);
    },
    readAt(id, offset, dst, n) {
      const f = files.get(id);
      if (!f || offset >= f.size) return 0;
      const want = Math.min(n, f.size - offset);
      for (const c of f.chunks) {
        if (c.offset <= offset && offset + want <= c.offset + c.bytes.length) {
          module().HEAPU8.set(c.bytes.subarray(offset - c.offset, offset - c.offset + want), dst);
          c.used = ++useTick;
          return want;
        }
      }
      return -1;
    },
    request(id, offset, n) {
      const f = files.get(id);
      if (!f || offset >= f.size) return;
      const end = Math.min(f.size, offset + Math.max(n, f.file.chunk || kChunk));
      const want = Math.min(f.size, offset + n);
      for (const c of f.chunks) if (c.offset <= offset && want <= c.offset + c.bytes.length) return;
      for (const r of f.inflight) if (r.offset <= offset && want <= r.end) return;
      const r = { offset, end };
      r.done = f.file.slice(offset, end).arrayBuffer().then((buf) => {
        f.chunks.push({ offset, bytes: new Uint8Array(buf), used: ++useTick });
        f.held += buf.byteLength;
        while (f.held > kBudget && f.chunks.length > 1) {  // least recently used goes first
          let old = 0;
          for (let i = 1; i < f.chunks.length; ++i) if (f.chunks[i].used < f.chunks[old].used) old = i;
          f.held -= f.chunks[old].bytes.length;
          f.chunks.splice(old, 1);
        }
      }, (e) => { f.error = e; }).finally(() => {
        f.inflight.delete(r);
        module()?._sv_data_arrived();
      });
      f.inflight.add(r);
    },
  };

  // Reads `file` into the viewer through the C++ entry points `svr` (streamed by slices) or
  // `csv` (read whole): sv_open_* for the run shown, sv_compare_* for the second one
  // (web/compare.js). Resolves to the streamed file's id (0 for a CSV); throws with the reason.
  const viewerError = () => Object.assign(new Error(module().ccall('sv_message', 'string', [], [])), { viewer: true });
  async function loadResults(file, svr, csv) {
    const M = module();
    const kind = M.ccall('sv_file_kind', 'string', ['string'], [file.name]);
    if (kind === 'csv') {
      const bytes = new Uint8Array(await file.arrayBuffer());
      const ptr = M._malloc(Math.max(1, bytes.length));
      M.HEAPU8.set(bytes, ptr);
      const rc = M.ccall(csv, 'number', ['string', 'number', 'number'], [file.name, ptr, bytes.length]);
      M._free(ptr);
      if (rc) throw viewerError();
      return 0;
    }
    const id = nextFile++;
    const f = { file, size: file.size, chunks: [], held: 0, inflight: new Set(), error: null };
    files.set(id, f);
    for (;;) {
      const rc = M.ccall(svr, 'number', ['number', 'string', 'number'], [id, file.name, file.size]);
      if (rc === 0) return id;
      if (rc === 1 || f.error || f.inflight.size === 0) {
        files.delete(id);
        throw f.error || viewerError();
      }
      await Promise.all([...f.inflight].map((r) => r.done));
    }
  }

  // A results file at a URL as the File the readers take ({name, size, slice(a, b)
  // .arrayBuffer(), arrayBuffer()}), read by HTTP range requests of kUrlChunk or more: the
  // header's first, then what the view and the scan ask for. A server that answers 200 (no
  // ranges) is found at the first response: read whole up to kWholeLimit, else refused. The
  // ETag (or Last-Modified) of every response must be the first's: a file replaced under the
  // reader is an error, not a mix. Throws an Error of one line; `bytes` counts what came.
  async function urlFile(url) {
    const href = new URL(url, location.href).href;
    const name = decodeURIComponent(new URL(href).pathname.split('/').pop() || href);
    const counter = { bytes: 0, requests: 0 };
    const get = async (first, last) => {
      let r;
      try {
        r = await fetch(href, { headers: { Range: `bytes=${first}-${last}` }, cache: 'no-store' });
      } catch (e) {  // the browser tells the page nothing more: a network error or CORS refused
        throw new Error(`${href}: could not be fetched (the server cannot be reached, or refuses this page: CORS)`);
      }
      ++counter.requests;
      if (!r.ok) throw new Error(`${href}: HTTP ${r.status}${r.statusText ? ' ' + r.statusText : ''}`);
      return r;
    };
    const first = await get(0, kUrlChunk - 1);
    const validator = first.headers.get('ETag') || first.headers.get('Last-Modified') || '';
    let size, whole = null, head;
    if (first.status === 206) {
      size = Number((first.headers.get('Content-Range') || '').split('/')[1]);
      if (!(size >= 0)) throw new Error(`${href}: the server gave no size (Content-Range)`);
      head = new Uint8Array(await first.arrayBuffer());
      counter.bytes += head.length;
    } else {  // 200: the whole file is coming
      const length = Number(first.headers.get('Content-Length'));
      if (length > kWholeLimit) {
        first.body?.cancel();
        throw new Error(`${href}: the server ignores Range requests and the file is ${length} bytes, ` +
                        `more than the ${kWholeLimit} read whole: serve it with range support`);
      }
      whole = new Uint8Array(await first.arrayBuffer());
      counter.bytes += whole.length;
      size = whole.length;
      counter.whole = true;
    }
    const slice = (a, b) => ({
      async arrayBuffer() {
        if (whole) return whole.slice(a, b).buffer;
        if (b <= head.length) return head.slice(a, b).buffer;
        const r = await get(a, b - 1);
        const v = r.headers.get('ETag') || r.headers.get('Last-Modified') || '';
        if (r.status !== 206 || v !== validator)
          throw new Error(`${href}: the file changed on the server while it was read (${validator} -> ${v || r.status})`);
        const buf = await r.arrayBuffer();
        counter.bytes += buf.byteLength;
        return buf;
      },
    });
    return { name, size, url: href, chunk: kUrlChunk, counter, slice, arrayBuffer: () => slice(0, size).arrayBuffer() };
  }

  return {
    callbacks, load: loadResults, urlFile,
    release: (id) => { files.delete(id); },
    keepOnly: (id) => { for (const old of [...files.keys()]) if (old !== id) files.delete(old); },
  };
};
