//! The delay line: the zero-order-held input history and the output it gives at a time.
//!
//! A co-simulation master holds each input constant over a communication step, so the input is the
//! piecewise-constant signal u(t) = u_m on [t_m, t_{m+1}). The output at a communication point t is
//! y(t) = u(t − d): the sample u_m of the latest step start t_m ≤ t − d, or the initial output (a
//! parameter) while t − d is before the first step. Hence:
//! - for d a multiple k·h of a constant communication step h, y(t_n) = u(t_{n−k}) exactly (the sample
//!   times are compared with a tolerance of 1e-6 of the step, far above the rounding of t − d and far
//!   below a step);
//! - for any other d, y is still exactly the held input d earlier; seen as samples, each is delayed by d
//!   rounded up to the next multiple of h (by less than one more step);
//! - the outputs never depend on the inputs of the same instant (d > 0), so the delay breaks the
//!   plant-controller loop's direct feed-through instead of adding one.

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Number of delayed signals: the five lateral positions and five lateral velocities that the
/// SpinePlant sends its controller.
pub const CHANNELS: usize = 10;

/// Sample times within this fraction of the current step of t − d count as at t − d.
const TIME_TOLERANCE_OF_STEP: f64 = 1e-6;

/// The input held from `time_s` on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Sample {
    time_s: f64,
    values: [f64; CHANNELS],
}

/// A transport delay of fixed length over [`CHANNELS`] signals: the input history it still needs and
/// the output of the current time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DelayLine {
    delay_s: f64,
    initial_output: [f64; CHANNELS],
    /// Oldest first; the front is the latest sample at or before t − d once there is one. It grows
    /// to about d / h + 2 samples and then stays that long.
    history: VecDeque<Sample>,
    output: [f64; CHANNELS],
}

impl DelayLine {
    /// A line of delay `delay_s` (s, finite and > 0) whose output is `initial_output` until one
    /// delay after the first step's start.
    pub fn new(delay_s: f64, initial_output: [f64; CHANNELS]) -> Result<DelayLine, String> {
        check_delay(delay_s)?;
        Ok(DelayLine {
            delay_s,
            initial_output,
            history: VecDeque::new(),
            output: initial_output,
        })
    }

    /// The delay (s).
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }

    /// The output at the current time.
    pub fn output(&self) -> &[f64; CHANNELS] {
        &self.output
    }

    /// One communication step: `input` is held from `time_s` over `step_s` (> 0); afterwards the
    /// output is that of `time_s + step_s`.
    pub fn step(&mut self, time_s: f64, step_s: f64, input: &[f64; CHANNELS]) {
        self.history.push_back(Sample {
            time_s,
            values: *input,
        });
        let target = time_s + step_s - self.delay_s;
        let tolerance = TIME_TOLERANCE_OF_STEP * step_s;
        while self.history.len() >= 2 && self.history[1].time_s <= target + tolerance {
            self.history.pop_front();
        }
        self.output = match self.history.front() {
            Some(s) if s.time_s <= target + tolerance => s.values,
            _ => self.initial_output,
        };
    }

    /// Checks a line read back from a saved state: the delay in range, every value finite, the
    /// samples in time order.
    pub fn validate(&self) -> Result<(), String> {
        check_delay(self.delay_s)?;
        let finite = |v: &[f64; CHANNELS]| v.iter().all(|x| x.is_finite());
        if !finite(&self.initial_output) || !finite(&self.output) {
            return Err("the initial output and the output must be finite".into());
        }
        for (i, s) in self.history.iter().enumerate() {
            if !s.time_s.is_finite() || !finite(&s.values) {
                return Err(format!("sample {i} of the history is not finite"));
            }
            if i > 0 && s.time_s <= self.history[i - 1].time_s {
                return Err(format!(
                    "sample {i} of the history is not later than the one before"
                ));
            }
        }
        Ok(())
    }
}

/// The largest delay accepted (s): the history holds d / h samples of 88 bytes, so 10 s at a 0.1 ms
/// step is 8.8 MB.
pub const MAX_DELAY_S: f64 = 10.0;

fn check_delay(delay_s: f64) -> Result<(), String> {
    if delay_s.is_finite() && delay_s > 0.0 && delay_s <= MAX_DELAY_S {
        Ok(())
    } else {
        Err(format!(
            "delay {delay_s} s: allowed finite, > 0 and <= {MAX_DELAY_S} s (a zero delay would feed the \
             inputs through to the outputs)"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp(n: usize) -> [f64; CHANNELS] {
        std::array::from_fn(|k| (n * 100 + k) as f64)
    }

    /// The outputs after each of `steps` steps of `h` from t = 0, input n at step n.
    fn run(delay_s: f64, h: f64, steps: usize) -> Vec<[f64; CHANNELS]> {
        let mut line = DelayLine::new(delay_s, [-1.0; CHANNELS]).unwrap();
        (0..steps)
            .map(|n| {
                line.step(n as f64 * h, h, &ramp(n));
                *line.output()
            })
            .collect()
    }

    #[test]
    fn a_multiple_of_the_step_delays_every_sample_exactly() {
        for (k, h) in [(1usize, 1e-4), (3, 1e-4), (7, 1e-3), (250, 1e-4)] {
            let d = k as f64 * h;
            let out = run(d, h, 2000);
            for (n, y) in out.iter().enumerate() {
                // After step n the time is t_{n+1}; its output is the input of step n + 1 − k.
                let expected = if n + 1 >= k {
                    ramp(n + 1 - k)
                } else {
                    [-1.0; CHANNELS]
                };
                assert_eq!(*y, expected, "k = {k}, h = {h}, step {n}");
            }
        }
    }

    #[test]
    fn other_delays_hold_the_input_that_was_held_one_delay_earlier() {
        // d = 2.5 h: at t_{n+1}, t − d = t_{n−1.5} lies inside step n − 2, so y = u_{n−2} (the samples
        // are delayed by 3 h, d rounded up to a step).
        let h = 1e-3;
        let out = run(2.5 * h, h, 50);
        for (n, y) in out.iter().enumerate() {
            let expected = if n >= 2 {
                ramp(n - 2)
            } else {
                [-1.0; CHANNELS]
            };
            assert_eq!(*y, expected, "step {n}");
        }
    }

    #[test]
    fn the_history_stays_bounded() {
        let h = 1e-4;
        let mut line = DelayLine::new(25.0 * h, [0.0; CHANNELS]).unwrap();
        for n in 0..10_000 {
            line.step(n as f64 * h, h, &ramp(n));
        }
        assert!(line.history.len() <= 27, "{} samples", line.history.len());
    }

    #[test]
    fn bad_delays_are_refused_naming_the_range() {
        for d in [0.0, -1e-3, f64::NAN, f64::INFINITY, 11.0] {
            let e = DelayLine::new(d, [0.0; CHANNELS]).unwrap_err();
            assert!(e.contains("allowed finite, > 0"), "{e}");
        }
    }
}
