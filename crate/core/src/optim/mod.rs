//! Multi-objective optimisation, generic over any problem: Sobol DOE, RM-MEDA, NSGA-II,
//! constraint handling, non-dominated sorting, indicators and benchmark problems.
