// Opens an `sssp report` page in the Debian chromium (headless, driven by
// puppeteer-core, which downloads no browser) and checks it the way a reader
// would see it: no console error, no page error, no request leaving the file
// (the page must open offline), and every expected figure rendered as an SVG
// holding marks. In every histogram (an id with "-hist-") each bar must stand
// on the x axis with a positive height; in every parallel-coordinates figure
// (an id ending "-parallel") dragging a brush over the first axis must turn
// some designs, not all, to "not selected", and a second brush on another
// axis must narrow the selection further (each axis has its own brush).
// Writes a screenshot of every figure into SHOTS_DIR (the parallel
// coordinates also brushed once and twice).
//
//   node check_report.mjs REPORT.html SHOTS_DIR FIGURE_ID...
//
// Exit 0 when every check holds, 1 with the failures listed otherwise.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

// The bars of a histogram against its x axis, in page pixels: each bar's
// bottom edge on the axis line (within a pixel), each bar's height positive.
async function histogramFailures(page, id) {
  return page.evaluate((figure) => {
    const svg = document.getElementById(figure).querySelector('svg');
    const out = [];
    const bars = Array.from(svg.querySelectorAll('g.mark-rect.role-mark path'));
    if (bars.length === 0) return ['no bars'];
    // The x axis's domain line is the horizontal one (zero height).
    const lines = Array.from(svg.querySelectorAll('g.role-axis-domain line'))
        .map((l) => l.getBoundingClientRect()).filter((r) => r.height < 0.5 && r.width > 1);
    if (lines.length === 0) return ['no horizontal axis line'];
    const axisY = lines[0].top;
    bars.forEach((bar, k) => {
      const r = bar.getBoundingClientRect();
      if (!(r.height > 0)) out.push(`bar ${k} has height ${r.height.toFixed(2)} px`);
      if (Math.abs(r.bottom - axisY) > 1.0)
        out.push(`bar ${k} ends at y=${r.bottom.toFixed(1)}, the axis is at y=${axisY.toFixed(1)}`);
    });
    return out;
  }, id);
}

// Counts the design lines drawn in the "not selected" grey (#e3e3e3).
async function greyLines(page, id) {
  return page.evaluate((figure) => {
    const paths = Array.from(document.getElementById(figure)
        .querySelectorAll('g.mark-line.role-mark path'));
    const grey = paths.filter((p) => (p.getAttribute('stroke') || '').toLowerCase() === '#e3e3e3');
    return {total: paths.length, grey: grey.length};
  }, id);
}

// The page position of each design line's vertex on axis `axis` (the
// axis-th point of its path, which Vega draws in axis order), with whether
// the line is grey ("not selected").
async function vertices(page, id, axis) {
  return page.evaluate((figure, k) => {
    const out = [];
    for (const p of document.getElementById(figure)
        .querySelectorAll('g.mark-line.role-mark path')) {
      const numbers = (p.getAttribute('d') || '').match(/-?[\d.]+(e-?\d+)?/g) || [];
      if (numbers.length < 2 * (k + 1)) continue;
      const svg = p.ownerSVGElement;
      const point = svg.createSVGPoint();
      point.x = Number(numbers[2 * k]);
      point.y = Number(numbers[2 * k + 1]);
      const page = point.matrixTransform(p.getScreenCTM());
      out.push({x: page.x, y: page.y,
                grey: (p.getAttribute('stroke') || '').toLowerCase() === '#e3e3e3'});
    }
    return out;
  }, id, axis);
}

async function drag(page, x, top, bottom) {
  await page.mouse.move(x - 12, top);
  await page.mouse.down();
  await page.mouse.move(x + 12, bottom, {steps: 8});
  await page.mouse.up();
  await new Promise((resolve) => setTimeout(resolve, 300));
}

