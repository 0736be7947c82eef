<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PidController" instantiationToken="{e8ac95b5-338d-5402-b19b-b08105f43b02}" description="One PID loop per lumbar level driving the left or the right muscle (never both), a conventional alternative to the NeuroFuzzyController on the same ports" author="spine-cosim" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <ModelVariables>
    <Float64 name="time" valueReference="50" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="target.L1.z" valueReference="0" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact" unit="mm" min="-100.0" max="100.0" start="10.0"/>
    <Float64 name="target.L2.z" valueReference="1" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact" unit="mm" min="-100.0" max="100.0" start="6.2"/>
    <Float64 name="target.L3.z" valueReference="2" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact" unit="mm" min="-100.0" max="100.0" start="3.0"/>
    <Float64 name="target.L4.z" valueReference="3" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact" unit="mm" min="-100.0" max="100.0" start="1.7"/>
    <Float64 name="target.L5.z" valueReference="4" description="target lateral coordinate Z of the node (decided: Table 2, the paper&apos;s target posture) [-100, 100] mm" causality="parameter" variability="tunable" initial="exact" unit="mm" min="-100.0" max="100.0" start="0.4"/>
    <Float64 name="pid.L1.kp" valueReference="5" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact" unit="1/mm" min="0.0" max="10000.0" start="0.5"/>
    <Float64 name="pid.L2.kp" valueReference="6" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact" unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    <Float64 name="pid.L3.kp" valueReference="7" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact" unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    <Float64 name="pid.L4.kp" valueReference="8" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact" unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    <Float64 name="pid.L5.kp" valueReference="9" description="proportional gain Kp of the level&apos;s PID loop, activation per mm of error [0, 10000] 1/mm" causality="parameter" variability="tunable" initial="exact" unit="1/mm" min="0.0" max="10000.0" start="0.1"/>
    <Float64 name="pid.L1.ki" valueReference="10" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact" unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pid.L2.ki" valueReference="11" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact" unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pid.L3.ki" valueReference="12" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact" unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pid.L4.ki" valueReference="13" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact" unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pid.L5.ki" valueReference="14" description="integral gain Ki of the level&apos;s PID loop, activation per mm.s of error integral [0, 10000] 1/(mm.s)" causality="parameter" variability="tunable" initial="exact" unit="1/(mm.s)" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pid.L1.kd" valueReference="15" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact" unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    <Float64 name="pid.L2.kd" valueReference="16" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact" unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    <Float64 name="pid.L3.kd" valueReference="17" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact" unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    <Float64 name="pid.L4.kd" valueReference="18" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact" unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    <Float64 name="pid.L5.kd" valueReference="19" description="derivative gain Kd of the level&apos;s PID loop, activation per mm/s of error rate [0, 10000] s/mm" causality="parameter" variability="tunable" initial="exact" unit="s/mm" min="0.0" max="10000.0" start="0.001"/>
    <Float64 name="node.L1.z" valueReference="20" description="lateral coordinate Z of node L1 (+ = right), from the plant" causality="input" variability="continuous" unit="mm" start="10.0"/>
    <Float64 name="node.L2.z" valueReference="21" description="lateral coordinate Z of node L2 (+ = right), from the plant" causality="input" variability="continuous" unit="mm" start="6.2"/>
    <Float64 name="node.L3.z" valueReference="22" description="lateral coordinate Z of node L3 (+ = right), from the plant" causality="input" variability="continuous" unit="mm" start="3.0"/>
    <Float64 name="node.L4.z" valueReference="23" description="lateral coordinate Z of node L4 (+ = right), from the plant" causality="input" variability="continuous" unit="mm" start="1.7"/>
    <Float64 name="node.L5.z" valueReference="24" description="lateral coordinate Z of node L5 (+ = right), from the plant" causality="input" variability="continuous" unit="mm" start="0.4"/>
    <Float64 name="node.L1.z_dot" valueReference="25" description="lateral velocity dZ/dt of node L1, from the plant" causality="input" variability="continuous" unit="mm/s" start="0.0"/>
    <Float64 name="node.L2.z_dot" valueReference="26" description="lateral velocity dZ/dt of node L2, from the plant" causality="input" variability="continuous" unit="mm/s" start="0.0"/>
    <Float64 name="node.L3.z_dot" valueReference="27" description="lateral velocity dZ/dt of node L3, from the plant" causality="input" variability="continuous" unit="mm/s" start="0.0"/>
    <Float64 name="node.L4.z_dot" valueReference="28" description="lateral velocity dZ/dt of node L4, from the plant" causality="input" variability="continuous" unit="mm/s" start="0.0"/>
    <Float64 name="node.L5.z_dot" valueReference="29" description="lateral velocity dZ/dt of node L5, from the plant" causality="input" variability="continuous" unit="mm/s" start="0.0"/>
    <Float64 name="muscle.L1_left.activation" valueReference="30" description="activation of muscle L1_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L1_right.activation" valueReference="31" description="activation of muscle L1_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L2_left.activation" valueReference="32" description="activation of muscle L2_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L2_right.activation" valueReference="33" description="activation of muscle L2_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L3_left.activation" valueReference="34" description="activation of muscle L3_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L3_right.activation" valueReference="35" description="activation of muscle L3_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L4_left.activation" valueReference="36" description="activation of muscle L4_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L4_right.activation" valueReference="37" description="activation of muscle L4_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L5_left.activation" valueReference="38" description="activation of muscle L5_left in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="muscle.L5_right.activation" valueReference="39" description="activation of muscle L5_right in [0, 1], to the plant" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L1.command" valueReference="40" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L1 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L1.error_integral" valueReference="41" description="error integral int(e) dt of level L1 (frozen while saturated)" causality="output" variability="continuous" initial="calculated" unit="mm.s"/>
    <Float64 name="controller.L2.command" valueReference="42" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L2 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L2.error_integral" valueReference="43" description="error integral int(e) dt of level L2 (frozen while saturated)" causality="output" variability="continuous" initial="calculated" unit="mm.s"/>
    <Float64 name="controller.L3.command" valueReference="44" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L3 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L3.error_integral" valueReference="45" description="error integral int(e) dt of level L3 (frozen while saturated)" causality="output" variability="continuous" initial="calculated" unit="mm.s"/>
    <Float64 name="controller.L4.command" valueReference="46" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L4 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L4.error_integral" valueReference="47" description="error integral int(e) dt of level L4 (frozen while saturated)" causality="output" variability="continuous" initial="calculated" unit="mm.s"/>
    <Float64 name="controller.L5.command" valueReference="48" description="unclipped command u = Kp e + Ki int(e) + Kd de/dt of level L5 (&gt; 0: right muscle, &lt; 0: left)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="controller.L5.error_integral" valueReference="49" description="error integral int(e) dt of level L5 (frozen while saturated)" causality="output" variability="continuous" initial="calculated" unit="mm.s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="20 25" dependenciesKind="dependent dependent"/>
    <Output valueReference="31" dependencies="20 25" dependenciesKind="dependent dependent"/>
    <Output valueReference="32" dependencies="21 26" dependenciesKind="dependent dependent"/>
    <Output valueReference="33" dependencies="21 26" dependenciesKind="dependent dependent"/>
    <Output valueReference="34" dependencies="22 27" dependenciesKind="dependent dependent"/>
    <Output valueReference="35" dependencies="22 27" dependenciesKind="dependent dependent"/>
    <Output valueReference="36" dependencies="23 28" dependenciesKind="dependent dependent"/>
    <Output valueReference="37" dependencies="23 28" dependenciesKind="dependent dependent"/>
    <Output valueReference="38" dependencies="24 29" dependenciesKind="dependent dependent"/>
    <Output valueReference="39" dependencies="24 29" dependenciesKind="dependent dependent"/>
    <Output valueReference="40" dependencies="20 25" dependenciesKind="dependent dependent"/>
    <Output valueReference="41" dependencies="" dependenciesKind=""/>
    <Output valueReference="42" dependencies="21 26" dependenciesKind="dependent dependent"/>
    <Output valueReference="43" dependencies="" dependenciesKind=""/>
    <Output valueReference="44" dependencies="22 27" dependenciesKind="dependent dependent"/>
    <Output valueReference="45" dependencies="" dependenciesKind=""/>
    <Output valueReference="46" dependencies="23 28" dependenciesKind="dependent dependent"/>
    <Output valueReference="47" dependencies="" dependenciesKind=""/>
    <Output valueReference="48" dependencies="24 29" dependenciesKind="dependent dependent"/>
    <Output valueReference="49" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 22 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 22 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 22 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 23 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
  <Annotations>
    <Annotation type="fmi-export">
      <StepSizeLimits maxCommunicationStepSize="1000000.0"/>
    </Annotation>
  </Annotations>
</fmiModelDescription>
