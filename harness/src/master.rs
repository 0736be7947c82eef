//! Fixed-step co-simulation algorithms (Jacobi, Gauss-Seidel) over connected FMU instances.
