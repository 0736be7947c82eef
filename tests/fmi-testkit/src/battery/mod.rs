//! The generic batteries, run on every FMU the workspace ships: each takes the loaded FMU (an
//! [`Importer`]: [`crate::Fmu`] for FMI 2.0, [`crate::Fmu3`] for FMI 3.0, where the battery runs in
//! both versions) and a [`Scenario`] that says how to drive it, and asserts what the standard and
//! the export layer promise, naming the call that broke it.

mod calls;
mod memory;
mod states;
mod steps;
mod symbols;
mod threads;
mod values;

pub use calls::{bad_calls, illegal_sequences};
pub use memory::memory_stays_flat;
pub use states::{restored_in_another_process, states};
pub use steps::absurd_steps;
pub use symbols::exports_exactly_the_fmi2_functions;
pub use threads::threads;
pub use values::non_finite_values;

use crate::driver::{Importer, Session};
use crate::instance::WARNING;

/// Real inputs of one step: (value reference, value) pairs.
pub type Inputs = Vec<(u32, f64)>;

/// How to drive one FMU through a reproducible run: the parameters to set before initialisation and the
/// inputs of every step along a trajectory chosen by `phase`, which should keep the model busy (changing
/// outputs) and inside its stable range for `steps` steps.
pub struct Scenario {
    /// Communication step (s).
    pub step_s: f64,
    /// Steps of one run of the thread and state batteries.
    pub steps: usize,
    /// Real parameters set before initialisation (value reference, value), e.g. a load case.
    pub parameters: Vec<(u32, f64)>,
    /// Inputs at step `k` of trajectory `phase`.
    pub inputs: Box<dyn Fn(usize, f64) -> Inputs + Send + Sync>,
}

/// One input of a sinusoidal scenario: value reference, centre and amplitude.
#[derive(Clone, Copy, Debug)]
pub struct Sine {
    /// Value reference of the Real input.
    pub vr: u32,
    /// Centre of the oscillation.
    pub centre: f64,
    /// Amplitude.
    pub amplitude: f64,
}

/// Angular frequency of [`Scenario::sinusoidal`] (rad/s).
const OMEGA_RAD_PER_S: f64 = 7.0;

impl Scenario {
    /// Every input of `signals` oscillates as centre + amplitude · sin(ω t + phase + its index), ω = 7
    /// rad/s, so each input, and each trajectory, differs from the others.
    pub fn sinusoidal(
        step_s: f64,
        steps: usize,
        parameters: Vec<(u32, f64)>,
        signals: Vec<Sine>,
    ) -> Scenario {
        Scenario {
            step_s,
            steps,
            parameters,
            inputs: Box::new(move |k, phase| {
                let t = k as f64 * step_s;
                signals
                    .iter()
                    .enumerate()
                    .map(|(n, s)| {
                        let angle = OMEGA_RAD_PER_S * t + phase + n as f64;
                        (s.vr, s.centre + s.amplitude * angle.sin())
                    })
                    .collect()
            }),
        }
    }

    /// Every Real input oscillates around its start value with the amplitude `amplitude` gives it (see
    /// [`Scenario::sinusoidal`]).
    pub fn around_start(
        fmu: &impl Importer,
        step_s: f64,
        steps: usize,
        parameters: Vec<(u32, f64)>,
        amplitude: impl Fn(&crate::layout::Variable) -> f64,
    ) -> Scenario {
        let signals = fmu
            .layout()
            .select(
                fmi_export::Causality::Input,
                fmi_export::variables::ScalarType::Real,
            )
            .into_iter()
            .map(|v| Sine {
                vr: v.vr,
                centre: v.start.unwrap_or(0.0),
                amplitude: amplitude(v),
            })
            .collect();
        Scenario::sinusoidal(step_s, steps, parameters, signals)
    }

