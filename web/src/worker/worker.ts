// The solver's dedicated module worker: loads a wasm flavour (engine.ts), then serves `call`
// messages with the handlers in handlers.ts, one job id each, with progress and cancel.

import { loadEngine } from './engine';
import { handlers, type Handler, type JobContext } from './handlers';
import type { FromWorker, Method, ToWorker, Wasm } from './protocol';

interface Scope {
  postMessage(m: FromWorker): void;
  addEventListener(type: 'message', fn: (e: MessageEvent<ToWorker>) => void): void;
}
const scope = self as unknown as Scope;

let wasm: Wasm | null = null;
const cancelled = new Set<number>();
const queued: Extract<ToWorker, { kind: 'call' }>[] = [];

scope.addEventListener('message', (e) => {
  const m = e.data;
  if (m.kind === 'init') void init(m);
  else if (m.kind === 'cancel') cancelled.add(m.id);
  else if (wasm) void run(m);
  else queued.push(m);
});

async function init(m: Extract<ToWorker, { kind: 'init' }>): Promise<void> {
  try {
    const loaded = await loadEngine(m.pkgBase, m.threads, m.note);
    wasm = loaded.wasm;
    scope.postMessage({ kind: 'ready', info: loaded.info });
    for (const q of queued.splice(0)) void run(q);
  } catch (e) {
    scope.postMessage({ kind: 'init-error', message: e instanceof Error ? e.message : String(e) });
  }
}

// A message to ourselves is a task after the pending messages (a cancel among them) without the
// 4 ms that nested setTimeout(0) is clamped to once a job has yielded a few times.
const wake = new MessageChannel();
const woken: (() => void)[] = [];
wake.port1.onmessage = () => woken.shift()?.();
function yieldToEvents(): Promise<void> {
  return new Promise((r) => {
    woken.push(r);
    wake.port2.postMessage(null);
  });
}

async function run({ id, method, payload }: Extract<ToWorker, { kind: 'call' }>): Promise<void> {
  const ctx: JobContext<unknown> = {
    wasm: wasm!,
    progress: (event) => scope.postMessage({ kind: 'progress', id, event }),
    get cancelled() {
      return cancelled.has(id);
    },
    checkpoint: yieldToEvents,
  };
  try {
    const handler = handlers[method as Method] as Handler<Method> | undefined;
    if (!handler) throw new Error(`unknown method ${String(method)}`);
    const value = await handler(payload as never, ctx as never);
    scope.postMessage({ kind: 'result', id, value });
  } catch (e) {
    const wasCancelled = cancelled.has(id);
    scope.postMessage({
      kind: 'error',
      id,
      message: e instanceof Error ? e.message : String(e),
      cancelled: wasCancelled,
    });
  } finally {
    cancelled.delete(id);
  }
}
