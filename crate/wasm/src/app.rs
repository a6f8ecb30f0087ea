//! App-facing wasm functions: JavaScript values in, olley-core (or the chart renderer) called,
//! JavaScript values out. No computation happens here.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::chart;

fn to_js<T: Serialize + ?Sized>(v: &T) -> Result<JsValue, JsError> {
    // Plain objects (not ES Maps) so the page can read fields directly.
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(|e| JsError::new(&e.to_string()))
}

fn from_js<T: serde::de::DeserializeOwned>(v: JsValue, what: &str) -> Result<T, JsError> {
    serde_wasm_bindgen::from_value(v).map_err(|e| JsError::new(&format!("{what}: {e}")))
}

/// The metric catalog (ids, units, groups, definitions).
#[wasm_bindgen]
pub fn metric_catalog() -> Result<JsValue, JsError> {
    to_js(olley_core::metrics::CATALOG)
}

/// Renders a line/point chart: `{svg, panels}`.
#[wasm_bindgen]
pub fn render_chart(spec: JsValue) -> Result<JsValue, JsError> {
    let spec: chart::ChartSpec = from_js(spec, "chart")?;
    to_js(&chart::render_chart(&spec).map_err(|e| JsError::new(&e))?)
}

/// Renders the objectives' scatter-plot matrix: `{svg, panels}`.
#[wasm_bindgen]
pub fn render_matrix(spec: JsValue) -> Result<JsValue, JsError> {
    let spec: chart::MatrixSpec = from_js(spec, "matrix")?;
    to_js(&chart::render_matrix(&spec).map_err(|e| JsError::new(&e))?)
}
