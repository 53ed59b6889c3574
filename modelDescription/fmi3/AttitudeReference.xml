<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AttitudeReference" instantiationToken="{76db5e56-39e8-28a8-80c5-3a292cb76bdf}" description="Commanded attitude γc(t) and its rate γ̇c(t); default: the profile of Section 6 of Yang et al., Drones 2023, 7, 107" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AttitudeReference" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <EnumerationType name="SignalKind" description="Shape of one axis of the commanded attitude">
      <Item name="constant" value="1" description="γc = initial"/>
      <Item name="steps" value="2" description="γc = initial, then step_value_k from step_time_k (k = 1..step_count, times increasing)"/>
      <Item name="ramp" value="3" description="γc = initial + ramp_slope·(t - ramp_start) for t ≥ ramp_start"/>
      <Item name="sine" value="4" description="γc = initial + sine_amplitude·sin(sine_frequency·t + sine_phase)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instance life cycle: initialization, termination, reset, FMU state"/>
    <Category name="logCalls" description="Every call with its arguments (verbose)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every message of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="roll_ref" valueReference="0" description="Commanded roll γc1(t)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="pitch_ref" valueReference="1" description="Commanded pitch γc2(t)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="yaw_ref" valueReference="2" description="Commanded yaw γc3(t)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="roll_ref_rate" valueReference="3" description="γ̇c1(t), rate of the commanded roll (0 for steps)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="pitch_ref_rate" valueReference="4" description="γ̇c2(t), rate of the commanded pitch (0 for steps)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="yaw_ref_rate" valueReference="5" description="γ̇c3(t), rate of the commanded yaw (0 for steps)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Enumeration name="roll_kind" valueReference="6" description="Shape of the commanded roll: 1 constant, 2 steps, 3 ramp, 4 sine." causality="parameter" variability="fixed" initial="exact" declaredType="SignalKind" start="2"/>
    <Float64 name="roll_initial" valueReference="7" description="Constant value, initial value (steps, ramp) or offset (sine) of the commanded roll. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Int32 name="roll_step_count" valueReference="8" description="Number of switch points used for the roll steps (kind = steps)." causality="parameter" variability="fixed" initial="exact" start="3" min="0" max="4"/>
    <Float64 name="roll_step_time_1" valueReference="9" description="Time of switch point 1 of the roll steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="1.0" min="0.0" max="1000000000.0"/>
    <Float64 name="roll_step_value_1" valueReference="10" description="Commanded roll from switch point 1 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.087" min="-3.2" max="3.2"/>
    <Float64 name="roll_step_time_2" valueReference="11" description="Time of switch point 2 of the roll steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="8.0" min="0.0" max="1000000000.0"/>
    <Float64 name="roll_step_value_2" valueReference="12" description="Commanded roll from switch point 2 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.02" min="-3.2" max="3.2"/>
    <Float64 name="roll_step_time_3" valueReference="13" description="Time of switch point 3 of the roll steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="20.0" min="0.0" max="1000000000.0"/>
    <Float64 name="roll_step_value_3" valueReference="14" description="Commanded roll from switch point 3 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.05" min="-3.2" max="3.2"/>
    <Float64 name="roll_step_time_4" valueReference="15" description="Time of switch point 4 of the roll steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="roll_step_value_4" valueReference="16" description="Commanded roll from switch point 4 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="roll_ramp_start" valueReference="17" description="Start time of the roll ramp. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="roll_ramp_slope" valueReference="18" description="Slope of the roll ramp. Allowed: [-10, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="-10.0" max="10.0"/>
    <Float64 name="roll_sine_amplitude" valueReference="19" description="Amplitude of the roll sine. Allowed: [0, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="0.0" max="3.2"/>
    <Float64 name="roll_sine_frequency" valueReference="20" description="Angular frequency of the roll sine. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="0.0" max="1000.0"/>
    <Float64 name="roll_sine_phase" valueReference="21" description="Phase of the roll sine. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-1000.0" max="1000.0"/>
    <Enumeration name="pitch_kind" valueReference="22" description="Shape of the commanded pitch: 1 constant, 2 steps, 3 ramp, 4 sine." causality="parameter" variability="fixed" initial="exact" declaredType="SignalKind" start="1"/>
    <Float64 name="pitch_initial" valueReference="23" description="Constant value, initial value (steps, ramp) or offset (sine) of the commanded pitch. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Int32 name="pitch_step_count" valueReference="24" description="Number of switch points used for the pitch steps (kind = steps)." causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="4"/>
    <Float64 name="pitch_step_time_1" valueReference="25" description="Time of switch point 1 of the pitch steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="pitch_step_value_1" valueReference="26" description="Commanded pitch from switch point 1 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="pitch_step_time_2" valueReference="27" description="Time of switch point 2 of the pitch steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="pitch_step_value_2" valueReference="28" description="Commanded pitch from switch point 2 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="pitch_step_time_3" valueReference="29" description="Time of switch point 3 of the pitch steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="pitch_step_value_3" valueReference="30" description="Commanded pitch from switch point 3 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="pitch_step_time_4" valueReference="31" description="Time of switch point 4 of the pitch steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="pitch_step_value_4" valueReference="32" description="Commanded pitch from switch point 4 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="pitch_ramp_start" valueReference="33" description="Start time of the pitch ramp. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="pitch_ramp_slope" valueReference="34" description="Slope of the pitch ramp. Allowed: [-10, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="-10.0" max="10.0"/>
    <Float64 name="pitch_sine_amplitude" valueReference="35" description="Amplitude of the pitch sine. Allowed: [0, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="0.0" max="3.2"/>
    <Float64 name="pitch_sine_frequency" valueReference="36" description="Angular frequency of the pitch sine. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="0.0" max="1000.0"/>
    <Float64 name="pitch_sine_phase" valueReference="37" description="Phase of the pitch sine. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-1000.0" max="1000.0"/>
    <Enumeration name="yaw_kind" valueReference="38" description="Shape of the commanded yaw: 1 constant, 2 steps, 3 ramp, 4 sine." causality="parameter" variability="fixed" initial="exact" declaredType="SignalKind" start="1"/>
    <Float64 name="yaw_initial" valueReference="39" description="Constant value, initial value (steps, ramp) or offset (sine) of the commanded yaw. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.035" min="-3.2" max="3.2"/>
    <Int32 name="yaw_step_count" valueReference="40" description="Number of switch points used for the yaw steps (kind = steps)." causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="4"/>
    <Float64 name="yaw_step_time_1" valueReference="41" description="Time of switch point 1 of the yaw steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="yaw_step_value_1" valueReference="42" description="Commanded yaw from switch point 1 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="yaw_step_time_2" valueReference="43" description="Time of switch point 2 of the yaw steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="yaw_step_value_2" valueReference="44" description="Commanded yaw from switch point 2 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="yaw_step_time_3" valueReference="45" description="Time of switch point 3 of the yaw steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="yaw_step_value_3" valueReference="46" description="Commanded yaw from switch point 3 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="yaw_step_time_4" valueReference="47" description="Time of switch point 4 of the yaw steps (times must increase). Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="yaw_step_value_4" valueReference="48" description="Commanded yaw from switch point 4 on. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-3.2" max="3.2"/>
    <Float64 name="yaw_ramp_start" valueReference="49" description="Start time of the yaw ramp. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    <Float64 name="yaw_ramp_slope" valueReference="50" description="Slope of the yaw ramp. Allowed: [-10, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="-10.0" max="10.0"/>
    <Float64 name="yaw_sine_amplitude" valueReference="51" description="Amplitude of the yaw sine. Allowed: [0, 3.2]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="0.0" max="3.2"/>
    <Float64 name="yaw_sine_frequency" valueReference="52" description="Angular frequency of the yaw sine. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.0" min="0.0" max="1000.0"/>
    <Float64 name="yaw_sine_phase" valueReference="53" description="Phase of the yaw sine. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0.0" min="-1000.0" max="1000.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="1" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="2" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53"/>
    <InitialUnknown valueReference="3" dependencies="6 17 18 19 20 21"/>
    <InitialUnknown valueReference="4" dependencies="22 33 34 35 36 37"/>
    <InitialUnknown valueReference="5" dependencies="38 49 50 51 52 53"/>
  </ModelStructure>
</fmiModelDescription>
