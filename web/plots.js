// The plots panel (next to the 3D view): time histories of the picked plates, drawn with uPlot
// (web/package.json, bundled into the site), one chart per quantity and one curve per plate.
// The numbers come from the C++ library (web/analysis.cpp: the code of `stripview history`);
// this file only asks for them, draws them and links the time both ways: the viewer's time is
// a magenta line on every chart, a press or drag in a chart sets it.
//
// The plates shown are the viewer's selection (sv_info's `selection`, owned by the C++ core:
// viewer/gestures.hpp): a click on a plate in the 3D view shows its history; shift-click adds
// a plate (or takes it away again). A click on a pin or sheave of a run whose bodies carry a
// field adds its field over time (`stripview history --body-field --bodies N`'s column). While two runs are compared (web/compare.js) the C++ side gives A, B and A - B
// (`stripview history A --compare B`'s columns): A solid and B dashed in one chart per
// quantity, A - B in its own. window.stripview.plots is the panel's API (the browser tests use it).
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const kCursor = '#ff00ff';  // the time line: no curve of the palette below comes near it
  // The curves' colours: analysis/plot.hpp's seriesColor (Okabe-Ito), from C++ once the module is up.
  let kPalette = ['#000000'];
  let M = null, sv = null;
  const st = {
    plates: [], bodies: [], picked: null, quantities: ['strain'], charts: [], history: null, job: 0, time: NaN,
    source: '', compare: '', done: false,
  };

  const ccall = (name, ret, types, args) => M.ccall(name, ret, types, args);
  const status = (text) => { $('plots-status').textContent = text; };

  // ---- the history, from C++ -------------------------------------------------------------
  function refresh() {
    const job = ++st.job;
    st.done = false;
    const plates = st.quantities.length ? st.plates : [];
    if (plates.length === 0 && st.bodies.length === 0) {
      st.history = null;
      draw();
      status(st.plates.length ? 'tick a quantity' : 'click a plate in the view (shift-click adds one), or a pin');
      return;
    }
    if (ccall('sv_history_start', 'number', ['string', 'string', 'string'],
              [plates.join(','), st.quantities.join(','), st.bodies.join(',')])) {
      status(ccall('sv_analysis_message', 'string', [], []));
      return;
    }
    const pump = () => {
      if (job !== st.job) return;  // asked again meanwhile
      const rc = ccall('sv_history_step', 'number', [], []);
      if (rc < 0) { status(ccall('sv_analysis_message', 'string', [], [])); return; }
      if (rc === 0) {
        status(`reading the history: ${Math.round(100 * ccall('sv_history_progress', 'number', [], []))} %`);
        setTimeout(pump, 0);
        return;
      }
      st.history = JSON.parse(ccall('sv_history_json', 'string', [], []));
      st.done = true;
      status('shift-click a plate to add it');
      draw();
    };
    pump();
  }

  // ---- the charts (uPlot) ----------------------------------------------------------------
  // The viewer's time as a vertical line over the plot area.
  const cursorPlugin = () => ({
    hooks: {
      draw: (u) => {
        if (!Number.isFinite(st.time)) return;
        const x = Math.round(u.valToPos(st.time, 'x', true));
        const { top, height } = u.bbox;
        const ctx = u.ctx;
        ctx.save();
        ctx.fillStyle = kCursor;
        ctx.fillRect(x - Math.round(devicePixelRatio), top, Math.max(2, Math.round(2 * devicePixelRatio)), height);
        ctx.restore();
      },
    },
  });

  // Tick labels from the C++ formatter (web/format.cpp: io/number_format.hpp's tickLabels,
  // the labels of `stripview history`'s PNG and SVG): the digits the step needs, all alike
  // (uPlot's own keep three decimals, so a strain axis in steps of 0.0005 read 0, 0.001, 0.001,
  // 0.002, 0.002), in powers of ten where the values are large or small. The ticks go over as
  // doubles in the module's memory; null (no tick) is NaN there and "" back.
  function tickLabels(u, splits) {
    const n = splits.length;
    if (n === 0) return [];
    const at = M._malloc(8 * n);
    try {
      new Float64Array(M.HEAPU8.buffer, at, n).set(splits.map((v) => (v == null ? NaN : v)));
      return JSON.parse(ccall('sv_tick_labels', 'string', ['number', 'number'], [at, n]));
    } finally {
      M._free(at);
    }
  }

  // A press or a drag in the plot area sets the viewer's time.
  function linkTime(u) {
    let down = false;
    const setFrom = (e) => {
      const r = u.over.getBoundingClientRect();
      const t = u.posToVal(Math.min(r.width, Math.max(0, e.clientX - r.left)), 'x');
      if (Number.isFinite(t)) sv.set('time', t);
    };
    u.over.addEventListener('pointerdown', (e) => { down = true; u.over.setPointerCapture(e.pointerId); setFrom(e); });
    u.over.addEventListener('pointermove', (e) => { if (down) setFrom(e); });
    u.over.addEventListener('pointerup', () => { down = false; });
    u.over.addEventListener('pointercancel', () => { down = false; });
  }

  function draw() {
    for (const c of st.charts) c.destroy();
    st.charts = [];
    const box = $('plots');
    box.replaceChildren();
    const h = st.history;
    if (!h) { $('plots-legend').replaceChildren(); return; }
    // One chart per quantity, in the columns' order; curves per plate.
    const order = [];
    for (const c of h.columns) if (!order.includes(c.quantity)) order.push(c.quantity);
    const plates = [...new Set(h.columns.map(who))];
    const run = (c) => (c.name.match(/^(A - B |A |B )/) || [''])[0];  // comparing: whose column
    const width = Math.max(200, box.clientWidth - 4);
    const height = Math.max(90, Math.floor((box.clientHeight - 4) / order.length));
    legend(h);
    for (const q of order) {
      const cols = h.columns.map((c, i) => ({ ...c, i })).filter((c) => c.quantity === q);
      const name = cols[0].name.slice(run(cols[0]).length);
      const label = run(cols[0]).replace(/^[AB] $/, '') + name.slice(name.indexOf(' ', 6) + 1);  // "plate 5 strain" -> "strain"
      const opts = {
        width, height,
        legend: { show: false },  // one legend for every chart: #plots-legend
        cursor: { drag: { x: false, y: false }, points: { show: false } },
        scales: { x: { time: false } },
        axes: [{ values: tickLabels, ...(q === order[order.length - 1] ? { label: 'time [s]', size: 34, labelSize: 16 } : { size: 28 }) },
               { label, size: 64, labelSize: 16, values: tickLabels }],
        series: [{ label: 'time [s]' },
                 ...cols.map((c) => ({ label: `${run(c)}${who(c)}`, width: 1.5, spanGaps: false,
                                       stroke: kPalette[plates.indexOf(who(c)) % kPalette.length],
                                       dash: run(c) === 'B ' ? [6, 4] : undefined, points: { show: false } }))],
        plugins: [cursorPlugin()],
      };
      const data = [h.time, ...cols.map((c) => h.values[c.i].map((v) => (v === null ? null : v)))];
      const div = document.createElement('div');
      div.className = 'plot';
      div.dataset.quantity = q;
      box.append(div);
      const u = new uPlot(opts, data, div);
      linkTime(u);
      st.charts.push(u);
    }
  }

  // A column's curve: its plate's, or its body's (the bodies' field, `history --body-field`).
  const who = (c) => (c.body != null ? `body ${c.body}` : `plate ${c.plate}`);

  // The plates' (and bodies') colours, once for every chart.
  function legend(h) {
    const plates = [...new Set(h.columns.map(who))];
    const spans = plates.map((p, k) => {
      const span = document.createElement('span');
      span.style.color = kPalette[k % kPalette.length];
      span.textContent = `\u25a0 ${p}`;
      return span;
    });
    if (h.columns.some((c) => c.name.startsWith('B '))) {
      const runs = document.createElement('span');
      runs.textContent = 'A solid, B dashed';
      spans.push(runs);
    }
    $('plots-legend').replaceChildren(...spans);
  }

  function csv() {
    if (!st.done) return '';
    return ccall('sv_history_csv', 'string', [], []);
  }

  function download() {
    const text = csv();
    if (!text) return;
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type: 'text/csv' }));
    a.download = `history-plates-${st.plates.join('-')}.csv`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  // ---- the quantities' checkboxes ---------------------------------------------------------
  function quantityBoxes() {
    const list = JSON.parse(ccall('sv_quantities', 'string', [], []));
    const box = $('plots-quantities');
    const key = list.map((q) => q.value).join('\n');
    if (box.dataset.options === key) return;
    box.dataset.options = key;
    st.quantities = st.quantities.filter((q) => list.some((o) => o.value === q));
    if (st.quantities.length === 0 && list.length) st.quantities = [list.find((o) => o.value === 'strain')?.value || list[0].value];
    box.replaceChildren(...list.map((o) => {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.value = o.value;
      input.checked = st.quantities.includes(o.value);
      input.addEventListener('change', () => {
        st.quantities = [...box.querySelectorAll('input:checked')].map((i) => i.value);
        refresh();
      });
      label.append(input, ` ${o.label}`);
      return label;
    }));
  }

  // ---- the viewer -> the panel ------------------------------------------------------------
  function onSync(i) {
    const source = `${i.source}|${i.plates}|${i.frames}|${i.t0}|${i.t1}`;
    const selection = i.selection || [];
    let again = false;
    if (source !== st.source) {  // another chain: its quantities
      st.source = source;
      st.compare = i.compare;
      quantityBoxes();
      again = true;
    } else if (i.compare !== st.compare) {  // B opened or closed: the same plates, A (B, A - B)
      st.compare = i.compare;
      again = true;
    }
    if (selection.join(',') !== st.plates.join(',')) {
      st.plates = [...selection];
      again = true;
    }
    // A picked pin or sheave of a run whose bodies carry a field: its field over time.
    const picked = i.bodyField && i.pickedBody ? i.pickedBody.body : null;
    if (picked !== st.picked) {
      st.picked = picked;
      st.bodies = picked === null ? [] : [picked];
      again = true;
    }
    if (again) refresh();
    if (i.time !== st.time) {
      st.time = i.time;
      for (const u of st.charts) u.redraw(false, false);
    }
  }

  window.stripview.ready.then(() => {
    sv = window.stripview;
    M = sv.module();
    kPalette = JSON.parse(ccall('sv_series_colors', 'string', [], []));
    $('plots-csv').addEventListener('click', download);
    new ResizeObserver(() => { if (st.charts.length) draw(); }).observe($('plots'));
    sv.onSync(onSync);
    onSync(sv.info());
  }, () => { $('analysis').hidden = true; });

  window.stripview.plots = {
    plates: () => [...st.plates],
    bodies: () => [...st.bodies],
    setPlates(list) { sv.select(list.map(Number)); },  // the viewer's selection, then onSync
    quantities: () => [...st.quantities],
    setQuantities(list) {
      st.quantities = [...list];
      for (const i of $('plots-quantities').querySelectorAll('input')) i.checked = st.quantities.includes(i.value);
      refresh();
    },
    done: () => st.done,
    csv,
    // Curves drawn per chart (uPlot's series less the x one), for the tests.
    curves: () => st.charts.map((u) => u.series.length - 1),
    // The value axis's tick labels as drawn per chart (uPlot's axis._values), for the tests.
    tickLabels: () => st.charts.map((u) => [...(u.axes[1]._values || [])]),
  };
})();
