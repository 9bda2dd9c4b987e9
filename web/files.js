// Results files read by slices: a File's bytes in slices of at least a MiB, held in JS up to
// 256 MiB (the least recently used go first), for the C++ readers that ask through
// js_arrived / js_read_at / js_request (web/main.cpp, chain/results_file.hpp's ByteArrival):
// a file larger than the page's memory plays. Put together by web/viewer.js:
//
//   const files = stripviewPage.files(() => M);        // M: the Emscripten module, once made
//   createStripview({ svFiles: files.callbacks, ... });
//   const id = await files.load(file, 'sv_open_svr', 'sv_open_csv');  // throws with the reason
//   files.keepOnly(id); files.release(id);
//   await files.poll(id, layout);  // a run at a URL being written: its new header bytes (?follow=1)
'use strict';

(window.stripviewPage = window.stripviewPage || {}).files = (module) => {
  const kChunk = 1 << 20;          // each File slice reads at least this much (header, frames ahead)
  const kUrlChunk = 1 << 18;       // a run at a URL: each range request at least this much
  const kWholeLimit = 256 * 1024 * 1024;  // a server without Range: read whole up to this
  const kBudget = 256 * 1024 * 1024;  // bytes of File slices kept in JS memory
  const files = new Map();         // id -> {file, size, chunks: [{offset, bytes, used}], inflight}
  let nextFile = 1, useTick = 0;
  let onError = null;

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
    // A followed file's size now (the last poll's), for ResultsFile::refresh.
    size(id) { return files.get(id)?.size ?? 0; },
    request(id, offset, n) {
      const f = files.get(id);
      if (!f || offset >= f.size || f.error) return;  // a file that failed is asked no more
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
      }, (e) => {
        f.error = e;
        onError?.(f.file.name, e);  // after the file opened: a frame's bytes that cannot come (the file changed)
      }).finally(() => {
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
  //
  // options.follow: a run being written (?follow=1). Appending changes the validators, so they
  // are not compared; what a follower reads stays whole by the format's ordering, and a file
  // replaced under it is found by its header (ResultsFile::refresh). poll(layout) fetches the
  // header's state and count (bytes 0..31) and the time table's new entries: [{offset, bytes}]
  // and the size the server gives now.
  async function urlFile(url, options = {}) {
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
        if (r.status !== 206 || (v !== validator && !options.follow))
          throw new Error(`${href}: the file changed on the server while it was read (${validator} -> ${v || r.status})`);
        const buf = await r.arrayBuffer();
        counter.bytes += buf.byteLength;
        return buf;
      },
    });
    const ranged = async (a, b) => {  // bytes a..b-1 and the size the server has now
      const r = await get(a, b - 1);
      if (r.status !== 206) {
        r.body?.cancel();
        throw new Error(`${href}: the server ignores Range requests: a run being written cannot be followed`);
      }
      const bytes = new Uint8Array(await r.arrayBuffer());
      counter.bytes += bytes.length;
      return { bytes, size: Number((r.headers.get('Content-Range') || '').split('/')[1]) };
    };
    async function poll({ frames, timesOffset }) {
      const top = await ranged(0, 32);
      if (top.bytes.length < 32 || !(top.size >= 32)) throw new Error(`${href}: the file shrank under the reader`);
      const patches = [{ offset: 0, bytes: top.bytes }];
      const count = Number(new DataView(top.bytes.buffer).getBigUint64(16, true));
      const kMaxNew = 1 << 24;  // the format's largest capacity: a count past it is for C++ to refuse
      if (count > frames && count - frames <= kMaxNew)
        patches.push({ offset: timesOffset + 8 * frames, bytes: (await ranged(timesOffset + 8 * frames, timesOffset + 8 * count)).bytes });
      for (const p of patches) patchBytes(head, 0, p);
      return { size: top.size, patches };
    }
    return { name, size, url: href, chunk: kUrlChunk, counter, slice, poll, arrayBuffer: () => slice(0, size).arrayBuffer() };
  }

  // Copies what of patch {offset, bytes} falls into `bytes` (which hold the file from `at`).
  function patchBytes(bytes, at, patch) {
    if (!bytes) return;
    const a = Math.max(at, patch.offset), b = Math.min(at + bytes.length, patch.offset + patch.bytes.length);
    if (a < b) bytes.set(patch.bytes.subarray(a - patch.offset, b - patch.offset), a - at);
  }

  // File id (a urlFile with follow) as its server has it now: the header bytes the next
  // sv_follow reads put into every slice that holds them (and a slice of their own), the size
  // the server's. Frames are never rewritten, so slices of frames stay as they are.
  async function poll(id, layout) {
    const f = files.get(id);
    if (!f?.file.poll) throw new Error('not a run at a URL');
    const got = await f.file.poll(layout);
    // The last poll's own slices were read by its sv_follow (the times are kept in C++ from then on).
    f.chunks = f.chunks.filter((c) => !c.patch || ((f.held -= c.bytes.length), false));
    for (const p of got.patches) {
      for (const c of f.chunks) patchBytes(c.bytes, c.offset, p);
      f.chunks.push({ offset: p.offset, bytes: p.bytes, used: ++useTick, patch: true });
      f.held += p.bytes.length;
    }
    f.size = f.file.size = Math.max(f.size, got.size);
  }

  return {
    callbacks, load: loadResults, urlFile, poll,
    // fn(name, error) for a slice that failed after its file opened (web/viewer.js says it).
    onError: (fn) => { onError = fn; },
    release: (id) => { files.delete(id); },
    keepOnly: (id) => { for (const old of [...files.keys()]) if (old !== id) files.delete(old); },
  };
};
