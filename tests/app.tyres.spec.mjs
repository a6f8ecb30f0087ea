// End-to-end checks of Setup's tyre curves and of an imported tyre in the share link: the shipped
// tyre's Fy(α) and Fx(κ) at 0.5, 1 and 1.5 × FNOMIN with named axes and loads in kN; a public
// MF 6.2 file imported for both axles, whose curves, warnings and header appear; the share link
// carrying the whole file (its length said in characters) into a fresh browser, where the
// study's vehicle holds the same text, the charts are the same drawing and an evaluation of the
// vehicle is identical to the original tab's; and the shipped file imported as text evaluating
// exactly as the built-in one.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { appSession, engineText, open, screenshot, tid } from './lib/browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const ROOT = join(here, '..');
const SHIPPED = join(ROOT, 'crate', 'core', 'data', 'tyres', 'mf61_205_55r16.tir');
const MF62 = join(ROOT, 'crate', 'core', 'src', 'tyre', 'magic_formula', 'testdata', 'teasit_fsae_mf62_left.tir');
const COI = process.env.OLLEY_COI !== '0';
/** share.ts: links whose fragment is longer are refused; longer than WARN get a note. */
const MAX_FRAGMENT_CHARS = 200_000;
const WARN_URL_CHARS = 2048;

/** FNOMIN × LFZO of a .tir text, read here from the file itself (not from the app). */
function nominalLoad(text) {
  const key = (k) => Number(new RegExp(`^\\s*${k}\\s*=\\s*([-+0-9.eE]+)`, 'm').exec(text)?.[1] ?? 1);
  return key('FNOMIN') * key('LFZO');
}
const kN = (n) => `Fz = ${Number((n / 1000).toPrecision(3))} kN`;

/** Texts and markup of a rendered chart, once its legend shows `legend`. */
async function chart(page, id, legend) {
  const svg = page.locator(`[data-testid="${id}"] .plot-base svg`);
  await page.waitForFunction(
    ([sel, l]) => Array.from(document.querySelectorAll(`${sel} text`)).some((t) => t.textContent.trim() === l),
    [`[data-testid="${id}"] .plot-base svg`, legend],
    { timeout: 60_000 },
  );
  return svg.evaluate((el) => ({
    texts: Array.from(el.querySelectorAll('text')).map((t) => t.textContent.trim()),
    lines: el.querySelectorAll('polyline, path').length,
    html: el.outerHTML,
  }));
}

/** The linear-mode evaluation of the study's vehicle, through the page's own worker. */
function evaluate(page) {
  return page.evaluate(async () => {
    const app = globalThis.olleyApp;
    const v = app.study.vehicle === 'default' ? app.catalogs.defaultVehicle : app.study.vehicle;
    const r = await app.engine.call('explore', { vehicle: JSON.stringify(v), speed_kmh: 80, road_class: 'C' });
    return r.evaluation;
  });
}

async function importTir(page, axle, path) {
  await page.locator(`input[aria-label="Import ${axle} .tir"]`).setInputFiles(path);
  await page.waitForFunction(
    (a) =>
      new RegExp(`imported for the ${a} tyres`).test(
        document.querySelector(`[data-testid="tir-${a}-msg"]`)?.textContent ?? '',
      ),
    axle,
    { timeout: 30_000 },
  );
}

