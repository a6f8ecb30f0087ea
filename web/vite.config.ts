// Vite builds web/ (run from this directory) into ../dist. static/ is copied verbatim (the
// service worker, _headers, icons). The two wasm-bindgen packages are not bundled: `make dist`
// copies them to dist/pkg/{single,threads} after this build and the worker imports them at run
// time, so wasm-bindgen-rayon's self-spawning helper workers keep their relative URLs.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './', // relative URLs: dist/ works from any sub-path (e.g. GitHub Pages project sites)
  publicDir: '../static',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    sourcemap: false,
  },
  worker: { format: 'es' },
  server: {
    headers: {
      'Cross-Origin-Opener-Policy': 'same-origin',
      'Cross-Origin-Embedder-Policy': 'require-corp',
    },
  },
});
