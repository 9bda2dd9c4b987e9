// `stripview export -o demo.glb` checked by real clients: Khronos' glTF-Validator finds no
// error (nor warning) in the demo's animated .glb, and three.js's GLTFLoader, in Chromium, draws
// it where `stripview render` draws the chain at the same time with the same camera (the
// silhouettes' overlap and the colours' chromaticity; lighting and shading differ). No web build needed: the page is three.js
// alone, served by page.route from tests/web/node_modules.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import validator from 'gltf-validator';

import { launch } from './engines.mjs';
import { decodePng, encodePng, nativeBin, outDir, repo } from './support.mjs';

const kOut = join(outDir, 'gltf');
const kGlb = join(kOut, 'demo.glb');
const kWidth = 320, kHeight = 240;
const kFrame = 32, kEvery = 4;  // frame 32 is the 9th written (0, 4, .., 32): at 32 * 2 s / 120
const kTime = (kFrame * 2) / 120;
const kThree = join(repo, 'tests/web/node_modules/three');
const kExportArgs = ['--zoom', '100', '--tessellation', 'coarse', '--pulleys', 'off'];  // the chain alone: no sheave face (a white highlight in render)

function stripview(args) {
  const r = spawnSync(nativeBin, args, { encoding: 'utf8' });
  assert.equal(r.status, 0, `stripview ${args.join(' ')}: ${r.stderr}`);
  return r.stderr;
}

// The JSON chunk of a GLB, and a GLB with new JSON (the BIN chunk kept).
function glbJson(bytes) {
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}
function withJson(bytes, json) {
  let text = JSON.stringify(json);
  while (text.length % 4) text += ' ';
  const oldLength = bytes.readUInt32LE(12);
  const bin = bytes.subarray(20 + oldLength);
  const head = Buffer.alloc(20);
  head.writeUInt32LE(0x46546c67, 0);
  head.writeUInt32LE(2, 4);
  head.writeUInt32LE(20 + text.length + bin.length, 8);
  head.writeUInt32LE(text.length, 12);
  head.writeUInt32LE(0x4e4f534a, 16);
  return Buffer.concat([head, Buffer.from(text), bin]);
}

const validate = (bytes) => validator.validateBytes(new Uint8Array(bytes), { maxIssues: 0 });

let summary = '';
before(() => {
  mkdirSync(kOut, { recursive: true });
  summary = stripview(['export', '-o', kGlb, '--every', String(kEvery), ...kExportArgs]);
});

