// The page glue: HTML controls -> the C++ viewer (web/main.cpp, through ccall) and back.
// Every decision lives in C++; this file moves values, files and bytes, and puts the page's
// parts together (window.stripviewPage, each loaded before it by web/index.html): files.js
// (results files read by slices), controls.js (the settings' controls and the readouts),
// video.js (Record video).
//
// URL: query and hash are in the settings vocabulary (viewer/settings.hpp). The query's keys
// start the viewer: the page's start options (canvas=WxH, webgl=2, links=N, across=N: read
// before the context is made, also from the hash) and any other key (batch=128, instancing,
// aa, a view); #zoom=..&time=..&cam=.. is the view state (sv_state / sv_set_state), kept up to
// date while you work, so a link shares a view. Before the context is made, a throwaway
// canvas's WEBGL_debug_renderer_info says whether WebGL runs on a software rasterizer
// (SwiftShader, llvmpipe, ...); there the canvas is made without multisampling (it costs 2.3x
// a frame) and the viewer antialiases the picture at rest (the aa key, viewer/viewer.hpp).
//
// window.stripview is the page's API (the browser tests use it too): ready (a promise),
// set(key, value), command(name), state(), info(), pick(x, y), screenshot(w, h, options)
// (PNG bytes: native render's picture at w x h, options transparent, legend true (burnt in),
// false (none, fitted without it) or 'room' (none, the model where `true` has it)),
// openFile(file), recordVideo(options) (a Blob), videoFormats() (which the browser encodes),
// onSync(fn) (fn(info) after every update: the analysis panel, web/plots.js); plots and
// chainMap are web/plots.js's and web/chain-map.js's.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  let M = null;  // the Emscripten module

  // Results files read by slices (web/files.js): its callbacks are the module's svFiles.
  const files = window.stripviewPage.files(() => M);

  // ---- calls into C++ ---------------------------------------------------------------------
  const message = (text, isError) => {
    const m = $('message');
    m.textContent = text;
    m.hidden = !text;
    m.classList.toggle('error', !!isError);
  };
  // Numbers as text by the C++ formatter (web/format.cpp: io/number_format.hpp), as the
  // native viewer's: the page formats none itself.
  const fmt = (v, digits = 4) => M.ccall('sv_format_value', 'string', ['number', 'number'], [v ?? NaN, digits]);
  const fixed = (v, decimals) => M.ccall('sv_format_fixed', 'string', ['number', 'number'], [v, decimals]);
  const set = (key, value) => {
    const text = typeof value === 'number' ? M.ccall('sv_exact_number', 'string', ['number'], [value]) : `${value}`;
    if (M.ccall('sv_set', 'number', ['string', 'string'], [key, text])) {
      message(M.ccall('sv_message', 'string', [], []), true);
      return false;
    }
    sync();
    return true;
  };
  const command = (name) => {
    if (M.ccall('sv_command', 'number', ['string'], [name])) message(M.ccall('sv_message', 'string', [], []), true);
    sync();
  };
  const state = () => M.ccall('sv_state', 'string', [], []);
  const info = () => JSON.parse(M.ccall('sv_info', 'string', [], []));
  // Record video (web/video.js): C++ draws the frames, WebCodecs encodes them.
  const video = window.stripviewPage.video({ module: () => M, info, sync, fixed });
  // The settings' controls and the readouts (web/controls.js), from the settings table and sv_info.
  const controls = window.stripviewPage.controls({ module: () => M, set, command, message, sync, info, fmt, fixed });

  let opening = '';  // the progress line while a file opens
  async function openFile(file) {
    message(`Opening ${file.name} …`);
    opening = `Opening ${file.name} (${fixed(file.size / 1e6, 1)} MB)…`;
    loading(opening);
    try {
      return await openFileNow(file);
    } finally {
      opening = '';
      sync();
    }
  }
  let shownId = 0;  // web/files.js's id of the .svr shown (0: a CSV or the demo)
  let local = false;  // the run shown is a local file (no link carries it)
  async function openFileNow(file, url = '', follow = false) {
    try {
      const id = await files.load(file, 'sv_open_svr', 'sv_open_csv');
      files.keepOnly(id);  // the new chain is the only one: a second run compared with the old one is closed too
      shownId = id;
      M._sv_scan_when_used(url ? 1 : 0);  // a run at a URL: its scan fetches frames only when the view uses it
      remote = url ? file : null;
      local = !url;
      addressOf(url, follow);
      message('');
      $('source').textContent = file.name;
      document.dispatchEvent(new CustomEvent('stripview-opened'));
      sync();
      return true;
    } catch (e) {
      return fail(file.name, e);
    }
  }
  // A run at a URL (?src=URL, window.stripview.openUrl): read by range requests (web/files.js).
  let remote = null;  // the File-like of the run at a URL shown, for its byte counter
  // options.follow: a run being written (?follow=1): its new frames taken as they come.
  async function openUrl(url, options = {}) {
    message(`Opening ${url} …`);
    loading(`Opening ${url} …`);
    try {
      const file = await files.urlFile(url, { follow: !!options.follow });
      const ok = await openFileNow(file, url, !!options.follow);
      if (ok && options.follow) follow(shownId, file.name);
      return ok;
    } catch (e) {
      return fail(url, e);
    } finally {
      loading('');
      sync();
    }
  }
  // Following a run at a URL being written: every kFollowMs the header's count (a range
  // request of 32 bytes; the new times when it grew), then sv_follow takes the new frames: the
  // time range grows, a time on the last frame moves on to the new last, the scan goes on
  // with the new frames only. Stops when the writer finishes, another run opens, or on an error
  // (one line; the frames read stay shown).
  const kFollowMs = 250;
  let followed = 0;  // the id followed
  function follow(id, name) {
    followed = id;
    const tick = async () => {
      if (followed !== id || shownId !== id) return;
      const layout = JSON.parse(M.ccall('sv_follow_layout', 'string', [], []));
      if (!layout.growing) { followed = 0; sync(); return; }
      try {
        await files.poll(id, layout);
      } catch (e) {
        followed = 0;
        message(`Stopped following ${name}: ${e.message || e} — still showing the frames read.`, true);
        return;
      }
      if (followed !== id || shownId !== id) return;
      if (M._sv_follow() < 0) { followed = 0; sync(); return; }  // sv_info's error says why
      sync();
      setTimeout(tick, kFollowMs);
    };
    setTimeout(tick, kFollowMs);
  }
  // A slice that failed after its file opened (a file changed on the server): one line.
  files.onError((name, e) => message(`${name}: ${e.message || e} — still showing what was read.`, true));

  // The address bar says which run is shown: ?src=URL (and follow=1) for a run at a URL,
  // neither for a local file (no link can carry it); the hash is the view (sync()).
  function addressOf(url, following) {
    const q = new URLSearchParams(location.search);
    if (url) q.set('src', url); else q.delete('src');
    if (following) q.set('follow', '1'); else if (q.get('follow') === '1') q.delete('follow');
    const search = `${q}` ? `?${q}` : '';
    if (search !== location.search) history.replaceState(null, '', `${location.pathname}${search}${location.hash}`);
  }
  // The link to this run and view: ?src= (and ?compare=) and the view state as the hash. null,
  // and one line, when the run shown is a local file.
  function link() {
    if (local) {
      message('This run was opened from this computer: a link cannot carry it. Open it by URL (Open URL…) to share it.', true);
      return null;
    }
    return `${location.origin}${location.pathname}${location.search}#${state()}`;
  }
  async function copyLink() {
    const l = link();
    if (!l) return null;
    try {
      await navigator.clipboard.writeText(l);
      message(`Link copied: ${l}`);
    } catch {  // no clipboard here (not a secure context, or refused): the link to copy by hand
      message(`Link: ${l}`);
    }
    return l;
  }

  function fail(name, error) {
    const why = error?.viewer ? error.message : error ? `${name}: ${error.message || error}`
                                                     : M.ccall('sv_message', 'string', [], []);
    message(`Could not open ${name}: ${why} — still showing the previous results.`, true);
    return false;
  }

  function screenshot(width, height, options = {}) {
    const ptr = M.ccall('sv_screenshot', 'number', ['number', 'number', 'number', 'number'],
                        [width, height, options.transparent ? 1 : 0,
                         options.legend === 'room' ? 2 : options.legend === false ? 0 : 1]);
    if (!ptr) throw new Error(M.ccall('sv_message', 'string', [], []));
    return M.HEAPU8.slice(ptr, ptr + M._sv_screenshot_size());
  }

  // ---- C++ -> controls ---------------------------------------------------------------------
  let lastHash = '', hashTimer = 0;
  const syncHooks = [];  // the analysis panel's (web/plots.js, web/chain-map.js): fn(info) after each sync

  function sync() {
    if (!M) return;
    const i = info();
    controls.show(Object.fromEntries(new URLSearchParams(state())), i);  // state() leaves out the defaults
    if (i.error) message(i.error, true);
    // A run at a URL: what it had fetched when its first frame was drawn (the tests read it).
    if (remote && remote.counter.atFirstDraw === undefined && i.stats.frames > 0 && !i.waiting)
      remote.counter.atFirstDraw = remote.counter.bytes;
    // Progress over the view: a file's bytes on their way, then the global range scan (the
    // first frame is drawn before it ends: the legend says how far it got).
    if (opening) loading(opening);
    else if (i.waiting) loading(`Reading ${i.source}…`);
    else if (!i.scan.done && i.legend && (i.legend.range === 'global' || i.legend.range === 'symmetric')) {
      loading(`Finding the field range: frame ${i.scan.frames} of ${i.frames}`, i.scan.frames, i.frames);
    } else loading('');

    for (const f of syncHooks) f(i);

    const hash = state();
    if (hash !== lastHash && !hashTimer) {  // at most 4 URL updates a second
      hashTimer = setTimeout(() => {
        hashTimer = 0;
        lastHash = state();
        history.replaceState(null, '', '#' + lastHash);
      }, 250);
    }
  }

  // ---- the controls' drawer (narrow and touch screens, viewer.css) and what the view shows
  // while it loads or when it cannot ---------------------------------------------------------
  function openPanel(open) {
    document.body.classList.toggle('panel-open', open);
    $('panel-toggle').setAttribute('aria-expanded', open ? 'true' : 'false');
    if (open) $('panel').querySelector('button, input, select').focus();
  }

  // A progress line over the view: text, and done of total (an indefinite bar when total is 0).
  function loading(text, done = 0, total = 0) {
    const box = $('loading'), bar = $('loading-bar');
    box.hidden = !text;
    if (!text) return;
    $('loading-text').textContent = text;
    if (total > 0) {
      bar.max = total;
      bar.value = Math.min(done, total);
    } else {
      bar.removeAttribute('value');
    }
  }

  // The view replaced by one sentence (and the detail in the status line) when it cannot run.
  function unavailable(sentence, detail) {
    const p = document.createElement('p');
    p.id = 'unavailable';
    p.setAttribute('role', 'alert');
    p.textContent = sentence;
    $('view').replaceChildren(p);
    $('panel').hidden = true;
    $('panel-toggle').hidden = true;
    $('status').textContent = detail;
  }
  const kNoWebGl = 'The 3D view needs WebGL, which this browser has turned off or cannot start here: ' +
    'turn on hardware acceleration (graphics acceleration) in the browser\'s settings, ' +
    'or open this page in another browser such as a current Firefox or Chrome.';

  // stripview.wasm fetched with its progress shown, compiled while it streams in (Emscripten's
  // instantiateWasm hook); a failure rejects `failed`.
  function wasmLoader(failed) {
    return (imports, receive) => {
      (async () => {
        const response = await fetch('stripview.wasm');
        if (!response.ok) throw new Error(`stripview.wasm: HTTP ${response.status}`);
        const total = Number(response.headers.get('content-length')) || 0;
        let got = 0;
        const counted = response.body.pipeThrough(new TransformStream({
          transform(chunk, out) {
            got += chunk.length;
            const mb = (n) => (n / 1e6).toFixed(1);  // number-format: before the module exists (its own download)
            loading(`Loading the viewer: ${mb(got)} of ${mb(total)} MB`, got, total);
            out.enqueue(chunk);
          },
        }));
        const { instance, module } = WebAssembly.instantiateStreaming
          ? await WebAssembly.instantiateStreaming(new Response(counted, { headers: { 'content-type': 'application/wasm' } }), imports)
          : await WebAssembly.instantiate(await new Response(counted).arrayBuffer(), imports);
        loading('Starting WebGL…');
        receive(instance, module);
      })().catch(failed);
      return {};
    };
  }

  // ---- controls -> C++ ---------------------------------------------------------------------
  function wire() {
    controls.wire();
    $('shot').addEventListener('click', () => {
      try {
        const png = screenshot(Number($('shot-width').value), Number($('shot-height').value),
                               { transparent: $('shot-transparent').checked, legend: $('shot-legend').checked });
        const a = document.createElement('a');
        a.href = URL.createObjectURL(new Blob([png], { type: 'image/png' }));
        a.download = 'stripview.png';
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 10000);
      } catch (e) {
        message(e.message, true);
      }
    });
    $('open-url').addEventListener('click', () => {
      const form = $('url-form');
      form.hidden = !form.hidden;
      $('open-url').setAttribute('aria-expanded', form.hidden ? 'false' : 'true');
      if (!form.hidden) $('url-input').focus();
    });
    $('url-form').addEventListener('submit', (e) => {
      e.preventDefault();
      $('url-form').hidden = true;
      $('open-url').setAttribute('aria-expanded', 'false');
      openUrl($('url-input').value.trim(), { follow: $('url-follow').checked });
    });
    $('copy-link').addEventListener('click', () => { copyLink(); });
    $('file').addEventListener('change', (e) => { if (e.target.files[0]) openFile(e.target.files[0]); e.target.value = ''; });

    const overlay = $('drop-overlay');
    document.addEventListener('dragover', (e) => { e.preventDefault(); overlay.hidden = false; });
    document.addEventListener('dragleave', (e) => { if (!e.relatedTarget) overlay.hidden = true; });
    document.addEventListener('drop', (e) => {
      e.preventDefault();
      overlay.hidden = true;
      if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
    });
    $('canvas').addEventListener('contextmenu', (e) => e.preventDefault());  // right drag pans
    // A press on the view gives it the keys (the pointer handlers' preventDefault would not).
    $('canvas').addEventListener('pointerdown', () => $('canvas').focus({ preventScroll: true }));
    // The native viewer's keys (src/viewer/keys.hpp, through sv_key) on the canvas, or on the
    // page when nothing has focus; a focused control keeps its own keys (space on a button,
    // arrows on a slider). s and v are the page's Save PNG and Record video; Escape closes
    // the controls' drawer.
    document.addEventListener('keydown', (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      if (e.key === 'Escape' && document.body.classList.contains('panel-open')) { openPanel(false); return; }
      if (e.target !== $('canvas') && e.target !== document.body) return;
      const page = { s: 'shot', v: 'record' };
      if (page[e.key]) { e.preventDefault(); $(page[e.key]).click(); return; }
      const rc = M.ccall('sv_key', 'number', ['string'], [e.key]);
      if (rc === 0) return;
      e.preventDefault();
      if (rc === 2) message(M.ccall('sv_message', 'string', [], []), true);
      sync();
    });
    $('panel-toggle').addEventListener('click', () => openPanel(!document.body.classList.contains('panel-open')));
    window.addEventListener('hashchange', () => {
      if (location.hash.slice(1) === lastHash) return;
      applyHash();
    });
  }

  // {software, renderer} of WebGL in this browser, from a throwaway context (null: none).
  function probeRenderer() {
    try {
      const gl = document.createElement('canvas').getContext('webgl');
      if (!gl) return null;
      const ext = gl.getExtension('WEBGL_debug_renderer_info');
      const renderer = `${gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER) || ''}`;  // a string or null
      gl.getExtension('WEBGL_lose_context')?.loseContext();  // browsers cap the live contexts
      return { renderer, software: /swiftshader|llvmpipe|softpipe|swrast|software|basic render/i.test(renderer) };
    } catch {
      return null;
    }
  }

  function applyHash() {
    const problems = M.ccall('sv_set_state', 'string', ['string'], [decodeURIComponent(location.hash.slice(1))]);
    if (problems) message(`Some of the view in the URL was not applied: ${problems}`, true);
    sync();
  }

  const ready = (async () => {
    loading('Loading the viewer…');
    try {
      let failed;
      const failure = new Promise((_, reject) => { failed = reject; });
      M = await Promise.race([createStripview({ svFiles: files.callbacks, svChanged: () => sync(), instantiateWasm: wasmLoader(failed) }),
                              failure]);
    } catch (e) {
      unavailable('The viewer could not load its WebAssembly module: reload the page, or open it in a current browser.',
                  `stripview.wasm: ${e.message || e}`);
      throw e;
    }
    // The browser's reason for refusing a context (Firefox and Chromium give one), for the status line.
    let refused = '';
    $('canvas').addEventListener('webglcontextcreationerror', (e) => { refused = e.statusMessage || ''; });
    // The URL's query and hash in the settings vocabulary: sv_start reads the start options
    // (canvas, webgl, links, across) from them, and makes the canvas without multisampling on
    // a software rasterizer (probeRenderer) or with aa=off.
    const probe = probeRenderer();
    controls.build();
    const rc = M.ccall('sv_start', 'number', ['string', 'string', 'string', 'number'],
      ['#canvas', decodeURIComponent(startQuery()), decodeURIComponent(location.hash.slice(1)),
       probe?.software ? 1 : 0]);
    if (rc) {
      const why = M.ccall('sv_message', 'string', [], []);
      if (rc === 2) {
        unavailable(kNoWebGl, `No WebGL: ${why}${refused ? ` (the browser says: ${refused})` : ''}`);
      } else {
        loading('');
        $('status').textContent = 'The viewer could not start: ' + why;
        message('The viewer could not start: ' + why, true);
      }
      throw new Error(why);
    }
    loading('');
    const start = info().start;
    if (start.canvas) {  // canvas=WxH: the drawing buffer's size, on the page as well
      const c = $('canvas');
      c.classList.add('fixed');
      c.style.width = `${start.canvas[0]}px`;
      c.style.height = `${start.canvas[1]}px`;
    }
    if (start.problems) message(`Some of the start options in the URL were not applied: ${start.problems}`, true);
    wire();
    if (location.hash.length > 1) applyHash();  // before anything awaits: sync() rewrites the hash
    sync();
    const query = new URLSearchParams(location.search);
    if (query.get('src')) await openUrl(query.get('src'), { follow: query.get('follow') === '1' });
    await video.wire();
  })();

  // The query as sv_start reads it: the start options, without the runs' ?src= and ?compare=
  // (the page's, and compare.js's) and follow=1 (following ?src=; the view key `follow` takes
  // frame or position, never 1).
  function startQuery() {
    const q = new URLSearchParams(location.search);
    q.delete('src');
    q.delete('compare');
    if (q.get('follow') === '1') q.delete('follow');
    return `${q}`;
  }

  window.stripview = {
    ready, set, command, state, info, openFile, openUrl, screenshot, link, copyLink,
    // What a run at a URL fetched so far: {bytes, requests, whole, atFirstDraw} (null for a local run).
    fetched: () => (remote ? { ...remote.counter } : null),
    following: () => followed !== 0, recordVideo: video.record, videoFormats: video.formats,
    pick: (x, y) => { const r = M.ccall('sv_pick', 'number', ['number', 'number'], [x, y]); sync(); return r; },
    // The selection of plates (the plots panel's): the core owns it (sv_info's selection).
    select: (plates) => { M.ccall('sv_select', null, ['string'], [plates.join(',')]); sync(); },
    module: () => M,
    onSync: (f) => { syncHooks.push(f); },
    // For web/compare.js: the same reading, and the release of a streamed file's slices.
    loadResults: files.load, releaseFile: files.release, urlFile: files.urlFile, message, sync,
  };
})();
