<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PidController" guid="{458c9c69-cf4f-9d07-ddbc-9eceafd2a7c8}" description="PX4-style cascaded attitude controller: attitude P to a body-rate setpoint with the reference rate fed forward, rate PID with the derivative on the filtered measurement, integrator anti-windup and output limited to the moment limits" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Rate">
      <Real quantity="Frequency" unit="1/s"/>
    </SimpleType>
    <SimpleType name="RateSquared">
      <Real quantity="RateSquared" unit="1/s2"/>
    </SimpleType>
    <SimpleType name="Frequency">
      <Real quantity="Frequency" unit="Hz"/>
    </SimpleType>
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
    <!-- index 1 -->
    <ScalarVariable name="roll" valueReference="0" description="Measured Euler angle γ1 (roll)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="pitch" valueReference="1" description="Measured Euler angle γ2 (pitch)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="yaw" valueReference="2" description="Measured Euler angle γ3 (yaw)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="p" valueReference="3" description="Measured body rate ω1 (p)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q" valueReference="4" description="Measured body rate ω2 (q)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="r" valueReference="5" description="Measured body rate ω3 (r)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="roll_ref" valueReference="6" description="Commanded roll γc1" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="pitch_ref" valueReference="7" description="Commanded pitch γc2" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="yaw_ref" valueReference="8" description="Commanded yaw γc3" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="roll_ref_rate" valueReference="9" description="Time derivative γ̇c1 of the commanded roll (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="pitch_ref_rate" valueReference="10" description="Time derivative γ̇c2 of the commanded pitch (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="yaw_ref_rate" valueReference="11" description="Time derivative γ̇c3 of the commanded yaw (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Mx" valueReference="12" description="Commanded body moment τ1 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="My" valueReference="13" description="Commanded body moment τ2 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="Mz" valueReference="14" description="Commanded body moment τ3 = sat(J*(K_p e_ω - K_d α̂) + ι)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rate_setpoint_x" valueReference="15" description="Body-rate setpoint ω_sp1 of the attitude loop" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="rate_setpoint_y" valueReference="16" description="Body-rate setpoint ω_sp2 of the attitude loop" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rate_setpoint_z" valueReference="17" description="Body-rate setpoint ω_sp3 of the attitude loop" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="integrator_x" valueReference="18" description="Rate-loop integrator ι1 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="integrator_y" valueReference="19" description="Rate-loop integrator ι2 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="integrator_z" valueReference="20" description="Rate-loop integrator ι3 (anti-windup, clamped)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="rejected_updates" valueReference="21" description="State updates refused because a new value was not finite (cumulative)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="attitude_gain_x" valueReference="22" description="K_att1, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="attitude_gain_y" valueReference="23" description="K_att2, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="attitude_gain_z" valueReference="24" description="K_att3, attitude P gain (attitude-loop bandwidth). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rate_p_x" valueReference="25" description="K_p1, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rate_p_y" valueReference="26" description="K_p2, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="rate_p_z" valueReference="27" description="K_p3, rate P gain (rate-loop bandwidth). Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="40.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="rate_i_x" valueReference="28" description="K_i1, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rate_i_y" valueReference="29" description="K_i2, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="rate_i_z" valueReference="30" description="K_i3, rate I gain. Allowed: [0, 10000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RateSquared" start="400.0" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="rate_d_x" valueReference="31" description="K_d1, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="rate_d_y" valueReference="32" description="K_d2, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="rate_d_z" valueReference="33" description="K_d3, rate D gain on the filtered measured angular acceleration. Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="derivative_cutoff" valueReference="34" description="f_d, cutoff frequency of the low-pass on the measured angular acceleration. Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="30.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="rate_limit_x" valueReference="35" description="ω̄1, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="rate_limit_y" valueReference="36" description="ω̄2, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="rate_limit_z" valueReference="37" description="ω̄3, limit of the body-rate setpoint. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="3.839724354387525" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="integrator_limit" valueReference="38" description="f_I, the integrator limit as a fraction of the moment limit. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="moment_limit_x" valueReference="39" description="u_max1, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="moment_limit_y" valueReference="40" description="u_max2, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="moment_limit_z" valueReference="41" description="u_max3, output limit (the airframe&apos;s moment authority about hover). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="inertia_xx" valueReference="42" description="Nominal inertia J* the law uses, diagonal entry 1. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.082" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="inertia_yy" valueReference="43" description="Nominal inertia J* the law uses, diagonal entry 2. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0845" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="inertia_zz" valueReference="44" description="Nominal inertia J* the law uses, diagonal entry 3. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.1377" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="inertia_xy" valueReference="45" description="Nominal inertia J*, product of inertia 1 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="inertia_xz" valueReference="46" description="Nominal inertia J*, product of inertia 2 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="inertia_yz" valueReference="47" description="Nominal inertia J*, product of inertia 3 (J12, J13, J23). Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="actuator_time_constant" valueReference="48" description="The vehicle&apos;s motor time constant: K_p is held to tan 30°/(τ_m + the input stage&apos;s delay + h/2), the rate bandwidth ftc airframe check prints (K_att scaled with it, K_i by its square); 0 = no cap. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="gyro_cutoff" valueReference="49" description="Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF 40 Hz); 0 = off. Below half the sample rate. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="40.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="notch_frequency" valueReference="50" description="Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4&apos;s default). Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="notch_bandwidth" valueReference="51" description="Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="20.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="attitude_blend" valueReference="52" description="Input stage: time constant of the complementary filter that blends the attitude estimate with the integrated filtered gyro; 0 = off. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="gyro_noise" valueReference="53" description="The gyro&apos;s white noise per sample (1 σ) the gains are sized for: where gyro noise through the input stage would move the command by more than noise_variation limits per second, K_att, K_p and K_d are scaled down together, K_i by the square (docs/paper-map.md, Input stage). Default 0.01, a MEMS gyro at 1 kHz; 0 = no cap. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.01" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="noise_variation" valueReference="54" description="The command variation Σ|Δτ|/(u·T) the gyro noise may cause per axis (limits per second). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="2.5" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="sample_time" valueReference="55" description="Controller sample time: a communication step is split into ceil(step/sample_time) updates. Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.001" min="0.0" max="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
