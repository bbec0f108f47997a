// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The page of `toposig view` in real browsers (Debian's chromium, headless,
// WebGL on the CPU; firefox-esr for a smoke test): what it shows equals the
// tool's `diagrams` and `signatures` to the last bit.

import assert from 'node:assert/strict';
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import {after, before, describe, test} from 'node:test';

import {
  canvasRegion, cliHelpers, examples, launchChromium, launchFirefox, openPage, pageDiagram, pageSignature,
  pictureContent,
  python, text, toolDiagram, toolSignature, toposig, visibleVertex, work
} from './browser.mjs';

const hand = examples + '/hand.off';
const handPage = work + '/hand.html';

// Clicks at the projected position of a vertex, with shift for a second selection.
async function clickVertex(page, target, shift = false) {
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.click(target.x, target.y);
  if (shift) await page.keyboard.up('Shift');
}

// The points of a diagram alive at radius r: the pieces of the surface beyond the ball.
function aliveAt(diagram, r) {
  return diagram.filter((p) => (p[1] === Infinity ? r < p[0] : p[0] <= r && r < p[1])).length;
}

async function assertShows(page, v, diagramId = 'diagram', signatureId = 'signature') {
  assert.deepEqual(await pageDiagram(page, diagramId), toolDiagram(hand, v), 'the diagram of vertex ' + v);
  assert.deepEqual(await pageSignature(page, signatureId), toolSignature(hand, v), 'the signature of vertex ' + v);
}

before(() => {
  toposig('view', hand, '-o', handPage, '--quiet');
});

