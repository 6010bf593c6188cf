<?xml version="1.0" encoding="UTF-8"?>
<!-- A contract-only PD controller written in C (pd_controller.c), for the tests: it declares
     the README's controller contract without the optional osc_amplitude and *_ref. -->
<fmiModelDescription fmiVersion="2.0" modelName="PDController" guid="{7d3c1f0e-3a52-4c8e-9b1e-5a0c2d9e8f41}"
    description="Cascaded PD holding the initial pose (test controller)" generationTool="hand-written C"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PDController" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="x1" valueReference="0" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="z1" valueReference="1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="theta1" valueReference="2" causality="input" variability="continuous"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="theta12" valueReference="3" causality="input" variability="continuous"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="theta1m" valueReference="4" causality="input" variability="continuous"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="x1_dot" valueReference="5" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="z1_dot" valueReference="6" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="theta1_dot" valueReference="7" causality="input" variability="continuous"><Real unit="rad/s" start="0.0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="theta12_dot" valueReference="8" causality="input" variability="continuous"><Real unit="rad/s" start="0.0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="theta1m_dot" valueReference="9" causality="input" variability="continuous"><Real unit="rad/s" start="0.0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="u_t" valueReference="10" causality="output" variability="continuous"><Real unit="N"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="u_r" valueReference="11" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="tau" valueReference="12" causality="output" variability="continuous"><Real unit="N.m"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="x1_d" valueReference="13" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="z1_d" valueReference="14" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="theta12_d" valueReference="15" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="g" valueReference="20" causality="parameter" variability="tunable" initial="exact"><Real unit="m/s2" start="9.81"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="m1" valueReference="21" causality="parameter" variability="tunable" initial="exact"><Real unit="kg" start="1.0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="mm" valueReference="22" causality="parameter" variability="tunable" initial="exact"><Real unit="kg" start="0.2"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="m2" valueReference="23" causality="parameter" variability="tunable" initial="exact"><Real unit="kg" start="0.3"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="J1" valueReference="24" causality="parameter" variability="tunable" initial="exact"><Real unit="kg.m2" start="0.028"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="J2" valueReference="25" causality="parameter" variability="tunable" initial="exact"><Real unit="kg.m2" start="0.004"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="Jm" valueReference="26" causality="parameter" variability="tunable" initial="exact"><Real unit="kg.m2" start="0.4100625"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="d2x" valueReference="27" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="d2z" valueReference="28" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.2"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="dex" valueReference="29" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="dez" valueReference="30" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.2"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="dGx" valueReference="31" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.01"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="dGz" valueReference="32" causality="parameter" variability="tunable" initial="exact"><Real unit="m" start="0.05"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="ke" valueReference="33" causality="parameter" variability="tunable" initial="exact"><Real unit="N.m/rad" start="8.0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="t_g" valueReference="34" causality="parameter" variability="tunable" initial="exact"><Real unit="s" start="2.67"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="m_o" valueReference="35" causality="parameter" variability="tunable" initial="exact"><Real unit="kg" start="0.5"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="osc_period" valueReference="36" causality="parameter" variability="tunable" initial="exact"><Real unit="s" start="0.255"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="elastic_joint" valueReference="0" causality="parameter" variability="tunable" initial="exact"><Boolean start="false"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="known_object_mass" valueReference="1" causality="parameter" variability="tunable" initial="exact"><Boolean start="false"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="trajectory" valueReference="0" causality="parameter" variability="tunable" initial="exact"><Integer start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
