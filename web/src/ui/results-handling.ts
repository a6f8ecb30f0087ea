// Handling responses of the selected designs against the original: Bode plots of yaw rate,
// lateral acceleration and roll (FRFs), pulse-steer time histories, the double lane change
// (paper Fig. 6) and constant radius (Fig. 7). Computed on request: time-domain runs take a while.

import type { Design, ManoeuvreHistory, Series, StudyResults, VehicleSpec, FrfSet } from './api';
import { h } from './dom';
import { Plot } from './plot';
import type { AppState } from './state';

interface Car {
  label: string;
  colour: number;
  vehicle: VehicleSpec;
}

const BODE: [keyof Omit<FrfSet, 'frequency_hz'>, string, string][] = [
  ['yaw_rate', 'Yaw rate / steering-wheel angle', '1/s'],
  ['lat_acc', 'Lateral acceleration / steering-wheel angle', 'm/s² per rad'],
  ['roll', 'Roll angle / steering-wheel angle', 'deg/deg'],
];

/** Time-history panels: [manoeuvre, title, x channel ('time' = time), y channel, y label]. */
const PANELS: [string, string, string, string, string][] = [
  ['pulse_steer', 'Pulse steer: yaw rate', 'time', 'yaw_rate_deg_s', 'yaw rate (deg/s)'],
  ['pulse_steer', 'Pulse steer: lateral acceleration', 'time', 'lat_acc', 'a_y (m/s²)'],
  ['pulse_steer', 'Pulse steer: roll', 'time', 'roll_deg', 'roll (deg)'],
  ['dlc', 'Double lane change: trajectory', 'x', 'y', 'y (m)'],
  ['dlc', 'Double lane change: steering-wheel angle', 'time', 'steering_wheel_deg', 'steering (deg)'],
  ['dlc', 'Double lane change: lateral acceleration', 'time', 'lat_acc', 'a_y (m/s²)'],
  ['dlc', 'Double lane change: yaw rate', 'time', 'yaw_rate_deg_s', 'yaw rate (deg/s)'],
  ['dlc', 'Double lane change: roll', 'time', 'roll_deg', 'roll (deg)'],
  ['dlc', 'Double lane change: front-left spring travel', 'time', 'spring_travel_fl_mm', 'spring travel (mm)'],
  ['constant_radius', 'Constant radius: steering-wheel angle vs a_y', 'lat_acc', 'steering_wheel_deg', 'steering (deg)'],
  ['constant_radius', 'Constant radius: roll vs a_y', 'lat_acc', 'roll_deg', 'roll (deg)'],
];

export class HandlingSection {
  readonly el: HTMLElement;
  private readonly msg = h('p', { class: 'plot-note', role: 'status' });
  private readonly grid = h('div', { class: 'plot-grid three' });
  private readonly legend = h('div', { class: 'legend' });
  private designs: Design[] = [];
  private results: StudyResults | null = null;
  private seq = 0;

  constructor(private readonly state: AppState) {
    const btn = h('button', { type: 'button', testid: 'compute-handling', onclick: () => void this.compute() }, 'Compute handling responses');
    this.el = h('div', { class: 'handling' }, h('h3', {}, 'Handling responses: selected designs vs original'), h('div', { class: 'toolbar' }, btn, this.msg), this.legend, this.grid);
  }

  show(designs: Design[], results: StudyResults): void {
    this.designs = designs;
    this.results = results;
    this.legend.replaceChildren(...this.cars0().map((c) => h('span', { class: `key c${c.colour}` }, c.label)));
  }

  private cars0(): { label: string; colour: number }[] {
    return [...this.designs.map((d, i) => ({ label: `Design ${i + 1} (#${d.id})`, colour: 1 + (i % 5) })), { label: 'Original', colour: 0 }];
  }

  private async compute(): Promise<void> {
    if (!this.results) return;
    const seq = ++this.seq;
    const e = this.state.engine;
    const text = this.state.studyText();
    this.msg.textContent = 'Computing…';
    const original = this.state.study.vehicle === 'default' ? this.state.catalogs.defaultVehicle : (this.state.study.vehicle as VehicleSpec);
    const cars: Car[] = [];
    for (const [i, d] of this.designs.entries()) cars.push({ label: `Design ${i + 1}`, colour: 1 + (i % 5), vehicle: await e.call('designVehicle', { text, variables: d.variables }) });
    cars.push({ label: 'Original', colour: 0, vehicle: original });
    const plots: Plot[] = [];
    const problems: string[] = [];
    // FRFs (Bode: gain and phase).
    const frfs = await Promise.all(cars.map((c) => e.call('explore', { vehicle: JSON.stringify(c.vehicle), speed_kmh: this.state.study.speed_kmh ?? 80, road_class: 'C' }).catch((err: unknown) => { problems.push(String(err)); return null; })));
    for (const [key, title, unit] of BODE) {
      for (const part of ['gain', 'phase_deg'] as const) {
        const series: Series[] = [];
        cars.forEach((c, k) => {
          const f = frfs[k]?.frf;
          if (f) series.push({ name: c.label, x: f.frequency_hz, y: f[key][part], colour: c.colour, dashed: c.colour === 0 });
        });
        if (!series.length) continue;
        const p = new Plot({ title: `${title}: ${part === 'gain' ? 'gain' : 'phase'}`, file: `bode-${key}-${part}` });
        p.render(await e.call('chart', { width: 420, height: 280, xLabel: 'frequency (Hz)', yLabel: part === 'gain' ? `gain (${unit})` : 'phase (deg)', xLog: true, series }));
        plots.push(p);
      }
    }
    // Time histories.
    const kinds = Array.from(new Set(PANELS.map((p) => p[0])));
    const hist = new Map<string, (ManoeuvreHistory | null)[]>();
    for (const kind of kinds) {
      hist.set(kind, await Promise.all(cars.map((c) => e.call('manoeuvre', { vehicle: JSON.stringify(c.vehicle), kind: kind as 'dlc' }).catch((err: unknown) => { problems.push(`${kind}: ${String(err)}`); return null; }))));
    }
    for (const [kind, title, xc, yc, yl] of PANELS) {
      const series: Series[] = [];
      (hist.get(kind) ?? []).forEach((m, k) => {
        if (!m) return;
        const x = xc === 'time' ? m.time : m.channels[xc];
        const y = m.channels[yc];
        if (x && y) series.push({ name: cars[k]!.label, x, y, colour: cars[k]!.colour, dashed: cars[k]!.colour === 0 });
      });
      const course = kind === 'dlc' && xc === 'x' ? hist.get(kind)?.find((m) => m)?.channels : undefined;
      if (course?.['course_x'] && course['course_left'] && course['course_right']) {
        series.push({ name: 'cones left', x: course['course_x'], y: course['course_left'], colour: 7, kind: 'points' });
        series.push({ name: 'cones right', x: course['course_x'], y: course['course_right'], colour: 7, kind: 'points' });
      }
      if (!series.length) continue;
      const p = new Plot({ title, file: title.toLowerCase().replace(/[^a-z0-9]+/g, '-') });
      p.render(await e.call('chart', { width: 420, height: 280, xLabel: xc === 'time' ? 'time (s)' : xc === 'x' ? 'x (m)' : 'a_y (m/s²)', yLabel: yl, series }));
      plots.push(p);
    }
    if (seq !== this.seq) return;
    this.grid.replaceChildren(...plots.map((p) => p.el));
    this.msg.textContent = problems.length ? `Some responses are unavailable: ${Array.from(new Set(problems)).slice(0, 3).join('; ')}` : '';
  }
}
