// Shared end-to-end helpers: Debian's Chromium through playwright-core (no browser download),
// a fresh profile per launch, and the static server with its COOP/COEP and service-worker switches.
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { after, before } from 'node:test';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from '../../tools/serve.mjs';

const here = dirname(fileURLToPath(import.meta.url));
export const DIST = join(here, '..', '..', 'dist');
export const ARTIFACTS = join(here, '..', 'artifacts');

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/**
 * Serves dist/ (options: coi, sw, root for another directory) and opens a fresh Chromium profile on it.
 * Returns { url, context, page, offOrigin, close() }; `offOrigin` collects every request that
 * left the page's origin (the tests assert it stays empty).
 */
export async function open({ coi = true, sw = true, root = DIST } = {}) {
  const server = await startServer({ root, port: 0, coi, sw });
  const profile = mkdtempSync(join(tmpdir(), 'olley-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
  });
  const origin = new URL(server.url).origin;
  const offOrigin = [];
  context.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) offOrigin.push(u);
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  return {
    url: server.url,
    context,
    page,
    offOrigin,
    errors,
    /** Stops the server but keeps the browser: the origin is now unreachable (offline). */
    stopServer: () => server.close(),
    async close() {
      await context.close();
      await server.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/** Waits until [data-testid="engine"] shows `threads N` or `single`; returns the text. */
export async function engineText(page, timeout = 60_000) {
  const el = page.locator('[data-testid="engine"]');
  await el.filter({ hasText: /^(threads \d+|single)$/ }).waitFor({ timeout });
  return (await el.textContent()).trim();
}

/** Saves a screenshot under tests/artifacts/. */
export async function screenshot(page, name) {
  mkdirSync(ARTIFACTS, { recursive: true });
  await page.screenshot({ path: join(ARTIFACTS, `${name}.png`), fullPage: true });
}

/** The element with `data-testid="id"`. */
export const tid = (page, id) => page.locator(`[data-testid="${id}"]`);

/** Sets Setup's algorithm fields (`{ doe_size: 24, … }`) and waits until Run is enabled. */
export async function setAlgorithm(page, values) {
  await tid(page, 'setup-tab').click();
  for (const [k, v] of Object.entries(values)) {
    const input = page.locator(`input[data-path="algorithm.${k}"]`);
    await input.fill(String(v));
    await input.dispatchEvent('change');
  }
  await page.waitForFunction(() => !document.querySelector('[data-testid="run"]')?.disabled, null, { timeout: 30_000 });
}

/**
 * One app page for a `describe` block: `before` opens it (options as for `open`) and waits for the
 * engine and Setup; `after` asserts no request left the origin and no page error was thrown, then
 * closes it. Returns the session object, filled in by `before`.
 */
export function appSession(options) {
  const s = {};
  before(async () => {
    Object.assign(s, await open(options));
    await s.page.goto(s.url);
    await engineText(s.page);
    await tid(s.page, 'setup-tab').waitFor();
  });
  after(async () => {
    assert.deepEqual(s.offOrigin, [], 'no request may leave the origin');
    assert.deepEqual(s.errors, [], 'no uncaught page errors');
    await s.close();
  });
  return s;
}
