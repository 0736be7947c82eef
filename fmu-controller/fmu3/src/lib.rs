//! NeuroFuzzyController as an FMI 3.0 co-simulation FMU: the same model and variable table as the
//! FMI 2.0 FMU ([`fmu_controller::fmi_model::ControllerFmu`] over
//! [`fmu_controller::NeuroFuzzyController`]) behind the FMI 3.0 interface of [`fmi_export::fmi3`].

/// The FMU's model type.
pub type NeuroFuzzyControllerFmu =
    fmu_controller::fmi_model::ControllerFmu<fmu_controller::NeuroFuzzyController>;

fmi_export::export_fmi3!(NeuroFuzzyControllerFmu);
