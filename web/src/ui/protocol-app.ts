// The app's methods on the worker bridge (web/src/worker/protocol.ts spreads these into its Api).
// Study and vehicle travel as JSON text so olley-core's own parser reports field paths.

import type {
  ChartSpec,
  DamperCurve,
  ExploreResult,
  FrfSet,
  SeatSpectrum,
  TyreCurves,
  FieldError,
  KinematicCurves,
  ManoeuvreHistory,
  MatrixSpec,
  MetricInfo,
  RenderedChart,
  StepReport,
  Study,
  StudyResults,
  VariableInfo,
  VehicleSpec,
} from './api';

/** olley-wasm's step report with what the worker adds: the rate and the checkpoint to store. */
export type RunProgress = StepReport & {
  evaluations_per_s: number;
  /** Opaque text to store; resuming from it continues after `generation`. Null on the steps
   *  between checkpoints (they come about every hundred times their sealing cost, and at least
   *  every tenth of the run's generations). */
  checkpoint: string | null;
};

export interface Catalogs {
  metrics: MetricInfo[];
  variables: VariableInfo[];
  defaultStudy: Study;
  defaultVehicle: VehicleSpec;
}

/** Names olley-core's `Manoeuvre` parser accepts (a string argument of olley-wasm's `manoeuvre`). */
export type ManoeuvreKind = 'dlc' | 'constant_radius' | 'pulse_steer';

export interface AppApi {
  catalogs: { req: Record<string, never>; res: Catalogs; progress: never };
  validateStudy: { req: { text: string }; res: FieldError[]; progress: never };
  /** Linear-mode metrics; the Bode curves too with `frf` (else `frf` is null). */
  explore: {
    req: { vehicle: string; speed_kmh: number; road_class: string; frf?: boolean };
    res: ExploreResult;
    progress: never;
  };
  /** Handling Bode curves (olley-core curves::handling_bode). */
  handlingFrf: { req: { vehicle: string; speed_kmh: number }; res: FrfSet; progress: never };
  rideSpectrum: {
    req: { vehicle: string; speed_kmh: number; road_class: string; n: number };
    res: SeatSpectrum;
    progress: never;
  };
  /** Camber, toe, roll-centre height of both axles over [from, to] m of wheel travel. */
  kinematics: {
    req: { vehicle: string; from?: number; to?: number; n?: number };
    res: KinematicCurves;
    progress: never;
  };
  manoeuvre: {
    req: { vehicle: string; kind: ManoeuvreKind; speed_kmh: number };
    res: ManoeuvreHistory;
    progress: never;
  };
  chart: { req: ChartSpec; res: RenderedChart; progress: never };
  matrix: { req: MatrixSpec; res: RenderedChart; progress: never };
  runStudy: { req: { text: string; checkpoint: string | null }; res: StudyResults; progress: RunProgress };
  designVehicle: { req: { text: string; variables: number[] }; res: VehicleSpec; progress: never };
  /** The piecewise damper force (olley-core eq. 4) sampled over [-v_max, v_max]. */
  damperCurve: {
    req: { damper: string; v_max: number; n: number };
    res: DamperCurve;
    progress: never;
  };
  checkTir: { req: { text: string }; res: FieldError[]; progress: never };
  /** Fy(α) and Fx(κ) of a `.tir` text or `builtin:<name>` at 0.5, 1, 1.5 × FNOMIN. */
  tyreCurves: { req: { tir: string; pressure_pa?: number; points: number }; res: TyreCurves; progress: never };
}

export type AppMethod = keyof AppApi;

/** What the UI needs from the bridge (web/src/worker/client.ts's Engine satisfies it). */
export interface Caller {
  call<M extends AppMethod>(
    method: M,
    payload: AppApi[M]['req'],
    opts?: { onProgress?: (e: AppApi[M]['progress']) => void; signal?: AbortSignal },
  ): Promise<AppApi[M]['res']>;
}
