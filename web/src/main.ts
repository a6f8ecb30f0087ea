// Page entry. The foundation skeleton only starts the engine and shows which one runs; the app
// (web/src/ui) builds the real UI on `engine.call(...)`.
import { startEngine } from './worker/client';
import { showEngine } from './worker/indicator';

const engine = await startEngine();
if (engine) showEngine(engine);
