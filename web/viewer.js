// The page glue: HTML controls -> the C++ viewer (web/main.cpp, through ccall) and back.
// Every decision lives in C++; this file moves values, files and bytes.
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
// set(key, value), command(name), state(), info(), pick(x, y), screenshot(w, h, options),
// openFile(file), recordVideo(options) (a Blob), videoFormats() (which the browser encodes),
// onSync(fn) (fn(info) after every update: the analysis panel, web/plots.js); plots and
// chainMap are web/plots.js's and web/chain-map.js's.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  let M = null;  // the Emscripten module

  // ---- streaming results files (C++ asks through js_arrived / js_read_at / js_request) ----
  const kChunk = 1 << 20;          // each File slice reads at least this much (header, frames ahead)
  const kBudget = 256 * 1024 * 1024;  // bytes of File slices kept in JS memory
  const files = new Map();         // id -> {file, size, chunks: [{offset, bytes, used}], inflight}
  let nextFile = 1, useTick = 0;

  const svFiles = {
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
          M.HEAPU8.set(c.bytes.subarray(offset - c.offset, offset - c.offset + want), dst);
          c.used = ++useTick;
          return want;
        }
      }
      return -1;
    },
    request(id, offset, n) {
      const f = files.get(id);
      if (!f || offset >= f.size) return;
      const end = Math.min(f.size, offset + Math.max(n, kChunk));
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
        if (M) M._sv_data_arrived();
      });
      f.inflight.add(r);
    },
  };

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
  // Reads `file` into the viewer through the C++ entry points `svr` (streamed by slices) or
  // `csv` (read whole): sv_open_* for the run shown, sv_compare_* for the second one
  // (web/compare.js). Resolves to the streamed file's id (0 for a CSV); throws with the reason.
  const viewerError = () => Object.assign(new Error(M.ccall('sv_message', 'string', [], [])), { viewer: true });
  async function loadResults(file, svr, csv) {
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
  async function openFileNow(file) {
    try {
      const id = await loadResults(file, 'sv_open_svr', 'sv_open_csv');
      // The new chain is the only one: a second run compared with the old one is closed too.
      for (const old of [...files.keys()]) if (old !== id) files.delete(old);
      message('');
      $('source').textContent = file.name;
      document.dispatchEvent(new CustomEvent('stripview-opened'));
      sync();
      return true;
    } catch (e) {
      return fail(file.name, e);
    }
  }
  function fail(name, error) {
    const why = error?.viewer ? error.message : error ? `${name}: ${error.message || error}`
                                                     : M.ccall('sv_message', 'string', [], []);
    message(`Could not open ${name}: ${why} — still showing the previous results.`, true);
    return false;
  }

  function screenshot(width, height, options = {}) {
    const ptr = M.ccall('sv_screenshot', 'number', ['number', 'number', 'number', 'number'],
                        [width, height, options.transparent ? 1 : 0, options.legend === false ? 0 : 1]);
    if (!ptr) throw new Error(M.ccall('sv_message', 'string', [], []));
    return M.HEAPU8.slice(ptr, ptr + M._sv_screenshot_size());
  }

  // ---- Record video: C++ draws each frame (sv_record_frame), WebCodecs encodes, a muxer of
  // web/package.json (bundled into the site) writes the file ----------------------------------
  const kFormats = {
    webm: { codec: 'vp09.00.10.08', type: 'video/webm', name: 'WebM (VP9)' },
    mp4: { codec: 'avc1.640028', type: 'video/mp4', name: 'MP4 (H.264)' },
  };
  let recording = null;  // {cancelled} while one runs

  function encoderConfig(format, width, height, fps) {
    return { codec: kFormats[format].codec, width, height, framerate: fps, latencyMode: 'quality',
             bitrate: Math.max(1e6, Math.round(width * height * fps * 0.15)) };
  }
  // {webm: true|false, mp4: true|false} for the size and rate asked (or 1280x720 at 30).
  async function videoFormats(width = 1280, height = 720, fps = 30) {
    const r = {};
    for (const f of Object.keys(kFormats)) {
      try {
        r[f] = typeof VideoEncoder !== 'undefined' &&
          (await VideoEncoder.isConfigSupported(encoderConfig(f, width, height, fps))).supported === true;
      } catch (e) {
        r[f] = false;
      }
    }
    return r;
  }

  class Cancelled extends Error {}
  const tick = () => new Promise((r) => setTimeout(r, 0));

  // options: {format: 'webm' | 'mp4', width, height, fps, sweep: K (0: none), onProgress(done, total)}.
  async function recordVideo(options) {
    const { format = 'webm', width = 1280, height = 720, fps = 30, sweep = 0 } = options;
    if (recording) throw new Error('a recording is running');
    if (!kFormats[format]) throw new Error(`unknown video format ${format}`);
    if (typeof VideoEncoder === 'undefined') throw new Error('this browser has no WebCodecs VideoEncoder');
    const config = encoderConfig(format, width, height, fps);
    if (!(await VideoEncoder.isConfigSupported(config)).supported) {
      const other = format === 'webm' ? 'mp4' : 'webm';
      throw new Error(`this browser cannot encode ${kFormats[format].name} at ${width}x${height}, ${fps} fps; try ${kFormats[other].name}`);
    }
    const i0 = info();
    const n = M.ccall('sv_record_begin', 'number',
      ['number', 'number', 'number', 'number', 'number', 'number', 'number', 'number', 'number', 'number'],
      [sweep > 0 ? i0.time : i0.t0, i0.t1, i0.speed, fps, sweep > 0 ? 1 : 0, sweep, 2, width, height, 1]);
    if (n < 0) throw new Error(M.ccall('sv_message', 'string', [], []));
    const run = recording = { cancelled: false };
    const mp4 = format === 'mp4';
    const target = mp4 ? new Mp4Muxer.ArrayBufferTarget() : new WebMMuxer.ArrayBufferTarget();
    const muxer = mp4
      ? new Mp4Muxer.Muxer({ target, video: { codec: 'avc', width, height, frameRate: fps }, fastStart: 'in-memory' })
      : new WebMMuxer.Muxer({ target, video: { codec: 'V_VP9', width, height, frameRate: fps } });
    let failure = null;
    const encoder = new VideoEncoder({ output: (chunk, meta) => muxer.addVideoChunk(chunk, meta), error: (e) => { failure = e; } });
    try {
      encoder.configure(config);
      for (let i = 0; i < n; ++i) {
        let ptr = 0;
        while (!M._sv_record_ready(i)) {  // a streamed file: its bytes are asked for and on their way
          if (run.cancelled) throw new Cancelled('cancelled');
          await new Promise((r) => setTimeout(r, 20));
        }
        if (run.cancelled) throw new Cancelled('cancelled');
        ptr = M.ccall('sv_record_frame', 'number', ['number'], [i]);
        if (!ptr) throw new Error(M.ccall('sv_message', 'string', [], []));
        const frame = new VideoFrame(M.HEAPU8.slice(ptr, ptr + width * height * 4), {
          format: 'RGBA', codedWidth: width, codedHeight: height,
          timestamp: Math.round(i * 1e6 / fps), duration: Math.round(1e6 / fps) });
        encoder.encode(frame, { keyFrame: i % (2 * fps) === 0 });
        frame.close();
        if (options.onProgress) options.onProgress(i + 1, n);
        while (encoder.encodeQueueSize > 2 && !failure) await tick();
        await tick();  // the page stays responsive: progress, Cancel
        if (failure) throw failure;
      }
      await encoder.flush();
      if (failure) throw failure;
      muxer.finalize();
      return new Blob([target.buffer], { type: kFormats[format].type });
    } finally {
      if (encoder.state !== 'closed') encoder.close();
      M.ccall('sv_record_end', null, [], []);
      recording = null;
      sync();
    }
  }

  async function wireVideo() {
    const status = $('video-status'), record = $('record'), cancel = $('record-cancel');
    const formats = await videoFormats();
    for (const opt of $('video-format').options) {
      if (!formats[opt.value]) { opt.disabled = true; opt.textContent += ' (no encoder in this browser)'; }
    }
    const usable = Object.keys(formats).filter((f) => formats[f]);
    if (usable.length === 0) {
      record.disabled = true;
      status.textContent = 'This browser has no WebCodecs video encoder: record with `stripview video` instead.';
      return;
    }
    if (!formats[$('video-format').value]) $('video-format').value = usable[0];
    record.addEventListener('click', async () => {
      const format = $('video-format').value;
      record.disabled = true;
      cancel.disabled = false;
      try {
        const blob = await recordVideo({
          format, width: Number($('video-width').value), height: Number($('video-height').value),
          fps: Number($('video-fps').value), sweep: Number($('video-sweep').value) || 0,
          onProgress: (done, total) => { status.textContent = `Recording: frame ${done} of ${total}`; },
        });
        status.textContent = `Recorded ${fixed(blob.size / 1e6, 1)} MB.`;
        const a = document.createElement('a');
        a.href = URL.createObjectURL(blob);
        a.download = `stripview.${format}`;
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 10000);
      } catch (e) {
        status.textContent = e instanceof Cancelled ? 'Recording cancelled: nothing saved.' : `Recording failed: ${e.message}`;
      } finally {
        record.disabled = false;
        cancel.disabled = true;
      }
    });
    cancel.addEventListener('click', () => { if (recording) recording.cancelled = true; });
  }

  // ---- C++ -> controls ---------------------------------------------------------------------
  let lastHash = '', hashTimer = 0;
  const syncHooks = [];  // the analysis panel's (web/plots.js, web/chain-map.js): fn(info) after each sync

  // ---- the settings' controls, made from the vocabulary's table (sv_settings_table,
  // viewer/settings.hpp): menus, labels and defaults; index.html holds only the elements --------
  let table = {};  // key -> {type, default, choices: [{value, label, menu}], ...}
  const kMenus = ['mode', 'normal', 'map', 'range', 'pulleys', 'speed'];  // <select id=KEY>
  const kFlags = ['rigid', 'overlay', 'field', 'loop', 'pins'];         // <input type=checkbox id=KEY>
  const settingOf = (s, k) => s[k] ?? table[k].default;  // state() leaves out what is at its default

  function buildControls() {
    const keys = JSON.parse(M.ccall('sv_settings_table', 'string', [], []));
    table = Object.fromEntries(keys.map((k) => [k.name, k]));
    const options = (k) => table[k].choices.filter((c) => c.menu).map((c) => new Option(c.label, c.value));
    for (const k of kMenus) $(k).replaceChildren(...options(k));
    // Tracking: none (track=-1), or the picked plate with one of follow's choices.
    $('track').replaceChildren(new Option(table.track.choices[0].label, 'off'), ...options('follow'));
    for (const c of table.view.choices) {  // the preset views, before Fit
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.view = c.value;
      b.textContent = c.label;
      $('fit').before(b);
    }
    showSettings({});
  }

  // The settings `s` (state()'s keys) on the controls, the defaults where `s` has none.
  function showSettings(s) {
    for (const k of [...kMenus, ...kFlags]) setControl(k, settingOf(s, k));
    setControl('lod', settingOf(s, 'lod') === 'off' ? '0' : '1');
    setControl('track', settingOf(s, 'track') === '-1' ? 'off' : settingOf(s, 'follow'));
    setControl('zoom-auto', settingOf(s, 'zoom') === 'auto' ? '1' : '0');
  }

  function setControl(id, value) {
    const el = $(id);
    if (!el || el === document.activeElement) return;  // never fight the user's hand
    if (el.type === 'checkbox') el.checked = value === '1';
    else el.value = value;
  }

  // The fields and the kinematic quantities of the open chain, the shown one selected.
  function colorMenu(i) {
    const menu = $('colorby');
    const options = i.colorOptions || [];
    const key = options.map((o) => o.value).join('\n');
    if (menu.dataset.options !== key) {
      menu.replaceChildren(...options.map((o) => new Option(o.label, o.value)));
      menu.dataset.options = key;
    }
    if (i.colorBy) menu.value = i.colorBy;
  }

  function sync() {
    if (!M) return;
    const s = Object.fromEntries(new URLSearchParams(state()));
    const i = info();
    // Auto: the controls show the factor drawn.
    const zoomText = s.zoom === 'auto' ? fmt(i.zoom) : s.zoom;
    const zoom = Number(zoomText);
    setControl('zoom-value', zoomText);
    setControl('zoom', Math.log10(Math.min(1000, Math.max(1, zoom))));
    showSettings(s);
    colorMenu(i);
    const time = $('time');
    time.min = i.t0;
    time.max = i.t1;
    setControl('time', i.time);
    $('time-value').textContent = `t = ${fixed(i.time, 4)} s · frame ${i.frame + 1} / ${i.frames}`;
    const play = $('play');
    play.textContent = i.playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', i.playing ? 'true' : 'false');

    const legend = $('legend');
    legend.hidden = !i.legend;
    if (i.legend) {
      $('legend-title').textContent = i.legend.title;
      $('legend-bar').style.background = i.legend.gradient;
      const ticks = $('legend-ticks').children;
      for (let k = 0; k < 3; ++k) ticks[k].textContent = i.legend.ticks[k];
      $('legend-range').textContent = i.legend.range === 'global'
        ? (i.scan.done ? 'range over all frames' : `range over ${i.scan.frames} of ${i.frames} frames so far`)
        : 'range of this frame';
    }

    const dl = $('picked');
    dl.replaceChildren();
    const row = (k, v) => {
      const dt = document.createElement('dt'); dt.textContent = k;
      const dd = document.createElement('dd'); dd.textContent = v;
      dl.append(dt, dd);
    };
    const p = i.picked;
    const b = i.pickedBody;
    if (b) {
      row(b.kind, `${b.body} (${b.type})`);
    } else if (!p) {
      row('none', 'click a plate');
    } else {
      row('plate', `${p.plate} (${p.type})`);
      row('strain', fmt(p.strain));
      row('twist', `${fmt(p.twist)} rad`);
      row('slopes', `${fmt(p.du0)}, ${fmt(p.du1)} rad`);
      row(p.field || 'field', `${fmt(p.f0)} … ${fmt(p.f1)} ${p.unit}`);
      if (!p.valid) row('note', 'not finite in this frame (not drawn)');
    }

    const st = i.stats;
    // fps: frames the page presented over the last second; ms: the CPU side of the last one.
    // GPU: EXT_disjoint_timer_query's time of the last frame read back, where the context has it.
    const gpu = M.svGpu;
    const gpuText = !gpu ? '' : !gpu.supported ? 'GPU time n/a (no EXT_disjoint_timer_query) · '
      : gpu.ms === null ? '' : `${fixed(gpu.ms, 1)} ms GPU · `;
    let status = `${i.plates} plates · ${st.drawCalls} draw calls · ${fixed(st.fps, 1)} fps · ` +
                 `${fixed(st.ms, 1)} ms CPU · ${gpuText}` +
                 `zoom ${fmt(i.zoom)}× · ${i.batching} · ${i.context}`;
    if (i.lost) status = 'WebGL context lost: waiting for the browser to restore it · ' + status;
    if (i.waiting) status = 'reading the file… · ' + status;
    if (i.restores) status += ` · context restored ${i.restores}×`;
    if (i.antialias) status += ` · antialias: ${i.antialias.mode}`;
    if (i.lod) status += ` · level of detail: ${i.lod.mode}`;
    $('status').textContent = status;
    if (i.error) message(i.error, true);
    // Progress over the view: a file's bytes on their way, then the global range scan (the
    // first frame is drawn before it ends: the legend says how far it got).
    if (opening) loading(opening);
    else if (i.waiting) loading(`Reading ${i.source}…`);
    else if (!i.scan.done && i.legend && i.legend.range === 'global') {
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
    for (const id of ['first', 'prev', 'next', 'last', 'fit']) $(id).addEventListener('click', () => command(id));
    $('play').addEventListener('click', () => command('toggle'));
    for (const b of document.querySelectorAll('[data-view]')) b.addEventListener('click', () => set('view', b.dataset.view));
    $('time').addEventListener('input', (e) => set('time', e.target.value));
    $('zoom').addEventListener('input', (e) => {
      const z = Math.pow(10, Number(e.target.value));
      $('zoom-value').value = fmt(z);
      set('zoom', fmt(z));
    });
    $('zoom-value').addEventListener('change', (e) => set('zoom', e.target.value));
    $('zoom-auto').addEventListener('change', (e) => set('zoom', e.target.checked ? 'auto' : $('zoom-value').value));
    $('track').addEventListener('change', (e) => {  // the tracking camera: settings track, follow
      const picked = info().picked;
      if (e.target.value !== 'off' && !picked) message('Pick a plate to track first.', true);
      const problems = M.ccall('sv_set_state', 'string', ['string'], [e.target.value === 'off' || !picked
        ? 'track=-1' : `track=${picked.plate}&follow=${e.target.value}`]);
      if (problems) message(problems, true);
      sync();
    });
    for (const id of ['mode', 'normal', 'map', 'range', 'speed']) $(id).addEventListener('change', (e) => set(id, e.target.value));
    for (const id of ['rigid', 'overlay', 'field', 'loop']) $(id).addEventListener('change', (e) => set(id, e.target.checked ? 1 : 0));
    $('lod').addEventListener('change', (e) => set('lod', e.target.checked ? 'auto' : 'off'));
    $('pins').addEventListener('change', (e) => set('pins', e.target.checked ? 1 : 0));
    $('pulleys').addEventListener('change', (e) => set('pulleys', e.target.value));
    $('colorby').addEventListener('change', (e) => set('colorby', e.target.value));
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
      M = await Promise.race([createStripview({ svFiles, svChanged: () => sync(), instantiateWasm: wasmLoader(failed) }),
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
    buildControls();
    const rc = M.ccall('sv_start', 'number', ['string', 'string', 'string', 'number'],
      ['#canvas', decodeURIComponent(location.search.slice(1)), decodeURIComponent(location.hash.slice(1)),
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
    await wireVideo();
  })();

  window.stripview = {
    ready, set, command, state, info, openFile, screenshot, recordVideo, videoFormats,
    pick: (x, y) => { const r = M.ccall('sv_pick', 'number', ['number', 'number'], [x, y]); sync(); return r; },
    // The selection of plates (the plots panel's): the core owns it (sv_info's selection).
    select: (plates) => { M.ccall('sv_select', null, ['string'], [plates.join(',')]); sync(); },
    module: () => M,
    onSync: (f) => { syncHooks.push(f); },
    // For web/compare.js: the same reading, and the release of a streamed file's slices.
    loadResults, releaseFile: (id) => files.delete(id), message, sync,
  };
})();
