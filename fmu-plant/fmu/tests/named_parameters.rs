//! `fmu_plant::named` (the plant's parameters by FMU variable name, used by `spine-cosim statics
//! --set`) must name exactly the FMU's parameters and set the same field each of them sets.

use fmi_export::variables::Kind;
use fmi_export::{Causality, Model};
use fmu_plant::PlantParams;
use fmu_plant::named::{parameter_names, set_parameter};
use spine_plant_fmu::SpinePlant;

#[test]
fn the_named_parameters_are_the_fmus_parameters_in_its_order() {
    let table: Vec<String> = SpinePlant::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| v.name)
        .collect();
    assert_eq!(parameter_names(), table);
}

#[test]
fn each_named_parameter_sets_the_field_the_fmu_sets() {
    for variable in SpinePlant::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let mut model = SpinePlant::new();
        // A value unlike the default and unlike every other parameter's, so that a name bound
        // to the wrong field leaves the two parameter sets different.
        let text = match &variable.kind {
            Kind::Real { get, set, .. } => {
                let value = get(&model) * 1.37 + 0.011;
                set.as_ref().expect("a parameter has a setter")(&mut model, value).unwrap();
                format!("{value:?}")
            }
            Kind::Integer { get, set, max, .. } => {
                let value = if get(&model) == max.unwrap_or(i32::MAX) {
                    get(&model) - 1
                } else {
                    get(&model) + 1
                };
                set.as_ref().expect("a parameter has a setter")(&mut model, value).unwrap();
                value.to_string()
            }
            Kind::Boolean { get, set } => {
                let value = !get(&model);
                set.as_ref().expect("a parameter has a setter")(&mut model, value).unwrap();
                value.to_string()
            }
            Kind::String { .. } => panic!("{}: the plant has no String parameter", variable.name),
        };
        let mut params = PlantParams::default();
        set_parameter(&mut params, &variable.name, &text)
            .unwrap_or_else(|e| panic!("{}: {e}", variable.name));
        assert_ne!(params, PlantParams::default(), "{} = {text}", variable.name);
        assert_eq!(
            &params,
            model.params(),
            "{} = {text}: the named field differs from the FMU's",
            variable.name
        );
    }
}
