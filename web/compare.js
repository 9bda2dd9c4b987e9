// "Compare with": a second results file of the same chain, read like the first (a .svr by
// slices, a .csv whole) and handed to the viewer's compare (src/viewer/compare.hpp through
// sv_compare_svr / sv_compare_csv): the canvas splits, A left and B right, on one clock and
// one camera; the colour menu's diff:Q (or #colorby=diff:Q) shows A - B in one view instead.
// Every decision is the C++ viewer's; this file moves the file and the button's state.
//
// window.stripview.compareFile(file), .compareUrl(url) (?compare=URL) and .closeCompare() (the
// browser tests use them too).
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const sv = window.stripview;
  let shown = 0;  // the streamed file id of the run compared with (0: a CSV or none)

  function showCompared(name) {
    $('compare-source').textContent = name ? `compared with ${name}` : '';
    $('compare-source').hidden = !name;
    $('compare-close').hidden = !name;
  }

  async function compareFile(file) {
    await sv.ready;
    sv.message(`Opening ${file.name} to compare …`);
    try {
      const id = await sv.loadResults(file, 'sv_compare_svr', 'sv_compare_csv');
      if (shown) sv.releaseFile(shown);
      shown = id;
      sv.message('');
      showCompared(file.name);
      return true;
    } catch (e) {
      const why = e.viewer ? e.message : `${file.name}: ${e.message || e}`;
      sv.message(`Could not compare with ${file.name}: ${why}`, true);
      return false;
    } finally {
      sv.sync();
    }
  }

  // A run at a URL to compare with (?compare=URL): read by range requests, as ?src= is.
  async function compareUrl(url) {
    await sv.ready;
    let file;
    try {
      file = await sv.urlFile(url);
    } catch (e) {
      sv.message(`Could not compare with ${url}: ${e.message || e}`, true);
      return false;
    }
    return compareFile(file);
  }

  function closeCompare() {
    sv.module()._sv_compare_close();
    if (shown) sv.releaseFile(shown);
    shown = 0;
    showCompared('');
    sv.sync();
  }

  $('compare-file').addEventListener('change', (e) => {
    if (e.target.files[0]) compareFile(e.target.files[0]);
    e.target.value = '';
  });
  $('compare-close').addEventListener('click', closeCompare);
  // Another run opened as A: the viewer has dropped B (Viewer::open), and viewer.js its file.
  document.addEventListener('stripview-opened', () => { shown = 0; showCompared(''); });

  // ?compare=URL: once the run shown (?src=, or the demo) is open.
  sv.ready.then(() => {
    const url = new URLSearchParams(location.search).get('compare');
    if (url) compareUrl(url);
  });

  Object.assign(sv, { compareFile, compareUrl, closeCompare });
})();
