// End-to-end acceptance of the browser app in headless Chromium: a reduced study run
// to the end, cancel, reload-and-resume, a share link reproduced in a fresh browser, hostile
// links, Explore's response time, and screenshots of the main views.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { deflateRawSync } from 'node:zlib';
import { engineText, open, screenshot, setAlgorithm, tid } from './lib/browser.mjs';

/** A study small enough for a test: linear mode, a few generations. */
const REDUCED = { doe_size: 24, population: 12, generations: 3, seed: 11 };
const RUN_TIMEOUT = 240_000;

async function ready(page, url) {
  await page.goto(url);
  await engineText(page);
  await tid(page, 'setup-tab').waitFor();
}

/** Shot for the test artifacts (tests/artifacts/); docs/img/ is made by tools/screenshots.mjs. */
async function shot(page, name) {
  await screenshot(page, `app-${name}`);
}

async function runToEnd(page) {
  await tid(page, 'run-tab').click();
  await tid(page, 'run').click();
  await tid(page, 'run-done').waitFor({ timeout: RUN_TIMEOUT });
}

/** Whether this build's wasm has an app function yet (others' work lands progressively). */
async function provides(page, method, payload) {
  return page.evaluate(
    async ([m, p]) => {
      try {
        await globalThis.olleyEngine.call(m, p);
        return true;
      } catch (e) {
        return !/does not provide/.test(String(e?.message));
      }
    },
    [method, payload],
  );
}

/** The run record as the app keeps it (web/src/ui/store.ts): { generation, state } or null. */
async function storedRun(page) {
  return page.evaluate(
    () =>
      new Promise((resolve, reject) => {
        const req = indexedDB.open('olley', 1);
        req.onupgradeneeded = () => req.result.createObjectStore('runs');
        req.onerror = () => reject(req.error);
        req.onsuccess = () => {
          const db = req.result;
          if (!db.objectStoreNames.contains('runs')) {
            db.close();
            resolve(null);
            return;
          }
          const get = db.transaction('runs', 'readonly').objectStore('runs').get('current');
          get.onerror = () => {
            db.close();
            reject(get.error);
          };
          get.onsuccess = () => {
            db.close();
            resolve(get.result ? { generation: get.result.generation, state: get.result.state } : null);
          };
        };
      }),
  );
}

async function firstDesignColumn(page) {
  return page.$$eval('[data-testid="comparison-table"] tbody tr', (rows) =>
    rows.map((r) => r.children[1]?.textContent ?? ''),
  );
}

