<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NeuroFuzzyController" guid="{fa326d8f-d0fb-5aa9-8ae8-d7e16abf0a0f}" description="Ten SISO fuzzy neuro-controllers with emotional-learning critics (Sharifzadeh-Kermani et al. 2020, Eqs. 5-10), one per trunk muscle, driving the lumbar spine&apos;s lateral posture to its targets" author="spine-cosim" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="NeuroFuzzyController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/mm2">
      <BaseUnit m="-2" factor="1000000.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="mm">
      <BaseUnit m="1" factor="0.001"/>
    </Unit>
    <Unit name="mm.s">
      <BaseUnit m="1" s="1" factor="0.001"/>
    </Unit>
    <Unit name="mm/s">
      <BaseUnit m="1" s="-1" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
      <StepSizeLimits maxCommunicationStepSize="1000000.0"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="target.L1.z" valueReference="0" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="-100.0" max="100.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="target.L2.z" valueReference="1" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="-100.0" max="100.0" start="6.2"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="target.L3.z" valueReference="2" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="-100.0" max="100.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="target.L4.z" valueReference="3" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="-100.0" max="100.0" start="1.7"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="target.L5.z" valueReference="4" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="-100.0" max="100.0" start="0.4"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="controller.h1" valueReference="5" description="h1, weight of e in the critic r_e = h1 e + h2 de/dt + h3 int(e) (paper: 2) [0, 1000] 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="controller.h2" valueReference="6" description="h2, weight of de/dt in the critic r_e (paper: 2) [0, 1000] s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="controller.h3" valueReference="7" description="h3, weight of int(e) in the critic r_e (paper: 2) [0, 1000] 1/s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="controller.k_e.L1" valueReference="8" description="k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5) [0, 10000] 1/mm2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm2" min="0.0" max="10000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="controller.k_e.L2" valueReference="9" description="k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5) [0, 10000] 1/mm2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm2" min="0.0" max="10000.0" start="7.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="controller.k_e.L3" valueReference="10" description="k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5) [0, 10000] 1/mm2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm2" min="0.0" max="10000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="controller.k_e.L4" valueReference="11" description="k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5) [0, 10000] 1/mm2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm2" min="0.0" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="controller.k_e.L5" valueReference="12" description="k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5) [0, 10000] 1/mm2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm2" min="0.0" max="10000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="controller.k_alpha" valueReference="13" description="k_alpha, weight of the activation cost E_alpha = k_alpha alpha^2 / 2 of Eq. 5 (paper: 0.2) [0, 1000] 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="controller.eta" valueReference="14" description="eta, learning rate of the weight rule dw/dt = -eta dE/dw, Eq. 7/10 in continuous time (decided) [0, 1000000] 1/s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="controller.error_scale" valueReference="15" description="e_s, the error e maps to the network input clip(e / e_s, -1, 1) (decided) [0.000001, 1000] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="1e-6" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="controller.error_rate_scale" valueReference="16" description="de/dt scale: the error rate maps to the network input clip(de/dt / scale, -1, 1) (decided) [0.000001, 1000000] mm/s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm/s" min="1e-6" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="controller.critic_error_limit" valueReference="17" description="e_c, the critic r_e = h1 e + h2 de/dt + h3 int(e) and its integral see e clipped to +-e_c and de/dt clipped to +-error_rate_scale, so one sample with a large error (e.g. connectors starting at 0.0) cannot make a large weight step (decided 0.5: above the closed-loop transients, no co-activation after a zero-input first step) [0.000001, 1000] mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="mm" min="1e-6" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="controller.membership_count" valueReference="18" description="n, Gaussian membership functions per network input, centres evenly on [-1, 1]; n x n rules (decided 2: centres -1 and +1, four rules that all fire at the target) [2, 15] 1" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="15" start="2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="controller.membership_width" valueReference="19" description="sigma, standard deviation of the Gaussian membership functions on the normalised inputs (decided 0.2 with n = 2: every rule fires at the target, so weights learned in the transient unlearn there) [0.01, 10] 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.01" max="10.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="controller.L1_left.initial_activation" valueReference="20" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="controller.L1_right.initial_activation" valueReference="21" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="controller.L2_left.initial_activation" valueReference="22" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="controller.L2_right.initial_activation" valueReference="23" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="controller.L3_left.initial_activation" valueReference="24" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="controller.L3_right.initial_activation" valueReference="25" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="controller.L4_left.initial_activation" valueReference="26" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="controller.L4_right.initial_activation" valueReference="27" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="controller.L5_left.initial_activation" valueReference="28" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="controller.L5_right.initial_activation" valueReference="29" description="pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="node.L1.z" valueReference="30" description="lateral coordinate Z of node L1 (+ = right), from the plant" causality="input" variability="continuous">
      <Real unit="mm" start="10.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="node.L2.z" valueReference="31" description="lateral coordinate Z of node L2 (+ = right), from the plant" causality="input" variability="continuous">
      <Real unit="mm" start="6.2"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="node.L3.z" valueReference="32" description="lateral coordinate Z of node L3 (+ = right), from the plant" causality="input" variability="continuous">
      <Real unit="mm" start="3.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="node.L4.z" valueReference="33" description="lateral coordinate Z of node L4 (+ = right), from the plant" causality="input" variability="continuous">
      <Real unit="mm" start="1.7"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="node.L5.z" valueReference="34" description="lateral coordinate Z of node L5 (+ = right), from the plant" causality="input" variability="continuous">
      <Real unit="mm" start="0.4"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="node.L1.z_dot" valueReference="35" description="lateral velocity dZ/dt of node L1, from the plant" causality="input" variability="continuous">
      <Real unit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="node.L2.z_dot" valueReference="36" description="lateral velocity dZ/dt of node L2, from the plant" causality="input" variability="continuous">
      <Real unit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="node.L3.z_dot" valueReference="37" description="lateral velocity dZ/dt of node L3, from the plant" causality="input" variability="continuous">
      <Real unit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="node.L4.z_dot" valueReference="38" description="lateral velocity dZ/dt of node L4, from the plant" causality="input" variability="continuous">
      <Real unit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="node.L5.z_dot" valueReference="39" description="lateral velocity dZ/dt of node L5, from the plant" causality="input" variability="continuous">
      <Real unit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="muscle.L1_left.activation" valueReference="40" description="activation of muscle L1_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="muscle.L1_right.activation" valueReference="41" description="activation of muscle L1_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="muscle.L2_left.activation" valueReference="42" description="activation of muscle L2_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="muscle.L2_right.activation" valueReference="43" description="activation of muscle L2_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="muscle.L3_left.activation" valueReference="44" description="activation of muscle L3_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="muscle.L3_right.activation" valueReference="45" description="activation of muscle L3_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="muscle.L4_left.activation" valueReference="46" description="activation of muscle L4_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="muscle.L4_right.activation" valueReference="47" description="activation of muscle L4_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="muscle.L5_left.activation" valueReference="48" description="activation of muscle L5_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="muscle.L5_right.activation" valueReference="49" description="activation of muscle L5_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="controller.L1_left.r_e" valueReference="50" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L1_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="controller.L1_left.error_integral" valueReference="51" description="error integral int(e) dt of muscle L1_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="controller.L1_left.cost" valueReference="52" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L1_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="controller.L1_right.r_e" valueReference="53" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L1_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="controller.L1_right.error_integral" valueReference="54" description="error integral int(e) dt of muscle L1_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="controller.L1_right.cost" valueReference="55" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L1_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="controller.L2_left.r_e" valueReference="56" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L2_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="controller.L2_left.error_integral" valueReference="57" description="error integral int(e) dt of muscle L2_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="controller.L2_left.cost" valueReference="58" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L2_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="controller.L2_right.r_e" valueReference="59" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L2_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="controller.L2_right.error_integral" valueReference="60" description="error integral int(e) dt of muscle L2_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="controller.L2_right.cost" valueReference="61" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L2_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="controller.L3_left.r_e" valueReference="62" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L3_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="controller.L3_left.error_integral" valueReference="63" description="error integral int(e) dt of muscle L3_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="controller.L3_left.cost" valueReference="64" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L3_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="controller.L3_right.r_e" valueReference="65" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L3_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="controller.L3_right.error_integral" valueReference="66" description="error integral int(e) dt of muscle L3_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="controller.L3_right.cost" valueReference="67" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L3_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="controller.L4_left.r_e" valueReference="68" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L4_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="controller.L4_left.error_integral" valueReference="69" description="error integral int(e) dt of muscle L4_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="controller.L4_left.cost" valueReference="70" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L4_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="controller.L4_right.r_e" valueReference="71" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L4_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="controller.L4_right.error_integral" valueReference="72" description="error integral int(e) dt of muscle L4_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="controller.L4_right.cost" valueReference="73" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L4_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="controller.L5_left.r_e" valueReference="74" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L5_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="controller.L5_left.error_integral" valueReference="75" description="error integral int(e) dt of muscle L5_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="controller.L5_left.cost" valueReference="76" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L5_left&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="controller.L5_right.r_e" valueReference="77" description="critic r_e = h1 e + h2 de/dt + h3 int(e) of muscle L5_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="controller.L5_right.error_integral" valueReference="78" description="error integral int(e) dt of muscle L5_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="controller.L5_right.cost" valueReference="79" description="cost E = k_e r_e^2 / 2 + k_alpha alpha^2 / 2 (Eq. 5) of muscle L5_right&apos;s controller" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="41" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="42" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="43" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="47" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="48" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="49" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="50" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="51" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="31 36" dependenciesKind="dependent dependent"/>
      <Unknown index="57" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="60" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="63" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="66" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="69" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="72" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="75" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="78" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="35 40" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