describe('chromium with WebGL', () => {
  let browser;
  before(async () => { browser = await launchChromium(); });
  after(async () => { await browser.close(); });

  test('opens offline and selects the clicked vertex, with the diagram and signature of the tool', async () => {
    const {page, requests, errors} = await openPage(browser, handPage);
    assert.equal(await page.evaluate(() => window.toposigView.hasWebGL), true, 'WebGL through SwiftShader');
    assert.equal(await text(page, '#selected-vertex'), '0', 'vertex 0 until a click');
    const first = await visibleVertex(page);
    await clickVertex(page, first);
    assert.equal(await text(page, '#selected-vertex'), String(first.vertex));
    assert.equal(await page.evaluate(() => location.hash), '#vertex=' + first.vertex, 'the address links to the view');
    await assertShows(page, first.vertex);
    const essential = await page.$$eval('#diagram [data-death="inf"]', (e) => e.length);
    assert.equal(essential, 1, 'one essential point, drawn');

    // Shift-click: a second vertex, both diagrams and vectors, and |X - Y|_inf.
    const second = await visibleVertex(page, [first]);
    await clickVertex(page, second, true);
    assert.equal(await text(page, '#selected-vertex'), String(first.vertex), 'the first selection stays');
    assert.equal(await text(page, '#second-vertex'), String(second.vertex));
    await assertShows(page, second.vertex, 'diagram-second', 'signature-second');
    const x = toolSignature(hand, first.vertex), y = toolSignature(hand, second.vertex);
    const distance = Math.max(...x.map((xi, i) => Math.abs(xi - y[i])));
    assert.equal(Number(await page.$eval('#signature-distance', (e) => e.getAttribute('data-value'))), distance);

    const png = await page.screenshot({path: work + '/hand_view.png'});
    const content = await pictureContent(page, png, await canvasRegion(page, '#view-source canvas'));
    assert.ok(content.drawn > 0.1 && content.colours > 200, 'the 3D view is drawn: ' + JSON.stringify(content));
    assert.deepEqual(requests, [], 'no request leaves the page');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('#vertex=I selects vertex I, &radius=R its ball; a new fragment selects another', async () => {
    const {page, errors} = await openPage(browser, handPage, '#vertex=700');
    assert.equal(await text(page, '#selected-vertex'), '700');
    await assertShows(page, 700);
    await page.evaluate(() => { location.hash = '#vertex=42'; });
    await page.waitForFunction(() => document.getElementById('selected-vertex').textContent === '42');
    await assertShows(page, 42);
    // &radius=R shows the ball of that radius.
    await page.evaluate(() => { location.hash = '#vertex=300&radius=0.55'; });
    await page.waitForFunction(() => document.getElementById('ball-info').getAttribute('data-radius') !== null);
    assert.equal(await text(page, '#selected-vertex'), '300');
    const info = await page.$eval('#ball-info',
      (e) => [e.getAttribute('data-radius'), e.getAttribute('data-components')]);
    assert.equal(Number(info[0]), 0.55);
    assert.equal(Number(info[1]), aliveAt(toolDiagram(hand, 300), 0.55));
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('the radius slider grows the ball; the rest of the surface has one piece per point alive', async () => {
    const {page, errors} = await openPage(browser, handPage, '#vertex=300');
    const diagram = toolDiagram(hand, 300);
    const before = await page.screenshot();
    let seen = new Set();
    for (const position of [0, 100, 250, 400, 500, 600, 700, 800, 900, 950, 990, 1000]) {
      await page.$eval('#radius', (e, value) => {
        e.value = value;
        e.dispatchEvent(new Event('input', {bubbles: true}));
      }, position);
      const r = Number(await page.$eval('#ball-info', (e) => e.getAttribute('data-radius')));
      const pieces = Number(await page.$eval('#ball-info', (e) => e.getAttribute('data-components')));
      assert.equal(pieces, aliveAt(diagram, r), 'radius ' + r);
      seen.add(pieces);
    }
    assert.ok(seen.size >= 3, 'the slider went through several counts of holes: ' + [...seen]);
    await page.$eval('#radius', (e) => { e.value = 500; e.dispatchEvent(new Event('input', {bubbles: true})); });
    const ball = await page.screenshot({path: work + '/hand_ball.png'});
    assert.notDeepEqual(Buffer.from(ball), Buffer.from(before), 'the ball is drawn');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test("the heat method: the diagrams and signatures the page shows are the tool's", async () => {
    const page_file = work + '/hand_heat.html';
    toposig('view', hand, '--distance', 'heat', '-o', page_file, '--quiet');
    const {page, errors} = await openPage(browser, page_file, '#vertex=123');
    assert.deepEqual(await pageDiagram(page, 'diagram'), toolDiagram(hand, 123, '--distance', 'heat'));
    assert.deepEqual(await pageSignature(page, 'signature'), toolSignature(hand, 123, '--distance', 'heat'));
    assert.match(await text(page, '#settings'), /heat distances/);
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('colour by distance, labels and every signature component', async () => {
    const labels = work + '/hand.labels';
    const faces = Number(toposig('info', hand).match(/faces: (\d+)/)[1]);
    fs.writeFileSync(labels, Array.from({length: faces}, (_, f) => String(f % 5)).join('\n') + '\n');
    const page_file = work + '/hand_labels.html';
    toposig('view', hand, '--labels', labels, '--dim', '4', '-o', page_file, '--quiet');
    const {page, errors} = await openPage(browser, page_file);
    const modes = await page.$$eval('#color-by option', (o) => o.map((e) => e.value));
    assert.deepEqual(modes, ['signature:0', 'signature:1', 'signature:2', 'signature:3', 'distance', 'labels']);
    const shots = [];
    for (const mode of modes) {
      await page.select('#color-by', mode);
      shots.push(Buffer.from(await page.screenshot()).toString('base64'));
    }
    assert.equal(new Set(shots).size, modes.length, 'each colouring draws differently');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('a map: the target beside the mesh, the selection on both', async () => {
    execFileSync(python, ['-B', cliHelpers + '/make_moved_copy.py', hand, work + '/moved']);
    const map = fs.readFileSync(work + '/moved.truth.txt', 'utf8').trim().split('\n').map(Number);
    const page_file = work + '/hand_map.html';
    toposig('view', hand, '--map', work + '/moved.truth.txt', '--target', work + '/moved.off', '-o', page_file,
      '--quiet');
    const {page, errors} = await openPage(browser, page_file, '#vertex=10');
    assert.equal(await page.$$eval('canvas', (c) => c.length), 2, 'two views');
    assert.equal(await text(page, '#target-vertex'), String(map[10]));
    const png = await page.screenshot({path: work + '/hand_map.png'});
    for (const selector of ['#view-source canvas', '#view-target canvas']) {
      const content = await pictureContent(page, png, await canvasRegion(page, selector));
      assert.ok(content.drawn > 0.1 && content.colours > 200, selector + ': ' + JSON.stringify(content));
    }
    // A click on the target selects the preimage of the vertex clicked.
    const t = await visibleVertex(page, [], true);
    await clickVertex(page, t);
    const v = map.indexOf(t.vertex);
    assert.equal(await text(page, '#selected-vertex'), String(v));
    assert.equal(await text(page, '#target-vertex'), String(t.vertex));
    await assertShows(page, v);
    assert.deepEqual(errors, []);
    await page.close();
  });
});

test('chromium without WebGL: the page says so, and the panels still work', async () => {
  const browser = await launchChromium(['--disable-webgl', '--disable-3d-apis']);
  try {
    const {page, errors} = await openPage(browser, handPage, '#vertex=5');
    assert.equal(await page.evaluate(() => window.toposigView.hasWebGL), false);
    assert.equal(await page.$eval('#no-webgl', (e) => e.hidden), false, 'the message is shown');
    assert.equal(await text(page, '#selected-vertex'), '5');
    await assertShows(page, 5);
    await page.$eval('#vertex-input', (e) => { e.value = '77'; e.dispatchEvent(new Event('change')); });
    assert.equal(await text(page, '#selected-vertex'), '77');
    await assertShows(page, 77);
    await page.$eval('#second-vertex-input', (e) => { e.value = '78'; e.dispatchEvent(new Event('change')); });
    await assertShows(page, 78, 'diagram-second', 'signature-second');
    await page.screenshot({path: work + '/hand_no_webgl.png'});
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
  }
});

test('firefox-esr opens the page offline (smoke test)', async () => {
  const browser = await launchFirefox();
  try {
    const {page, requests, errors} = await openPage(browser, handPage, '#vertex=700');
    assert.equal(await text(page, '#selected-vertex'), '700');
    await assertShows(page, 700);
    await page.screenshot({path: work + '/hand_firefox.png'});
    assert.deepEqual(requests, []);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
  }
});
