// Worker-side handlers of the app's methods (spread into web/src/worker/handlers.ts). Each one is
// a call into olley-wasm, which is itself a thin translation to olley-core. A wasm function that
// this build does not have yet becomes a readable error, not a crash.

import type { Wasm } from '../worker/protocol';
import type { AppApi, AppMethod, RunProgress } from './protocol-app';

export interface AppContext<P> {
  wasm: unknown;
  progress(event: P): void;
  readonly cancelled: boolean;
  checkpoint(): Promise<void>;
}

type AppHandler<M extends AppMethod> = (
  payload: AppApi[M]['req'],
  ctx: AppContext<AppApi[M]['progress']>,
) => Promise<AppApi[M]['res']> | AppApi[M]['res'];

type WasmFn = (...a: never[]) => unknown;
/** The olley-wasm exports the app calls: their signatures are wasm-bindgen's .d.ts, their JS
 *  results the types generated from the Rust types (`unchecked_return_type`). */
type Export = { [K in keyof Wasm]: Wasm[K] extends WasmFn ? K : never }[keyof Wasm];

function fn<K extends keyof Wasm>(wasm: unknown, name: K): Wasm[K] {
  const f = (wasm as Partial<Wasm>)[name];
  if (f === undefined) throw new Error(`this build of Olley does not provide ${name} yet`);
  return f as Wasm[K];
}

/** wasm-bindgen errors arrive as Error objects whose message is olley-core's Display text. */
function call<K extends Export>(
  wasm: unknown,
  name: K,
  ...args: Parameters<Extract<Wasm[K], WasmFn>>
): ReturnType<Extract<Wasm[K], WasmFn>> {
  const f = fn(wasm, name) as unknown as (...a: unknown[]) => ReturnType<Extract<Wasm[K], WasmFn>>;
  return f(...args);
}

/** Time between checkpoints over the time one took to seal: sealing then holds the worker's
 *  thread about 1% of the run, and the page's clone and IndexedDB write a few times that. */
const CHECKPOINT_SPACING = 100;
/** Whatever the timing, a checkpoint at least every tenth of the run's generations: a reload
 *  never loses more, and a short run checkpoints every generation. */
const CHECKPOINTS_PER_RUN = 10;

export const appHandlers: { [M in AppMethod]: AppHandler<M> } = {
  catalogs(_p, { wasm }) {
    return {
      metrics: call(wasm, 'metric_catalog'),
      variables: call(wasm, 'variable_catalog'),
      defaultStudy: call(wasm, 'default_study'),
      defaultVehicle: call(wasm, 'default_vehicle'),
    };
  },
  validateStudy: ({ text }, { wasm }) => call(wasm, 'validate_study', text),
  explore: ({ vehicle, speed_kmh, road_class, frf }, { wasm }) =>
    call(wasm, 'explore', vehicle, speed_kmh, road_class, frf ?? false),
  handlingFrf: ({ vehicle, speed_kmh }, { wasm }) => call(wasm, 'handling_frf', vehicle, speed_kmh),
  rideSpectrum: ({ vehicle, speed_kmh, road_class, n }, { wasm }) =>
    call(wasm, 'ride_spectrum', vehicle, speed_kmh, road_class, n),
  kinematics: ({ vehicle, from, to, n }, { wasm }) =>
    call(wasm, 'kinematic_curves', vehicle, from ?? -0.08, to ?? 0.08, n ?? 33),
  manoeuvre: ({ vehicle, kind, speed_kmh }, { wasm }) => call(wasm, 'manoeuvre', vehicle, kind, speed_kmh, 800),
  chart: (spec, { wasm }) => call(wasm, 'render_chart', spec),
  matrix: (spec, { wasm }) => call(wasm, 'render_matrix', spec),
  damperCurve: ({ damper, v_max, n }, { wasm }) => call(wasm, 'damper_curve', damper, v_max, n),
  designVehicle: ({ text, variables }, { wasm }) => call(wasm, 'design_vehicle', text, Float64Array.from(variables)),
  checkTir: ({ text }, { wasm }) => call(wasm, 'check_tir', text),
  tyreCurves: ({ tir, pressure_pa, points }, { wasm }) => call(wasm, 'tyre_curves', tir, pressure_pa, points),

  async runStudy({ text, checkpoint }, ctx) {
    const R = fn(ctx.wasm, 'StudyRunner');
    const run = checkpoint ? R.resume(text, checkpoint) : R.start(text);
    try {
      let cancelled = false;
      let t = performance.now();
      let done: number | null = null;
      // Sealing the whole state (the improvements archive is most of it) runs on this thread while
      // the thread pool waits, and the page then clones and stores the text: a checkpoint is due
      // once the time since the last one is CHECKPOINT_SPACING times what that one cost to seal.
      let due = 0;
      let sealedAt = -1;
      while (!run.finished()) {
        const p = run.step();
        const now = performance.now();
        const rate = done === null || now <= t ? 0 : ((p.evaluations - done) * 1000) / (now - t);
        [t, done] = [now, p.evaluations];
        let sealed: string | null = null;
        const every = Math.max(1, Math.ceil(p.generations / CHECKPOINTS_PER_RUN));
        const milestone = p.generation > 0 && p.generation % every === 0 && p.generation !== sealedAt;
        if (now >= due || milestone || run.finished()) {
          sealed = run.checkpoint();
          sealedAt = p.generation;
          const end = performance.now();
          due = end + CHECKPOINT_SPACING * (end - now);
        }
        const event: RunProgress = { ...p, evaluations_per_s: rate, checkpoint: sealed };
        ctx.progress(event);
        // Yield so a cancel message is seen; stop at this generation boundary if asked.
        await ctx.checkpoint();
        if (ctx.cancelled) {
          cancelled = !run.finished();
          break;
        }
      }
      return run.results(cancelled);
    } finally {
      run.free();
    }
  },
};