describe('app', () => {
  let s;
  before(async () => {
    s = await open({ coi: true, sw: false });
  });
  after(async () => {
    assert.deepEqual(s.offOrigin, [], 'no request may leave the origin');
    assert.deepEqual(s.errors, [], 'no uncaught page errors');
    await s.close();
  });

  test('opens on the default study, all four tabs, Setup screenshot', async () => {
    await ready(s.page, s.url);
    for (const t of ['setup', 'run', 'results', 'explore']) assert.equal(await tid(s.page, `${t}-tab`).count(), 1);
    assert.ok(await tid(s.page, 'run').count());
    await shot(s.page, 'setup');
  });

  test('an invalid field shows the core message at the field and disables Run', async () => {
    await tid(s.page, 'setup-tab').click();
    const pop = s.page.locator('input[data-path="algorithm.population"]');
    const before = await pop.inputValue();
    await pop.fill('0');
    await pop.dispatchEvent('change');
    await s.page.waitForFunction(() => document.querySelector('[data-testid="run"]')?.disabled === true);
    const msg = s.page.locator(
      'input[data-path="algorithm.population"] >> xpath=ancestor::label//span[contains(@class,"field-error")]',
    );
    await msg.waitFor({ state: 'visible' });
    assert.ok((await msg.textContent()).length > 3);
    await pop.fill(before);
    await pop.dispatchEvent('change');
    await s.page.waitForFunction(() => document.querySelector('[data-testid="run"]')?.disabled === false);
  });

  test('Explore: moving a slider changes metric values within 100 ms', async (t) => {
    if (!(await provides(s.page, 'explore', { vehicle: 'null', speed_kmh: 80, road_class: 'C' })))
      return t.skip('explore not in this build yet');
    await tid(s.page, 'explore-tab').click();
    const metric = tid(s.page, 'metric-weighted_rms_acc');
    await s.page.waitForFunction(
      () => /\d/.test(document.querySelector('[data-testid="metric-weighted_rms_acc"]')?.textContent ?? ''),
      null,
      { timeout: 60_000 },
    );
    // Three situations, twice each: right after the previous update, while the previous state's
    // plots are being computed in the worker (they start PLOT_DELAY_MS = 250 ms after the last
    // change), and at rest (plots done). The time is from the input event to the new value shown.
    const times = [];
    for (const [delta, wait] of [
      [4, 0],
      [-8, 0],
      [4, 265],
      [-4, 265],
      [4, 900],
      [-4, 900],
    ]) {
      const ms = await s.page.evaluate(
        ([d, w]) =>
          new Promise((resolve, reject) =>
            setTimeout(() => {
              const el = document.querySelector('[data-testid="metric-weighted_rms_acc"]');
              const slider = document.querySelector('[data-testid="slider-front.spring.rate"]');
              const before = el.textContent;
              const t0 = performance.now();
              const obs = new MutationObserver(() => {
                if (el.textContent !== before) {
                  obs.disconnect();
                  resolve(performance.now() - t0);
                }
              });
              obs.observe(el, { childList: true, characterData: true, subtree: true });
              slider.value = String(Number(slider.value) + d);
              slider.dispatchEvent(new Event('input', { bubbles: true }));
              setTimeout(() => reject(new Error(`no change after 2 s (still ${before})`)), 2000);
            }, w),
          ),
        [delta, wait],
      );
      times.push(ms);
    }
    console.log(
      `# explore slider → metric update (back to back ×2, plots in flight ×2, at rest ×2): ${times.map((t) => t.toFixed(1)).join(', ')} ms`,
    );
    assert.ok(Math.max(...times) < 100, `slowest update ${Math.max(...times)} ms`);
    assert.match(await metric.textContent(), /\d/);
    await s.page.waitForTimeout(300);
    await shot(s.page, 'explore');
  });

  let shared = null;
  let canRun = false;
  test('a reduced study runs to the end: scatter matrix and comparison table', async (t) => {
    canRun = await provides(s.page, 'runStudy', { text: 'null', checkpoint: null });
    if (!canRun) return t.skip('the study run loop is not in this build yet');
    await setAlgorithm(s.page, REDUCED);
    await runToEnd(s.page);
    assert.match(
      await tid(s.page, 'progress').textContent(),
      new RegExp(`generation ${REDUCED.generations}/${REDUCED.generations}`),
    );
    await shot(s.page, 'run');
    await tid(s.page, 'results-tab').click();
    const count = Number(await tid(s.page, 'pareto-count').textContent());
    assert.ok(count > 0, `pareto-count ${count}`);
    await s.page.locator('[data-testid="pareto-plot"] svg circle').first().waitFor({ timeout: 30_000 });
    assert.ok((await s.page.locator('[data-testid="pareto-plot"] .plot-base svg circle').count()) >= count);
    await s.page.locator('[data-testid="comparison-table"] tbody tr').first().waitFor();
    const col = await firstDesignColumn(s.page);
    assert.ok(col.length > 5 && col.some((t) => /\d/.test(t)));
    await shot(s.page, 'results');
    await tid(s.page, 'copy-link').click();
    await s.page.waitForFunction(() =>
      /#s1=/.test(document.querySelector('[data-testid="share-url"]')?.textContent ?? ''),
    );
    const url = (await tid(s.page, 'share-url').textContent()).trim();
    assert.match(url, /#s1=[A-Za-z0-9_-]+$/);
    shared = { url, count, col };
  });

  test('a share link reproduces pareto-count and the first design in a fresh browser', async (t) => {
    if (!canRun) return t.skip('the study run loop is not in this build yet');
    assert.ok(shared, 'needs the previous test');
    const b = await open({ coi: true, sw: false });
    try {
      // Same study, served from another origin (a fresh server): keep only the fragment.
      const url = b.url.replace(/\/?$/, '/') + shared.url.slice(shared.url.indexOf('#'));
      await ready(b.page, url);
      await runToEnd(b.page);
      await tid(b.page, 'results-tab').click();
      assert.equal(Number(await tid(b.page, 'pareto-count').textContent()), shared.count);
      await b.page.locator('[data-testid="comparison-table"] tbody tr').first().waitFor();
      assert.deepEqual(await firstDesignColumn(b.page), shared.col);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('cancel mid-run keeps the completed generations', async (t) => {
    if (!canRun) return t.skip('the study run loop is not in this build yet');
    await setAlgorithm(s.page, { ...REDUCED, generations: 40 });
    await tid(s.page, 'run-tab').click();
    await tid(s.page, 'run').click();
    await s.page.waitForFunction(
      () => /generation [2-9]\/40/.test(document.querySelector('[data-testid="progress"]')?.textContent ?? ''),
      null,
      { timeout: RUN_TIMEOUT },
    );
    await tid(s.page, 'cancel').click();
    await tid(s.page, 'run-done').waitFor({ timeout: RUN_TIMEOUT });
    const text = await tid(s.page, 'progress').textContent();
    const g = Number(/generation (\d+)\/40/.exec(text)[1]);
    assert.ok(g >= 2 && g < 40, text);
    assert.match(await tid(s.page, 'run-done').textContent(), /Cancelled after generation/);
    await tid(s.page, 'results-tab').click();
    assert.ok(Number(await tid(s.page, 'pareto-count').textContent()) > 0);
  });

  test('reload mid-run offers to resume, and the resumed run finishes', async (t) => {
    if (!canRun) return t.skip('the study run loop is not in this build yet');
    await setAlgorithm(s.page, { ...REDUCED, generations: 6 });
    await tid(s.page, 'run-tab').click();
    await tid(s.page, 'run').click();
    await s.page.waitForFunction(
      () => /generation [2-5]\/6/.test(document.querySelector('[data-testid="progress"]')?.textContent ?? ''),
      null,
      { timeout: RUN_TIMEOUT },
    );
    // The page shows a generation only once its checkpoint is stored: what a reload resumes from.
    const shown = Number(/generation (\d)\/6/.exec(await tid(s.page, 'progress').textContent())[1]);
    const stored = await storedRun(s.page);
    assert.ok(stored && stored.generation >= shown, `shown ${shown}, stored ${JSON.stringify(stored)}`);
    await s.page.reload();
    await engineText(s.page);
    await tid(s.page, 'run-tab').click();
    const resume = tid(s.page, 'resume');
    await resume.waitFor({ timeout: 30_000 });
    assert.match(await resume.textContent(), /Resume from generation [2-6]\/6/);
    await resume.click();
    await tid(s.page, 'run-done').waitFor({ timeout: RUN_TIMEOUT });
    assert.match(await tid(s.page, 'progress').textContent(), /generation 6\/6/);
    // Whichever generation the checkpoint was stored at, the resumed run ends where a run
    // without the interruption ends.
    const [resumed, straight] = await s.page.evaluate(async () => {
      const app = globalThis.olleyApp;
      const r = await globalThis.olleyEngine.call('runStudy', { text: JSON.stringify(app.study), checkpoint: null });
      return [app.results.json, r.json];
    });
    assert.ok(resumed === straight, "the resumed run's results.json differs from an uninterrupted run's");
  });
});

describe('hostile share links', () => {
  const b64url = (b) => Buffer.from(b).toString('base64url');
  const links = {
    garbage: '#s1=%%%not-base64%%%',
    truncated: `#s1=${b64url(deflateRawSync(Buffer.from(JSON.stringify({ study: { version: 1 } })))).slice(0, 9)}`,
    'invalid study': `#s1=${b64url(deflateRawSync(Buffer.from(JSON.stringify({ study: { version: 1, hostile: '<img src=x onerror=alert(1)>' } }))))}`,
    bomb: `#s1=${b64url(deflateRawSync(Buffer.alloc(16 << 20, 32)))}`,
  };
  test('each gives a readable message and the default study, never a broken page', async () => {
    const s = await open({ coi: true, sw: false });
    try {
      for (const [name, hash] of Object.entries(links)) {
        await s.page.goto('about:blank');
        await ready(s.page, s.url + hash);
        const note = s.page.locator('.status-area .notice');
        await note.first().waitFor({ timeout: 30_000 });
        const text = await note.first().textContent();
        assert.match(text, /default study/, `${name}: ${text}`);
        assert.equal(await s.page.locator('img[src=x]').count(), 0);
        assert.equal(await s.page.locator('input[data-path="algorithm.population"]').inputValue(), '100', name);
      }
      await shot(s.page, 'hostile-link');
      assert.deepEqual(s.errors, []);
    } finally {
      await s.close();
    }
  });
});
