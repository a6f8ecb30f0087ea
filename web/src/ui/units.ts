// Units at the edge: olley-core is SI; the page shows engineering units (mm, N/mm, deg).

export interface DisplayUnit {
  label: string;
  /** display = si * scale */
  scale: number;
}

const RAD_TO_DEG = 180 / Math.PI;

/** Display unit for an SI unit string as olley-core names them. */
export function displayUnit(si: string): DisplayUnit {
  switch (si) {
    case 'm':
      return { label: 'mm', scale: 1000 };
    case 'N/m':
      return { label: 'N/mm', scale: 1e-3 };
    case 'rad':
      return { label: 'deg', scale: RAD_TO_DEG };
    case 'N·m/rad':
    case 'N m/rad':
    case 'Nm/rad':
      return { label: 'N·m/deg', scale: 1 / RAD_TO_DEG };
    case 'm/s':
      return { label: 'm/s', scale: 1 };
    default:
      return { label: si, scale: 1 };
  }
}

export function toDisplay(v: number, si: string): number {
  return v * displayUnit(si).scale;
}

export function fromDisplay(v: number, si: string): number {
  return v / displayUnit(si).scale;
}