    /// A new instance initialised with the scenario's parameters.
    pub fn start<'a, F: Importer>(&self, fmu: &'a F) -> F::Instance<'a> {
        fmu.initialised(&self.parameters)
    }

    /// Runs `n` steps from step `k0` (time `k0` · step) along trajectory `phase`; returns the bits of
    /// every Real output after every step. Every call must return at most Warning.
    pub fn run(&self, inst: &impl Session, k0: usize, n: usize, phase: f64) -> Vec<u64> {
        let outputs = inst.layout().real_outputs();
        let mut bits = Vec::with_capacity(n * outputs.len());
        for k in k0..k0 + n {
            let (vrs, values): (Vec<u32>, Vec<f64>) = (self.inputs)(k, phase).into_iter().unzip();
            let s = inst.set_reals(&vrs, &values);
            assert!(
                s <= WARNING,
                "inputs of step {k}: {s} {:?}",
                inst.messages()
            );
            let s = inst.step(k as f64 * self.step_s, self.step_s);
            assert!(s <= WARNING, "step {k}: {s} {:?}", inst.messages());
            let (s, values) = inst.get_reals(&outputs);
            assert!(
                s <= WARNING,
                "outputs after step {k}: {s} {:?}",
                inst.messages()
            );
            bits.extend(values.iter().map(|v| v.to_bits()));
        }
        bits
    }
}

/// The test functions of the batteries that share a test binary, for the FMU crate `$crate_name`
/// (underscored) whose model is `$model`: a `fn fmu() -> &'static Fmu` loading its library once, and
/// one `#[test]` per battery, each driven by `$scenario` (an expression that may call `fmu()`). The
/// memory battery needs a test binary of its own and is not among them.
#[macro_export]
macro_rules! ffi_batteries {
    ($crate_name:literal, $model:ty, $scenario:expr) => {
        fn fmu() -> &'static $crate::Fmu {
            static FMU: ::std::sync::OnceLock<$crate::Fmu> = ::std::sync::OnceLock::new();
            FMU.get_or_init(|| $crate::Fmu::load::<$model>($crate_name))
        }

        #[test]
        fn bad_calls_are_refused_with_a_reason_and_reset_recovers() {
            $crate::battery::bad_calls(fmu(), &$scenario);
        }

        #[test]
        fn the_library_exports_exactly_the_fmi2_functions() {
            $crate::battery::exports_exactly_the_fmi2_functions(&$crate::library_path($crate_name));
        }

        $crate::ffi_batteries!(@both $model, $scenario);
    };
    // The batteries of both versions, over the `fmu()` of the caller.
    (@both $model:ty, $scenario:expr) => {
        #[test]
        fn nan_and_infinite_values_never_give_non_finite_outputs() {
            $crate::battery::non_finite_values(fmu(), &$scenario);
        }

        #[test]
        fn absurd_steps_are_refused_and_extreme_inputs_never_give_non_finite_outputs() {
            let max_step_s =
                <$model as $crate::fmi_export::Model>::info().max_communication_step_size_s;
            $crate::battery::absurd_steps(fmu(), &$scenario, max_step_s);
        }

        #[test]
        fn instances_in_threads_do_not_interfere() {
            $crate::battery::threads(fmu(), &$scenario);
        }

        #[test]
        fn saved_states_continue_bit_identically() {
            $crate::battery::states(fmu(), &$scenario);
        }

        #[test]
        fn a_serialized_state_restores_bit_identically_in_another_process() {
            $crate::battery::restored_in_another_process(
                fmu(),
                &$scenario,
                "a_serialized_state_restores_bit_identically_in_another_process",
            );
        }
    };
}

/// [`ffi_batteries!`] for an FMI 3.0 FMU crate `$crate_name` (underscored) whose model is `$model`:
/// a `fn fmu() -> &'static Fmu3` loading its library once, and one `#[test]` per battery that runs
/// in both versions: the illegal call sequences, NaN and infinite values, absurd steps, instances
/// in threads, FMU-state round trips in this process and restored in another one.
#[macro_export]
macro_rules! ffi_batteries3 {
    ($crate_name:literal, $model:ty, $scenario:expr) => {
        fn fmu() -> &'static $crate::Fmu3 {
            static FMU: ::std::sync::OnceLock<$crate::Fmu3> = ::std::sync::OnceLock::new();
            FMU.get_or_init(|| $crate::Fmu3::load::<$model>($crate_name))
        }

        #[test]
        fn illegal_call_sequences_are_refused_with_a_reason_and_reset_recovers() {
            $crate::battery::illegal_sequences(fmu(), &$scenario);
        }

        $crate::ffi_batteries!(@both $model, $scenario);
    };
}
