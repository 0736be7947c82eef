//! `documentation/_main.html` of the FMU: prose on the model and its decisions, and the tables of every
//! parameter (with its default), input and output generated from the same variable table as the
//! modelDescription, so the page cannot disagree with the binary. A test keeps the checked-in file equal
//! to [`main_html`].

use crate::SpinePlant;
use fmi_export::documentation::{Columns, escape, variable_table};
use fmi_export::{Causality, Described};

fn table(out: &mut String, d: &Described<SpinePlant>, causality: Causality, with_default: bool) {
    let columns = Columns {
        default_and_range: with_default,
        variability: false,
    };
    variable_table(out, d, |v| v.causality == causality, columns);
}

const HEAD: &str = r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>SpinePlant FMU</title>
<style>
body { font-family: sans-serif; max-width: 60em; margin: 2em auto; line-height: 1.4; }
table { border-collapse: collapse; font-size: 90%; }
td, th { border: 1px solid #aaa; padding: 0.2em 0.5em; vertical-align: top; text-align: left; }
code { white-space: nowrap; }
</style>
</head>
<body>
<h1>SpinePlant</h1>
<p>An FMI 2.0 co-simulation FMU of the lumbar spine in the frontal plane, re-implementing the plant of
Sharifzadeh-Kermani et al. (2020): a 2D corotational beam-column finite-element model from the sacrum (S1,
clamped) to L1, loaded by vertical gravity loads and driven by ten Hill-type muscles, one pair per vertebra
L1..L5. The inputs are the ten muscle activations (and optional extra loads); the outputs are the vertebra
positions and velocities, the muscle forces, lengths and velocities, and the internal loads of the five
segments. A controller FMU (e.g. NeuroFuzzyController) that reads <code>node.Li.z</code> and writes the
ten <code>muscle.*.activation</code> closes the loop.</p>

<h2>Frame and units</h2>
<p>X is vertical (up), Z lateral (+ = the subject's right), rotations positive from +X toward +Z. Units:
mm, N, s, rad, N&middot;mm; masses in tonnes (t = N&middot;s&sup2;/mm) and densities in t/mm&sup3;, so that
the mm-N-s system is consistent. Every unit is declared in the modelDescription's UnitDefinitions.</p>

<h2>Model and modelling decisions</h2>
<ul>
<li><b>Geometry</b> (paper Table 2): S1 at (0, 0); L5..L1 at X = 38, 80, 105, 150, 190 mm and Z = 0.4, 1.7,
3.0, 6.2, 10.0 mm. Decided: the beam is stress-free in this shape, and it is also the target posture.</li>
<li><b>Beam</b>: EI = 1.9e6 N&middot;mm&sup2;, A = 1225 mm&sup2; (a 35 mm square, I = 35&#8308;/12 mm&#8308;,
E = EI/I). The paper's Hughes-Liu beam is shear-deformable; decided: Timoshenko (&nu; = 0.3, &kappa; = 5/6) by
default, Euler-Bernoulli as an option. Geometric non-linearity by a 2D corotational formulation (Crisfield
1991); one element per segment by default (a parameter, for mesh studies).</li>
<li><b>Loads</b> (paper Table 1): vertical (-X), fixed direction, ramped linearly from 0 to P over
<code>load.ramp_time</code> ({RAMP} s) from the experiment's start time, then held. Defaults are load case 1
({P1} N at L1, D = {D} mm). <code>load.Li.extra</code> inputs add perturbations (paper Fig. 7).</li>
<li><b>Muscles</b> (paper Eqs. 1-4): F = f_max (&alpha; f_l(l) f_v(l&#775;) + f_p(l)), f_max = 800 N,
l&#775;_max = l0 / 0.1 s. Decided: l0 is each muscle's length in the initial geometry; f_l is clamped at
&ge; 0; the passive force f_p is off by default (<code>muscle.passive</code>), because with l0 = initial
length it would put about 40 N in every muscle at rest. Activations outside [0, 1] are clamped (with a
warning once per muscle); NaN is rejected with fmi2Error.</li>
<li><b>Dynamics</b>: the paper is quasi-static, but the open-loop posture is unstable, so the transient
needs mass and damping. Decided, physical by default: at each vertebra the mass of the lumbar trunk slice
around it, {VERTEBRA_KG} kg (Pearsall, Reid &amp; Livingston 1996, CT of the living trunk: 2.3-2.6 % of body
mass per lumbar level, 2.46 % on average, of a 73 kg adult), with the slice's frontal-plane radius of gyration
{RADIUS_MM} mm (Pearsall et al.'s T12 slice: 110.5 kg&middot;cm&sup2;; an elliptic slab of the lumbar trunk's
~0.30 m breadth: 75 mm); plus, by default, the mass whose weight is each node's load (P/g, the upper-body
mass the paper represents by forces only: <code>mass.carried_from_loads</code> = {CARRIED}), plus the beam
density; mass-proportional Rayleigh damping ({ALPHA}/s, the passive tissue around the column: 90 N&middot;s/m
per lightly loaded level, within the 32-2094 N&middot;s/m Izambert et al. 2003 measured for lumbar discs; not
taken from a measurement of lateral trunk damping, which we did not find); and an implicit generalised-&alpha; integrator
(&rho;&infin; = {RHO}) with Newton iterations on the corotational tangent, in internal sub-steps of at most
{SUBSTEP_MS} ms inside each communication step (halved on Newton failure). All are parameters below.</li>
<li><b>Instability</b>: when a vertebra's lateral deflection from its reference Z exceeds
<code>stability.lateral_deflection_bound</code> ({BOUND} mm), or the integrator fails even at the smallest
sub-step, <code>fmi2DoStep</code> returns fmi2Discard with the reason logged (category logStatusDiscard),
<code>fmi2GetBooleanStatus(fmi2Terminated)</code> becomes true and
<code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code> gives the time of the last good state, whose outputs
can still be read. Without muscle activation every load case of the paper buckles this way: the column's
Euler load is about 130 N.</li>
<li><b>Segment loads</b>: for segment Li-Lj, the resultant force that the part above the segment's lower
node exerts on the part below, at the lower end: compression along the deformed chord (+ compressive),
shear normal to it (+ toward +Z), the bending moment, and the follower-load angle atan(|shear|/compression).
</li>
</ul>

<h2>Using the FMU</h2>
<ul>
<li>Parameters are fixed: set them before or during initialisation; they are applied, and checked, when
initialisation ends (an invalid combination gives fmi2Error with the reason logged).</li>
<li>Any positive communication step is accepted (canHandleVariableCommunicationStepSize); steps must follow
each other in time. The default experiment is 0-20 s with a {STEP_MS} ms step: with the trunk-slice masses
the neuro-fuzzy controller's loop converges in every load case and both exchange orders up to about
0.31 ms (case 1, Jacobi), and the default keeps a factor of three below it. The first defaults (50 kg per
vertebra, which let the loop hold at 1 ms) remain a parameter setting: <code>mass.vertebra</code> = 0.05,
<code>mass.vertebra_radius_of_gyration</code> = 14.2887.</li>
<li>FMU states can be saved, restored and serialised (canGetAndSetFMUstate, canSerializeFMUstate): a
restored state continues bit-identically, also in another process.</li>
<li>Log categories: logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll.
With debug logging off, the status categories stay on and logEvents is off.</li>
</ul>
"#;

const TAIL: &str = r#"
<h2>References</h2>
<ul>
<li>Sharifzadeh-Kermani A, Arjmand N, Vossoughi G, Shirazi-Adl A, Patwardhan AG, Parnianpour M,
Khalaf K (2020). Estimation of trunk muscle forces using a bio-inspired control strategy implemented in a
neuro-osteo-ligamentous finite element model of the lumbar spine. Front. Bioeng. Biotechnol. 8:949.</li>
<li>Patwardhan AG, Meade KP, Lee B (2001). A frontal plane model of the lumbar spine subjected to a
follower load: implications for the role of muscles. J. Biomech. Eng. 123:212-217.</li>
<li>Crisfield MA (1991). Non-linear Finite Element Analysis of Solids and Structures, Vol. 1. Wiley.</li>
<li>Chung J, Hulbert GM (1993). A time integration algorithm for structural dynamics with improved
numerical dissipation: the generalized-&alpha; method. J. Appl. Mech. 60:371-375.</li>
<li>Pearsall DJ, Reid JG, Livingston LA (1996). Segmental inertial parameters of the human trunk as
determined from computed tomography. Ann. Biomed. Eng. 24:198-210.</li>
<li>Izambert O, Mitton D, Thourot M, Lavaste F (2003). Dynamic stiffness and damping of human intervertebral
disc using axial oscillatory displacement under a free mass system. Eur. Spine J. 12:562-566.</li>
<li>Zajac FE (1989). Muscle and tendon: properties, models, scaling, and application to biomechanics and
motor control. Crit. Rev. Biomed. Eng. 17:359-411.</li>
<li>Modelica Association (2014). Functional Mock-up Interface for Model Exchange and Co-Simulation,
version 2.0.</li>
</ul>
</body>
</html>
"#;

/// The complete `_main.html`.
pub fn main_html() -> String {
    let d = Described::<SpinePlant>::try_new().expect("the SpinePlant variable table is valid");
    let p = fmu_plant::PlantParams::default();
    let mut out = HEAD
        .replace(
            "{VERTEBRA_KG}",
            &format!("{}", (p.vertebra_mass_t * 1e6).round() / 1e3),
        )
        .replace(
            "{RADIUS_MM}",
            &format!("{}", p.vertebra_radius_of_gyration_mm),
        )
        .replace(
            "{STEP_MS}",
            &format!("{}", fmu_plant::DEFAULT_EXCHANGE_STEP_S * 1e3),
        )
        .replace("{CARRIED}", &p.carried_mass_from_loads.to_string())
        .replace("{ALPHA}", &format!("{}", p.rayleigh_alpha_per_s))
        .replace("{RHO}", &format!("{}", p.rho_infinity))
        .replace("{SUBSTEP_MS}", &format!("{}", p.max_substep_s * 1000.0))
        .replace("{BOUND}", &format!("{}", p.lateral_deflection_bound_mm))
        .replace("{RAMP}", &format!("{}", p.ramp_time_s))
        .replace("{P1}", &format!("{}", p.loads_n[0]))
        .replace("{D}", &format!("{}", p.origin_distance_mm));
    out.push_str(&format!(
        "<p>GUID of this build's modelDescription: <code>{}</code>.</p>\n",
        escape(d.guid())
    ));
    out.push_str("\n<h2>Parameters (all fixed) and their defaults</h2>\n");
    table(&mut out, &d, Causality::Parameter, true);
    out.push_str("\n<h2>Inputs (start value 0)</h2>\n");
    table(&mut out, &d, Causality::Input, false);
    out.push_str("\n<h2>Outputs</h2>\n");
    table(&mut out, &d, Causality::Output, false);
    out.push_str(TAIL);
    out
}
