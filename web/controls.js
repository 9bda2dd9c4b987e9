// The page's controls and readouts, both ways: the settings' controls made from the settings
// table (sv_settings_table, viewer/settings.hpp: menus, labels, defaults; web/index.html holds
// only the elements), the settings and sv_info shown on them (time, legend, the picked plate,
// the status line; every number by the C++ formatter), and the controls' changes sent back as
// settings and commands. Put together by web/viewer.js:
//
//   const controls = stripviewPage.controls({ module: () => M, set, command, message, sync, info, fmt, fixed });
//   controls.build();       // once the module is made, before the viewer starts
//   controls.wire();        // once it has started
//   controls.show(s, i);    // s: state()'s keys, i: info(), after every change
'use strict';

(window.stripviewPage = window.stripviewPage || {}).controls = ({ module, set, command, message, sync, info, fmt, fixed }) => {
  const $ = (id) => document.getElementById(id);
  let table = {};  // key -> {type, default, choices: [{value, label, menu}], ...}
  const kMenus = ['mode', 'normal', 'map', 'range', 'pulleys', 'speed'];  // <select id=KEY>
  const kFlags = ['rigid', 'overlay', 'field', 'bodyfield', 'loop', 'pins'];  // <input type=checkbox id=KEY>
  const settingOf = (s, k) => s[k] ?? table[k].default;  // state() leaves out what is at its default
  const box = (k) => table[k].checkbox;  // {on, off}: the values the key's checkbox sets
  const noTrack = () => table.track.choices[0].value;  // track's one choice: no plate

  function buildControls() {
    const keys = JSON.parse(module().ccall('sv_settings_table', 'string', [], []));
    table = Object.fromEntries(keys.map((k) => [k.name, k]));
    const options = (k) => table[k].choices.filter((c) => c.menu).map((c) => new Option(c.label, c.value));
    for (const k of kMenus) $(k).replaceChildren(...options(k));
    // Tracking: none (track=-1), or the picked plate with one of follow's choices.
    $('track').replaceChildren(new Option(table.track.choices[0].label, noTrack()), ...options('follow'));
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
    setControl('lod', settingOf(s, 'lod') === box('lod').off ? '0' : '1');
    setControl('track', settingOf(s, 'track') === noTrack() ? noTrack() : settingOf(s, 'follow'));
    setControl('zoom-auto', settingOf(s, 'zoom') === box('zoom').on ? '1' : '0');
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

  // The settings `s` and the viewer's info `i` on the controls and readouts.
  // The camera fit leaves the HTML legend's box free (viewer/picture_layout.hpp): the box in
  // the canvas's pixels from its top left, none while hidden; told again when it moves.
  let reserved = '';
  function reserveLegend(legend) {
    const canvas = $('canvas');
    let box = [0, 0, 0, 0];
    const c = canvas.getBoundingClientRect();
    if (!legend.hidden && c.width > 0 && c.height > 0) {
      const l = legend.getBoundingClientRect();
      const kx = canvas.width / c.width, ky = canvas.height / c.height;
      box = [(l.left - c.left) * kx, (l.top - c.top) * ky, (l.right - c.left) * kx, (l.bottom - c.top) * ky].map(Math.round);
    }
    if (box.join(',') === reserved) return;
    reserved = box.join(',');
    module().ccall('sv_reserve', null, ['number', 'number', 'number', 'number'], box);
  }

  function show(s, i) {
    // Auto: the controls show the factor drawn.
    const zoomText = s.zoom === box('zoom').on ? fmt(i.zoom) : s.zoom;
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

    // The round ticks the C++ legend has (image/legend.hpp), each at its place along the bar.
    const bar = (prefix, l) => {
      $(`${prefix}-title`).textContent = l.title;
      $(`${prefix}-bar`).style.background = l.gradient;
      const box = $(`${prefix}-ticks`);
      while (box.children.length < l.ticks.length) box.append(document.createElement('span'));
      while (box.children.length > l.ticks.length) box.lastChild.remove();
      l.ticks.forEach((label, k) => {
        box.children[k].textContent = label;
        box.children[k].style.left = `${100 * l.at[k]}%`;
      });
    };
    const legend = $('legend');
    legend.hidden = !i.legend && !i.bodyLegend;
    $('legend-field').hidden = !i.legend;
    $('body-legend').hidden = !i.bodyLegend;
    if (i.bodyLegend) bar('body-legend', i.bodyLegend);  // the pins' and sheaves' field (bodyfield=1)
    if (i.legend) {
      bar('legend', i.legend);
      const ofRun = i.legend.range === 'global' || i.legend.range === 'symmetric';
      const centred = i.legend.range === 'symmetric' ? ', centred at 0' : '';
      $('legend-range').textContent = ofRun
        ? (i.scan.done ? `range over all frames${centred}` : `range over ${i.scan.frames} of ${i.frames} frames so far${centred}`)
        : i.legend.range === 'fixed' ? 'fixed range' : 'range of this frame';
    }
    reserveLegend(legend);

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
    const gpu = module().svGpu;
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
  }

  // The controls -> the viewer: each is a settings key or a command (viewer/keys.hpp's names).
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
    $('zoom-auto').addEventListener('change', (e) => set('zoom', e.target.checked ? box('zoom').on : $('zoom-value').value));
    $('track').addEventListener('change', (e) => {  // the tracking camera: settings track, follow
      const picked = info().picked;
      const off = e.target.value === noTrack();
      if (!off && !picked) message('Pick a plate to track first.', true);
      const problems = module().ccall('sv_set_state', 'string', ['string'], [off || !picked
        ? `track=${noTrack()}` : `track=${picked.plate}&follow=${e.target.value}`]);
      if (problems) message(problems, true);
      sync();
    });
    for (const id of ['mode', 'normal', 'map', 'range', 'speed']) $(id).addEventListener('change', (e) => set(id, e.target.value));
    for (const id of ['rigid', 'overlay', 'field', 'bodyfield', 'loop']) $(id).addEventListener('change', (e) => set(id, e.target.checked ? 1 : 0));
    $('lod').addEventListener('change', (e) => set('lod', e.target.checked ? box('lod').on : box('lod').off));
    $('pins').addEventListener('change', (e) => set('pins', e.target.checked ? 1 : 0));
    $('pulleys').addEventListener('change', (e) => set('pulleys', e.target.value));
    $('colorby').addEventListener('change', (e) => set('colorby', e.target.value));
  }

  return { build: buildControls, show, wire };
};
