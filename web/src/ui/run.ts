// The Run tab: starts the study in the worker, shows progress (generation, ETA, evaluations/s),
// live front and statistics plots, cancels at the next generation boundary, stores the worker's
// checkpoints (sent after completed generations, spaced by their cost) in IndexedDB and offers to
// resume an interrupted run after a reload.

import { metricAxis } from './metrics';
import type { GenerationStats, Study, StudyResults } from './api';
import type { View } from './app';
import { fmt, h, notice } from './dom';
import { Plot } from './plot';
import { hypervolumeChart } from './results';
import type { RunProgress } from './protocol-app';
import type { AppState } from './state';
import { clearRun, loadRun, saveResults, saveRun, storeAvailable, type RunRecord } from './store';

/** Shortest time between two live redraws (ms): each one is two charts rendered on the solver's
 *  thread between generations and two SVGs laid out on the page's. */
const LIVE_PLOT_MS = 1000;

function eta(s: number | null): string {
  if (s === null || !Number.isFinite(s)) return '—';
  if (s < 60) return `${Math.ceil(s)} s`;
  return `${Math.floor(s / 60)} min ${Math.ceil(s % 60)} s`;
}

export class RunView implements View {
  readonly el: HTMLElement;
  private readonly runBtn = h('button', { type: 'button', class: 'primary', testid: 'run' }, 'Run study');
  private readonly cancelBtn = h('button', { type: 'button', testid: 'cancel', disabled: true }, 'Cancel');
  private readonly bar = h('progress', { max: 1, value: 0, 'aria-label': 'Study progress' });
  private readonly text = h(
    'div',
    { class: 'progress-text', testid: 'progress', 'aria-live': 'polite' },
    'Not started.',
  );
  private readonly resumeBox = h('div', { class: 'resume', hidden: true });
  private readonly doneBox = h('div', { class: 'done-box' });
  private readonly why = h('p', { class: 'run-why' });
  private readonly frontPlot = new Plot({ title: 'Current front (first two objectives)', file: 'live-front' });
  private readonly statsPlot = new Plot({ title: 'Hypervolume per generation', file: 'live-hypervolume' });
  private abort: AbortController | null = null;
  private stats: GenerationStats[] = [];
  private drawing = false;
  /** The newest progress not drawn yet, and whether a redraw of it is scheduled. */
  private live: { p: RunProgress; study: Study } | null = null;
  private liveTimer = false;
  private lastDraw = -Infinity;
  /** IndexedDB writes in order: a late progress write must not overwrite the final state. */
  private saving: Promise<void> = Promise.resolve();

  constructor(
    private readonly state: AppState,
    private readonly showResults: () => void,
  ) {
    this.runBtn.addEventListener('click', () => void this.start(null));
    this.cancelBtn.addEventListener('click', () => this.cancel());
    this.el = h(
      'div',
      { class: 'run' },
      this.resumeBox,
      h('div', { class: 'run-controls' }, this.runBtn, this.cancelBtn, this.why),
      h('div', { class: 'progress' }, this.bar, this.text),
      this.doneBox,
      h('div', { class: 'plot-grid' }, this.frontPlot.el, this.statsPlot.el),
    );
    state.on('errors', () => this.updateButtons());
    this.updateButtons();
    void this.offerResume();
  }

  shown(): void {}

  private updateButtons(): void {
    const n = this.state.problems().length;
    const bad = n > 0;
    this.runBtn.disabled = bad || this.state.running;
    this.cancelBtn.disabled = !this.state.running;
    this.why.textContent = bad ? `Fix ${n} problem${n === 1 ? '' : 's'} in Setup first.` : '';
  }

  private async offerResume(): Promise<void> {
    if (!(await storeAvailable())) {
      this.resumeBox.hidden = false;
      this.resumeBox.replaceChildren(
        notice('warn', 'This browser does not allow storage here, so a run cannot survive a reload.'),
      );
      return;
    }
    const rec = await loadRun();
    if (rec?.state !== 'running') return;
    const resume = h(
      'button',
      { type: 'button', class: 'primary', testid: 'resume' },
      `Resume from generation ${rec.generation}/${rec.generations}`,
    );
    const discard = h('button', { type: 'button', testid: 'discard-run' }, 'Discard');
    resume.addEventListener('click', () => {
      this.resumeBox.hidden = true;
      void this.state.setStudy(rec.study).then(() => this.start(rec));
    });
    discard.addEventListener('click', () => {
      this.resumeBox.hidden = true;
      void clearRun();
    });
    this.resumeBox.hidden = false;
    this.resumeBox.replaceChildren(
      h(
        'p',
        {},
        `An interrupted run was found (${new Date(rec.savedAt).toLocaleString()}): ${rec.generation} of ${rec.generations} generations completed.`,
      ),
      resume,
      discard,
    );
  }

  private cancel(): void {
    this.abort?.abort();
    this.cancelBtn.disabled = true;
    this.text.textContent += ' — cancelling after this generation…';
  }

