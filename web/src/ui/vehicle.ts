// Reading and writing fields of a vehicle file by dotted path ("front.spring.rate",
// "front.hardpoints.lca_outer.2"). Editing input only; every computation is olley-core's.

import type { VehicleSpec, VehicleValue } from './api';

export function getPath(v: VehicleSpec, path: string): number {
  let cur: VehicleValue | undefined = v;
  for (const k of path.split('.')) {
    if (cur === null || typeof cur !== 'object') return NaN;
    cur = Array.isArray(cur) ? cur[Number(k)] : (cur as VehicleSpec)[k];
  }
  return typeof cur === 'number' ? cur : NaN;
}

export function setPath(v: VehicleSpec, path: string, value: number): void {
  const keys = path.split('.');
  let cur: VehicleValue = v;
  for (const k of keys.slice(0, -1)) {
    cur = Array.isArray(cur) ? (cur[Number(k)] as unknown as VehicleValue) : (cur as VehicleSpec)[k]!;
    if (cur === null || typeof cur !== 'object') return;
  }
  const last = keys[keys.length - 1]!;
  if (Array.isArray(cur)) cur[Number(last)] = value;
  else (cur as VehicleSpec)[last] = value;
}

/** The study's vehicle as a full vehicle file. */
export function studyVehicle(vehicle: 'default' | VehicleSpec, defaultVehicle: VehicleSpec): VehicleSpec {
  return structuredClone(vehicle === 'default' ? defaultVehicle : vehicle);
}
