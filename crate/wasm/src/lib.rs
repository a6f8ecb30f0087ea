//! olley-wasm: translates between JavaScript values and olley-core calls for the web worker.
//! It implements nothing itself; every computation is a call into olley-core.

use wasm_bindgen::prelude::*;

#[cfg(feature = "threads")]
pub use wasm_bindgen_rayon::init_thread_pool;

/// Which build this is: `"threads"` or `"single"`.
#[wasm_bindgen]
pub fn flavour() -> String {
    if cfg!(feature = "threads") { "threads" } else { "single" }.to_string()
}

/// Number of threads rayon uses in this build (1 in the single flavour).
#[wasm_bindgen]
pub fn thread_count() -> usize {
    rayon::current_num_threads()
}

/// The embedded default vehicle as a JS object.
#[wasm_bindgen]
pub fn default_vehicle() -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(&olley_core::vehicle::default::default_vehicle()).map_err(|e| JsError::new(&e.to_string()))
}

// App-facing functions (issue 8): charts and the study/explore translation.
pub mod app;
pub mod chart;
