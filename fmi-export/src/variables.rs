//! The variable table: one entry per FMI scalar variable, carrying everything the modelDescription says
//! about it and the accessor (getter, optional setter) the adapter dispatches `fmi2Get*`/`fmi2Set*` to.
//! Value references are the positions in the table (0, 1, 2, ...). Start values are not written by hand:
//! they are read through the getter from a model fresh from [`crate::Model::new`], so the file cannot
//! disagree with the code's defaults.

use crate::lifecycle::Lifecycle;
use crate::units::Unit;

/// Reads a value of type `T` from the model.
pub type Getter<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
/// Writes a value of type `T` into the model; `Err` is a message naming what was wrong and what is allowed.
pub type Setter<M, T> = Box<dyn Fn(&mut M, T) -> Result<(), String> + Send + Sync>;

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// A parameter set by the user before initialisation (or tunable later).
    Parameter,
    /// A parameter computed from other parameters.
    CalculatedParameter,
    /// An input set by the master.
    Input,
    /// An output read by the master.
    Output,
    /// An internal variable exposed for inspection.
    Local,
}

impl Causality {
    /// The XML spelling.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// May be changed between steps.
    Tunable,
    /// Changes only at communication points (non-Real variables are at most discrete).
    Discrete,
    /// Changes continuously (Real only).
    Continuous,
}

impl Variability {
    /// The XML spelling.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess the FMU may change.
    Approx,
    /// The FMU computes the initial value; no start value.
    Calculated,
}

impl Initial {
    /// The XML spelling.
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The type of a variable with its accessors and type-specific attributes.
pub enum Kind<M> {
    /// fmi2Real.
    Real {
        /// Unit (every unit used is written into `<UnitDefinitions>`).
        unit: Option<Unit>,
        /// Smallest allowed value.
        min: Option<f64>,
        /// Largest allowed value.
        max: Option<f64>,
        /// Reads the value.
        get: Getter<M, f64>,
        /// Writes the value (None: the variable cannot be set).
        set: Option<Setter<M, f64>>,
    },
    /// fmi2Integer.
    Integer {
        /// Smallest allowed value.
        min: Option<i32>,
        /// Largest allowed value.
        max: Option<i32>,
        /// Reads the value.
        get: Getter<M, i32>,
        /// Writes the value.
        set: Option<Setter<M, i32>>,
    },
    /// fmi2Boolean.
    Boolean {
        /// Reads the value.
        get: Getter<M, bool>,
        /// Writes the value.
        set: Option<Setter<M, bool>>,
    },
    /// fmi2String.
    String {
        /// Reads the value.
        get: Getter<M, String>,
        /// Writes the value.
        set: Option<Setter<M, String>>,
    },
}

/// The four FMI scalar types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

impl ScalarType {
    /// The XML element name.
    pub fn name(self) -> &'static str {
        match self {
            ScalarType::Real => "Real",
            ScalarType::Integer => "Integer",
            ScalarType::Boolean => "Boolean",
            ScalarType::String => "String",
        }
    }
}

impl<M> Kind<M> {
    /// The scalar type.
    #[inline]
    pub fn scalar_type(&self) -> ScalarType {
        match self {
            Kind::Real { .. } => ScalarType::Real,
            Kind::Integer { .. } => ScalarType::Integer,
            Kind::Boolean { .. } => ScalarType::Boolean,
            Kind::String { .. } => ScalarType::String,
        }
    }

    #[inline]
    fn has_setter(&self) -> bool {
        match self {
            Kind::Real { set, .. } => set.is_some(),
            Kind::Integer { set, .. } => set.is_some(),
            Kind::Boolean { set, .. } => set.is_some(),
            Kind::String { set, .. } => set.is_some(),
        }
    }
}

/// One scalar variable of the table.
pub struct Variable<M> {
    /// Structured name, e.g. `node.L1.z`.
    pub name: String,
    /// Human-readable description with the meaning and, where it helps, the range.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, None where the rules forbid the attribute (inputs).
    pub initial: Option<Initial>,
    /// Type, attributes and accessors.
    pub kind: Kind<M>,
    /// For an output: the inputs its value reads directly at the same instant (its direct
    /// feed-through), as opposed to through the state a step advances.
    pub direct_inputs: DirectInputs,
}

/// Which inputs an output reads directly (without a step in between): what `<ModelStructure>`
/// declares as its `dependencies`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DirectInputs {
    /// Every input (the conservative default of an output that declares nothing).
    All,
    /// Exactly these inputs, by name (empty: the output depends on the state only).
    Only(Vec<String>),
}

/// Causality, variability and `initial` of one kind of variable, as the FMI 2.0 rules pair them.
#[derive(Clone, Copy)]
struct Role {
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
}

