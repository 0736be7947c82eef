<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SpinePlant" guid="{6abcc9c5-0174-504d-91d5-10004d8f7150}" description="2D corotational beam-column FE model of the lumbar spine (frontal plane, L1-S1) with ten Hill muscles and ramped gravity loads (Sharifzadeh-Kermani et al. 2020)" author="spine-cosim" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SpinePlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.mm">
      <BaseUnit kg="1" m="2" s="-2" factor="0.001"/>
    </Unit>
    <Unit name="N.mm2">
      <BaseUnit kg="1" m="3" s="-2" factor="1e-6"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="mm">
      <BaseUnit m="1" factor="0.001"/>
    </Unit>
    <Unit name="mm/s">
      <BaseUnit m="1" s="-1" factor="0.001"/>
    </Unit>
    <Unit name="mm2">
      <BaseUnit m="2" factor="1e-6"/>
    </Unit>
    <Unit name="mm4">
      <BaseUnit m="4" factor="1e-12"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="t">
      <BaseUnit kg="1" factor="1000.0"/>
    </Unit>
    <Unit name="t/mm3">
      <BaseUnit kg="1" m="-3" factor="1000000000000.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle transitions and step information"/>
    <Category name="logStatusWarning" description="Messages that accompany fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages that accompany fmi2Discard"/>
    <Category name="logStatusError" description="Messages that accompany fmi2Error"/>
    <Category name="logStatusFatal" description="Messages that accompany fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.0001"/>
  <VendorAnnotations>
    <Tool name="fmi-export">
      <StepSizeLimits maxCommunicationStepSize="100.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="load.L1.P" valueReference="0" description="Gravitational load P at L1 (N), acting in -X, ramped linearly from 0 over load.ramp_time then held (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000.0" max="100000.0" start="635.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="load.L2.P" valueReference="1" description="Gravitational load P at L2 (N), acting in -X, ramped linearly from 0 over load.ramp_time then held (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="load.L3.P" valueReference="2" description="Gravitational load P at L3 (N), acting in -X, ramped linearly from 0 over load.ramp_time then held (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="load.L4.P" valueReference="3" description="Gravitational load P at L4 (N), acting in -X, ramped linearly from 0 over load.ramp_time then held (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="load.L5.P" valueReference="4" description="Gravitational load P at L5 (N), acting in -X, ramped linearly from 0 over load.ramp_time then held (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="load.ramp_time" valueReference="5" description="Duration of the linear load ramp from 0 to P, starting at the experiment&apos;s start time (s); 0 = step load (Table 1: 0.2 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="muscle.origin_distance" valueReference="6" description="Lateral distance D of the muscle origins (mm, &gt; 0): origins at (X = 0, Z = -D) left and (0, +D) right (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="0.001" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="muscle.f_max" valueReference="7" description="Maximum muscle force f_max of Eq. 1 (N, paper 800)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" start="800.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="muscle.passive" valueReference="8" description="Include the passive force f_p of Eq. 4 (the model spec decides off: the paper&apos;s Table 3 does not show it)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="beam.EI" valueReference="9" description="Flexural rigidity EI of the beam-column (N.mm2, &gt; 0; paper 1.9e6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.mm2" min="1e-16" max="1e22" start="1900000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="beam.A" valueReference="10" description="Cross-sectional area A (mm2, &gt; 0; paper 1225, a 35 mm square); EA = (EI / I) A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm2" min="1e-6" max="100000000.0" start="1225.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="beam.I" valueReference="11" description="Second moment of area I (mm4, &gt; 0) giving Young&apos;s modulus E = EI / I (35^4/12 for the paper&apos;s 35 mm square)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm4" min="1e-13" max="1000000000000000.0" start="125052.08333333333"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="beam.stiffness_factor" valueReference="12" description="Stiffness factor f (1 = the paper&apos;s column): E = f EI / I, so EI, EA and kappa GA are all multiplied by f (a reduced Young&apos;s modulus, the paper&apos;s Fig. 7 perturbation); fixed for a run" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-6" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="beam.poisson_ratio" valueReference="13" description="Poisson ratio nu (&gt; -1, &lt;= 0.5; min is the number next above -1) for the shear modulus G = E / (2 (1 + nu)) (decided 0.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.9999999999999999" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="beam.shear_coefficient" valueReference="14" description="Timoshenko shear coefficient kappa (&gt; 0; decided 5/6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="1.0" start="0.8333333333333334"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="beam.theory" valueReference="15" description="Local beam law: 0 = Timoshenko (shear-deformable), 1 = Euler-Bernoulli (shear-rigid)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="beam.elements_per_segment" valueReference="16" description="Beam elements per vertebral segment (paper 1); intermediate nodes lie on the straight chord" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="geometry.L1.X" valueReference="17" description="Reference (stress-free) vertical position X of L1 (mm, Table 2); S1 is at (0, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="190.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="geometry.L1.Z" valueReference="18" description="Reference (stress-free) lateral position Z of L1 (mm, + right; Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="geometry.L2.X" valueReference="19" description="Reference (stress-free) vertical position X of L2 (mm, Table 2); S1 is at (0, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="geometry.L2.Z" valueReference="20" description="Reference (stress-free) lateral position Z of L2 (mm, + right; Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="6.2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="geometry.L3.X" valueReference="21" description="Reference (stress-free) vertical position X of L3 (mm, Table 2); S1 is at (0, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="105.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="geometry.L3.Z" valueReference="22" description="Reference (stress-free) lateral position Z of L3 (mm, + right; Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="geometry.L4.X" valueReference="23" description="Reference (stress-free) vertical position X of L4 (mm, Table 2); S1 is at (0, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="geometry.L4.Z" valueReference="24" description="Reference (stress-free) lateral position Z of L4 (mm, + right; Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="1.7"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="geometry.L5.X" valueReference="25" description="Reference (stress-free) vertical position X of L5 (mm, Table 2); S1 is at (0, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="38.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="geometry.L5.Z" valueReference="26" description="Reference (stress-free) lateral position Z of L5 (mm, + right; Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000.0" max="10000.0" start="0.4"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mass.density" valueReference="27" description="Beam density lumped to the nodes (t/mm3 = 1e12 kg/m3; 1.1e-9 t/mm3 = 1100 kg/m3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="t/mm3" min="0.0" max="1e-7" start="1.1e-9"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mass.vertebra" valueReference="28" description="Mass moving with each vertebra node L1..L5, the lumbar trunk slice (t = 1000 kg; default 1.8e-3 t = 1.8 kg, Pearsall et al. 1996); with the carried mass it sets how fast the unstable open-loop column falls" causality="parameter" variability="fixed" initial="exact">
      <Real unit="t" min="0.0" max="1.0" start="0.0018"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="mass.carried_from_loads" valueReference="29" description="Each vertebra node also carries the mass whose weight is its load, P / g (g = 9806.65 mm/s2): the upper-body mass the paper represents by forces only (case 1: 64.7 kg at L1)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="mass.vertebra_radius_of_gyration" valueReference="30" description="Radius of gyration about its node of the mass at each vertebra node, frontal plane (mm), rotary inertia m r^2 (default 75 mm, the lumbar trunk slice&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="0.0" max="10000.0" start="75.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="damping.rayleigh_alpha" valueReference="31" description="Mass-proportional Rayleigh damping alpha (1/s) in C = alpha M + beta K0, M with the carried mass (the passive tissue around the column, referred to the pelvis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="damping.rayleigh_beta" valueReference="32" description="Stiffness-proportional Rayleigh damping beta (s), K0 the reference linear stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="integrator.rho_infinity" valueReference="33" description="Spectral radius at infinity of the generalised-alpha integrator, in [0, 1] (1 = no numerical dissipation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="integrator.max_substep" valueReference="34" description="Largest internal sub-step (s, &gt; 0); a communication step is split evenly" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="integrator.min_substep" valueReference="35" description="Smallest sub-step of the halving on Newton failure (s, &gt; 0, &lt;= max_substep)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1.0" start="1e-6"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="integrator.newton_tolerance" valueReference="36" description="Newton convergence bound on the infinity norm of the dynamic residual (N, N.mm on rotations; &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1e-12" max="1000.0" start="1e-7"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="integrator.newton_increment_tolerance" valueReference="37" description="Second Newton criterion: a correction with infinity norm below this (mm, rad), from a residual within 100 x newton_tolerance, ends the iteration (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="1e-15" max="1.0" start="1e-8"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="integrator.max_newton_iterations" valueReference="38" description="Newton iterations per sub-step before it is halved" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="30"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="stability.lateral_deflection_bound" valueReference="39" description="Instability bound: a vertebra node&apos;s |Z - Z_ref| beyond it stops the simulation with fmi2Discard (mm, &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="1e-6" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="muscle.L1_left.activation" valueReference="40" description="Activation of muscle L1_left (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="muscle.L1_right.activation" valueReference="41" description="Activation of muscle L1_right (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="muscle.L2_left.activation" valueReference="42" description="Activation of muscle L2_left (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="muscle.L2_right.activation" valueReference="43" description="Activation of muscle L2_right (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="muscle.L3_left.activation" valueReference="44" description="Activation of muscle L3_left (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="muscle.L3_right.activation" valueReference="45" description="Activation of muscle L3_right (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="muscle.L4_left.activation" valueReference="46" description="Activation of muscle L4_left (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="muscle.L4_right.activation" valueReference="47" description="Activation of muscle L4_right (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="muscle.L5_left.activation" valueReference="48" description="Activation of muscle L5_left (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="muscle.L5_right.activation" valueReference="49" description="Activation of muscle L5_right (1, in [0, 1]; values outside are clamped with a warning)" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="load.L1.extra" valueReference="50" description="Extra load at L1 (N, -X direction, added to the ramped gravity load; perturbations)" causality="input" variability="continuous">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="load.L2.extra" valueReference="51" description="Extra load at L2 (N, -X direction, added to the ramped gravity load; perturbations)" causality="input" variability="continuous">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="load.L3.extra" valueReference="52" description="Extra load at L3 (N, -X direction, added to the ramped gravity load; perturbations)" causality="input" variability="continuous">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="load.L4.extra" valueReference="53" description="Extra load at L4 (N, -X direction, added to the ramped gravity load; perturbations)" causality="input" variability="continuous">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="load.L5.extra" valueReference="54" description="Extra load at L5 (N, -X direction, added to the ramped gravity load; perturbations)" causality="input" variability="continuous">
      <Real unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="load.L1.moment" valueReference="55" description="External moment at L1 (N.mm, + from +X toward +Z, the sense of theta; perturbations)" causality="input" variability="continuous">
      <Real unit="N.mm" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="load.L2.moment" valueReference="56" description="External moment at L2 (N.mm, + from +X toward +Z, the sense of theta; perturbations)" causality="input" variability="continuous">
      <Real unit="N.mm" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="load.L3.moment" valueReference="57" description="External moment at L3 (N.mm, + from +X toward +Z, the sense of theta; perturbations)" causality="input" variability="continuous">
      <Real unit="N.mm" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="load.L4.moment" valueReference="58" description="External moment at L4 (N.mm, + from +X toward +Z, the sense of theta; perturbations)" causality="input" variability="continuous">
      <Real unit="N.mm" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="load.L5.moment" valueReference="59" description="External moment at L5 (N.mm, + from +X toward +Z, the sense of theta; perturbations)" causality="input" variability="continuous">
      <Real unit="N.mm" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="node.L1.x" valueReference="60" description="Vertical position X of L1 (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="node.L1.z" valueReference="61" description="Lateral position Z of L1 (mm, + right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="node.L1.theta" valueReference="62" description="Rotation of L1 (rad, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="node.L1.x_dot" valueReference="63" description="Vertical velocity of L1 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="node.L1.z_dot" valueReference="64" description="Lateral velocity of L1 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="node.L1.theta_dot" valueReference="65" description="Angular velocity of L1 (rad/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="node.L2.x" valueReference="66" description="Vertical position X of L2 (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="node.L2.z" valueReference="67" description="Lateral position Z of L2 (mm, + right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="node.L2.theta" valueReference="68" description="Rotation of L2 (rad, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="node.L2.x_dot" valueReference="69" description="Vertical velocity of L2 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="node.L2.z_dot" valueReference="70" description="Lateral velocity of L2 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="node.L2.theta_dot" valueReference="71" description="Angular velocity of L2 (rad/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="node.L3.x" valueReference="72" description="Vertical position X of L3 (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="node.L3.z" valueReference="73" description="Lateral position Z of L3 (mm, + right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="node.L3.theta" valueReference="74" description="Rotation of L3 (rad, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="node.L3.x_dot" valueReference="75" description="Vertical velocity of L3 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="node.L3.z_dot" valueReference="76" description="Lateral velocity of L3 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="node.L3.theta_dot" valueReference="77" description="Angular velocity of L3 (rad/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="node.L4.x" valueReference="78" description="Vertical position X of L4 (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="node.L4.z" valueReference="79" description="Lateral position Z of L4 (mm, + right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="node.L4.theta" valueReference="80" description="Rotation of L4 (rad, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="node.L4.x_dot" valueReference="81" description="Vertical velocity of L4 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="node.L4.z_dot" valueReference="82" description="Lateral velocity of L4 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="node.L4.theta_dot" valueReference="83" description="Angular velocity of L4 (rad/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="node.L5.x" valueReference="84" description="Vertical position X of L5 (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="node.L5.z" valueReference="85" description="Lateral position Z of L5 (mm, + right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="node.L5.theta" valueReference="86" description="Rotation of L5 (rad, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="node.L5.x_dot" valueReference="87" description="Vertical velocity of L5 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="node.L5.z_dot" valueReference="88" description="Lateral velocity of L5 (mm/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="node.L5.theta_dot" valueReference="89" description="Angular velocity of L5 (rad/s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="muscle.L1_left.force" valueReference="90" description="Tension of muscle L1_left (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="muscle.L1_left.length" valueReference="91" description="Length of muscle L1_left from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="muscle.L1_left.velocity" valueReference="92" description="Lengthening velocity of muscle L1_left (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="muscle.L1_right.force" valueReference="93" description="Tension of muscle L1_right (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="muscle.L1_right.length" valueReference="94" description="Length of muscle L1_right from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="muscle.L1_right.velocity" valueReference="95" description="Lengthening velocity of muscle L1_right (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="muscle.L2_left.force" valueReference="96" description="Tension of muscle L2_left (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="muscle.L2_left.length" valueReference="97" description="Length of muscle L2_left from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="muscle.L2_left.velocity" valueReference="98" description="Lengthening velocity of muscle L2_left (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="muscle.L2_right.force" valueReference="99" description="Tension of muscle L2_right (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="muscle.L2_right.length" valueReference="100" description="Length of muscle L2_right from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="muscle.L2_right.velocity" valueReference="101" description="Lengthening velocity of muscle L2_right (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="muscle.L3_left.force" valueReference="102" description="Tension of muscle L3_left (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="muscle.L3_left.length" valueReference="103" description="Length of muscle L3_left from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="muscle.L3_left.velocity" valueReference="104" description="Lengthening velocity of muscle L3_left (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="muscle.L3_right.force" valueReference="105" description="Tension of muscle L3_right (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="muscle.L3_right.length" valueReference="106" description="Length of muscle L3_right from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="muscle.L3_right.velocity" valueReference="107" description="Lengthening velocity of muscle L3_right (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="muscle.L4_left.force" valueReference="108" description="Tension of muscle L4_left (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="muscle.L4_left.length" valueReference="109" description="Length of muscle L4_left from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="muscle.L4_left.velocity" valueReference="110" description="Lengthening velocity of muscle L4_left (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="muscle.L4_right.force" valueReference="111" description="Tension of muscle L4_right (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="muscle.L4_right.length" valueReference="112" description="Length of muscle L4_right from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="muscle.L4_right.velocity" valueReference="113" description="Lengthening velocity of muscle L4_right (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="muscle.L5_left.force" valueReference="114" description="Tension of muscle L5_left (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="muscle.L5_left.length" valueReference="115" description="Length of muscle L5_left from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="muscle.L5_left.velocity" valueReference="116" description="Lengthening velocity of muscle L5_left (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="muscle.L5_right.force" valueReference="117" description="Tension of muscle L5_right (N, &gt;= 0; Eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="muscle.L5_right.length" valueReference="118" description="Length of muscle L5_right from origin to insertion node (mm)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="muscle.L5_right.velocity" valueReference="119" description="Lengthening velocity of muscle L5_right (mm/s, &gt; 0 lengthening)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="segment.L1_L2.compression" valueReference="120" description="Compression at the lower end of segment L1-L2, along its deformed chord (N, + compressive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="segment.L1_L2.shear" valueReference="121" description="Shear at the lower end of segment L1-L2, normal to its chord (N, + toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="segment.L1_L2.moment" valueReference="122" description="Bending moment at the lower end of segment L1-L2 (N.mm, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="segment.L1_L2.follower_angle" valueReference="123" description="Follower-load angle atan(|shear| / compression) of segment L1-L2 (deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="segment.L2_L3.compression" valueReference="124" description="Compression at the lower end of segment L2-L3, along its deformed chord (N, + compressive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="segment.L2_L3.shear" valueReference="125" description="Shear at the lower end of segment L2-L3, normal to its chord (N, + toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="segment.L2_L3.moment" valueReference="126" description="Bending moment at the lower end of segment L2-L3 (N.mm, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="segment.L2_L3.follower_angle" valueReference="127" description="Follower-load angle atan(|shear| / compression) of segment L2-L3 (deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="segment.L3_L4.compression" valueReference="128" description="Compression at the lower end of segment L3-L4, along its deformed chord (N, + compressive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="segment.L3_L4.shear" valueReference="129" description="Shear at the lower end of segment L3-L4, normal to its chord (N, + toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="segment.L3_L4.moment" valueReference="130" description="Bending moment at the lower end of segment L3-L4 (N.mm, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="segment.L3_L4.follower_angle" valueReference="131" description="Follower-load angle atan(|shear| / compression) of segment L3-L4 (deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="segment.L4_L5.compression" valueReference="132" description="Compression at the lower end of segment L4-L5, along its deformed chord (N, + compressive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="segment.L4_L5.shear" valueReference="133" description="Shear at the lower end of segment L4-L5, normal to its chord (N, + toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="segment.L4_L5.moment" valueReference="134" description="Bending moment at the lower end of segment L4-L5 (N.mm, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="segment.L4_L5.follower_angle" valueReference="135" description="Follower-load angle atan(|shear| / compression) of segment L4-L5 (deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="segment.L5_S1.compression" valueReference="136" description="Compression at the lower end of segment L5-S1, along its deformed chord (N, + compressive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="segment.L5_S1.shear" valueReference="137" description="Shear at the lower end of segment L5-S1, normal to its chord (N, + toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="segment.L5_S1.moment" valueReference="138" description="Bending moment at the lower end of segment L5-S1 (N.mm, + from +X toward +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="segment.L5_S1.follower_angle" valueReference="139" description="Follower-load angle atan(|shear| / compression) of segment L5-S1 (deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="41" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="42" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="43" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="44" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="46" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="47" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="48" dependenciesKind="dependent"/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="49" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="50" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 48" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 49" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 50" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
