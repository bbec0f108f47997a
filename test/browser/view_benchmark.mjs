// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The size and speed of a page of `toposig view` in headless chromium: the
// page's size, the time from opening it to its first drawn selection, and the
// time from a click to the diagram shown. It reports; it does not fail on a
// slow machine (only on a page that does not work).
//
// usage: node view_benchmark.mjs [MESH]   (default: $TOPOSIG_BENCHMARK_MESH,
// else the armadillo of the shared data when present, else a carried mesh)

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {launchChromium, openPage, pageDiagram, text, toolDiagram, toposig, visibleVertex, work} from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const candidates = [process.argv[2], process.env.TOPOSIG_BENCHMARK_MESH,
  path.join(here, '../../../shared/data/cgal/armadillo.off'), path.join(here, '../data/elephant.off')];
const mesh = candidates.find((p) => p && fs.existsSync(p));
const page_file = path.join(work, 'benchmark.html');

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

let start = Date.now();
toposig('view', mesh, '-o', page_file, '--quiet');
const writeSeconds = (Date.now() - start) / 1000;
const bytes = fs.statSync(page_file).size;

const browser = await launchChromium();
try {
  const opens = [];
  for (let i = 0; i < 3; ++i) {
    const {page, openMs, errors} = await openPage(browser, page_file);
    assert.deepEqual(errors, []);
    opens.push(openMs);
    await page.close();
  }
  const {page} = await openPage(browser, page_file);
  const shown = [], painted = [];
  const away = [];
  for (let i = 0; i < 6; ++i) {
    const target = await visibleVertex(page, away);
    away.push(target);
    await page.mouse.click(target.x, target.y);
    await page.waitForFunction(() => {
      const click = window.toposigView.lastClick();
      return click && click.paintedMs !== null;
    });
    const click = await page.evaluate(() => window.toposigView.lastClick());
    assert.equal(await text(page, '#selected-vertex'), String(target.vertex));
    if (i === 0) continue; // the first click also compiles the page's code
    shown.push(click.shownMs);
    painted.push(click.paintedMs);
  }
  const last = away[away.length - 1].vertex;
  assert.deepEqual(await pageDiagram(page, 'diagram'), toolDiagram(mesh, last), 'the diagram of the tool');
  const vertices = await page.evaluate(() => window.toposigView.vertexCount);
  console.log('mesh                     %s (%d vertices)', path.basename(mesh), vertices);
  console.log('toposig view             %s s', writeSeconds.toFixed(1));
  console.log('page size                %s MB  (limit 10 MB: ratio %s)', (bytes / 1e6).toFixed(2),
    (bytes / 10e6).toFixed(2));
  console.log('open to first selection  %d ms median of %d, max %d  (limit 3000 ms: ratio %s)', median(opens),
    opens.length, Math.max(...opens), (median(opens) / 3000).toFixed(2));
  console.log('click to diagram shown   %s ms median of %d, max %s  (limit 100 ms: ratio %s)',
    median(shown).toFixed(1), shown.length, Math.max(...shown).toFixed(1), (median(shown) / 100).toFixed(2));
  console.log('click to frame painted   %s ms median, max %s  (the 3D view redrawn on the CPU)',
    median(painted).toFixed(1), Math.max(...painted).toFixed(1));
} finally {
  await browser.close();
}
