// Page entry: start the solver worker (foundation: web/src/worker), show which engine runs,
// then build the app (web/src/ui) on the engine's typed `call`.
import './style.css';
import { startEngine } from './worker/client';
import { showEngine } from './worker/indicator';
import { startApp } from './ui/app';

const engine = await startEngine();
if (engine) {
  void showEngine(engine);
  const root = document.getElementById('app');
  if (root) await startApp(root, engine);
}
