// Profile (not a test): the default study in headless Chromium with the threads engine under
// the DevTools CPU profiler, attributed per thread to what holds the solver worker's thread and
// the page's main thread. Prints one JSON line: wall seconds, the breakdown of
// docs/benchmarks-app.md (per cent of each thread's sampled time), then per thread the sampled
// milliseconds of each group (inclusive of callees) and of the thread's idle time.
//   cd tests && [TOP=15] [TRACE=/tmp/trace.json] node app.profile.mjs
// TOP adds each thread's heaviest functions by self time; TRACE keeps the trace, which the
// DevTools performance panel opens; DIST serves another build of the site. The wasm's own
// functions have names only in a build without wasm-opt (`make wasm-threads site WASM_OPT=`).
import { writeFileSync } from 'node:fs';
import { engineText, open } from './lib/browser.mjs';
import { timedRun } from './lib/timed-run.mjs';

const CATEGORIES = [
  '__metadata',
  'toplevel',
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'v8.execute',
  'disabled-by-default-v8.cpu_profiler',
].join(',');

/** Function names (wasm-bindgen's wrappers and the app's own) → the group their time counts in. */
const GROUPS = [
  ['pool wait', /Condvar>::wait$/],
  ['libm', /^libm\[/],
  ['allocator', /dlmalloc|__rdl_|Mutex>::lock_contended/],
  ['StudyRunner.checkpoint', /^checkpoint$|StudyRunner_checkpoint/],
  ['StudyRunner.step', /^step$|StudyRunner_step/],
  ['StudyRunner.results', /^results$|StudyRunner_results/],
  ['render_chart', /render_chart/],
  ['postMessage', /^postMessage$/],
  ['IndexedDB', /^(put|saveRun|withStore|open)$/],
  ['Plot.render', /^render$/],
  ['(garbage collector)', /^\(garbage collector\)$/],
  ['(idle)', /^\(idle\)$/],
  ['(program)', /^\(program\)$/],
];

const TOP = Number(process.env.TOP ?? 0);
const s = await open({ coi: true, sw: false, root: process.env.DIST });
const events = [];
try {
  await s.page.goto(s.url);
  const engine = await engineText(s.page);
  await s.page.locator('[data-testid="run-tab"]').click();
  const cdp = await s.context.newCDPSession(s.page);
  cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
  const done = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { traceConfig: { includedCategories: CATEGORIES.split(',') } });
  await s.page.locator('[data-testid="run"]:not([disabled])').waitFor();
  const seconds = await timedRun(s.page);
  await cdp.send('Tracing.end');
  await done;
  if (process.env.TRACE) writeFileSync(process.env.TRACE, JSON.stringify({ traceEvents: events }));
  const threads = attribute(events);
  console.log(JSON.stringify({ engine, seconds, breakdown: breakdown(threads), threads }));
} finally {
  await s.close();
}

/** Per thread: sampled ms per group, from the CPU profile's samples and each sample's stack. */
function attribute(evs) {
  const names = new Map();
  for (const e of evs) if (e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const profiles = new Map(); // profile id → { thread, nodes: Map(id → {name, parent}), samples, deltas }
  for (const e of evs) {
    if (e.name === 'Profile')
      profiles.set(e.id, { thread: `${e.pid}:${e.tid}`, nodes: new Map(), samples: [], deltas: [] });
    if (e.name !== 'ProfileChunk') continue;
    const p = profiles.get(e.id);
    if (!p) continue;
    const c = e.args.data.cpuProfile ?? {};
    for (const n of c.nodes ?? []) p.nodes.set(n.id, { name: n.callFrame.functionName, parent: n.parent });
    p.samples.push(...(c.samples ?? []));
    p.deltas.push(...(e.args.data.timeDeltas ?? []));
  }
  const out = {};
  for (const p of profiles.values()) {
    const thread = names.get(p.thread) ?? p.thread;
    const ms = {};
    let total = 0;
    for (let i = 0; i < p.samples.length; i++) {
      const dt = (p.deltas[i + 1] ?? 0) / 1000;
      total += dt;
      const seen = new Set();
      for (let id = p.samples[i]; id !== undefined; id = p.nodes.get(id)?.parent) {
        const name = p.nodes.get(id)?.name ?? '';
        for (const [g, re] of GROUPS) if (!seen.has(g) && re.test(name)) seen.add(g);
      }
      if (!seen.size) seen.add('(other)');
      for (const g of seen) ms[g] = (ms[g] ?? 0) + dt;
    }
    for (const g of Object.keys(ms)) ms[g] = Math.round(ms[g]);
    const key = out[thread] ? `${thread} ${p.thread}` : thread;
    const self = {};
    for (let i = 0; i < p.samples.length; i++) {
      const n = p.nodes.get(p.samples[i])?.name || '(anonymous)';
      self[n] = (self[n] ?? 0) + (p.deltas[i + 1] ?? 0) / 1000;
    }
    const top = Object.entries(self)
      .sort((a, b) => b[1] - a[1])
      .slice(0, TOP)
      .map(([n, v]) => [n, Math.round(v)]);
    out[key] = { total: Math.round(total), ...ms, ...(TOP ? { top } : {}) };
  }
  return out;
}

/** Per cent of each thread's sampled time: the solver's thread (W), the pool (P), the page (M). */
function breakdown(threads) {
  const all = Object.entries(threads);
  const w = all.find(([, v]) => v['StudyRunner.step'])?.[1] ?? {};
  const pool = all.filter(([k, v]) => k.startsWith('DedicatedWorker') && !v['StudyRunner.step']).map(([, v]) => v);
  const m = all.find(([k]) => k.startsWith('CrRendererMain'))?.[1] ?? {};
  const g = (v, k) => v[k] ?? 0;
  const pct = (x, t) => Math.round((1000 * x) / Math.max(1, t)) / 10;
  const sum = (k) => pool.reduce((a, v) => a + g(v, k), 0);
  const poolTotal = sum('total');
  const own = [
    'StudyRunner.step',
    'StudyRunner.checkpoint',
    'postMessage',
    'render_chart',
    'StudyRunner.results',
    '(idle)',
  ];
  return {
    'W waiting for the pool in step': pct(g(w, 'pool wait'), w.total),
    'W serial in step': pct(g(w, 'StudyRunner.step') - g(w, 'pool wait'), w.total),
    'W checkpoint seal': pct(g(w, 'StudyRunner.checkpoint'), w.total),
    'W postMessage': pct(g(w, 'postMessage'), w.total),
    'W live charts': pct(g(w, 'render_chart'), w.total),
    'W results': pct(g(w, 'StudyRunner.results'), w.total),
    'W idle': pct(g(w, '(idle)'), w.total),
    'W other': pct(w.total - own.reduce((a, k) => a + g(w, k), 0), w.total),
    'P evaluating': pct(poolTotal - sum('pool wait'), poolTotal),
    'P libm': pct(sum('libm'), poolTotal),
    'P allocator': pct(sum('allocator'), poolTotal),
    'P waiting': pct(sum('pool wait'), poolTotal),
    'M busy': pct(m.total - g(m, '(idle)'), m.total),
    'M IndexedDB': pct(g(m, 'IndexedDB'), m.total),
    'M plot render': pct(g(m, 'Plot.render'), m.total),
    'M (program)': pct(g(m, '(program)'), m.total),
  };
}
