// End-to-end checks of the app's plots and files: the Setup → Vehicle views (damper
// F(v), front/side suspension views that redraw, kinematic curves), Explore's FRF, seat spectrum
// and kinematics, labelled charts (axis labels, legends), plot exports (SVG/PNG), .tir import,
// and on a real run: hover, click-to-select and brushing in the scatter matrix with real mouse
// events at the points where plotters drew the designs, handling responses, results JSON/CSV exports and
// the design exported as a vehicle file that the CLI `olley evaluate --vehicle` accepts.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { appSession, screenshot, setAlgorithm, tid } from './lib/browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const ROOT = join(here, '..');
const TIR = join(ROOT, 'crate', 'core', 'data', 'tyres', 'mf61_205_55r16.tir');
const OLLEY = process.env.OLLEY_BIN ?? join(ROOT, 'target', 'debug', 'olley');
const REDUCED = { doe_size: 24, population: 12, generations: 3, seed: 11 };
const RUN_TIMEOUT = 240_000;
// The dev build is served without COOP/COEP (single flavour); `make test` serves dist/ either way.
const COI = process.env.OLLEY_COI !== '0';

/** Texts of a rendered plot's SVG (the plotters drawing, not the overlay). */
async function plotTexts(page, id, timeout = 60_000) {
  const svg = page.locator(`[data-testid="${id}"] .plot-base svg`);
  await svg.waitFor({ timeout });
  return svg.evaluate((el) => ({
    texts: Array.from(el.querySelectorAll('text')).map((t) => t.textContent.trim()),
    lines: el.querySelectorAll('polyline, path, circle').length,
    html: el.outerHTML,
  }));
}

async function assertLabelled(page, id, { labels = [], legend = [] } = {}) {
  const p = await plotTexts(page, id);
  assert.ok(p.lines > 0, `${id}: no lines or points`);
  for (const l of [...labels, ...legend])
    assert.ok(p.texts.includes(l), `${id}: "${l}" missing from ${JSON.stringify(p.texts)}`);
  return p;
}

async function download(page, click) {
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), click()]);
  const path = await d.path();
  return { name: d.suggestedFilename(), bytes: readFileSync(path) };
}

/**
 * Where plotters drew each Pareto design in the scatter matrix, read from the drawing itself (not
 * from the app's mapping): the cloud points are the r = 2 circles, panel after panel (row i,
 * column j, diagonal skipped), each panel in the order of the Pareto set. SVG pixels.
 */
async function drawnPoints(page, n, count) {
  return page.locator('[data-testid="pareto-plot"] .plot-base svg').evaluate(
    (svg, [nn, c]) => {
      const pts = Array.from(svg.querySelectorAll('circle'))
        .filter((e) => e.getAttribute('r') === '2')
        .map((e) => [Number(e.getAttribute('cx')), Number(e.getAttribute('cy'))]);
      const panels = {};
      let k = 0;
      for (let i = 0; i < nn; i++)
        for (let j = 0; j < nn; j++) if (i !== j) panels[`${i},${j}`] = pts.slice(c * k, c * ++k);
      return { total: pts.length, panels };
    },
    [n, count],
  );
}

/** Scrolls the first SVG point of the matrix to mid-viewport; the viewport (CSS px) positions of all. */
async function screenPoints(page, points) {
  return page.locator('[data-testid="pareto-plot"] .plot-base svg').evaluate((svg, ps) => {
    const k = () => svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
    window.scrollBy(0, svg.getBoundingClientRect().top + ps[0][1] * k() - innerHeight / 2);
    const b = svg.getBoundingClientRect();
    return ps.map(([x, y]) => ({ x: b.left + x * k(), y: b.top + y * k() }));
  }, points);
}

/** Texts of the design columns' ids in the comparison table (`#12`, …). */
async function tableIds(page) {
  return page.$$eval('[data-testid="comparison-table"] thead th small', (els) => els.map((e) => e.textContent.trim()));
}

