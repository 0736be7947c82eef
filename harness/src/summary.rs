//! The JSON summary of a static analysis or co-simulation run (schema of the architecture page).
