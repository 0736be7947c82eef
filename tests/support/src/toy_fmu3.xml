<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Toy3" instantiationToken="{toy3-token}" generationTool="test-support">
  <CoSimulation modelIdentifier="{id}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" mightReturnEarlyFromDoStep="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="u" valueReference="0" causality="input" start="0"{u}/>
    <Float64 name="y" valueReference="1" causality="output" initial="calculated"{y}/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="tunable" start="1"/>
    <Float64 name="c" valueReference="3" causality="parameter" variability="tunable" start="0"/>
    <Float64 name="fail_at" valueReference="4" causality="parameter" variability="fixed" start="1e300"/>
    <Int32 name="fail_status" valueReference="5" causality="parameter" variability="fixed" start="2"/>
    <Int32 name="steps" valueReference="6" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="enabled" valueReference="7" causality="input" variability="discrete" start="true"/>
    <String name="label" valueReference="8" causality="parameter" variability="fixed"><Start value="toy"/></String>
    <Float64 name="return_early_at" valueReference="9" causality="parameter" variability="fixed" start="1e300"/>
    <Float64 name="terminate_at" valueReference="10" causality="parameter" variability="fixed" start="1e300"/>
    <Float64 name="time" valueReference="11" causality="independent"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="0 7"/>
    <Output valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies="0 7"/>
    <InitialUnknown valueReference="6" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
