// Display of catalog metrics: unit at the edge (spring travel in mm), comfort band names.

import type { MetricInfo } from './api';

/** ISO 2631-1 Annex C reactions, index 0..5 as in olley-core's `comfort_band`. */
export const COMFORT_BANDS = [
  'not uncomfortable', 'a little uncomfortable', 'fairly uncomfortable',
  'uncomfortable', 'very uncomfortable', 'extremely uncomfortable',
];

export function comfortLabel(v: number | undefined): string {
  if (v === undefined || !Number.isFinite(v)) return '—';
  return COMFORT_BANDS[Math.round(v)] ?? '—';
}

export function metricDisplay(m: MetricInfo): { unit: string; scale: number } {
  if (m.unit === 'm') return { unit: 'mm', scale: 1e3 };
  return { unit: m.unit, scale: 1 };
}
