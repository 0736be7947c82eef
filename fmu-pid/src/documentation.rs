//! `documentation/_main.html` of the PidController FMU: the controller's prose, with the shared sections
//! and the generated tables of [`fmu_controller::documentation`]. The test `documentation` keeps the
//! checked-in page equal to [`main_html`].

use fmu_controller::PidController;
use fmu_controller::documentation::{Page, main_html as page_html};

const INTRO: &str = r#"<p>A conventional controller on the ports of the NeuroFuzzyController, to show that the controller FMU can be
swapped: one PID loop per lumbar level, of the kind the earlier control-based finite-element models of the
spine used.</p>"#;

const LAW: &str = r#"<h2>The controller of one level</h2>
<p>For level Li: e = Z<sub>target</sub> &minus; Z (mm), &#279; = &minus;&#380; (mm/s), and the command
u = Kp&middot;e + Ki&middot;&int;e dt + Kd&middot;&#279; (1). u &gt; 0 asks to move the node toward +Z, which the
<code>Li_right</code> muscle does (its origin is at Z = +D): <code>Li_right</code> = clip(u, 0, 1) and
<code>Li_left</code> = clip(&minus;u, 0, 1), so the two muscles of a level are never active together. Anti-windup by
conditional integration: while |u| &ge; 1 and the error would drive u further out, &int;e is frozen. Within a
step the inputs are held and &int;e grows by e&middot;h.</p>
<p>Pre-activation: <code>controller.&lt;muscle&gt;.initial_activation</code> (default 0) starts a level's
integrator at &int;e(0) = (&alpha;<sub>right</sub> &minus; &alpha;<sub>left</sub>) / Ki, so that on target at rest
the first activations are the initial ones (the parameters of the NeuroFuzzyController's pre-activation, by the
same names). At most one muscle of a level may start active, and that level needs Ki &gt; 0.</p>
"#;

const PARAMETERS: &str = r#"<p>All tunable between steps except the pre-activation (fixed); their defaults are in the table below. Measured with these defaults and the
project's SpinePlant and its defaults (at each vertebra the 1.8 kg lumbar trunk slice plus the carried upper-body
mass P/g, mass-proportional damping 50 /s) at the default 0.1 ms communication step, 20 s, all five load cases of
the paper's Table 1: every case settles within about 1 s, max |e| over the last second at most 1.1e-10 mm, steady
forces equal to the plant's static inverse within 1e-7 N, both when the controller sees the plant's current outputs
(a master that steps the plant first) and with a Jacobi master's one-step delay; the +100 N, 0.5 s perturbation at
L1 (paper Fig. 7) stays below the load ramp's 0.32 mm peak, within the paper's 2 mm. The gains were chosen on the
first plant defaults (50 kg vertebrae, 1 ms step) and hold unchanged on these. They are small on purpose: a
derivative gain over a step's hold is explicit damping, and with 50 /s damping the light lower vertebrae limit-cycle
at about 0.1 mm with Kp = 0.5 /mm there.</p>"#;

/// The complete `_main.html`.
pub fn main_html() -> String {
    page_html::<PidController>(&Page {
        intro: INTRO,
        law: LAW,
        parameters: PARAMETERS,
        diagnostics_heading: "Diagnostic outputs (per level)",
        closing: "",
    })
}
