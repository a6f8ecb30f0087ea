// Clicks Run and resolves with the seconds until the "run done" element appears, timed in the page
// and seen by a MutationObserver: Playwright's own waiting polls on animation frames, which would
// add a rendered frame every 16 ms to the page's thread (tools/bench-app.mjs, tests/app.profile.mjs).

/** Seconds from the click on Run to "run done", measured in `page`. */
export function timedRun(page) {
  return page.evaluate(
    () =>
      new Promise((resolve) => {
        const t0 = performance.now();
        const seen = new MutationObserver(() => {
          if (!document.querySelector('[data-testid="run-done"]')) return;
          seen.disconnect();
          resolve((performance.now() - t0) / 1000);
        });
        seen.observe(document.body, { childList: true, subtree: true });
        document.querySelector('[data-testid="run"]').click();
      }),
  );
}