/** Opens the share popover and returns the link and its note. */
async function shareLink(page) {
  await tid(page, 'copy-link').click();
  await page.waitForFunction(() => /#s1=/.test(document.querySelector('[data-testid="share-url"]')?.textContent ?? ''));
  const url = (await tid(page, 'share-url').textContent()).trim();
  const warn = tid(page, 'share-warn');
  const note = (await warn.isVisible()) ? (await warn.textContent()).trim() : '';
  await page.keyboard.press('Escape');
  return { url, note };
}

/** A fresh browser (profile and server) on the fragment of `url`. */
async function openFresh(url) {
  const b = await open({ coi: COI, sw: false });
  await b.page.goto(b.url.replace(/\/?$/, '/') + url.slice(url.indexOf('#')));
  await engineText(b.page);
  await tid(b.page, 'setup-tab').click();
  return b;
}

describe('tyre curves and imported tyres in the share link', () => {
  const s = appSession({ coi: COI, sw: false });
  const shipped = readFileSync(SHIPPED, 'utf8');
  const mf62 = readFileSync(MF62, 'utf8');

  test('Setup draws the shipped tyre at 0.5, 1 and 1.5 × FNOMIN with named axes', async () => {
    await tid(s.page, 'setup-tab').click();
    const fz = nominalLoad(shipped);
    const legend = [0.5, 1, 1.5].map((k) => kN(k * fz));
    assert.deepEqual(legend, ['Fz = 2 kN', 'Fz = 4 kN', 'Fz = 6 kN']);
    for (const axle of ['front', 'rear']) {
      const fy = await chart(s.page, `tyre-${axle}-fy`, legend[0]);
      for (const t of ['slip angle α (deg)', 'lateral force Fy (kN)', ...legend])
        assert.ok(fy.texts.includes(t), `${axle} Fy: "${t}" missing from ${JSON.stringify(fy.texts)}`);
      const fx = await chart(s.page, `tyre-${axle}-fx`, legend[0]);
      for (const t of ['slip ratio κ (%)', 'longitudinal force Fx (kN)', ...legend])
        assert.ok(fx.texts.includes(t), `${axle} Fx: "${t}" missing from ${JSON.stringify(fx.texts)}`);
      assert.ok(fy.lines >= 3 && fx.lines >= 3);
      assert.match(await tid(s.page, `tyre-${axle}-source`).textContent(), /mf61_205_55r16 \(shipped with Olley\)/);
      assert.match(await tid(s.page, `tyre-${axle}-source`).textContent(), /FNOMIN = 4 kN/);
    }
  });

  let shared;
  test('an imported MF 6.2 file: its curves, warnings and header; the link says its size', async () => {
    const before = await evaluate(s.page);
    const fz = nominalLoad(mf62);
    const legend = [0.5, 1, 1.5].map((k) => kN(k * fz));
    assert.deepEqual(legend, ['Fz = 1.35 kN', 'Fz = 2.7 kN', 'Fz = 4.05 kN']);
    await importTir(s.page, 'front', MF62);
    await importTir(s.page, 'rear', MF62);
    const fy = await chart(s.page, 'tyre-front-fy', legend[1]);
    for (const t of legend) assert.ok(fy.texts.includes(t), `"${t}" in ${JSON.stringify(fy.texts)}`);
    await chart(s.page, 'tyre-rear-fx', legend[1]);
    const source = await tid(s.page, 'tyre-front-source').textContent();
    assert.match(source, /imported file: Public MF 6\.2 \(FITTYP 62\) property file/);
    // The file has no FZMAX: the reader says so (docs/tyre.md, missing coefficients).
    assert.match(await tid(s.page, 'tyre-front-warnings').textContent(), /FZMAX/);
    const vehicle = await s.page.evaluate(() => globalThis.olleyApp.study.vehicle);
    assert.equal(vehicle.front.wheel.tyre.model.tir, mf62, 'the whole file is in the study');
    assert.equal(vehicle.rear.wheel.tyre.model.tir, mf62);
    const evaluation = await evaluate(s.page);
    assert.notDeepEqual(evaluation.metrics, before.metrics, 'another tyre, other metrics');

    const { url, note } = await shareLink(s.page);
    const fragment = url.length - url.indexOf('#') - 1;
    assert.ok(url.length > WARN_URL_CHARS && fragment < MAX_FRAGMENT_CHARS, `link of ${url.length} characters`);
    const n = (x) => x.toLocaleString('en-GB');
    assert.ok(
      note.startsWith(
        `This link is ${n(url.length)} characters long: it carries the whole text of the imported tyre files`,
      ),
      note,
    );
    assert.ok(note.includes(`front .tir, ${n(mf62.length)} characters`), note);
    console.log(`# MF 6.2 file of ${mf62.length} characters on both axles: share link of ${url.length} characters`);
    await screenshot(s.page, 'app-tyre-curves');
    shared = { url, evaluation, fy: fy.html, vehicle };
  });

  test('the link opens the imported tyre in a fresh browser: same file, same curves, same evaluation', async () => {
    assert.ok(shared, 'needs the previous test');
    const b = await openFresh(shared.url);
    try {
      const legend = kN(nominalLoad(mf62));
      const fy = await chart(b.page, 'tyre-front-fy', legend);
      assert.equal(fy.html, shared.fy, 'the same drawing as in the original tab');
      assert.match(await tid(b.page, 'tyre-rear-source').textContent(), /Public MF 6\.2 \(FITTYP 62\)/);
      const vehicle = await b.page.evaluate(() => globalThis.olleyApp.study.vehicle);
      assert.deepEqual(vehicle, shared.vehicle);
      assert.equal(vehicle.front.wheel.tyre.model.tir, mf62);
      assert.deepEqual(await evaluate(b.page), shared.evaluation);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('the shipped file imported as text survives the link and evaluates as the built-in one', async () => {
    const b = await openFresh(`${s.url}#`);
    try {
      const builtin = await evaluate(b.page);
      await importTir(b.page, 'front', SHIPPED);
      const { url, note } = await shareLink(b.page);
      assert.ok(url.length - url.indexOf('#') - 1 < MAX_FRAGMENT_CHARS, `link of ${url.length} characters`);
      assert.ok(note.includes(`(front .tir, ${shipped.length.toLocaleString('en-GB')} characters)`), note);
      console.log(
        `# shipped file of ${shipped.length} characters on the front axle: share link of ${url.length} characters`,
      );
      const c = await openFresh(url);
      try {
        const vehicle = await c.page.evaluate(() => globalThis.olleyApp.study.vehicle);
        assert.equal(vehicle.front.wheel.tyre.model.tir, shipped);
        assert.match(vehicle.rear.wheel.tyre.model.tir, /^builtin:/);
        await chart(c.page, 'tyre-front-fy', 'Fz = 4 kN');
        assert.match(
          await tid(c.page, 'tyre-front-source').textContent(),
          /imported file: Olley default tyre: 205\/55 R16/,
        );
        assert.deepEqual(await evaluate(c.page), builtin);
        assert.deepEqual(c.errors, []);
      } finally {
        await c.close();
      }
    } finally {
      await b.close();
    }
  });
});
