//! SVG figures drawn with plotters, shared by the CLI reports and the browser.