impl Role {
    const CONTINUOUS_OUTPUT: Role = Role {
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
    };
    const DISCRETE_OUTPUT: Role = Role {
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
    };
    const CONTINUOUS_INPUT: Role = Role {
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
    };
    const FIXED_PARAMETER: Role = Role {
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
    };
}

impl<M> Variable<M> {
    fn with_role(
        name: impl Into<String>,
        description: impl Into<String>,
        role: Role,
        kind: Kind<M>,
    ) -> Self {
        Variable {
            name: name.into(),
            description: description.into(),
            causality: role.causality,
            variability: role.variability,
            initial: role.initial,
            kind,
            direct_inputs: DirectInputs::All,
        }
    }

    /// A Real output (continuous, initial = calculated), e.g. a displacement in mm.
    pub fn real_output(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Unit,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::CONTINUOUS_OUTPUT,
            Kind::Real {
                unit: Some(unit),
                min: None,
                max: None,
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// A Real input (continuous; its start value is the getter's value on a new model).
    pub fn real_input(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Unit,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::CONTINUOUS_INPUT,
            Kind::Real {
                unit: Some(unit),
                min: None,
                max: None,
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
    }

    /// A Real parameter (fixed, initial = exact; start = the getter's value on a new model).
    pub fn real_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Unit,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::FIXED_PARAMETER,
            Kind::Real {
                unit: Some(unit),
                min: None,
                max: None,
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
    }

    /// An Integer parameter (fixed, initial = exact).
    pub fn integer_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
        set: impl Fn(&mut M, i32) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::FIXED_PARAMETER,
            Kind::Integer {
                min: None,
                max: None,
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
    }

    /// A Boolean parameter (fixed, initial = exact).
    pub fn boolean_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
        set: impl Fn(&mut M, bool) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::FIXED_PARAMETER,
            Kind::Boolean {
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
    }

    /// A String parameter (fixed, initial = exact).
    pub fn string_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        get: impl Fn(&M) -> String + Send + Sync + 'static,
        set: impl Fn(&mut M, String) -> Result<(), String> + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::FIXED_PARAMETER,
            Kind::String {
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
    }

    /// An Integer output (discrete, initial = calculated).
    pub fn integer_output(
        name: impl Into<String>,
        description: impl Into<String>,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::DISCRETE_OUTPUT,
            Kind::Integer {
                min: None,
                max: None,
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// A Boolean output (discrete, initial = calculated).
    pub fn boolean_output(
        name: impl Into<String>,
        description: impl Into<String>,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
    ) -> Self {
        Self::with_role(
            name,
            description,
            Role::DISCRETE_OUTPUT,
            Kind::Boolean {
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// Declare the inputs (by name) this output reads directly; none: it depends on the state only.
    /// Without this, an output is declared to depend on every input.
    pub fn depends_on<S: Into<String>>(mut self, inputs: impl IntoIterator<Item = S>) -> Self {
        self.direct_inputs = DirectInputs::Only(inputs.into_iter().map(Into::into).collect());
        self
    }

    /// Make a parameter tunable (settable between steps). The model must apply such changes itself.
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Make an output of a Real variable discrete (changes only at communication points).
    pub fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }

    /// Allowed range of a Real variable (inclusive; None = unbounded). Ignored for other types.
    pub fn range(mut self, lo: Option<f64>, hi: Option<f64>) -> Self {
        if let Kind::Real { min, max, .. } = &mut self.kind {
            *min = lo;
            *max = hi;
        }
        self
    }

    /// Allowed range of an Integer variable (inclusive). Ignored for other types.
    pub fn int_range(mut self, lo: i32, hi: i32) -> Self {
        if let Kind::Integer { min, max, .. } = &mut self.kind {
            *min = Some(lo);
            *max = Some(hi);
        }
        self
    }

    /// Whether the variable has a start attribute (initial exact/approx, or an input).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(self.initial, Some(Initial::Exact | Initial::Approx))
    }

    /// Whether the standard lets this variable be set in `state` (FMI 2.0 CS, section 4.2.4).
    #[inline]
    pub fn settable_in(&self, state: Lifecycle) -> Result<(), String> {
        if self.can_be_set_in(state) {
            Ok(())
        } else {
            Err(self.not_settable_message(state))
        }
    }

    /// Whether [`Variable::settable_in`] allows `state` (without the message of a refusal).
    pub fn can_be_set_in(&self, state: Lifecycle) -> bool {
        self.kind.has_setter()
            && match state {
                Lifecycle::Instantiated | Lifecycle::InitializationMode => {
                    self.variability != Variability::Constant && self.has_start()
                }
                Lifecycle::StepComplete => {
                    self.causality == Causality::Input
                        || (self.causality == Causality::Parameter
                            && self.variability == Variability::Tunable)
                }
                _ => false,
            }
    }

    /// Why [`Variable::settable_in`] refuses `state` (off the per-step path).
    #[cold]
    #[inline(never)]
    fn not_settable_message(&self, state: Lifecycle) -> String {
        if !self.kind.has_setter() {
            return format!(
                "variable \"{}\" (causality {}) cannot be set",
                self.name,
                self.causality.name()
            );
        }
        format!(
            "variable \"{}\" (causality {}, variability {}) cannot be set in state {}: {}",
            self.name,
            self.causality.name(),
            self.variability.name(),
            state,
            "after initialisation only inputs and tunable parameters can be set"
        )
    }

    /// Check the causality/variability/initial combination and the attributes against the FMI 2.0
    /// rules; `Err` names the variable and the rule.
    pub fn check_rules(&self) -> Result<(), String> {
        use Causality as C;
        use Variability as V;
        let err = |rule: &str| Err(format!("variable \"{}\": {rule}", self.name));
        if self.name.is_empty() {
            return err("empty name");
        }
        if self.kind.scalar_type() != ScalarType::Real && self.variability == V::Continuous {
            return err("only Real variables can be continuous");
        }
        match self.causality {
            C::Parameter => {
                if !matches!(self.variability, V::Fixed | V::Tunable) {
                    return err("a parameter must be fixed or tunable");
                }
                if self.initial != Some(Initial::Exact) {
                    return err("a parameter must have initial=\"exact\"");
                }
            }
            C::CalculatedParameter => {
                if !matches!(self.variability, V::Fixed | V::Tunable) {
                    return err("a calculatedParameter must be fixed or tunable");
                }
                if !matches!(self.initial, Some(Initial::Calculated | Initial::Approx)) {
                    return err(
                        "a calculatedParameter must have initial=\"calculated\" or \"approx\"",
                    );
                }
            }
            C::Input => {
                if !matches!(self.variability, V::Discrete | V::Continuous) {
                    return err("an input must be discrete or continuous");
                }
                if self.initial.is_some() {
                    return err("an input must not have an initial attribute");
                }
            }
            C::Output => {
                if self.variability == V::Constant {
                    if self.initial != Some(Initial::Exact) {
                        return err("a constant output must have initial=\"exact\"");
                    }
                } else if !matches!(self.variability, V::Discrete | V::Continuous) {
                    return err("an output must be constant, discrete or continuous");
                } else if self.initial.is_none() {
                    return err("an output must have an initial attribute");
                }
            }
            C::Local => {
                if self.initial.is_none() {
                    return err("a local must have an initial attribute");
                }
            }
        }
        if self.causality != C::Output && self.direct_inputs != DirectInputs::All {
            return err("only outputs declare the inputs they depend on");
        }
        if matches!(self.causality, C::Parameter | C::Input) && !self.kind.has_setter() {
            return err("parameters and inputs need a setter");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units;

    struct M {
        x: f64,
    }

    fn input() -> Variable<M> {
        Variable::real_input(
            "u",
            "an input",
            units::N,
            |m: &M| m.x,
            |m, v| {
                m.x = v;
                Ok(())
            },
        )
    }

    #[test]
    fn builders_follow_the_rules() {
        let out = Variable::real_output("y", "an output", units::MM, |m: &M| m.x);
        let par = Variable::real_parameter(
            "p",
            "a parameter",
            units::S,
            |m: &M| m.x,
            |m, v| {
                m.x = v;
                Ok(())
            },
        );
        for v in [
            out,
            par,
            input(),
            Variable::integer_output("k", "", |_: &M| 1),
        ] {
            v.check_rules().unwrap();
        }
    }

    #[test]
    fn rule_violations_are_named() {
        let mut v = input();
        v.initial = Some(Initial::Exact);
        assert!(
            v.check_rules()
                .unwrap_err()
                .contains("input must not have an initial")
        );
        let mut k = Variable::integer_output("k", "", |_: &M| 1);
        k.variability = Variability::Continuous;
        assert!(k.check_rules().unwrap_err().contains("only Real"));
    }

    #[test]
    fn settable_states() {
        let par = Variable::real_parameter(
            "p",
            "",
            units::S,
            |m: &M| m.x,
            |m, v| {
                m.x = v;
                Ok(())
            },
        );
        assert!(par.settable_in(Lifecycle::Instantiated).is_ok());
        assert!(par.settable_in(Lifecycle::InitializationMode).is_ok());
        assert!(par.settable_in(Lifecycle::StepComplete).is_err());
        assert!(par.tunable().settable_in(Lifecycle::StepComplete).is_ok());
        assert!(input().settable_in(Lifecycle::StepComplete).is_ok());
        let out = Variable::real_output("y", "", units::MM, |m: &M| m.x);
        assert!(out.settable_in(Lifecycle::Instantiated).is_err());
    }
}
