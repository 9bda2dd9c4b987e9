// Record video: C++ draws each frame (sv_record_frame, the viewer core of `stripview video`),
// the browser's WebCodecs encodes it, a muxer of web/package.json (bundled into the site:
// mp4-muxer.js, webm-muxer.js) writes the file. Put together by web/viewer.js:
//
//   const video = stripviewPage.video({ module: () => M, info, sync, fixed });
//   await video.wire();            // the Record video controls of web/index.html
//   const blob = await video.record({ format: 'webm', width, height, fps, sweep, onProgress });
//   const ok = await video.formats(1280, 720, 30);  // {webm: bool, mp4: bool}
'use strict';

(window.stripviewPage = window.stripviewPage || {}).video = ({ module, info, sync, fixed }) => {
  const $ = (id) => document.getElementById(id);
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
    const M = module();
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

  return { record: recordVideo, formats: videoFormats, wire: wireVideo };
};
