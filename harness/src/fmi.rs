//! Loading FMI 2.0 co-simulation FMUs: archive extraction, modelDescription parsing, binary loading.
