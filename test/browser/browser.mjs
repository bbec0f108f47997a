// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// What the browser tests and the benchmark share: the tool's outputs as
// oracles, Debian's browsers driven by puppeteer-core, and reading the page.

import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const tool = process.env.TOPOSIG_TOOL;
export const examples = process.env.TOPOSIG_EXAMPLE_DATA;
export const work = process.env.TOPOSIG_BROWSER_WORK;
export const python = process.env.TOPOSIG_TEST_PYTHON || '/usr/bin/python3';
export const cliHelpers = process.env.TOPOSIG_TEST_CLI;
export const chromium = process.env.TOPOSIG_CHROMIUM || '/usr/bin/chromium';
export const firefox = process.env.TOPOSIG_FIREFOX || '/usr/bin/firefox-esr';
if (!tool || !examples || !work) throw new Error('set TOPOSIG_TOOL, TOPOSIG_EXAMPLE_DATA and TOPOSIG_BROWSER_WORK');
fs.mkdirSync(work, {recursive: true});

export function toposig(...args) {
  return execFileSync(tool, args, {encoding: 'utf8', maxBuffer: 1 << 30});
}

const parse = (s) => (s === 'inf' ? Infinity : Number(s));
const byBirthThenDeath = (p, q) => p[0] - q[0] || (p[1] === q[1] ? 0 : p[1] < q[1] ? -1 : 1);

/// The diagram of vertex v by `toposig diagrams`, as sorted (birth, death) pairs.
export function toolDiagram(mesh, v, ...options) {
  return toposig('diagrams', mesh, '--vertices', String(v), ...options).trim().split('\n')
    .map((line) => line.split(' ').slice(1).map(parse)).sort(byBirthThenDeath);
}

/// The signature of vertex v by `toposig signatures`.
export function toolSignature(mesh, v, ...options) {
  const rows = toposig('signatures', mesh, '--vertices', String(v), ...options).trim().split('\n');
  return rows[1].split(',').slice(1).map(Number);
}

/// The diagram drawn inside the element `id`, from its points' attributes.
export async function pageDiagram(page, id) {
  const points = await page.$$eval('#' + id + ' [data-birth]',
    (elements) => elements.map((e) => [e.getAttribute('data-birth'), e.getAttribute('data-death')]));
  return points.map((p) => p.map(parse)).sort(byBirthThenDeath);
}

export async function pageSignature(page, id) {
  const bars = await page.$$eval('#' + id + ' [data-value]',
    (elements) => elements.map((e) => [Number(e.getAttribute('data-index')), e.getAttribute('data-value')]));
  return bars.sort((a, b) => a[0] - b[0]).map((b) => Number(b[1]));
}

export async function text(page, selector) {
  return page.$eval(selector, (e) => e.textContent);
}

export function launchChromium(extraArguments = []) {
  return puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // WebGL on the CPU (SwiftShader): no GPU here.
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--window-size=1280,860',
      ...extraArguments],
    defaultViewport: {width: 1280, height: 860}
  });
}

export function launchFirefox() {
  return puppeteer.launch({browser: 'firefox', executablePath: firefox, headless: true,
    extraPrefsFirefox: {'network.proxy.type': 0}, defaultViewport: {width: 1280, height: 860}});
}

/// Opens a page file with an optional fragment; records what the page asked
/// of the network (nothing, for a self-contained page) and its script errors.
export async function openPage(browser, file, fragment = '') {
  const page = await browser.newPage();
  const requests = [], errors = [];
  page.on('request', (r) => { if (!/^(file|data|blob|about):/.test(r.url())) requests.push(r.url()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const start = Date.now();
  await page.goto('file://' + path.resolve(file) + fragment, {waitUntil: 'load', timeout: 60000});
  await page.waitForSelector('body[data-ready="true"]', {timeout: 60000});
  return {page, requests, errors, openMs: Date.now() - start};
}

/// A vertex to click: the one nearest to the eye among those drawn at least
/// `awayFrom` pixels from the given points, well inside the canvas.
export async function visibleVertex(page, awayFrom = [], onTarget = false) {
  return page.evaluate((awayFrom, onTarget) => {
    const view = window.toposigView;
    const count = onTarget ? view.targetVertexCount : view.vertexCount;
    let best = null;
    for (let v = 0; v < count; ++v) {
      const p = view.project(v, onTarget), r = p.canvas;
      if (p.x < r.left + 40 || p.x > r.right - 40 || p.y < r.top + 40 || p.y > r.bottom - 40) continue;
      if (awayFrom.some((q) => Math.hypot(q.x - p.x, q.y - p.y) < 80)) continue;
      if (best === null || p.depth < best.depth) best = {vertex: v, x: p.x, y: p.y, depth: p.depth};
    }
    return best;
  }, awayFrom, onTarget);
}

/// Whether a screenshot (PNG) shows something: the share of pixels that are
/// not the background, and the number of distinct colours, decoded by the page.
export async function pictureContent(page, png, region) {
  return page.evaluate(async (base64, region) => {
    const image = new Image();
    image.src = 'data:image/png;base64,' + base64;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width; canvas.height = image.height;
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const r = region || {x: 0, y: 0, width: image.width, height: image.height};
    const pixels = context.getImageData(r.x, r.y, r.width, r.height).data;
    const colours = new Set();
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (pixels[i] < 245 || pixels[i + 1] < 245 || pixels[i + 2] < 245) ++drawn;
      colours.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
    }
    return {drawn: drawn / (pixels.length / 4), colours: colours.size};
  }, Buffer.from(png).toString('base64'), region);
}

export async function canvasRegion(page, selector) {
  return page.$eval(selector, (e) => {
    const r = e.getBoundingClientRect();
    return {x: Math.round(r.left), y: Math.round(r.top), width: Math.round(r.width), height: Math.round(r.height)};
  });
}
