// The chain map beside the plots: a quantity over time (rows, time down) and across the chain
// (by plate, or by position along the chain's path), the picture `stripview map` draws (axes,
// colour bar) made by the C++ library (web/analysis.cpp) and put on a canvas. Hovering reads
// a cell (plate or position, time, value); a click sets the viewer's time and, by plate,
// picks that plate in the 3D view. "Go to worst plate" picks the plate of largest |value|
// over the run and goes to its time. The viewer's time is a magenta line across the map.
// While two runs are compared the map is A - B (`stripview map A --compare B`: coolwarm,
// centred at zero), its worst plate that of largest |A - B|; closing the compare, A again.
// window.stripview.chainMap is the API the browser tests use.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  let M = null, sv = null;
  const st = { job: 0, info: null, image: null, time: NaN, source: '', width: 0, height: 0, pending: false };
  const ccall = (name, ret, types, args) => M.ccall(name, ret, types, args);
  // Numbers as text by the C++ formatter (web/format.cpp), as the legend and `stripview map`.
  const fmt = (v) => ccall('sv_format_value', 'string', ['number', 'number'], [v === null ? NaN : v, 4]);
  const fixed = (v, decimals) => ccall('sv_format_fixed', 'string', ['number', 'number'], [v, decimals]);

  function start() {
    const job = ++st.job;
    st.info = null;
    const canvas = $('chain-map');
    st.width = Math.max(160, Math.round(canvas.clientWidth));
    st.height = Math.max(120, Math.round(canvas.clientHeight));
    canvas.width = st.width;
    canvas.height = st.height;
    const q = $('map-quantity').value, by = $('map-by').value;
    if (!q) return;
    if (ccall('sv_map_start', 'number', ['string', 'string', 'number', 'number'], [q, by, 400, st.height])) {
      $('map-readout').textContent = ccall('sv_analysis_message', 'string', [], []);
      return;
    }
    const pump = () => {
      if (job !== st.job) return;
      const rc = ccall('sv_map_step', 'number', [], []);
      if (rc < 0) { $('map-readout').textContent = ccall('sv_analysis_message', 'string', [], []); return; }
      if (rc === 0) {
        $('map-readout').textContent = `reading the map: ${Math.round(100 * ccall('sv_map_progress', 'number', [], []))} %`;
        setTimeout(pump, 0);
        return;
      }
      picture();
      $('map-readout').textContent = 'hover for values; click to go there';
    };
    pump();
  }

  function picture() {
    const ptr = ccall('sv_map_image', 'number', ['number', 'number', 'string'],
                      [st.width, st.height, new URLSearchParams(ccall('sv_state', 'string', [], [])).get('map') || 'viridis']);
    if (!ptr) { $('map-readout').textContent = ccall('sv_analysis_message', 'string', [], []); return; }
    st.image = new ImageData(new Uint8ClampedArray(M.HEAPU8.slice(ptr, ptr + st.width * st.height * 4).buffer),
                             st.width, st.height);
    st.info = JSON.parse(ccall('sv_map_info', 'string', ['number', 'number'], [st.width, st.height]));
    $('worst').disabled = !st.info.worst;
    paint();
  }

  // The picture, and the viewer's time as a line across the rows.
  function paint() {
    const canvas = $('chain-map');
    const ctx = canvas.getContext('2d');
    if (!st.image) { ctx.clearRect(0, 0, canvas.width, canvas.height); return; }
    ctx.putImageData(st.image, 0, 0);
    const i = st.info, a = i.area;
    if (!Number.isFinite(st.time) || i.rows === 0) return;
    const t0 = i.time[0], t1 = i.time[i.rows - 1];
    const step = i.rows > 1 ? (t1 - t0) / (i.rows - 1) : 1;
    const y = a.y0 + ((st.time - (t0 - step / 2)) / (step * i.rows)) * (a.y1 - a.y0);
    ctx.fillStyle = '#ff00ff';
    ctx.fillRect(a.x0, Math.round(y) - 1, a.x1 - a.x0, 2);
  }

  // The cell under canvas pixel (x, y), or null off the cells.
  function cellAt(x, y) {
    const i = st.info;
    if (!i || i.rows === 0) return null;
    const a = i.area;
    if (x < a.x0 || x >= a.x1 || y < a.y0 || y >= a.y1) return null;
    const column = Math.min(i.columns - 1, Math.floor(((x - a.x0) / (a.x1 - a.x0)) * i.columns));
    const row = Math.min(i.rows - 1, Math.floor(((y - a.y0) / (a.y1 - a.y0)) * i.rows));
    return { row, column, time: i.time[row], value: ccall('sv_map_value', 'number', ['number', 'number'], [row, column]) };
  }

  function where(c) {
    return st.info.by === 'plate' ? `plate ${c.column}`
      : `s = ${fixed((c.column + 0.5) * st.info.binWidth, 4)} m`;
  }

  function wire() {
    const canvas = $('chain-map');
    const local = (e) => { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
    canvas.addEventListener('mousemove', (e) => {
      const c = cellAt(...local(e));
      if (c) $('map-readout').textContent = `${where(c)} · t = ${fixed(c.time, 4)} s · ${fmt(c.value)} ${st.info.unit}`;
    });
    canvas.addEventListener('click', (e) => {
      const c = cellAt(...local(e));
      if (!c) return;
      if (st.info.by === 'plate') sv.set('pick', c.column);
      sv.set('time', c.time);
    });
    $('map-quantity').addEventListener('change', start);
    $('map-by').addEventListener('change', start);
    $('worst').addEventListener('click', () => {
      const w = st.info && st.info.worst;
      if (!w) return;
      sv.set('pick', w.plate);
      sv.set('time', w.time);
      $('map-readout').textContent = `worst: plate ${w.plate}, ${fmt(w.value)} ${st.info.unit} at t = ${fixed(w.time, 4)} s`;
    });
  }

  // A new chain: its quantities at once, its map once the viewer's own pass over the frames
  // (the global range) is done, so the two do not share the file's bandwidth.
  function onSync(i) {
    const source = `${i.source}|${i.plates}|${i.frames}|${i.t0}|${i.t1}|${i.compare}`;
    if (source !== st.source) {
      st.source = source;
      st.pending = true;
      st.job++;
      st.info = null;
      st.image = null;
      $('worst').disabled = true;
      paint();
      const list = JSON.parse(ccall('sv_quantities', 'string', [], []));
      const menu = $('map-quantity');
      const keep = menu.value;
      menu.replaceChildren(...list.map((o) => new Option(o.label, o.value)));
      menu.value = list.some((o) => o.value === keep) ? keep : (list.find((o) => o.value === 'strain') || list[0]).value;
      $('map-readout').textContent = 'the map follows the range scan';
    }
    if (st.pending && i.scan.done) {
      st.pending = false;
      start();
    }
    if (i.time !== st.time) {
      st.time = i.time;
      if (st.image) paint();
    }
  }

  window.stripview.ready.then(() => {
    sv = window.stripview;
    M = sv.module();
    wire();
    sv.onSync(onSync);
    onSync(sv.info());
  }, () => {});

  window.stripview.chainMap = {
    info: () => st.info,
    done: () => !!st.info && st.info.done,
    // The centre of cell (row, column) in CSS pixels from the canvas's top left.
    cellCenter(row, column) {
      const a = st.info.area;
      return [a.x0 + ((column + 0.5) / st.info.columns) * (a.x1 - a.x0),
              a.y0 + ((row + 0.5) / st.info.rows) * (a.y1 - a.y0)];
    },
    set(quantity, by) {
      $('map-quantity').value = quantity;
      $('map-by').value = by;
      start();
    },
  };
})();
