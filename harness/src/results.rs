//! Recorded results: CSV time series in the layout fmpy writes.
