//! `documentation/_main.html` of the TransportDelay FMU: prose and the generated variable table. The
//! test `documentation` keeps the checked-in page equal to [`main_html`].

use crate::TransportDelay;
use fmi_export::Described;
use fmi_export::documentation::{Columns, variable_table};

const PROSE: &str = r#"<h1>TransportDelay</h1>
<p>Ten real signals delayed by a fixed time: <code>y[k](t) = u[k](t &minus; delay)</code>. Placed between the
SpinePlant's node outputs (<code>node.Li.z</code>, <code>node.Li.z_dot</code>) and a controller's inputs
(<code>systems/spine-delayed.ssd</code>), it models the neural delay of the loop without changing either FMU.</p>
<h2>Behaviour</h2>
<ul>
<li>A co-simulation master holds each input constant over a communication step, so the input is the
piecewise-constant signal u(t) = u<sub>m</sub> on [t<sub>m</sub>, t<sub>m+1</sub>). The output at a
communication point t is u(t &minus; d): the input of the latest step that started at or before
t &minus; d.</li>
<li>Exact for d a multiple k&middot;h of a constant step h: y(t<sub>n</sub>) = u(t<sub>n&minus;k</sub>)
(sample times are compared within 1e-6 of the step).</li>
<li>Any other d: y is still the held input d earlier; as samples, each is delayed by d rounded up to the
next multiple of h.</li>
<li>Initial output: the parameters <code>y_start[k]</code>, held until one delay after the first step's
start. They are parameters, not the first input, so that no output ever depends on an input of the same
instant: the delay never adds a direct feed-through to a loop.</li>
<li>The delay is fixed for a run (it sizes the history: about d / h samples of 88 bytes). The FMU state
(get, set, serialise) holds the whole history.</li>
</ul>
"#;

/// The complete `_main.html`.
pub fn main_html() -> String {
    let d = Described::<TransportDelay>::try_new()
        .unwrap_or_else(|e| panic!("TransportDelay variable table: {e}"));
    let mut out = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>TransportDelay</title></head><body>\n",
    );
    out.push_str(PROSE);
    out.push_str("<h2>Variables</h2>\n");
    variable_table(
        &mut out,
        &d,
        |_| true,
        Columns {
            default_and_range: true,
            variability: true,
        },
    );
    out.push_str("</body></html>\n");
    out
}
