"""The fmpy route of the spine co-simulation: a fixed-step master on fmpy's FMU2Slave that does what
the Rust master does call for call (`master`), the paper's cases (`paper`), the spine system
(`spine`) and results files in `spine-cosim`'s formats (`results`)."""