  private async start(from: RunRecord | null): Promise<void> {
    if (this.state.running) return;
    const study: Study = structuredClone(this.state.study);
    const generations = study.algorithm.generations;
    this.state.running = true;
    this.updateButtons();
    this.doneBox.replaceChildren();
    this.stats = [];
    this.abort = new AbortController();
    const g0 = from?.generation ?? 0;
    this.text.textContent = `generation ${g0}/${generations} · sampling the design of experiments…`;
    this.bar.value = g0 / Math.max(1, generations);
    await saveRun({
      study,
      checkpoint: from?.checkpoint ?? null,
      generation: g0,
      generations,
      state: 'running',
      savedAt: Date.now(),
    });
    let result: StudyResults | null = null;
    let failure: string | null = null;
    try {
      result = await this.state.engine.call(
        'runStudy',
        { text: JSON.stringify(study), checkpoint: from?.checkpoint ?? null },
        {
          signal: this.abort.signal,
          onProgress: (p) => this.progress(p, study),
        },
      );
    } catch (e) {
      failure = e instanceof Error ? e.message : String(e);
    }
    this.state.running = false;
    this.abort = null;
    this.updateButtons();
    await this.saving;
    if (!result) {
      this.text.textContent = `The run stopped: ${failure}`;
      // A refused checkpoint (corrupted or edited in storage) stays stored as it was: the
      // message says why, and the stored run can still be discarded or kept for inspection.
      const refused = from?.checkpoint && failure?.includes('checkpoint: ');
      this.doneBox.replaceChildren(
        notice(
          'error',
          refused
            ? `The stored run could not be resumed (${failure}). It is kept unchanged; discard it to start afresh.`
            : `The run failed: ${failure}`,
        ),
      );
      if (refused) await this.offerResume();
      return;
    }
    const rec = await loadRun();
    if (rec)
      await saveRun({
        ...rec,
        state: result.cancelled ? 'cancelled' : 'done',
        generation: result.generation,
        savedAt: Date.now(),
      });
    this.state.setResults(result);
    await saveResults({ study, results: result, savedAt: Date.now() });
    this.text.textContent = `generation ${result.generation}/${generations} · ${result.cancelled ? 'cancelled; completed generations kept' : 'finished'} · ${result.pareto.length} Pareto designs`;
    this.bar.value = result.generation / Math.max(1, generations);
    const show = h('button', { type: 'button', class: 'primary', onclick: () => this.showResults() }, 'Show results');
    this.doneBox.replaceChildren(
      h(
        'p',
        { testid: 'run-done', class: result.cancelled ? 'cancelled' : 'done' },
        result.cancelled
          ? `Cancelled after generation ${result.generation}: ${result.pareto.length} Pareto designs kept. `
          : `Run finished: ${result.pareto.length} Pareto designs. `,
        show,
      ),
    );
  }

  /** Queues `rec` behind the earlier writes, then runs `after` once it is stored. */
  private save(rec: RunRecord, after: () => void): void {
    this.saving = this.saving
      .then(() => saveRun(rec))
      .catch(() => undefined)
      .then(after);
  }

  private progress(p: RunProgress, study: Study): void {
    if (p.stats) this.stats.push(p.stats);
    this.live = { p, study };
    this.scheduleDraw();
    if (p.checkpoint === null) return;
    // ETA from the evaluations still planned at the recent rate (DOE and generations alike).
    const left = p.evaluations_per_s > 0 ? (p.planned_evaluations - p.evaluations) / p.evaluations_per_s : null;
    // "generation g" appears only once g's checkpoint is in IndexedDB, so a reload at any time
    // resumes from at least the generation on screen (never from one before it).
    this.save(
      {
        study,
        checkpoint: p.checkpoint,
        generation: p.generation,
        generations: p.generations,
        state: 'running',
        savedAt: Date.now(),
      },
      () => {
        this.bar.value = p.generation / Math.max(1, p.generations);
        this.text.textContent = `generation ${p.generation}/${p.generations} · ETA ${eta(left)} · ${fmt(p.evaluations_per_s, 3)} evaluations/s · ${p.evaluations} evaluations`;
      },
    );
  }

  /** Draws the newest progress at most every LIVE_PLOT_MS and never two at once; the last
   *  progress of a run is always drawn. */
  private scheduleDraw(): void {
    if (this.drawing || this.liveTimer) return;
    this.liveTimer = true;
    const wait = Math.max(0, this.lastDraw + LIVE_PLOT_MS - performance.now());
    setTimeout(() => {
      this.liveTimer = false;
      const l = this.live;
      if (!l) return;
      this.live = null;
      this.drawing = true;
      this.lastDraw = performance.now();
      void this.drawLive(l.p, l.study).finally(() => {
        this.drawing = false;
        if (this.live) this.scheduleDraw();
      });
    }, wait);
  }

  /** The live plots of one progress event. */
  private async drawLive(p: RunProgress, study: Study): Promise<void> {
    const labels = study.objectives.map((o) => o.metric);
    const e = this.state.engine;
    const jobs: Promise<void>[] = [];
    if (p.front.length && labels.length >= 2) {
      jobs.push(
        e
          .call('chart', {
            ...this.frontPlot.chartSize(520, 340),
            title: 'Current non-dominated set (first two objectives)',
            x_label: metricAxis(this.state.catalogs.metrics, labels[0]!),
            y_label: metricAxis(this.state.catalogs.metrics, labels[1]!),
            series: [
              {
                name: 'front',
                x: p.front.map((f) => f[0]!),
                y: p.front.map((f) => f[1]!),
                kind: 'points',
                colour: 1,
              },
            ],
          })
          .then((c) => this.frontPlot.render(c)),
      );
    }
    if (this.stats.length) {
      jobs.push(
        e
          .call('chart', hypervolumeChart(this.statsPlot.chartSize(520, 340), this.stats))
          .then((c) => this.statsPlot.render(c)),
      );
    }
    await Promise.allSettled(jobs);
  }
}