// Drags a brush over the middle of the first axis and checks that it
// changes the selection: before it no line is grey, after it some are and
// some are not. Then brushes a second axis over the upper half of the lines
// still selected there, and checks that the two brushes together select
// fewer designs than the first alone, and still some.
async function brushFailures(page, handle, id, shots) {
  const out = [];
  const before = await greyLines(page, id);
  if (before.total === 0) return ['no design lines'];
  if (before.grey !== 0) out.push(`${before.grey} lines grey before any brush`);
  await handle.scrollIntoView();
  const first = await vertices(page, id, 0);
  if (first.length === 0) return ['no line reaches the first axis'];
  const box = await page.evaluate((figure) => {
    const bg = document.getElementById(figure).querySelector('svg g.mark-group.role-frame path');
    const r = bg.getBoundingClientRect();
    return {left: r.left, top: r.top, width: r.width, height: r.height};
  }, id);
  await drag(page, first[0].x, box.top + box.height * 0.35, box.top + box.height * 0.7);
  const after = await greyLines(page, id);
  if (after.grey === 0) out.push('brushing the first axis left every line selected');
  if (after.grey >= after.total) out.push('brushing the first axis left no line selected');
  console.log(`figure ${id}: brushing one axis turned ${after.grey} of ${after.total} lines grey`);
  await handle.screenshot({path: path.join(shots, id + '-brushed.png')});
  if (out.length > 0) return out;
  // The first further axis on which the selected lines lie apart (a gap of
  // more than 4 px between neighbours); the second brush runs from the top
  // line to the middle of the widest gap.
  const axes = await page.evaluate((figure) =>
    document.getElementById(figure).querySelectorAll('g.role-axis-label text').length, id);
  let second = null;
  for (let k = 1; k < axes && !second; ++k) {
    const ys = (await vertices(page, id, k)).filter((v) => !v.grey);
    if (ys.length === 0) continue;
    const sorted = ys.map((v) => v.y).sort((a, b) => a - b);
    let gap = 0, widest = 0;
    for (let g = 1; g < sorted.length; ++g) {
      if (sorted[g] - sorted[g - 1] > widest) {
        widest = sorted[g] - sorted[g - 1];
        gap = g;
      }
    }
    if (widest > 4)
      second = {k, x: ys[0].x, top: sorted[0] - 3, bottom: (sorted[gap] + sorted[gap - 1]) / 2};
  }
  if (!second) return ['no second axis on which the selected lines spread'];
  await drag(page, second.x, second.top, second.bottom);
  const both = await greyLines(page, id);
  console.log(`figure ${id}: brushing axes 1 and ${second.k + 1} turned ${both.grey} of ` +
              `${both.total} lines grey`);
  if (both.grey <= after.grey)
    out.push(`brushing a second axis left ${both.total - both.grey} lines selected, ` +
             `no fewer than the first brush's ${after.total - after.grey}`);
  if (both.grey >= both.total) out.push('brushing two axes left no line selected');
  await handle.screenshot({path: path.join(shots, id + '-brushed-twice.png')});
  return out;
}

const [report, shots, ...expected] = process.argv.slice(2);
if (!report || !shots || expected.length === 0) {
  console.error('usage: node check_report.mjs REPORT.html SHOTS_DIR FIGURE_ID...');
  process.exit(1);
}
const chromium = process.env.SSSP_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(chromium)) {
  console.error(`${chromium}: no such browser (scripts/setup installs the Debian chromium)`);
  process.exit(1);
}
fs.mkdirSync(shots, {recursive: true});
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sssp-browser-'));
const failures = [];
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: profile,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  const page = await browser.newPage();
  await page.setViewport({width: 1400, height: 1000, deviceScaleFactor: 1});
  page.on('console', (m) => { if (m.type() === 'error') failures.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => failures.push(`page error: ${e.message}`));
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const url = r.url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('about:')) {
      r.continue();
    } else {
      failures.push(`request leaves the file: ${url}`);
      r.abort();
    }
  });
  await page.goto('file://' + path.resolve(report), {waitUntil: 'load'});
  await page.waitForFunction(
      () => ['all', 'error'].includes(document.body.getAttribute('data-rendered')),
      {timeout: 120000});
  const state = await page.evaluate(() => document.body.getAttribute('data-rendered'));
  if (state !== 'all') failures.push(`the page reports data-rendered=${state}`);
  for (const id of expected) {
    const marks = await page.evaluate((figure) => {
      const element = document.getElementById(figure);
      if (!element) return -1;
      const svg = element.querySelector('svg');
      if (!svg) return -2;
      // Vega draws each data mark as a child of a g.role-mark group (axes,
      // legends and titles have other roles); text and group marks do not count.
      let n = 0;
      for (const g of svg.querySelectorAll('g.role-mark:not(.mark-group):not(.mark-text)'))
        n += g.children.length;
      return n;
    }, id);
    if (marks === -1) failures.push(`figure ${id}: no element with this id`);
    else if (marks === -2) failures.push(`figure ${id}: no SVG rendered`);
    else if (marks === 0) failures.push(`figure ${id}: an SVG without marks`);
    else console.log(`figure ${id}: ${marks} marks`);
    const handle = await page.$('#' + id);
    if (handle && marks > 0) await handle.screenshot({path: path.join(shots, id + '.png')});
    if (id.includes('-hist-')) {
      for (const f of await histogramFailures(page, id)) failures.push(`figure ${id}: ${f}`);
    }
    if (id.endsWith('-parallel') && handle && marks > 0) {
      for (const f of await brushFailures(page, handle, id, shots)) failures.push(`figure ${id}: ${f}`);
    }
  }
  const unrendered = await page.evaluate(() => Array.from(document.querySelectorAll('.chart'))
      .filter((c) => c.getAttribute('data-rendered') !== 'yes').map((c) => c.id));
  for (const id of unrendered) failures.push(`figure ${id}: not rendered`);
} finally {
  await browser.close();
  fs.rmSync(profile, {recursive: true, force: true});
}
if (failures.length > 0) {
  for (const f of failures) console.error('FAIL ' + f);
  process.exit(1);
}
console.log(`ok: ${expected.length} figures rendered, screenshots in ${shots}`);
