<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="trivial" guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}" description="The benchmarks' trivial FMU: x' = 1 - x by one explicit Euler step per fmi2DoStep" generationTool="vehicle benches" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="trivial" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true"/>
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="The state" causality="output" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
