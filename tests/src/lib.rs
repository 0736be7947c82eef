//! Cross-crate integration tests (see tests/ of this package) and the fmpy harness (tests/fmpy).
