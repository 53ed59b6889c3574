<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PidController" instantiationToken="{d6626f0b-5178-db59-82dc-672579ab1dd6}" description="PX4-style cascaded attitude controller: attitude P to a body-rate setpoint with the reference rate fed forward, rate PID with the derivative on the filtered measurement, integrator anti-windup and output limited to the moment limits" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <ScheduledExecution modelIdentifier="PidController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Rate" quantity="Frequency" unit="1/s"/>
    <Float64Type name="RateSquared" quantity="RateSquared" unit="1/s2"/>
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
    <Float64 name="Mx" valueReference="12" description="Commanded body moment τ1 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="My" valueReference="13" description="Commanded body moment τ2 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="Mz" valueReference="14" description="Commanded body moment τ3 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="rate_setpoint_x" valueReference="15" description="Body-rate setpoint ω_sp1 of the attitude loop" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="rate_setpoint_y" valueReference="16" description="Body-rate setpoint ω_sp2 of the attitude loop" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="rate_setpoint_z" valueReference="17" description="Body-rate setpoint ω_sp3 of the attitude loop" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="integrator_x" valueReference="18" description="Rate-loop integrator ι1 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="integrator_y" valueReference="19" description="Rate-loop integrator ι2 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="integrator_z" valueReference="20" description="Rate-loop integrator ι3 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Int32 name="rejected_updates" valueReference="21" description="State updates refused because a new value was not finite (cumulative)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="attitude_gain_x" valueReference="22" description="K_att1, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="attitude_gain_y" valueReference="23" description="K_att2, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="attitude_gain_z" valueReference="24" description="K_att3, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="rate_p_x" valueReference="25" description="K_p1, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    <Float64 name="rate_p_y" valueReference="26" description="K_p2, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    <Float64 name="rate_p_z" valueReference="27" description="K_p3, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    <Float64 name="rate_i_x" valueReference="28" description="K_i1, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact" declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    <Float64 name="rate_i_y" valueReference="29" description="K_i2, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact" declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    <Float64 name="rate_i_z" valueReference="30" description="K_i3, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact" declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    <Float64 name="rate_d_x" valueReference="31" description="K_d1, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact" start="0.1" min="0.0" max="100.0"/>
    <Float64 name="rate_d_y" valueReference="32" description="K_d2, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact" start="0.1" min="0.0" max="100.0"/>
    <Float64 name="rate_d_z" valueReference="33" description="K_d3, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact" start="0.1" min="0.0" max="100.0"/>
    <Float64 name="derivative_cutoff" valueReference="34" description="f_d, cutoff frequency of the low-pass on the measured angular acceleration. Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="30.0" min="0.0" max="100000.0"/>
    <Float64 name="rate_limit_x" valueReference="35" description="ω̄1, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    <Float64 name="rate_limit_y" valueReference="36" description="ω̄2, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    <Float64 name="rate_limit_z" valueReference="37" description="ω̄3, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    <Float64 name="integrator_limit" valueReference="38" description="f_I, the integrator limit as a fraction of the moment limit. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact" start="0.6" min="0.0" max="1.0"/>
    <Float64 name="moment_limit_x" valueReference="39" description="u_max1, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="moment_limit_y" valueReference="40" description="u_max2, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="moment_limit_z" valueReference="41" description="u_max3, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    <Float64 name="inertia_xx" valueReference="42" description="Nominal inertia J* the law uses, diagonal entry 1. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.082" min="0.0" max="1000.0"/>
    <Float64 name="inertia_yy" valueReference="43" description="Nominal inertia J* the law uses, diagonal entry 2. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0845" min="0.0" max="1000.0"/>
    <Float64 name="inertia_zz" valueReference="44" description="Nominal inertia J* the law uses, diagonal entry 3. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.1377" min="0.0" max="1000.0"/>
    <Float64 name="inertia_xy" valueReference="45" description="Nominal inertia J*, product of inertia 1 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="inertia_xz" valueReference="46" description="Nominal inertia J*, product of inertia 2 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="inertia_yz" valueReference="47" description="Nominal inertia J*, product of inertia 3 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    <Float64 name="actuator_time_constant" valueReference="48" description="The vehicle&apos;s motor time constant: K_p is held to tan 30°/(τ_m + the input stage&apos;s delay + h/2), the rate bandwidth ftc airframe check prints (K_att scaled with it, K_i by its square); 0 = no cap. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    <Float64 name="gyro_cutoff" valueReference="49" description="Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF 40 Hz); 0 = off. Below half the sample rate. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="40.0" min="0.0" max="10000.0"/>
    <Float64 name="notch_frequency" valueReference="50" description="Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4&apos;s default). Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="0.0" min="0.0" max="10000.0"/>
    <Float64 name="notch_bandwidth" valueReference="51" description="Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" start="20.0" min="0.0" max="10000.0"/>
    <Float64 name="attitude_blend" valueReference="52" description="Input stage: time constant of the complementary filter that blends the attitude estimate with the integrated filtered gyro; 0 = off. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.02" min="0.0" max="10.0"/>
    <Float64 name="gyro_noise" valueReference="53" description="The gyro&apos;s white noise per sample (1 σ) the gains are sized for: where gyro noise through the input stage would move the command by more than noise_variation limits per second, K_att, K_p and K_d are scaled down together, K_i by the square (docs/paper-map.md, Input stage). Default 0.01, a MEMS gyro at 1 kHz; 0 = no cap. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0.01" min="0.0" max="10.0"/>
    <Float64 name="noise_variation" valueReference="54" description="The command variation Σ|Δτ|/(u·T) the gyro noise may cause per axis (limits per second). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="2.5" min="0.0" max="1000000.0"/>
    <Float64 name="sample_time" valueReference="55" description="Controller sample time: a communication step is split into ceil(step/sample_time) updates. Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.001" min="0.0" max="1.0"/>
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