describe('app views', () => {
  const s = appSession({ coi: COI, sw: false });

  test('Setup → Vehicle: damper, suspension views and kinematic curves are labelled SVG', async () => {
    await tid(s.page, 'setup-tab').click();
    const unit = 'wheel travel (mm, + bump)';
    await assertLabelled(s.page, 'damper-front', {
      labels: ['Front damper force (paper eq. 4)', 'extension velocity v (m/s)', 'force F (N)'],
    });
    // The suspension drawings: every hardpoint of the vehicle file named, the template's links,
    // ground line and wheel, axes in mm.
    const hp = await s.page.evaluate(() =>
      Object.fromEntries(
        ['front', 'rear'].map((a) => [a, Object.keys(globalThis.olleyApp.catalogs.defaultVehicle[a].hardpoints)]),
      ),
    );
    assert.ok(hp.front.includes('strut_top') && hp.rear.includes('arm_pivot_inner'), JSON.stringify(hp));
    for (const axle of ['front', 'rear']) {
      const ids =
        axle === 'front'
          ? ['suspension-front-view', 'suspension-side-view']
          : ['suspension-rear-front-view', 'suspension-rear-side-view'];
      await assertLabelled(s.page, ids[0], {
        labels: ['y (mm, + left)', 'z (mm, + up)', ...hp[axle]],
        legend: [`${axle} links`, 'hardpoints', 'ground', 'wheel plane (static camber)'],
      });
      await assertLabelled(s.page, ids[1], {
        labels: ['x (mm, + forward)', 'z (mm, + up)', ...hp[axle]],
        legend: [`${axle} links`, 'hardpoints', 'ground', 'tyre (unloaded radius)'],
      });
    }
    await assertLabelled(s.page, 'kinematics-camber', {
      labels: [unit, 'camber (deg, − top in)'],
      legend: ['front', 'rear'],
    });
    await assertLabelled(s.page, 'kinematics-toe', {
      labels: [unit, 'toe (deg, + toe-in)'],
      legend: ['front', 'rear'],
    });
    await assertLabelled(s.page, 'kinematics-roll-centre', {
      labels: [unit, 'roll-centre height (mm)'],
      legend: ['front', 'rear'],
    });
    await screenshot(s.page, 'app-setup-vehicle');
  });

  test('editing a hardpoint redraws the front view and the kinematic curves', async () => {
    const before = await plotTexts(s.page, 'suspension-front-view');
    const camber = await plotTexts(s.page, 'kinematics-camber');
    const z = s.page.locator('input[data-path="vehicle.front.hardpoints.lca_outer[2]"]');
    const old = Number(await z.inputValue());
    await z.fill(String(old - 15));
    await z.dispatchEvent('change');
    await s.page.waitForFunction(
      (html) => document.querySelector('[data-testid="suspension-front-view"] .plot-base svg')?.outerHTML !== html,
      before.html,
      { timeout: 30_000 },
    );
    await s.page.waitForFunction(
      (html) => document.querySelector('[data-testid="kinematics-camber"] .plot-base svg')?.outerHTML !== html,
      camber.html,
      { timeout: 30_000 },
    );
    await z.fill(String(old));
    await z.dispatchEvent('change');
  });

  test('plot exports: SVG keeps the labels, PNG is a PNG', async () => {
    const fig = tid(s.page, 'kinematics-camber');
    const svg = await download(s.page, () => fig.getByRole('button', { name: 'SVG' }).click());
    assert.equal(svg.name, 'kinematics-camber.svg');
    const text = svg.bytes.toString('utf8');
    assert.match(text, /^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    assert.match(text, /camber \(deg, − top in\)/);
    const png = await download(s.page, () => fig.getByRole('button', { name: 'PNG' }).click());
    assert.equal(png.name, 'kinematics-camber.png');
    assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    assert.ok(png.bytes.length > 2000, `PNG of ${png.bytes.length} bytes`);
  });

  test('.tir import: a valid file is accepted, a corrupt one gives a readable message', async () => {
    const input = s.page.locator('input[aria-label="Import front .tir"]');
    const dir = mkdtempSync(join(tmpdir(), 'olley-tir-'));
    const bad = join(dir, 'broken.tir');
    // Truncated just after a corrupt PCY1 (the shipped file's long licence header comes first).
    const lines = readFileSync(TIR, 'utf8')
      .replace(/^\s*PCY1\s*=.*$/m, 'PCY1 = not-a-number')
      .split('\n');
    writeFileSync(bad, lines.slice(0, lines.findIndex((l) => l.startsWith('PCY1')) + 1).join('\n'));
    await input.setInputFiles(bad);
    const msg = s.page.locator('.tir .plot-note').first();
    await s.page.waitForFunction(
      () => /broken\.tir/.test(document.querySelector('.tir .plot-note')?.textContent ?? ''),
      null,
      { timeout: 30_000 },
    );
    const err = await msg.textContent();
    assert.doesNotMatch(err, /imported/);
    assert.ok(err.length > 'broken.tir: '.length + 5, err);
    await input.setInputFiles(TIR);
    await s.page.waitForFunction(
      () => /imported for the front tyres/.test(document.querySelector('.tir .plot-note')?.textContent ?? ''),
      null,
      { timeout: 30_000 },
    );
    assert.equal(s.errors.length, 0);
  });

  test('Explore: FRF, seat spectrum, camber and roll-centre plots, comfort band and Olley criteria', async () => {
    await tid(s.page, 'explore-tab').click();
    const hz = 'frequency (Hz)';
    await assertLabelled(s.page, 'explore-frf', { labels: [hz, 'gain (1/s)'] });
    const ride = await assertLabelled(s.page, 'explore-ride', {
      labels: [hz, 'PSD ((m/s²)²/Hz)'],
      legend: ['vertical (Wk)', 'fore-aft (Wd)', 'lateral (Wd)'],
    });
    assert.ok(ride.texts.some((t) => /Weighted seat acceleration PSD/.test(t)));
    await assertLabelled(s.page, 'explore-camber', { labels: ['camber (deg)'], legend: ['front', 'rear'] });
    await assertLabelled(s.page, 'explore-roll-centre', {
      labels: ['roll-centre height (mm)'],
      legend: ['front', 'rear'],
    });
    assert.match(await tid(s.page, 'explore-comfort').textContent(), /ISO 2631 comfort: .*m\/s²/);
    const olley = s.page.locator('.criteria li', { hasText: 'Olley' });
    assert.match(await olley.locator('.badge').textContent(), /^(pass|fail)$/);
    await screenshot(s.page, 'app-explore-plots');
  });

  let n = 0;
  test('a real run: brushing one panel highlights the same designs in every panel', async () => {
    await setAlgorithm(s.page, REDUCED);
    await tid(s.page, 'run-tab').click();
    await tid(s.page, 'run').click();
    await tid(s.page, 'run-done').waitFor({ timeout: RUN_TIMEOUT });
    await tid(s.page, 'results-tab').click();
    const count = Number(await tid(s.page, 'pareto-count').textContent());
    assert.ok(count >= 2, `pareto-count ${count}`);
    const base = s.page.locator('[data-testid="pareto-plot"] .plot-base svg');
    await base.waitFor({ timeout: 60_000 });
    n = await s.page.evaluate(() => globalThis.olleyApp?.results?.objective_labels.length ?? 0);
    assert.ok(n >= 2, `objectives ${n}`);
    // The matrix is drawn first; the selection (table, parallel coordinates) follows: let it settle.
    await s.page.waitForFunction(
      () => /Selected:|Nothing selected/.test(document.querySelector('[data-testid="selection"]')?.textContent ?? ''),
      null,
      { timeout: 60_000 },
    );
    // Brush panel (row 0, column 1: objective 1 on x against objective 0 on y) from between the
    // drawn points of about the median x to just past the last point, over the points' full height:
    // exactly the designs drawn right of that split are in range. From the drawing itself.
    const drawn = await drawnPoints(s.page, n, count);
    assert.equal(drawn.total, count * n * (n - 1), 'one drawn point per design and off-diagonal panel');
    const pts = drawn.panels['0,1'];
    const xs = [...new Set(pts.map((p) => p[0]))].sort((a, b) => a - b);
    assert.ok(xs.length >= 2, `distinct drawn x ${xs}`);
    // The widest gap between neighbouring drawn x in the middle half, so rounding cannot matter.
    let m = Math.max(1, Math.floor(xs.length / 4));
    for (let q = m; q <= Math.max(1, Math.floor((3 * xs.length) / 4)); q++)
      if (xs[q] - xs[q - 1] > xs[m] - xs[m - 1]) m = q;
    assert.ok(xs[m] - xs[m - 1] >= 3, `a gap of 3 px between drawn points: ${xs}`);
    const split = (xs[m - 1] + xs[m]) / 2;
    const ys = pts.map((p) => p[1]);
    const expected = pts.filter((p) => p[0] > split).length;
    const [a, b] = await screenPoints(s.page, [
      [split, Math.min(...ys) - 2],
      [xs.at(-1) + 2, Math.max(...ys) + 2],
    ]);
    await s.page.mouse.move(a.x, a.y);
    await s.page.mouse.down();
    await s.page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 5 });
    await s.page.mouse.move(b.x, b.y, { steps: 5 });
    await s.page.mouse.up();
    await s.page.waitForFunction(
      () => /brushed range/.test(document.querySelector('[data-testid="selection"]')?.textContent ?? ''),
      null,
      { timeout: 10_000 },
    );
    const info = await tid(s.page, 'selection').textContent();
    const k = Number(/(\d+) design\(s\) in the brushed range/.exec(info)?.[1]);
    assert.equal(k, expected, `${info} (drawn right of x = ${split} px: ${expected} of ${pts.length})`);
    const ov = s.page.locator('[data-testid="pareto-plot"] .plot-overlay');
    // Count highlight marks per matrix cell from their SVG coordinates.
    const perCell = await ov.evaluate((el, nn) => {
      const size = el.viewBox.baseVal.width;
      const cells = {};
      for (const c of el.querySelectorAll('circle.hl')) {
        const key = `${Math.floor(Number(c.getAttribute('cy')) / (size / nn))},${Math.floor(Number(c.getAttribute('cx')) / (size / nn))}`;
        cells[key] = (cells[key] ?? 0) + 1;
      }
      return cells;
    }, n);
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n; j++) {
        if (i !== j) assert.equal(perCell[`${i},${j}`] ?? 0, k, `cell ${i},${j}: ${JSON.stringify(perCell)}`);
      }
    // The parallel-coordinates view shows the same set.
    await s.page.waitForFunction(
      () =>
        Array.from(document.querySelectorAll('.results .plot-base svg text')).some(
          (t) => t.textContent.trim() === 'brushed designs',
        ),
      null,
      { timeout: 30_000 },
    );
  });

  test('hovering a plotted design shows its values; clicking it selects it, clicking again deselects it', async () => {
    const r = await s.page.evaluate(() => ({
      ids: globalThis.olleyApp.results.pareto.map((d) => d.id),
      selected: [...globalThis.olleyApp.selected],
    }));
    const drawn = await drawnPoints(s.page, n, r.ids.length);
    // A design not selected yet whose drawn point is clear of every other design's (> 8 px: the pick radius).
    let target = null;
    for (const [key, pts] of Object.entries(drawn.panels)) {
      for (let t = 0; t < pts.length && !target; t++) {
        if (r.selected.includes(r.ids[t])) continue;
        const clear = pts.every((q, u) => u === t || Math.hypot(q[0] - pts[t][0], q[1] - pts[t][1]) > 8);
        if (clear) target = { key, t, id: r.ids[t], svg: pts[t] };
      }
      if (target) break;
    }
    assert.ok(
      target,
      `an unselected design clear of the others in some panel (selected ${r.selected}, ${r.ids.length} designs)`,
    );
    const [at] = await screenPoints(s.page, [target.svg]);
    const tip = s.page.locator('[data-testid="pareto-plot"] .plot-tip');
    // Hover: real mouse events over the drawn point.
    await s.page.mouse.move(at.x - 30, at.y - 30);
    await s.page.mouse.move(at.x, at.y, { steps: 4 });
    await tip.waitFor({ state: 'visible', timeout: 10_000 });
    assert.match(await tip.textContent(), new RegExp(`^design #${target.id} · penalty`));
    // Click: the design joins the comparison table and gets a selected mark where it is drawn.
    const before = await tableIds(s.page);
    assert.ok(!before.includes(`#${target.id}`), `#${target.id} already in the table ${before}`);
    await s.page.mouse.click(at.x, at.y);
    await s.page.waitForFunction(
      (id) =>
        Array.from(document.querySelectorAll('[data-testid="comparison-table"] thead th small')).some(
          (e) => e.textContent.trim() === `#${id}`,
        ),
      target.id,
      { timeout: 10_000 },
    );
    const after = await tableIds(s.page);
    assert.equal(after.length, Math.min(before.length + 1, 5), `table columns ${before} → ${after}`);
    const info = await tid(s.page, 'selection').textContent();
    assert.match(info, new RegExp(`#${target.id} selected`));
    if (before.length === 5) {
      assert.ok(!after.includes(before[0]), `the oldest selection ${before[0]} makes room: ${after}`);
      assert.match(info, new RegExp(`replacing ${before[0]}\\b`));
    }
    const selMarks = await s.page
      .locator('[data-testid="pareto-plot"] .plot-overlay circle.sel')
      .evaluateAll((cs) => cs.map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))]));
    assert.ok(
      selMarks.some((c) => Math.hypot(c[0] - target.svg[0], c[1] - target.svg[1]) <= 1.5),
      `a selected mark on the drawn point ${target.svg}`,
    );
    // Clicking the same point again deselects it.
    await s.page.mouse.click(at.x, at.y);
    await s.page.waitForFunction(
      (id) =>
        !Array.from(document.querySelectorAll('[data-testid="comparison-table"] thead th small')).some(
          (e) => e.textContent.trim() === `#${id}`,
        ),
      target.id,
      { timeout: 10_000 },
    );
    assert.match(await tid(s.page, 'selection').textContent(), new RegExp(`#${target.id} deselected`));
    // Over a diagonal panel (labels, no points) the values go away.
    const size = await s.page
      .locator('[data-testid="pareto-plot"] .plot-base svg')
      .evaluate((el) => el.viewBox.baseVal.width);
    const [diag] = await screenPoints(s.page, [[size / n / 2, size / n / 2]]);
    await s.page.mouse.move(diag.x, diag.y, { steps: 4 });
    await tip.waitFor({ state: 'hidden', timeout: 10_000 });
  });

  test('results export as JSON and CSV', async () => {
    const json = await download(s.page, () => tid(s.page, 'export-json').click());
    const r = JSON.parse(json.bytes.toString('utf8'));
    assert.ok(r && typeof r === 'object');
    const csv = (await download(s.page, () => tid(s.page, 'export-csv').click())).bytes
      .toString('utf8')
      .trim()
      .split('\n');
    const count = Number(await tid(s.page, 'pareto-count').textContent());
    assert.equal(csv.length, count + 1, 'header + one row per Pareto design');
    const cols = csv[0].split(',').length;
    assert.ok(csv.every((l) => l.split(',').length === cols));
  });

  test('a selected design exports as a vehicle file that olley evaluate accepts', async () => {
    assert.ok(existsSync(OLLEY), `the CLI binary ${OLLEY} (cargo build -p olley-cli, or OLLEY_BIN)`);
    // One selected design (the export takes the first; click-to-select is tested above).
    await s.page.evaluate(() => globalThis.olleyApp.select([globalThis.olleyApp.results.pareto[0].id]));
    await s.page.waitForFunction(() => globalThis.olleyApp.selected.length === 1, null, { timeout: 10_000 });
    const file = await download(s.page, () => tid(s.page, 'export-vehicle').click());
    assert.match(file.name, /^design-\d+\.vehicle\.json$/);
    const dir = mkdtempSync(join(tmpdir(), 'olley-veh-'));
    const path = join(dir, file.name);
    writeFileSync(path, file.bytes);
    const out = execFileSync(OLLEY, ['evaluate', '--vehicle', path], { encoding: 'utf8', timeout: 120_000 });
    const ev = JSON.parse(out);
    const text = JSON.stringify(ev);
    assert.match(text, /weighted_rms_acc/);
  });

  test('handling responses: Bode, pulse steer, double lane change and constant radius, labelled', async () => {
    await tid(s.page, 'compute-handling').click();
    await s.page.waitForFunction(
      () =>
        /plots of \d+ cars|unavailable/.test(
          document.querySelector('[data-testid="handling-status"]')?.textContent ?? '',
        ),
      null,
      { timeout: RUN_TIMEOUT },
    );
    const status = await tid(s.page, 'handling-status').textContent();
    assert.match(status, /^\d+ plots of \d+ cars\.$/, status);
    await assertLabelled(s.page, 'bode-yaw_rate-gain', {
      labels: ['frequency (Hz)', 'gain ((rad/s)/rad)'],
      legend: ['Original'],
    });
    await assertLabelled(s.page, 'bode-roll-phase_deg', { labels: ['phase (deg)'] });
    await assertLabelled(s.page, 'handling-pulse-steer-yaw-rate', {
      labels: ['time (s)', 'yaw rate (deg/s)'],
      legend: ['Original'],
    });
    const dlc = await assertLabelled(s.page, 'handling-double-lane-change-trajectory-and-course', {
      labels: ['x (m)', 'y (m)'],
      legend: ['lane boundaries', 'Original'],
    });
    assert.ok(dlc.lines > 50);
    for (const id of ['steering-wheel-angle', 'lateral-acceleration', 'yaw-rate', 'roll', 'front-left-spring-travel']) {
      await assertLabelled(s.page, `handling-double-lane-change-${id}`, { labels: ['time (s)'] });
    }
    await assertLabelled(s.page, 'handling-constant-radius-40-m-steering-wheel-angle-vs-a-y', {
      labels: ['lateral acceleration (m/s²)', 'steering wheel (deg)'],
    });
    await assertLabelled(s.page, 'handling-constant-radius-40-m-roll-vs-a-y', { labels: ['roll (deg)'] });
    await screenshot(s.page, 'app-handling');
  });
});
