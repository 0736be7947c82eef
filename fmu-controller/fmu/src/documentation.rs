//! `documentation/_main.html` of the NeuroFuzzyController FMU: the controller's prose, with the shared
//! sections and the generated tables of [`fmu_controller::documentation`]. The test `documentation`
//! keeps the checked-in page equal to [`main_html`].

use fmu_controller::NeuroFuzzyController;
use fmu_controller::NeuroFuzzyParams;
use fmu_controller::documentation::{Page, main_html as page_html};

const INTRO: &str = r#"<p>Ten single-input single-output fuzzy neuro-controllers with emotional-learning critics, one per trunk
muscle, as in Sharifzadeh-Kermani et al., <i>Estimation of Trunk Muscle Forces Using a Bio-Inspired Control
Strategy Implemented in a Neuro-Osteo-Ligamentous Finite Element Model of the Lumbar Spine</i>, Front. Bioeng.
Biotechnol. 8:949 (2020), Eqs. 5-10. Each controller keeps the lateral coordinate Z of the node its muscle
inserts on at its target (Table 2) while penalising its own activation.</p>"#;

const LAW: &str = r#"<h2>The controller of one muscle</h2>
<p>For the muscle at node Li (units: mm, s):</p>
<ul>
<li>error e = Z<sub>target</sub> &minus; Z, error rate &#279; = &minus;&#380;;</li>
<li>critics (paper Fig. 2): r<sub>e</sub> = h1&middot;&emacr; + h2&middot;&#279;&#772; + h3&middot;&int;&emacr; dt and r<sub>&alpha;</sub> = |&alpha;|,
where the critic sees saturated signals (decided): &emacr; = clip(e, &plusmn;e<sub>c</sub>) with the critic's error limit
e<sub>c</sub> = {E_C} mm, and &#279;&#772; = clip(&#279;, &plusmn;&#279;<sub>s</sub>). The closed-loop transients stay far below
e<sub>c</sub> (peak |e| 0.086 mm), so it changes nothing there; it bounds how far one sample with a large error
moves the weights. A master that starts every connector at 0.0 (e.g. fmpy's <code>simulate_ssp</code>) shows the
L1 controller e = 10 mm at t = 0: with the raw error that one 1 ms step (50 kg vertebrae) moved the L1 weights by about 0.6 and the
loop ended in a bang-bang limit cycle of a muscle pair (up to ~840 N from the static inverse);</li>
<li>cost (Eq. 5): E = &frac12;k<sub>e</sub>r<sub>e</sub>&sup2; + &frac12;k<sub>&alpha;</sub>r<sub>&alpha;</sub>&sup2;;</li>
<li>network (decided, the paper does not publish it): a zero-order Takagi-Sugeno system on
&ecirc; = clip(e/e<sub>s</sub>, &minus;1, 1) and clip(&#279;/&#279;<sub>s</sub>, &minus;1, 1); n Gaussian membership
functions per input, exp(&minus;(x &minus; c<sub>k</sub>)&sup2;/(2&sigma;&sup2;)) with centres c<sub>k</sub> spread evenly on
[&minus;1, 1]; n&times;n rules with the product t-norm; &phi;<sub>i</sub> the firing strengths normalised to sum 1;
activation &alpha; = &Sigma; w<sub>i</sub>&phi;<sub>i</sub>;</li>
<li>weight rule (Eq. 10, steepest descent on E, Eq. 7, in continuous time):
dw<sub>i</sub>/dt = &eta;(k<sub>e</sub>h1&middot;r<sub>e</sub>&middot;j &minus; k<sub>&alpha;</sub>&alpha;)&phi;<sub>i</sub>, with the Jacobian
sign j = sign(&part;Z/&part;&alpha;) (Eq. 6) = +1 for <code>_right</code> muscles and &minus;1 for <code>_left</code>
ones: a muscle pulls its node toward its origin at Z = &plusmn;D, and |Z| &le; 10 mm &lt; D, so the right muscle
moves the node toward +Z. The derivative is that of E with the plant replaced by its Jacobian sign
(the critic's error &emacr; &minus; j&middot;(&alpha; &minus; &alpha;<sub>0</sub>), ė&#772; and &int;&emacr; held);</li>
<li>within a communication step the inputs are held, so &phi;, e and &#279; are constant, &int;e grows linearly,
and the rule is a linear differential equation in &alpha;, integrated exactly; after each step every weight is
projected onto [0, 1], which keeps &alpha; in [0, 1]. Initial weights are zero (initial activation 0, as in the
paper).</li>
</ul>
<p>Deterministic: identical inputs and states give bit-identical outputs.</p>
"#;

const PARAMETERS: &str = r#"<p>The paper's constants: h1 = h2 = h3 = 2, k<sub>&alpha;</sub> = 0.2, k<sub>e</sub> = 15, 7, 2.5, 1, 0.1 for L1..L5 (errors in mm).
Decided here: &eta;, e<sub>s</sub>, &#279;<sub>s</sub>, n, &sigma;, the critic's error limit e<sub>c</sub> and the targets. All are tunable between steps except
<code>controller.membership_count</code> (it sets the number of weights; fixed after initialisation).</p>"#;

const CLOSING: &str = r#"<h2>What it needs of the plant</h2>
<p>Measured with the project's SpinePlant and its defaults (at each vertebra the 1.8 kg lumbar trunk slice
plus the carried upper-body mass P/g, damping 50 /s), the default 0.1 ms communication step, 20 s, all five
load cases of the paper's Table 1, both exchange orders (plant first, and a Jacobi master's one-step delay):
max |e| at most 0.0027 mm at 20 s, no co-activation (the weaker muscle of a level at most 1.8e-4) and every
muscle force within 0.57 N of the plant's static inverse. The network's dependence on the error rate acts as
a velocity feedback; applied over one communication step it is an explicit damping term, stable only while
the step is short against the mass that moves with a level: with the trunk-slice masses the loop converges
up to a 0.31 ms step (case 1, Jacobi order; 0.83 ms plant first), with 1 kg up to 0.1-0.2 ms, with 0.1 kg up to
0.02-0.05 ms (<code>spine-cosim envelope</code>). The defaults (&eta; = 1 /s, n = 2, &sigma; = 0.2) were chosen by
<code>fmu-controller/examples/search_defaults.rs</code> on the first plant defaults (50 kg vertebrae, 1 ms).
Why n = 2: at the target all four rules fire (centres &plusmn;1), so weights learned during the transient are
unlearned there; with n = 5 (a centre rule) the outer rules keep them and a level stays co-activated (with
n = 5, &sigma; = 0.3, 50 kg: case 5 L1_left 0.10 with L1_right 0.05 at 20 s).
A zero-input first step (every input 0.0 over the first step) leaves the same criteria met in every case and
both orders (<code>fmu-controller/tests/closed_loop.rs</code>).</p>
"#;

/// The complete `_main.html`.
pub fn main_html() -> String {
    let defaults = NeuroFuzzyParams::default();
    let law = LAW.replace("{E_C}", &defaults.critic_error_limit_mm.to_string());
    page_html::<NeuroFuzzyController>(&Page {
        intro: INTRO,
        law: &law,
        parameters: PARAMETERS,
        diagnostics_heading: "Diagnostic outputs (per muscle)",
        closing: CLOSING,
    })
}