test('glTF-Validator: the demo .glb has no error, warning or info', async () => {
  const bytes = readFileSync(kGlb);
  const report = await validate(bytes);
  const codes = report.issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer}`);
  assert.equal(report.issues.numErrors, 0, codes.join('\n'));
  assert.equal(report.issues.numWarnings, 0, codes.join('\n'));
  assert.equal(report.issues.numInfos, 0, codes.join('\n'));
  const json = glbJson(bytes);
  assert.equal(json.nodes[0].children.length, 1000 + 200, 'a node per plate and per pin (no sheave: --pulleys off)');
  assert.equal(json.meshes[0].primitives[0].targets.length, 29);
  assert.equal(json.animations[0].channels.length, 1000 * 3 + 200 * 2);  // no plate hides in the demo
  assert.equal(json.accessors[json.animations[0].samplers[0].input].count, 120 / kEvery);
  assert.match(summary, /largest deviation from the CPU kinematics [0-9.e-]+ m/);
  // The check can fail: an accessor reaching past its buffer view is an error.
  json.accessors[json.meshes[0].primitives[0].attributes.POSITION].count += 1000;
  assert.ok((await validate(withJson(bytes, json))).issues.numErrors > 0);
});

// The pixels that are not the white background (as support.mjs foregroundPixels counts them).
function mask(png) {
  const m = new Uint8Array(png.width * png.height);
  for (let i = 0; i < m.length; ++i) {
    const d = png.data;
    m[i] = 765 - d[4 * i] - d[4 * i + 1] - d[4 * i + 2] > 16 ? 1 : 0;
  }
  return m;
}
// The mean chromaticity (r, g over r + g + b) of the foreground: the field's colour, apart from
// how bright the lighting makes it.
function chromaticity(png) {
  const m = mask(png);
  let r = 0, g = 0, sum = 0;
  for (let i = 0; i < m.length; ++i) {
    if (!m[i]) continue;
    const d = png.data;
    r += d[4 * i];
    g += d[4 * i + 1];
    sum += d[4 * i] + d[4 * i + 1] + d[4 * i + 2];
  }
  return [r / sum, g / sum];
}
function iou(a, b) {
  let both = 0, either = 0;
  for (let i = 0; i < a.length; ++i) {
    both += a[i] & b[i];
    either += a[i] | b[i];
  }
  return either ? both / either : 0;
}

const kPage = `<!doctype html><html><body style="margin:0">
<canvas id="c" width="${kWidth}" height="${kHeight}"></canvas>
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const renderer = new THREE.WebGLRenderer({ canvas: document.getElementById('c'), preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(${kWidth}, ${kHeight}, false);
const gltf = await new GLTFLoader().loadAsync('/demo.glb');
const scene = new THREE.Scene();
scene.background = new THREE.Color(1, 1, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(1, 2, 1);
scene.add(sun, gltf.scene);
const mixer = new THREE.AnimationMixer(gltf.scene);
mixer.clipAction(gltf.animations[0]).play();
// chain (z up) <-> glTF (y up), as the file's root node turns it
const toGltf = (c) => new THREE.Vector3(c[0], c[2], -c[1]);
const toChain = (v) => [v.x, -v.z, v.y];
window.plateAt = (time, plate) => {
  mixer.setTime(time);
  gltf.scene.updateMatrixWorld(true);
  return toChain(gltf.scene.getObjectByName('plate_' + plate).getWorldPosition(new THREE.Vector3()));
};
window.draw = (time, cam) => {  // cam: eye, target, up (chain coordinates), fov
  mixer.setTime(time);
  const eye = toGltf(cam.slice(0, 3)), d = eye.distanceTo(toGltf(cam.slice(3, 6)));
  const camera = new THREE.PerspectiveCamera(cam[9], ${kWidth / kHeight}, 0.05 * d, d + 2);  // the chain: < 1 m
  camera.position.copy(eye);
  camera.up.copy(toGltf(cam.slice(6, 9)));
  camera.lookAt(toGltf(cam.slice(3, 6)));
  renderer.render(scene, camera);
  return renderer.domElement.toDataURL('image/png');
};
window.loaded = { nodes: gltf.scene.children[0].children.length, clip: gltf.animations[0].duration };
</script></body></html>`;

let browser;
after(() => browser?.close());

test('three.js GLTFLoader draws the .glb where render draws the chain at that time', async () => {
  browser = await launch('chromium', { viewport: { width: kWidth, height: kHeight } });
  const page = await browser.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.route('http://gltf.test/**', (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/') return route.fulfill({ contentType: 'text/html', body: kPage });
    if (path === '/demo.glb') return route.fulfill({ contentType: 'model/gltf-binary', body: readFileSync(kGlb) });
    if (path.startsWith('/three/'))
      return route.fulfill({ contentType: 'text/javascript', body: readFileSync(join(kThree, path.slice(7))) });
    return route.fulfill({ status: 404, body: '' });
  });
  await page.goto('http://gltf.test/');
  const loaded = await page.waitForFunction(() => window.loaded, null, { timeout: 60000 }).then((h) => h.jsonValue());
  assert.deepEqual(problems, []);
  assert.equal(loaded.nodes, 1000 + 200);
  assert.ok(Math.abs(loaded.clip - (120 - kEvery) * 2 / 120) < 1e-4, `clip of ${loaded.clip} s`);

  // A close-up of plate 500 at the frame's time: the chain's motion shifts the plates there.
  const target = await page.evaluate(([t, p]) => window.plateAt(t, p), [kTime, 500]);
  const cam = [target[0] + 0.01, target[1] - 0.02, target[2] + 0.07, ...target, 0, 0, 1, 30];
  const three = decodePng(Buffer.from((await page.evaluate(([t, c]) => window.draw(t, c), [kTime, cam])).split(',')[1], 'base64'));
  writeFileSync(join(kOut, 'three.png'), encodePng(three));
  const picture = (frame) => {
    const file = join(kOut, `render_${frame}.png`);
    stripview(['render', '--frame', String(frame), ...kExportArgs, '--no-legend', '--width', String(kWidth), '--height',
               String(kHeight), '--state', `cam=${cam.join(',')}`, '-o', file]);
    return decodePng(readFileSync(file));
  };
  // The demo's chain moves one link every 16 frames: 8 frames off is half a link, the least alike.
  const rendered = picture(kFrame);
  const same = iou(mask(three), mask(rendered));
  // The field's colours come through the colour targets: the chromaticities agree (measured 0.044
  // apart, the lighting's tint; white plates, the base colour alone, would be 0.157 off).
  const [c3, cr] = [chromaticity(three), chromaticity(rendered)];
  console.log(`# chromaticity three.js ${c3.map((x) => x.toFixed(3))}, render ${cr.map((x) => x.toFixed(3))}`);
  assert.ok(Math.hypot(c3[0] - cr[0], c3[1] - cr[1]) < 0.08, `chromaticity ${c3} against render's ${cr}`);
  const halfLink = iou(mask(three), mask(picture(kFrame - 8)));
  console.log(`# three.js vs render: silhouette IoU ${same.toFixed(3)} at frame ${kFrame}, ` +
              `${halfLink.toFixed(3)} against frame ${kFrame - 8}`);
  assert.ok(mask(three).reduce((a, b) => a + b, 0) > 0.2 * kWidth * kHeight, 'the plates fill the close-up');
  assert.ok(same > 0.98, `IoU ${same} at the same time`);
  assert.ok(halfLink < same - 0.015, `IoU ${halfLink} half a link off: the animation moves the plates`);
  const start = await page.evaluate(([t, p]) => window.plateAt(t, p), [0, 500]);
  assert.ok(Math.hypot(...start.map((x, i) => x - target[i])) > 0.005, 'plate 500 moves between time 0 and the frame');
});
