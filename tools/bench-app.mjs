// Benchmark (not a test): the default study run by the native CLI and in the page (headless
// Chromium, threads engine), alternated round by round so both see the same machine, with the
// medians, their ratio and whether every browser run's results.json equals the CLI's byte for byte.
//   node tools/bench-app.mjs [--rounds R] [--cli PATH] [--dist DIR]...
// Needs target/release/olley (cargo build --release -p olley-cli), dist/ (make dist) and
// tests/node_modules (cd tests && npm ci). Each further --dist is timed in the same rounds (A/B of
// two builds of the site); the ratio is the first one's. Prints one JSON line (docs/benchmarks-app.md).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { timedRun } from '../tests/lib/timed-run.mjs';
import { startServer } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const { chromium } = createRequire(join(root, 'tests', 'package.json'))('playwright-core');

const args = process.argv.slice(2);
const opt = (name) => args.flatMap((a, i) => (a === `--${name}` ? [args[i + 1]] : []));
const rounds = Number(opt('rounds')[0] ?? 3);
const cli = opt('cli')[0] ?? join(root, 'target', 'release', 'olley');
const dists = opt('dist').length ? opt('dist') : [join(root, 'dist')];
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const tmp = mkdtempSync(join(tmpdir(), 'olley-bench-app-'));
const study = join(tmp, 'study.json');
writeFileSync(study, execFileSync(cli, ['study', 'init']));

/** Wall seconds of `olley study run` (process start to exit) and its results.json. */
function runCli() {
  const out = join(tmp, 'out');
  rmSync(out, { recursive: true, force: true });
  const t0 = performance.now();
  execFileSync(cli, ['study', 'run', study, '--out', out], { stdio: 'ignore' });
  const seconds = (performance.now() - t0) / 1000;
  return { seconds, json: readFileSync(join(out, 'results.json'), 'utf8') };
}

/** Seconds from the click on Run to "run done" in a fresh profile, the engine and results.json. */
async function runBrowser(dist) {
  const server = await startServer({ root: dist, port: 0, coi: true, sw: false });
  const profile = mkdtempSync(join(tmp, 'chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
  });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    await page.goto(server.url);
    const engine = page.locator('[data-testid="engine"]');
    await engine.filter({ hasText: /^(threads \d+|single)$/ }).waitFor({ timeout: 120_000 });
    await page.locator('[data-testid="run-tab"]').click();
    await page.locator('[data-testid="run"]:not([disabled])').waitFor();
    const seconds = await timedRun(page);
    const json = await page.evaluate(() => globalThis.olleyApp.results.json);
    return { seconds, engine: (await engine.textContent()).trim(), json };
  } finally {
    await context.close();
    await server.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

const times = { cli: [], ...Object.fromEntries(dists.map((d) => [d, []])) };
let identical = true;
let engine = null;
try {
  for (let r = 0; r < rounds; r++) {
    const c = runCli();
    times.cli.push(c.seconds);
    for (const d of dists) {
      const b = await runBrowser(d);
      times[d].push(b.seconds);
      engine = b.engine;
      identical &&= b.json === c.json;
    }
  }
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
const round3 = (x) => Math.round(x * 1000) / 1000;
const cliMedian = median(times.cli);
const browser = dists.map((d) => ({ dist: d, median: round3(median(times[d])), runs: times[d].map(round3) }));
console.log(
  JSON.stringify({
    engine,
    rounds,
    cli: { median: round3(cliMedian), runs: times.cli.map(round3) },
    browser: browser.length === 1 ? browser[0] : browser,
    ratio: round3(median(times[dists[0]]) / cliMedian),
    identical,
  }),
);
