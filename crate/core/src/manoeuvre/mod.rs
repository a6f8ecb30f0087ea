//! The simulated tests, each returning time histories: road run, pulse and step steer (ISO 7401),
//! double lane change (ISO 3888-1) and constant radius (ISO 4138).
