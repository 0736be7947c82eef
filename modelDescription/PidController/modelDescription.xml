<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PidController" guid="{955aaf78-5bdc-5d32-8f7d-ac60d9cfa312}" description="One PID loop per lumbar level driving the left or the right muscle (never both), a conventional alternative to the NeuroFuzzyController on the same ports" author="spine-cosim" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/(mm.s)">
      <BaseUnit m="-1" s="-1" factor="1000.0"/>
    </Unit>
    <Unit name="1/mm">
      <BaseUnit m="-1" factor="1000.0"/>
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
    <Unit name="s/mm">
      <BaseUnit m="-1" s="1" factor="1000.0"/>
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
    <ScalarVariable name="pid.L1.kp" valueReference="5" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm" min="0.0" max="10000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="pid.L2.kp" valueReference="6" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="pid.L3.kp" valueReference="7" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="pid.L4.kp" valueReference="8" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="pid.L5.kp" valueReference="9" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="pid.L1.ki" valueReference="10" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="pid.L2.ki" valueReference="11" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="pid.L3.ki" valueReference="12" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="pid.L4.ki" valueReference="13" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="pid.L5.ki" valueReference="14" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="pid.L1.kd" valueReference="15" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pid.L2.kd" valueReference="16" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pid.L3.kd" valueReference="17" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pid.L4.kd" valueReference="18" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="pid.L5.kd" valueReference="19" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="controller.L1_left.initial_activation" valueReference="20" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="controller.L1_right.initial_activation" valueReference="21" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="controller.L2_left.initial_activation" valueReference="22" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="controller.L2_right.initial_activation" valueReference="23" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="controller.L3_left.initial_activation" valueReference="24" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="controller.L3_right.initial_activation" valueReference="25" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="controller.L4_left.initial_activation" valueReference="26" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="controller.L4_right.initial_activation" valueReference="27" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="controller.L5_left.initial_activation" valueReference="28" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="controller.L5_right.initial_activation" valueReference="29" description="pre-activation: the activation the muscle starts at, by the integrator&apos;s initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki &gt; 0 there); fixed, default 0 (zero integrals) [0, 1] 1" causality="parameter" variability="fixed" initial="exact">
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
    <ScalarVariable name="controller.L1.command" valueReference="50" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L1 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="controller.L1.error_integral" valueReference="51" description="error integral int(e) dt of level L1 (frozen while saturated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="controller.L2.command" valueReference="52" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L2 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="controller.L2.error_integral" valueReference="53" description="error integral int(e) dt of level L2 (frozen while saturated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="controller.L3.command" valueReference="54" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L3 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="controller.L3.error_integral" valueReference="55" description="error integral int(e) dt of level L3 (frozen while saturated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="controller.L4.command" valueReference="56" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L4 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="controller.L4.error_integral" valueReference="57" description="error integral int(e) dt of level L4 (frozen while saturated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="controller.L5.command" valueReference="58" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L5 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="controller.L5.error_integral" valueReference="59" description="error integral int(e) dt of level L5 (frozen while saturated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm.s"/>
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
      <Unknown index="53" dependencies="32 37" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="33 38" dependenciesKind="dependent dependent"/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="34 39" dependenciesKind="dependent dependent"/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="35 40" dependenciesKind="dependent dependent"/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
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
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
