<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SmcNdoController" instantiationToken="{fed29f1a-bfea-20d2-0332-778c22725c0d}" description="Sliding-mode attitude controller with a nonlinear disturbance observer on the nominal inertia: the Case 2 baseline of Yang et al., Drones 2023, 7, 107" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SmcNdoController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <ScheduledExecution modelIdentifier="SmcNdoController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Rate" quantity="Frequency" unit="1/s"/>
    <Float64Type name="Frequency" quantity="Frequency" unit="Hz"/>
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
    <Clock name="sample_clock" valueReference="1000001" causality="input" variability="discrete" intervalVariability="fixed" priority="0" description="The controller's sample clock: one update per activation. Fixed periodic; its interval is the parameter sample_time (fmi3GetIntervalDecimal), shift 0."/>
    <Float64 name="roll" valueReference="0" description="Measured Euler angle γ1 (roll)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="pitch" valueReference="1" description="Measured Euler angle γ2 (pitch)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="yaw" valueReference="2" description="Measured Euler angle γ3 (yaw)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="p" valueReference="3" description="Measured body rate ω1 (p)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="q" valueReference="4" description="Measured body rate ω2 (q)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="r" valueReference="5" description="Measured body rate ω3 (r)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="roll_ref" valueReference="6" description="Commanded roll γc1" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="pitch_ref" valueReference="7" description="Commanded pitch γc2" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="yaw_ref" valueReference="8" description="Commanded yaw γc3" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="roll_ref_rate" valueReference="9" description="Time derivative γ̇c1 of the commanded roll (0 for steps)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="pitch_ref_rate" valueReference="10" description="Time derivative γ̇c2 of the commanded pitch (0 for steps)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="yaw_ref_rate" valueReference="11" description="Time derivative γ̇c3 of the commanded yaw (0 for steps)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="Mx" valueReference="12" description="Commanded body moment τ1 = J*(-f0 + ω̇r - K s - k_sw tanh(s/φ) - δ̂)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="My" valueReference="13" description="Commanded body moment τ2 = J*(-f0 + ω̇r - K s - k_sw tanh(s/φ) - δ̂)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="Mz" valueReference="14" description="Commanded body moment τ3 = J*(-f0 + ω̇r - K s - k_sw tanh(s/φ) - δ̂)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="dist_est_x" valueReference="15" description="Observer disturbance estimate J*δ̂ component 1" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="dist_est_y" valueReference="16" description="Observer disturbance estimate J*δ̂ component 2" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="dist_est_z" valueReference="17" description="Observer disturbance estimate J*δ̂ component 3" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="sliding_x" valueReference="18" description="Sliding variable s1 = ω1 - ωr1" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="sliding_y" valueReference="19" description="Sliding variable s2 = ω2 - ωr2" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="sliding_z" valueReference="20" description="Sliding variable s3 = ω3 - ωr3" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Int32 name="rejected_updates" valueReference="21" description="State updates refused because a new value was not finite (cumulative)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="surface_slope_x" valueReference="22" description="c_s1, sliding-surface slope on the attitude error. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="surface_slope_y" valueReference="23" description="c_s2, sliding-surface slope on the attitude error. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="surface_slope_z" valueReference="24" description="c_s3, sliding-surface slope on the attitude error. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="reaching_gain_x" valueReference="25" description="K1, linear reaching gain on s. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="reaching_gain_y" valueReference="26" description="K2, linear reaching gain on s. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="reaching_gain_z" valueReference="27" description="K3, linear reaching gain on s. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    <Float64 name="switching_gain_x" valueReference="28" description="k_sw1, switching gain of the boundary-layer term. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularAcceleration" start="0.5" min="0.0" max="1000000.0"/>
    <Float64 name="switching_gain_y" valueReference="29" description="k_sw2, switching gain of the boundary-layer term. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularAcceleration" start="0.5" min="0.0" max="1000000.0"/>
    <Float64 name="switching_gain_z" valueReference="30" description="k_sw3, switching gain of the boundary-layer term. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularAcceleration" start="0.5" min="0.0" max="1000000.0"/>
    <Float64 name="boundary_layer" valueReference="31" description="φ, boundary-layer width of tanh(s/φ). Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.05" min="0.0" max="1000.0"/>
    <Float64 name="observer_gain" valueReference="32" description="L, observer gain (bandwidth) of the disturbance observer. Allowed: [0, 100000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="100.0" min="0.0" max="100000.0"/>
    <Float64 name="inertia_xx" valueReference="33" description="Nominal inertia J* the law and observer use, diagonal entry 1. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.082" min="0.0" max="1000.0"/>
    <Float64 name="inertia_yy" valueReference="34" description="Nominal inertia J* the law and observer use, diagonal entry 2. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0845" min="0.0" max="1000.0"/>
    <Float64 name="inertia_zz" valueReference="35" description="Nominal inertia J* the law and observer use, diagonal entry 3. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.1377" min="0.0" max="1000.0"/>
    <Float64 name="inertia_xy" valueReference="36" description="Nominal inertia J*, product of inertia 1 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="inertia_xz" valueReference="37" description="Nominal inertia J*, product of inertia 2 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="inertia_yz" valueReference="38" description="Nominal inertia J*, product of inertia 3 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="filter_time_constant" valueReference="39" description="Time constant of the command filter that gives ω̇r (same filter as the FTC). Allowed: (0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.02" min="0.0" max="10.0"/>
    <Float64 name="actuator_time_constant" valueReference="40" description="The vehicle&apos;s motor time constant: K and L are held to tan 30°/(τ_m + the input stage&apos;s delay + h/2); 0 = no cap (the paper&apos;s baseline). Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    <Float64 name="gyro_cutoff" valueReference="41" description="Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF 40 Hz); 0 = off (the default: the paper&apos;s baseline has no filter). Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="0.0" min="0.0" max="10000.0"/>
    <Float64 name="notch_frequency" valueReference="42" description="Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4&apos;s default). Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="0.0" min="0.0" max="10000.0"/>
    <Float64 name="notch_bandwidth" valueReference="43" description="Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="20.0" min="0.0" max="10000.0"/>
    <Float64 name="attitude_blend" valueReference="44" description="Input stage: time constant of the complementary filter that blends the attitude estimate with the integrated filtered gyro; 0 = off. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    <Float64 name="sample_time" valueReference="45" description="Controller sample time: a communication step is split into ceil(step/sample_time) updates. Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.001" min="0.0" max="1.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12" dependencies="1000001"/>
    <Output valueReference="13" dependencies="1000001"/>
    <Output valueReference="14" dependencies="1000001"/>
    <Output valueReference="15" dependencies="1000001"/>
    <Output valueReference="16" dependencies="1000001"/>
    <Output valueReference="17" dependencies="1000001"/>
    <Output valueReference="18" dependencies="1000001"/>
    <Output valueReference="19" dependencies="1000001"/>
    <Output valueReference="20" dependencies="1000001"/>
    <Output valueReference="21" dependencies="1000001"/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies=""/>
    <InitialUnknown valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
