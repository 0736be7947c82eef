//! NeuroFuzzyController FMU: ten SISO neuro-fuzzy controllers behind the FMI 2.0 co-simulation interface.
