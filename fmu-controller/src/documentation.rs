//! `documentation/_main.html` of a controller FMU (feature `fmi`): the controller's own prose around
//! the sections every controller FMU shares (ports, FMI), with the tables of ports, parameters (with
//! their defaults, ranges and variability) and diagnostic outputs generated from the FMU's variable
//! table, so the page cannot disagree with the binary. Each FMU crate keeps its checked-in page equal to
//! [`main_html`] with a test.

use crate::fmi_model::{ControllerFmu, FmiController};
use fmi_export::documentation::{Columns, escape, variable_table};
use fmi_export::{Causality, Described, Model};

/// The parts of a controller's page that are its own (HTML).
pub struct Page<'a> {
    /// Paragraphs after the title: what the controller is and where it comes from.
    pub intro: &'a str,
    /// Sections on the control law (with their `<h2>`), between the ports and the parameters.
    pub law: &'a str,
    /// Paragraphs that open the parameters section, before the table.
    pub parameters: &'a str,
    /// The diagnostics section's heading, e.g. `Diagnostic outputs (per muscle)`.
    pub diagnostics_heading: &'a str,
    /// Sections after the diagnostics (with their `<h2>`); may be empty.
    pub closing: &'a str,
}

const STYLE: &str = "<style>
body { font-family: sans-serif; max-width: 62em; margin: 2em auto; line-height: 1.45; }
table { border-collapse: collapse; } td, th { border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; }
code { background: #f3f3f3; }
</style>";

const PORTS: &str = "<p>The outputs are direct feed-through of the inputs: after new inputs are set, the \
outputs read are those of\nthe current internal state and the new inputs. <code>fmi2DoStep</code> advances the \
internal state over the step\nwith the inputs held (zero-order hold). Any FMU that reads <code>node.Li.z</code> \
(and <code>node.Li.z_dot</code>)\nand writes the ten <code>muscle.*.activation</code> plugs into the SpinePlant \
FMU without a code change.\n<code>Li_left</code> runs from the pelvis at (X = 0, Z = &minus;D) to node Li, \
<code>Li_right</code> from (0, +D).</p>\n";

fn is_activation<M>(v: &fmi_export::Variable<M>) -> bool {
    v.causality == Causality::Output && v.name.starts_with("muscle.")
}

fn fmi_section<C: FmiController>() -> String {
    let info = ControllerFmu::<C>::info();
    let de = info.default_experiment;
    let step = de
        .step_size
        .map(|h| format!(" with a {} ms step", h * 1000.0))
        .unwrap_or_default();
    format!(
        "<h2>FMI</h2>\n<p>FMI 2.0 co-simulation, binary <code>binaries/linux64/{id}.so</code>. Variable \
         communication step sizes are\naccepted; the default experiment is {t0} to {t1} s{step}. Instances \
         share nothing (several instances in\nseveral threads are fine). \
         <code>fmi2GetFMUstate</code>/<code>fmi2SetFMUstate</code> and state serialisation are\nsupported: \
         the state is the parameters, the inputs and the controller's internal state, serialised by value\n\
         (JSON with exact floating-point round trip), restorable in another process. Log categories: the \
         standard ones\n(<code>logEvents</code>, <code>logStatusWarning</code>, \
         <code>logStatusDiscard</code>, <code>logStatusError</code>,\n<code>logStatusFatal</code>, \
         <code>logAll</code>).</p>\n",
        id = escape(info.model_identifier),
        t0 = de.start_time,
        t1 = de.stop_time,
    )
}

/// The complete `_main.html` of the FMU of controller `C`.
pub fn main_html<C: FmiController>(page: &Page) -> String {
    let d = Described::<ControllerFmu<C>>::new();
    let name = escape(d.info.model_name);
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n{STYLE}\
         </head><body>\n<h1>{name}</h1>\n{}\n",
        page.intro
    );
    out.push_str("\n<h2>Ports (the same on every controller FMU of this project)</h2>\n");
    out.push_str("<p>Inputs, from the plant (start values as listed):</p>\n");
    let inputs = |v: &fmi_export::Variable<ControllerFmu<C>>| v.causality == Causality::Input;
    let start = Columns {
        default_and_range: true,
        variability: false,
    };
    variable_table(&mut out, &d, inputs, start);
    out.push_str("<p>Outputs, to the plant:</p>\n");
    variable_table(&mut out, &d, is_activation, Columns::default());
    out.push_str(PORTS);
    out.push('\n');
    out.push_str(page.law);
    out.push_str("\n<h2>Parameters</h2>\n");
    out.push_str(page.parameters);
    out.push('\n');
    let parameters =
        |v: &fmi_export::Variable<ControllerFmu<C>>| v.causality == Causality::Parameter;
    let all = Columns {
        default_and_range: true,
        variability: true,
    };
    variable_table(&mut out, &d, parameters, all);
    out.push_str(&format!("\n<h2>{}</h2>\n", page.diagnostics_heading));
    let diagnostics = |v: &fmi_export::Variable<ControllerFmu<C>>| {
        v.causality == Causality::Output && !is_activation(v)
    };
    variable_table(&mut out, &d, diagnostics, Columns::default());
    if !page.closing.is_empty() {
        out.push('\n');
        out.push_str(page.closing);
    }
    out.push('\n');
    out.push_str(&fmi_section::<C>());
    out.push_str(&format!(
        "<p>GUID of this build's modelDescription: <code>{}</code>.</p>\n</body></html>\n",
        escape(d.guid())
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{NeuroFuzzyController, PidController};

    const PAGE: Page = Page {
        intro: "<p>intro</p>",
        law: "<h2>law</h2>",
        parameters: "<p>parameters</p>",
        diagnostics_heading: "diagnostics",
        closing: "",
    };

    #[test]
    fn the_tables_list_every_port_and_parameter_with_its_default() {
        for (page, parameter) in [
            (
                main_html::<NeuroFuzzyController>(&PAGE),
                "controller.membership_count</code></td><td>Integer</td><td>2</td><td>[2, 15]</td><td>fixed",
            ),
            (
                main_html::<PidController>(&PAGE),
                "pid.L1.kp</code></td><td>1/mm</td><td>0.5</td><td>[0.0, 10000.0]</td><td>tunable",
            ),
        ] {
            for needle in [
                "<tr><td><code>target.L1.z</code></td><td>mm</td><td>10.0</td><td>[-100.0, 100.0]</td><td>tunable</td>",
                "<tr><td><code>node.L5.z_dot</code></td><td>mm/s</td><td>0.0</td>",
                "<code>muscle.L5_right.activation</code>",
                "a 0.1 ms step",
                parameter,
            ] {
                assert!(page.contains(needle), "missing {needle}");
            }
        }
    }
}
