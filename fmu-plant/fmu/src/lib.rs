//! SpinePlant FMU: the plant core behind the FMI 2.0 co-simulation interface.
