//! System descriptions: the built-in spine system and SSP 1.0 (.ssp / .ssd).
