//! The two controller cores as [`FmiController`]s: identity, parameters, state and diagnostic outputs.

use crate::error::ControllerError;
use crate::fmi_model::{DiagnosticSpec, FmiController, Identity, level_inputs};
use crate::measurement::Measurement;
use crate::names::{LEVEL_NAMES, MUSCLE_NAMES};
use crate::units::MM_S;
use crate::{
    NeuroFuzzyController, NeuroFuzzyParams, NeuroFuzzyState, PidController, PidParams, PidState,
};
use fmi_export::units;

impl FmiController for NeuroFuzzyController {
    type Params = NeuroFuzzyParams;
    type State = NeuroFuzzyState;

    fn identity() -> Identity {
        Identity {
            model_name: "NeuroFuzzyController",
            model_identifier: "NeuroFuzzyController",
            description: "Ten SISO fuzzy neuro-controllers with emotional-learning critics (Sharifzadeh-Kermani \
                          et al. 2020, Eqs. 5-10), one per trunk muscle, driving the lumbar spine's lateral \
                          posture to its targets",
        }
    }

    fn from_params(params: NeuroFuzzyParams) -> Result<Self, ControllerError> {
        NeuroFuzzyController::new(params)
    }

    fn parameters(&self) -> &NeuroFuzzyParams {
        self.params()
    }

    fn set_parameters(&mut self, params: NeuroFuzzyParams) -> Result<(), ControllerError> {
        self.set_params(params)
    }

    fn state_copy(&self) -> NeuroFuzzyState {
        self.state().clone()
    }

    fn restore_state(&mut self, state: NeuroFuzzyState) -> Result<(), ControllerError> {
        self.set_state(state)
    }

    fn diagnostic_specs() -> Vec<DiagnosticSpec> {
        let mut specs = Vec::new();
        for (muscle, m) in MUSCLE_NAMES.iter().enumerate() {
            let level = crate::names::level_of_muscle(muscle);
            specs.push(DiagnosticSpec {
                name: format!("controller.{m}.r_e"),
                unit: units::MM,
                description: format!(
                    "critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle {m}'s controller"
                ),
                direct_inputs: level_inputs(level),
            });
            specs.push(DiagnosticSpec {
                name: format!("controller.{m}.error_integral"),
                unit: MM_S,
                description: format!("error integral int(e) dt of muscle {m}'s controller"),
                direct_inputs: Vec::new(),
            });
            specs.push(DiagnosticSpec {
                name: format!("controller.{m}.cost"),
                unit: units::ONE,
                description: format!("cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle {m}'s controller"),
                direct_inputs: level_inputs(level),
            });
        }
        specs
    }

    fn outputs(
        &self,
        m: &Measurement,
        activations: &mut [f64; 10],
        diagnostics: &mut [f64],
    ) -> Result<(), ControllerError> {
        self.with_diagnostics(m, |muscles| {
            for ((a, d), out) in activations
                .iter_mut()
                .zip(muscles)
                .zip(diagnostics.chunks_exact_mut(3))
            {
                *a = d.activation;
                out.copy_from_slice(&[d.r_e_mm, d.error_integral_mm_s, d.cost]);
            }
        })
    }
}

impl FmiController for PidController {
    type Params = PidParams;
    type State = PidState;

    fn identity() -> Identity {
        Identity {
            model_name: "PidController",
            model_identifier: "PidController",
            description: "One PID loop per lumbar level driving the left or the right muscle (never both), \
                          a conventional alternative to the NeuroFuzzyController on the same ports",
        }
    }

    fn from_params(params: PidParams) -> Result<Self, ControllerError> {
        PidController::new(params)
    }

    fn parameters(&self) -> &PidParams {
        self.params()
    }

    fn set_parameters(&mut self, params: PidParams) -> Result<(), ControllerError> {
        self.set_params(params)
    }

    fn state_copy(&self) -> PidState {
        self.state().clone()
    }

    fn restore_state(&mut self, state: PidState) -> Result<(), ControllerError> {
        self.set_state(state)
    }

    fn diagnostic_specs() -> Vec<DiagnosticSpec> {
        let mut specs = Vec::new();
        for (level, l) in LEVEL_NAMES.iter().enumerate() {
            specs.push(DiagnosticSpec {
                name: format!("controller.{l}.command"),
                unit: units::ONE,
                description: format!(
                    "unclipped command u = Kp e + Ki int(e) + Kd de/dt of level {l} (> 0: right muscle, < 0: left)"
                ),
                direct_inputs: level_inputs(level),
            });
            specs.push(DiagnosticSpec {
                name: format!("controller.{l}.error_integral"),
                unit: MM_S,
                description: format!(
                    "error integral int(e) dt of level {l} (frozen while saturated)"
                ),
                direct_inputs: Vec::new(),
            });
        }
        specs
    }

    fn outputs(
        &self,
        m: &Measurement,
        activations: &mut [f64; 10],
        diagnostics: &mut [f64],
    ) -> Result<(), ControllerError> {
        let u = self.commands(m)?;
        *activations = PidController::activations_of(&u);
        let integral = &self.state().error_integral_mm_s;
        for ((out, u), integral) in diagnostics.chunks_exact_mut(2).zip(&u).zip(integral) {
            out.copy_from_slice(&[*u, *integral]);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::Controller;

    #[test]
    fn defaults_are_valid() {
        NeuroFuzzyController::from_params(NeuroFuzzyParams::default()).unwrap();
        PidController::from_params(PidParams::default()).unwrap();
    }

    #[test]
    fn diagnostics_match_their_specs_in_length() {
        let m = Measurement::at_rest(crate::names::TABLE2_TARGET_Z_MM);
        let nf = NeuroFuzzyController::from_params(NeuroFuzzyParams::default()).unwrap();
        let mut activations = [f64::NAN; 10];
        let mut values = vec![f64::NAN; NeuroFuzzyController::diagnostic_specs().len()];
        nf.outputs(&m, &mut activations, &mut values).unwrap();
        assert!(values.iter().all(|v| v.is_finite()), "{values:?}");
        assert_eq!(activations, nf.activations(&m).unwrap());
        let pid = PidController::from_params(PidParams::default()).unwrap();
        let mut activations = [f64::NAN; 10];
        let mut values = vec![f64::NAN; PidController::diagnostic_specs().len()];
        pid.outputs(&m, &mut activations, &mut values).unwrap();
        assert!(values.iter().all(|v| v.is_finite()), "{values:?}");
        assert_eq!(activations, pid.activations(&m).unwrap());
    }
}
