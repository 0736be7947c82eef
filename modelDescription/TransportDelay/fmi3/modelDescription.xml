<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TransportDelay" instantiationToken="{c541ebdc-73ca-5929-8695-34edc462d874}" description="Ten real signals delayed by a fixed time: y[k](t) = u[k](t - delay), the initial output held until one delay after the start" author="spine-cosim" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TransportDelay" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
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
  <ModelVariables>
    <Float64 name="time" valueReference="31" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="delay" valueReference="0" description="Transport delay d (s, &gt; 0, &lt;= 10): y[k](t) = u[k](t - d), u held over each communication step; exact for d a multiple of the step" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.01"/>
    <Float64 name="y_start[1]" valueReference="1" description="Initial output of channel 1: y[1] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[2]" valueReference="2" description="Initial output of channel 2: y[2] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[3]" valueReference="3" description="Initial output of channel 3: y[3] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[4]" valueReference="4" description="Initial output of channel 4: y[4] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[5]" valueReference="5" description="Initial output of channel 5: y[5] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[6]" valueReference="6" description="Initial output of channel 6: y[6] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[7]" valueReference="7" description="Initial output of channel 7: y[7] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[8]" valueReference="8" description="Initial output of channel 8: y[8] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[9]" valueReference="9" description="Initial output of channel 9: y[9] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="y_start[10]" valueReference="10" description="Initial output of channel 10: y[10] until one delay after the start time" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="u[1]" valueReference="11" description="Input of channel 1, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[2]" valueReference="12" description="Input of channel 2, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[3]" valueReference="13" description="Input of channel 3, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[4]" valueReference="14" description="Input of channel 4, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[5]" valueReference="15" description="Input of channel 5, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[6]" valueReference="16" description="Input of channel 6, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[7]" valueReference="17" description="Input of channel 7, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[8]" valueReference="18" description="Input of channel 8, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[9]" valueReference="19" description="Input of channel 9, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[10]" valueReference="20" description="Input of channel 10, held over each communication step" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="y[1]" valueReference="21" description="Output of channel 1: u[1] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[2]" valueReference="22" description="Output of channel 2: u[2] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[3]" valueReference="23" description="Output of channel 3: u[3] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[4]" valueReference="24" description="Output of channel 4: u[4] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[5]" valueReference="25" description="Output of channel 5: u[5] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[6]" valueReference="26" description="Output of channel 6: u[6] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[7]" valueReference="27" description="Output of channel 7: u[7] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[8]" valueReference="28" description="Output of channel 8: u[8] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[9]" valueReference="29" description="Output of channel 9: u[9] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[10]" valueReference="30" description="Output of channel 10: u[10] one delay earlier" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21" dependencies="" dependenciesKind=""/>
    <Output valueReference="22" dependencies="" dependenciesKind=""/>
    <Output valueReference="23" dependencies="" dependenciesKind=""/>
    <Output valueReference="24" dependencies="" dependenciesKind=""/>
    <Output valueReference="25" dependencies="" dependenciesKind=""/>
    <Output valueReference="26" dependencies="" dependenciesKind=""/>
    <Output valueReference="27" dependencies="" dependenciesKind=""/>
    <Output valueReference="28" dependencies="" dependenciesKind=""/>
    <Output valueReference="29" dependencies="" dependenciesKind=""/>
    <Output valueReference="30" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="21" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
  <Annotations>
    <Annotation type="fmi-export">
      <StepSizeLimits maxCommunicationStepSize="10.0"/>
    </Annotation>
  </Annotations>
</fmiModelDescription>
