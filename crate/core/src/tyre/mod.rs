//! Tyre models: Pacejka Magic Formula from `.tir` property files, and a linear tyre.
