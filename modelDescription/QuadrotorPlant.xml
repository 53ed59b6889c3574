<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorPlant" guid="{8ca14e38-b088-a42e-9914-ae9eb0fc50a1}" description="Quadrotor attitude dynamics with CoM-offset inertia uncertainty, eccentric moment, actuator faults, saturation and disturbances, Yang et al., Drones 2023, 7, 107, eqs. (1)-(9)" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="QuadrotorPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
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
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="ThrustCoefficient">
      <Real quantity="ThrustCoefficient" unit="N.s2/rad2"/>
    </SimpleType>
    <SimpleType name="TorqueCoefficient">
      <Real quantity="TorqueCoefficient" unit="N.m.s2/rad2"/>
    </SimpleType>
    <SimpleType name="EccentricModel" description="Model of the eccentric moment Λ of eq. (7)">
      <Enumeration>
        <Item name="as_printed" value="1" description="Eq. (7) as printed: Λ = v^× ρ̄ (applied moment × CoM offset)"/>
        <Item name="thrust" value="2" description="Physical reading: hover thrust m·g acting at the geometric centre, Λ = ρ̄ × [0, 0, m g]"/>
        <Item name="none" value="3" description="No eccentric moment (ablation)"/>
      </Enumeration>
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
    <ScalarVariable name="Mx" valueReference="0" description="Commanded body moment τ1 (held over the step), eq. (8)" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="My" valueReference="1" description="Commanded body moment τ2 (held over the step), eq. (8)" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="Mz" valueReference="2" description="Commanded body moment τ3 (held over the step), eq. (8)" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="thrust" valueReference="3" description="Collective thrust T (held over the step), rotor-level mode only. Until set: hover m·g of the current mass (the start value is m·g for the default mass)." causality="input" variability="continuous">
      <Real declaredType="Force" start="42.560860999999996"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="roll" valueReference="4" description="Measured Euler angle γ1 (roll), eq. (1): the attitude estimate the sensor model reports (noise, lag, delay, quantisation; the true angle with the sensors off). Named as the controllers&apos; input, so connect-by-name wires the measurement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="pitch" valueReference="5" description="Measured Euler angle γ2 (pitch), eq. (1): the attitude estimate the sensor model reports (noise, lag, delay, quantisation; the true angle with the sensors off). Named as the controllers&apos; input, so connect-by-name wires the measurement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="yaw" valueReference="6" description="Measured Euler angle γ3 (yaw), eq. (1): the attitude estimate the sensor model reports (noise, lag, delay, quantisation; the true angle with the sensors off). Named as the controllers&apos; input, so connect-by-name wires the measurement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="p" valueReference="7" description="Measured body rate ω1 (p), eq. (3): the gyro the sensor model reports (noise, bias, delay, quantisation; the true rate with the sensors off)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="q" valueReference="8" description="Measured body rate ω2 (q), eq. (3): the gyro the sensor model reports (noise, bias, delay, quantisation; the true rate with the sensors off)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="r" valueReference="9" description="Measured body rate ω3 (r), eq. (3): the gyro the sensor model reports (noise, bias, delay, quantisation; the true rate with the sensors off)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Mx_applied" valueReference="10" description="Applied moment v1 = l1·sat(τ1) + ū1 during the last step, eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="My_applied" valueReference="11" description="Applied moment v2 = l2·sat(τ2) + ū2 during the last step, eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Mz_applied" valueReference="12" description="Applied moment v3 = l3·sat(τ3) + ū3 during the last step, eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="eccentric_x" valueReference="13" description="Eccentric moment Λ1 during the last step, eq. (7)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="eccentric_y" valueReference="14" description="Eccentric moment Λ2 during the last step, eq. (7)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="eccentric_z" valueReference="15" description="Eccentric moment Λ3 during the last step, eq. (7)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="disturbance_x" valueReference="16" description="External disturbance d1 at the end of the step, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="disturbance_y" valueReference="17" description="External disturbance d2 at the end of the step, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="disturbance_z" valueReference="18" description="External disturbance d3 at the end of the step, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="J_xx" valueReference="19" description="Effective inertia (J* + ΔJ)[1,1] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="J_yy" valueReference="20" description="Effective inertia (J* + ΔJ)[2,2] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="J_zz" valueReference="21" description="Effective inertia (J* + ΔJ)[3,3] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="J_xy" valueReference="22" description="Effective inertia (J* + ΔJ)[1,2] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="J_xz" valueReference="23" description="Effective inertia (J* + ΔJ)[1,3] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="J_yz" valueReference="24" description="Effective inertia (J* + ΔJ)[2,3] in force, eqs. (3), (5)-(6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MomentOfInertia"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="saturated_x" valueReference="25" description="|τ1| exceeded its limit u_max,1 in the last step, eq. (9)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="saturated_y" valueReference="26" description="|τ2| exceeded its limit u_max,2 in the last step, eq. (9)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="saturated_z" valueReference="27" description="|τ3| exceeded its limit u_max,3 in the last step, eq. (9)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="rotor_speed_1" valueReference="28" description="Rotor 1 speed at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rotor_speed_2" valueReference="29" description="Rotor 2 speed at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="rotor_speed_3" valueReference="30" description="Rotor 3 speed at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="rotor_speed_4" valueReference="31" description="Rotor 4 speed at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="rotor_thrust_1" valueReference="32" description="Rotor 1 thrust e·k_f·ϖ² at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="rotor_thrust_2" valueReference="33" description="Rotor 2 thrust e·k_f·ϖ² at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="rotor_thrust_3" valueReference="34" description="Rotor 3 thrust e·k_f·ϖ² at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="rotor_thrust_4" valueReference="35" description="Rotor 4 thrust e·k_f·ϖ² at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="rotor_clipped_1" valueReference="36" description="Rotor 1 speed command was clipped to its limits in the last step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="rotor_clipped_2" valueReference="37" description="Rotor 2 speed command was clipped to its limits in the last step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="rotor_clipped_3" valueReference="38" description="Rotor 3 speed command was clipped to its limits in the last step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="rotor_clipped_4" valueReference="39" description="Rotor 4 speed command was clipped to its limits in the last step" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="thrust_applied" valueReference="40" description="Collective thrust ΣTᵢ of the rotors at the end of the step (rotor-level mode; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="kinematics_guard" valueReference="41" description="The θ = ±90° guard of eq. (2) is active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="inertia_xx" valueReference="42" description="Nominal inertia J*, diagonal entry 1 (eq. 3). Default: Lee et al. multirotor. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.082" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="inertia_yy" valueReference="43" description="Nominal inertia J*, diagonal entry 2 (eq. 3). Default: Lee et al. multirotor. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0845" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="inertia_zz" valueReference="44" description="Nominal inertia J*, diagonal entry 3 (eq. 3). Default: Lee et al. multirotor. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.1377" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="inertia_xy" valueReference="45" description="Nominal inertia J*, product of inertia 1 (matrix entries J12, J13, J23). J* must be positive definite. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="inertia_xz" valueReference="46" description="Nominal inertia J*, product of inertia 2 (matrix entries J12, J13, J23). J* must be positive definite. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="inertia_yz" valueReference="47" description="Nominal inertia J*, product of inertia 3 (matrix entries J12, J13, J23). J* must be positive definite. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="mass" valueReference="48" description="m, vehicle mass, used by ΔJ of eq. (6) and the thrust reading of eq. (7). Ours: 4.34 (Lee et al.; the paper gives no value). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" start="4.34" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="com_offset_x" valueReference="49" description="CoM offset ρ̄ component 1 (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" start="-0.04" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="com_offset_y" valueReference="50" description="CoM offset ρ̄ component 2 (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="com_offset_z" valueReference="51" description="CoM offset ρ̄ component 3 (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="com_offset_time" valueReference="52" description="When the CoM offset appears. Paper: 10 s. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="10.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="effectiveness_x" valueReference="53" description="Remaining effectiveness l1 ∈ [0, 1] after fault_time (F of eq. 8). Paper: 0.8, 0.83, 0.8. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="effectiveness_y" valueReference="54" description="Remaining effectiveness l2 ∈ [0, 1] after fault_time (F of eq. 8). Paper: 0.8, 0.83, 0.8. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.83" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="effectiveness_z" valueReference="55" description="Remaining effectiveness l3 ∈ [0, 1] after fault_time (F of eq. 8). Paper: 0.8, 0.83, 0.8. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="fault_time" valueReference="56" description="Onset of the loss-of-effectiveness fault. Paper: 5 s. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="5.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="stuck_moment_x" valueReference="57" description="Stuck/bias moment ū1 of eq. (8), active from stuck_time. Allowed: [-10000, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="stuck_moment_y" valueReference="58" description="Stuck/bias moment ū2 of eq. (8), active from stuck_time. Allowed: [-10000, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="stuck_moment_z" valueReference="59" description="Stuck/bias moment ū3 of eq. (8), active from stuck_time. Allowed: [-10000, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="stuck_time" valueReference="60" description="Onset of the stuck fault. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="moment_limit_x" valueReference="61" description="Saturation limit u_max,1 of eq. (9). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="moment_limit_y" valueReference="62" description="Saturation limit u_max,2 of eq. (9). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="moment_limit_z" valueReference="63" description="Saturation limit u_max,3 of eq. (9). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="disturbance_amplitude_x" valueReference="64" description="Disturbance amplitude A1 of d1 = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="2.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="disturbance_amplitude_y" valueReference="65" description="Disturbance amplitude A2 of d2 = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="5.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="disturbance_amplitude_z" valueReference="66" description="Disturbance amplitude A3 of d3 = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="5.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="disturbance_frequency_x" valueReference="67" description="Disturbance angular frequency ω1. Paper: 3, 4, 4. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="3.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="disturbance_frequency_y" valueReference="68" description="Disturbance angular frequency ω2. Paper: 3, 4, 4. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="4.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="disturbance_frequency_z" valueReference="69" description="Disturbance angular frequency ω3. Paper: 3, 4, 4. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="4.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="disturbance_phase_x" valueReference="70" description="Disturbance phase φ1. Paper: 0.2, -0.2, 0.2. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.2" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="disturbance_phase_y" valueReference="71" description="Disturbance phase φ2. Paper: 0.2, -0.2, 0.2. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="-0.2" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="disturbance_phase_z" valueReference="72" description="Disturbance phase φ3. Paper: 0.2, -0.2, 0.2. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.2" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="disturbance_scale" valueReference="73" description="s, one scale factor on all three disturbance amplitudes (1 = the paper&apos;s). Allowed: [0, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="eccentric_model" valueReference="74" description="Model of the eccentric moment Λ, eq. (7): 1 = as printed, 2 = thrust, 3 = none." causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="EccentricModel" start="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="initial_roll" valueReference="75" description="Initial Euler angle γ1(0). Paper: 0.017, 0.026, 0.017. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.017" min="-3.2" max="3.2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="initial_pitch" valueReference="76" description="Initial Euler angle γ2(0). Paper: 0.017, 0.026, 0.017. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.026" min="-3.2" max="3.2"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="initial_yaw" valueReference="77" description="Initial Euler angle γ3(0). Paper: 0.017, 0.026, 0.017. Allowed: [-3.2, 3.2]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.017" min="-3.2" max="3.2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="initial_p" valueReference="78" description="Initial body rate ω1(0). Allowed: [-100, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="initial_q" valueReference="79" description="Initial body rate ω2(0). Allowed: [-100, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="initial_r" valueReference="80" description="Initial body rate ω3(0). Allowed: [-100, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="substeps" valueReference="81" description="RK4 substeps per communication step." causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="1000"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="rotor_level" valueReference="82" description="Actuators: false = the paper&apos;s per-axis loss of effectiveness and saturation, eqs. (8)-(9); true = an X quadrotor&apos;s four rotors (allocation, speed limits, motor lag, per-rotor faults), which ignores effectiveness_*, fault_time, stuck_moment_*, stuck_time and moment_limit_*." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="arm_length" valueReference="83" description="Rotor-level: distance l from the body centre to each rotor axis. Default: the lee airframe (Lee et al. d = 0.315 m). Allowed: (0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" start="0.315" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="arm_angle" valueReference="84" description="Rotor-level: angle α of the front arms from the body x axis (π/4 = symmetric X); lever arms lx = l cos α, ly = l sin α. Allowed: (0, 1.5707963267948966)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.7853981633974483" min="0.0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="thrust_coefficient" valueReference="85" description="Rotor-level: k_f, rotor thrust T = k_f ϖ². Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="ThrustCoefficient" start="2.1280430499999997e-5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="drag_coefficient" valueReference="86" description="Rotor-level: k_m, rotor drag torque Q = k_m ϖ². Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TorqueCoefficient" start="1.70328565722e-8" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="rotor_speed_min" valueReference="87" description="Rotor-level: lower limit of every rotor speed. Allowed: [0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="rotor_speed_max" valueReference="88" description="Rotor-level: upper limit of every rotor speed; above rotor_speed_min. Allowed: (0, 100000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="1000.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="motor_time_constant" valueReference="89" description="Rotor-level: τ_m of the first-order motor lag dϖ/dt = (ϖ_c − ϖ)/τ_m; 0 = no lag. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.05" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="rotor_effectiveness_1" valueReference="90" description="Rotor-level: remaining effectiveness of rotor 1 (thrust and torque) from its fault time. Rotors: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="rotor_effectiveness_2" valueReference="91" description="Rotor-level: remaining effectiveness of rotor 2 (thrust and torque) from its fault time. Rotors: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="rotor_effectiveness_3" valueReference="92" description="Rotor-level: remaining effectiveness of rotor 3 (thrust and torque) from its fault time. Rotors: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="rotor_effectiveness_4" valueReference="93" description="Rotor-level: remaining effectiveness of rotor 4 (thrust and torque) from its fault time. Rotors: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="rotor_fault_time_1" valueReference="94" description="Rotor-level: onset of rotor 1&apos;s loss of effectiveness. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="rotor_fault_time_2" valueReference="95" description="Rotor-level: onset of rotor 2&apos;s loss of effectiveness. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="rotor_fault_time_3" valueReference="96" description="Rotor-level: onset of rotor 3&apos;s loss of effectiveness. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="rotor_fault_time_4" valueReference="97" description="Rotor-level: onset of rotor 4&apos;s loss of effectiveness. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="stuck_rotor" valueReference="98" description="Rotor-level: rotor (1-4) that keeps its speed from stuck_rotor_time; 0 = none." causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="4"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="stuck_rotor_time" valueReference="99" description="Rotor-level: onset of the stuck rotor. Allowed: [0, 1000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="gyro_noise" valueReference="100" description="Sensors: gyro white noise per plant step, 1 σ; 0 = off. A MEMS gyro at 1 kHz: about 0.002-0.015 (PX4 EKF2_GYR_NOISE 0.015). Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="gyro_bias_walk" valueReference="101" description="Sensors: gyro bias random walk in rad/s per √s; 0 = off (PX4 EKF2_GYR_B_NOISE 0.001). Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="gyro_bias_x" valueReference="102" description="Sensors: gyro bias 1 at start. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="gyro_bias_y" valueReference="103" description="Sensors: gyro bias 2 at start. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="gyro_bias_z" valueReference="104" description="Sensors: gyro bias 3 at start. Allowed: [-1, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="attitude_noise" valueReference="105" description="Sensors: attitude-estimate white noise per plant step, 1 σ; 0 = off. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="estimator_lag" valueReference="106" description="Sensors: first-order lag of the attitude estimate; 0 = none. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="sensor_delay" valueReference="107" description="Sensors: plant steps of delay on the measured attitude and rates." causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="32"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="gyro_quantum" valueReference="108" description="Sensors: gyro resolution (one LSB; ICM-20602 at ±2000 °/s: 1.06e-3); 0 = none. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="attitude_quantum" valueReference="109" description="Sensors: attitude-estimate resolution; 0 = none. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="sensor_seed" valueReference="110" description="Sensors: seed of the noise generator (a run is bit-reproducible)." causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="Mx_allocated" valueReference="111" description="The roll moment the allocator realised from the command over the last step, before faults and motor lag: sat(τ1) of eq. (9); rotor-level, that of the clipped rotor commands. Connect to FtcController&apos;s input of the same name." causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="My_allocated" valueReference="112" description="The pitch moment the allocator realised from the command over the last step, before faults and motor lag: sat(τ2) of eq. (9); rotor-level, that of the clipped rotor commands. Connect to FtcController&apos;s input of the same name." causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="Mz_allocated" valueReference="113" description="The yaw moment the allocator realised from the command over the last step, before faults and motor lag: sat(τ3) of eq. (9); rotor-level, that of the clipped rotor commands. Connect to FtcController&apos;s input of the same name." causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="roll_true" valueReference="114" description="True Euler angle γ1 at the end of the step, eq. (1), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="pitch_true" valueReference="115" description="True Euler angle γ2 at the end of the step, eq. (1), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="yaw_true" valueReference="116" description="True Euler angle γ3 at the end of the step, eq. (1), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="p_true" valueReference="117" description="True body rate ω1 at the end of the step, eq. (3), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="q_true" valueReference="118" description="True body rate ω2 at the end of the step, eq. (3), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="r_true" valueReference="119" description="True body rate ω3 at the end of the step, eq. (3), before the sensors" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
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
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="76 106 110 111"/>
      <Unknown index="6" dependencies="77 106 110 111"/>
      <Unknown index="7" dependencies="78 106 110 111"/>
      <Unknown index="8" dependencies="79 101 103 104 105 109 111"/>
      <Unknown index="9" dependencies="80 101 103 104 105 109 111"/>
      <Unknown index="10" dependencies="81 101 103 104 105 109 111"/>
      <Unknown index="11" dependencies="49 58 61 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="12" dependencies="49 59 61 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="13" dependencies="49 60 61 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="65 68 71 74"/>
      <Unknown index="18" dependencies="66 69 72 74"/>
      <Unknown index="19" dependencies="67 70 73 74"/>
      <Unknown index="20" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="21" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="22" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="23" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="24" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="25" dependencies="43 44 45 46 47 48 49 50 51 52 53"/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="30" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="31" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="32" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="33" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="34" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="35" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="36" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="42" dependencies="76 77 78"/>
      <Unknown index="112" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="113" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="114" dependencies="49 83 84 85 86 87 88 89 91 92 93 94 95 96 97 98 99"/>
      <Unknown index="115" dependencies="76"/>
      <Unknown index="116" dependencies="77"/>
      <Unknown index="117" dependencies="78"/>
      <Unknown index="118" dependencies="79"/>
      <Unknown index="119" dependencies="80"/>
      <Unknown index="120" dependencies="81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
