<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FtcController" guid="{6e31cb5b-636b-d560-15fa-215bf8547273}" description="Adaptive fault-tolerant quadrotor attitude controller (critic-actor RBF networks, Nussbaum gains, adaptive bound), Yang et al., Drones 2023, 7, 107, eqs. (17)-(43)" author="quad-ftc contributors" version="0.1.0" copyright="quad-ftc contributors" license="MIT OR Apache-2.0" generationTool="quad-ftc fmu-glue 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FtcController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Frequency">
      <Real quantity="Frequency" unit="Hz"/>
    </SimpleType>
    <SimpleType name="PenaltyMode" description="Direction of the penalty term of eq. (28)">
      <Enumeration>
        <Item name="as_printed" value="1" description="As printed: -lΓ Γ̂ (pᵀκ̂c) on every axis"/>
        <Item name="signed" value="2" description="Ours: -lΓ sign(z1i) Γ̂i (pᵀκ̂c), back toward the inside"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Law" description="Which control law">
      <Enumeration>
        <Item name="paper" value="1" description="The paper&apos;s law, eqs. (17)-(43), as printed"/>
        <Item name="hardened" value="2" description="The paper&apos;s structure with the engineering repairs (docs/paper-map.md)"/>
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
    <ScalarVariable name="roll" valueReference="0" description="Measured Euler angle γ1 (roll), eq. (1)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="pitch" valueReference="1" description="Measured Euler angle γ2 (pitch), eq. (1)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="yaw" valueReference="2" description="Measured Euler angle γ3 (yaw), eq. (1)" causality="input" variability="continuous">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="p" valueReference="3" description="Measured body rate ω1 (p), eq. (1)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q" valueReference="4" description="Measured body rate ω2 (q), eq. (1)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="r" valueReference="5" description="Measured body rate ω3 (r), eq. (1)" causality="input" variability="continuous">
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
    <ScalarVariable name="roll_ref_rate" valueReference="9" description="Time derivative of the commanded roll, γ̇c1 (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="pitch_ref_rate" valueReference="10" description="Time derivative of the commanded pitch, γ̇c2 (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="yaw_ref_rate" valueReference="11" description="Time derivative of the commanded yaw, γ̇c3 (0 for steps)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Mx" valueReference="12" description="Commanded body moment τ1, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="My" valueReference="13" description="Commanded body moment τ2, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="Mz" valueReference="14" description="Commanded body moment τ3, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="chi_x" valueReference="15" description="Nussbaum state χ1, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="chi_y" valueReference="16" description="Nussbaum state χ2, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="chi_z" valueReference="17" description="Nussbaum state χ3, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="N_x" valueReference="18" description="Nussbaum gain N(χ1), eq. (15)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="N_y" valueReference="19" description="Nussbaum gain N(χ2), eq. (15)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="N_z" valueReference="20" description="Nussbaum gain N(χ3), eq. (15)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="h_hat" valueReference="21" description="Adaptive bound ĥ, eq. (41)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="gamma_hat_x" valueReference="22" description="Critic output Γ̂1 = Ŵcᵀ Hc, eq. (22)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="gamma_hat_y" valueReference="23" description="Critic output Γ̂2 = Ŵcᵀ Hc, eq. (22)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="gamma_hat_z" valueReference="24" description="Critic output Γ̂3 = Ŵcᵀ Hc, eq. (22)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="kappa_hat_x" valueReference="25" description="κ̂c1, estimated interval cost, eq. (25)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="kappa_hat_y" valueReference="26" description="κ̂c2, estimated interval cost, eq. (25)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="kappa_hat_z" valueReference="27" description="κ̂c3, estimated interval cost, eq. (25)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="constraint_measure" valueReference="28" description="z1ᵀz1 with z1 = γ/kb; the constraint set is z1i² ≤ c_κi, eq. (18)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="violation_x" valueReference="29" description="κ(z11) of eq. (18): true while z11² &gt; c_κ1 (state constraint violated)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="violation_y" valueReference="30" description="κ(z12) of eq. (18): true while z12² &gt; c_κ2 (state constraint violated)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="violation_z" valueReference="31" description="κ(z13) of eq. (18): true while z13² &gt; c_κ3 (state constraint violated)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="penalty_norm" valueReference="32" description="‖lΓ Γ̂ (pᵀκ̂c)‖, the penalty term of eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="rejected_updates" valueReference="33" description="Adaptive-state updates refused because a new value was not finite (cumulative)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="k1_x" valueReference="34" description="k1 (diagonal entry 1), attitude gain of the virtual control, eq. (28). Paper: 1.23. Paper law only (hardened: hardened_attitude_gain). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="k1_y" valueReference="35" description="k1 (diagonal entry 2), attitude gain of the virtual control, eq. (28). Paper: 1.23. Paper law only (hardened: hardened_attitude_gain). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="k1_z" valueReference="36" description="k1 (diagonal entry 3), attitude gain of the virtual control, eq. (28). Paper: 1.23. Paper law only (hardened: hardened_attitude_gain). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="ka" valueReference="37" description="k_a, rate-error gain in ω_a, eq. (41). Paper: 1.23. Paper law only (hardened: hardened_rate_gain). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="1.23" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="kn" valueReference="38" description="k_N, Nussbaum adaptation gain, eq. (41). Paper: 0.8. Paper law only (hardened: hardened_adaptation_gain). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="eta" valueReference="39" description="η, adaptation rate of ĥ, eq. (41). Paper: 0.5. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="h_leakage" valueReference="40" description="l_ĥ, leakage of ĥ, eq. (41). Paper silent; ours. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="k_vartheta" valueReference="41" description="k_ϑ in ϑ = k_ϑ/(1 + ‖𝔖‖∞), eq. (41). Paper silent; ours. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ell_gamma" valueReference="42" description="lΓ, penalty gain, eq. (28). Paper: 0.15. Paper law only (hardened: hardened_penalty_gain). Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.15" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="c_kappa_x" valueReference="43" description="c_κ1, reward threshold on z11², eq. (18). Paper: 0.23. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.23" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="c_kappa_y" valueReference="44" description="c_κ2, reward threshold on z12², eq. (18). Paper: 0.23. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.23" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="c_kappa_z" valueReference="45" description="c_κ3, reward threshold on z13², eq. (18). Paper: 0.23. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.23" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="kb_x" valueReference="46" description="k_b1 in z11 = γ1/k_b1; the boundary is |γ1| &lt; k_b1·√c_κ1. Paper silent; ours. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.25" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="kb_y" valueReference="47" description="k_b2 in z12 = γ2/k_b2; the boundary is |γ2| &lt; k_b2·√c_κ2. Paper silent; ours. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.25" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="kb_z" valueReference="48" description="k_b3 in z13 = γ3/k_b3; the boundary is |γ3| &lt; k_b3·√c_κ3. Paper silent; ours. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" start="0.25" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="discount" valueReference="49" description="λ, discount factor, eq. (17). Paper: 0.97. Paper law only (hardened: hardened_discount). Allowed: (0, 1)." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.97" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="interval" valueReference="50" description="T, integral reinforcement interval, eq. (17); T/sample_time must lie in [1, 1024]. Paper silent; ours. Allowed: (0, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="critic_rate" valueReference="51" description="Λc, critic learning rate, eq. (25). Paper: 0.75. Paper law only (hardened: hardened_critic_rate). Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.75" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="critic_leakage" valueReference="52" description="lc, critic leakage, eq. (25). Paper silent; ours. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="eta_kappa" valueReference="53" description="η_κ, rate of κ̂c, eq. (25). Paper: 0.75. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.75" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="kappa_leakage" valueReference="54" description="l_κ, rate at which κ̂c tracks the measured interval cost, eq. (25). Paper silent; ours. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="actor_rate" valueReference="55" description="Λa, actor learning rate, eq. (43). Paper: 0.82. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.82" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="actor_leakage" valueReference="56" description="Actor leakage, written k_a in eq. (43). Paper: 1.23. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.23" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="critic_rbf_centre_1" valueReference="57" description="Centre c1 of node 1 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="critic_rbf_width_1" valueReference="58" description="Width b1 of node 1 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="critic_rbf_centre_2" valueReference="59" description="Centre c2 of node 2 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="critic_rbf_width_2" valueReference="60" description="Width b2 of node 2 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="critic_rbf_centre_3" valueReference="61" description="Centre c3 of node 3 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="critic_rbf_width_3" valueReference="62" description="Width b3 of node 3 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="critic_rbf_centre_4" valueReference="63" description="Centre c4 of node 4 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="critic_rbf_width_4" valueReference="64" description="Width b4 of node 4 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="critic_rbf_centre_5" valueReference="65" description="Centre c5 of node 5 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="critic_rbf_width_5" valueReference="66" description="Width b5 of node 5 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="critic_rbf_centre_6" valueReference="67" description="Centre c6 of node 6 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="critic_rbf_width_6" valueReference="68" description="Width b6 of node 6 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="critic_rbf_centre_7" valueReference="69" description="Centre c7 of node 7 of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="critic_rbf_width_7" valueReference="70" description="Width b7 of node 7 of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only (hardened: hardened_critic_width). Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="actor_rbf_centre_1" valueReference="71" description="Centre c1 of node 1 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="actor_rbf_width_1" valueReference="72" description="Width b1 of node 1 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="actor_rbf_centre_2" valueReference="73" description="Centre c2 of node 2 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="actor_rbf_width_2" valueReference="74" description="Width b2 of node 2 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="actor_rbf_centre_3" valueReference="75" description="Centre c3 of node 3 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="actor_rbf_width_3" valueReference="76" description="Width b3 of node 3 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="actor_rbf_centre_4" valueReference="77" description="Centre c4 of node 4 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="actor_rbf_width_4" valueReference="78" description="Width b4 of node 4 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="actor_rbf_centre_5" valueReference="79" description="Centre c5 of node 5 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="actor_rbf_width_5" valueReference="80" description="Width b5 of node 5 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="actor_rbf_centre_6" valueReference="81" description="Centre c6 of node 6 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="actor_rbf_width_6" valueReference="82" description="Width b6 of node 6 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="actor_rbf_centre_7" valueReference="83" description="Centre c7 of node 7 of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5. Allowed: [-1000, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="actor_rbf_width_7" valueReference="84" description="Width b7 of node 7 of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="filter_time_constant" valueReference="85" description="τf, time constant of the command filter that gives ω̇c. Ours. Allowed: (0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="chi_max" valueReference="86" description="χ_max, projection bound that keeps χ and N(χ) finite. Ours. Allowed: (0, 30]." causality="parameter" variability="fixed" initial="exact">
      <Real start="7.853981633974483" min="0.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="chi_initial_x" valueReference="87" description="χ1(0); Lemma 1 requires 0. Must lie in [-chi_max, chi_max]. Allowed: [-30, 30]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="-30.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="chi_initial_y" valueReference="88" description="χ2(0); Lemma 1 requires 0. Must lie in [-chi_max, chi_max]. Allowed: [-30, 30]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="-30.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="chi_initial_z" valueReference="89" description="χ3(0); Lemma 1 requires 0. Must lie in [-chi_max, chi_max]. Allowed: [-30, 30]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="-30.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="h_initial" valueReference="90" description="ĥ(0). Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="sample_time" valueReference="91" description="Controller sample time h. A communication step is split into n = ceil(step/h) updates of step/n; the critic delay line holds T/(step/n) samples. Allowed: (0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.001" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="constraint_enabled" valueReference="92" description="State-constraint mechanism (critic and penalty) on. false = Case 2&apos;s unconstrained control group." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="penalty" valueReference="93" description="Direction of the penalty term of eq. (28): 1 = as printed, 2 = signed (ours)." causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PenaltyMode" start="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="law" valueReference="94" description="Control law: 1 = paper (eqs. (17)-(43) as printed), 2 = hardened (the paper&apos;s structure with the repairs of docs/paper-map.md). The hardened law brings its own gains (the hardened_* parameters; k1, ka, kn, ell_gamma, discount, critic_rate, the critic widths and penalty are read by the paper law only): set only the vehicle&apos;s moment_limit (required, the authority about hover), nominal_inertia and actuator_time_constant. Under hardened, validate refuses nominal_inertia = 0 (unset) and actuator_time_constant = 0 unless ideal_actuators = true says the motors have no lag." causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Law" start="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="moment_limit_x" valueReference="95" description="Limit on the commanded moment 1: the output never exceeds it (both laws). Allowed: (0, 1000000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="1000000000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="moment_limit_y" valueReference="96" description="Limit on the commanded moment 2: the output never exceeds it (both laws). Allowed: (0, 1000000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="1000000000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="moment_limit_z" valueReference="97" description="Limit on the commanded moment 3: the output never exceeds it (both laws). Allowed: (0, 1000000000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" start="1000000000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="nominal_inertia_x" valueReference="98" description="Nominal inertia J₀ entry 1, from which the hardened law scales its gains. 0 = unset (the default): law = hardened refuses it. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="nominal_inertia_y" valueReference="99" description="Nominal inertia J₀ entry 2, from which the hardened law scales its gains. 0 = unset (the default): law = hardened refuses it. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="nominal_inertia_z" valueReference="100" description="Nominal inertia J₀ entry 3, from which the hardened law scales its gains. 0 = unset (the default): law = hardened refuses it. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="hardened_anti_windup" valueReference="101" description="Hardened repair: χ, Ŵa and ĥ held while the command is at its limit." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="hardened_nussbaum_start" valueReference="102" description="Hardened repair: χ(0) = χ₀ with N(χ₀) = hardened_nominal_gain." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="hardened_nussbaum_lobe" valueReference="103" description="Hardened repair: χ kept on the first lobe of N, where N &gt; 0 and rises with χ." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="hardened_chi_dead_zone" valueReference="104" description="Hardened repair: χ and ĥ frozen while |z₃| is inside the dead zone." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="hardened_critic_projection" valueReference="105" description="Hardened repair: Γ̂ ≥ 0 by projection of the critic weights." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="hardened_critic_scaling" valueReference="106" description="Hardened repair: penalty signed and scaled to the constraint boundary." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="hardened_gain_scaling" valueReference="107" description="Hardened repair: τ = J₀ N(χ) ω_a, gains as bandwidths, χ̇ scaled by J₀/u_max." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="hardened_nominal_gain" valueReference="108" description="Hardened law: the Nussbaum gain at start, N(χ₀). Allowed: (0, 150]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="150.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="hardened_max_gain" valueReference="109" description="Hardened law: N at the top of the lobe; not below hardened_nominal_gain. Allowed: (0, 150]." causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" min="0.0" max="150.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="hardened_dead_zone" valueReference="110" description="Hardened law: dead zone on |z₃ᵢ| for the χ and ĥ laws. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.3" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="ablation_no_gamma_in_actor" valueReference="111" description="Ablation: Γ̂ left out of the actor&apos;s error term of (42)-(43)." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="ablation_no_actor" valueReference="112" description="Ablation: no actor (f̂ = 0, Ŵa held at 0)." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="ablation_no_adaptive_bound" valueReference="113" description="Ablation: ĥ held at ĥ(0) and the tanh robust term removed." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="ablation_fixed_gain" valueReference="114" description="Ablation: N(χ) replaced by this constant gain when &gt; 0 (χ held); 0 = off. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="hardened_reward_margin" valueReference="115" description="Hardened law (critic_scaling): the reward κ rises from 0 at |γ| = m·b to 1 at b; 1 = as printed. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.8" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="hardened_attitude_gain_x" valueReference="116" description="Hardened law: k1 (entry 1) of eq. (28), an attitude bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="12.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="hardened_attitude_gain_y" valueReference="117" description="Hardened law: k1 (entry 2) of eq. (28), an attitude bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="12.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="hardened_attitude_gain_z" valueReference="118" description="Hardened law: k1 (entry 3) of eq. (28), an attitude bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="12.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="hardened_rate_gain_x" valueReference="119" description="Hardened law: k_a of eq. (41) on axis 1, a rate bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="50.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="hardened_rate_gain_y" valueReference="120" description="Hardened law: k_a of eq. (41) on axis 2, a rate bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="50.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="hardened_rate_gain_z" valueReference="121" description="Hardened law: k_a of eq. (41) on axis 3, a rate bandwidth with hardened_gain_scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="50.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="hardened_adaptation_gain" valueReference="122" description="Hardened law: k_N of eq. (41); χ̇ in fractions of the authority with gain scaling. Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="hardened_penalty_gain" valueReference="123" description="Hardened law: lΓ of eq. (28); 1 = the largest penalty is k1·b. Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="hardened_discount" valueReference="124" description="Hardened law: λ, discount factor of eq. (17). Allowed: (0, 1)." causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="hardened_critic_rate" valueReference="125" description="Hardened law: Λc, critic learning rate of eq. (25). Allowed: [0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="100.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="hardened_critic_width" valueReference="126" description="Hardened law: width of every Hc node of eq. (21), in units of the boundary. Allowed: (0.000001, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="1e-6" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="actuator_time_constant" valueReference="127" description="The vehicle&apos;s motor time constant τ_m; the hardened law bounds its rate gain by the phase margin this lag leaves. 0 = unset: law = hardened refuses it unless ideal_actuators = true. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="hardened_actuator_bandwidth" valueReference="128" description="Hardened repair: k_a (and k1 with it) within the phase margin the motor lag leaves, N(χ) capped where half of it is left, robust slope at most 0.25 k_a." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="hardened_phase_margin" valueReference="129" description="Hardened law: the rate loop&apos;s phase margin at the nominal gain, in degrees (actuator_bandwidth). Allowed: (0, 89]." causality="parameter" variability="fixed" initial="exact">
      <Real start="60.0" min="0.0" max="89.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="hardened_gain_return" valueReference="130" description="Hardened repair: χ̇ gets -σ(χ - χ0), so N comes back to its start." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="hardened_gain_return_rate" valueReference="131" description="Hardened law: σ of gain_return. Allowed: [0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="0.5" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="hardened_allocation_limit" valueReference="132" description="Hardened repair: |τx|/ux + |τy|/uy ≤ 1 with roll and pitch first, yaw gets what is left (the rotors&apos; limit about hover). Off by default (a moment-level plant); on for a rotor vehicle." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="hardened_reference_shaping" valueReference="133" description="Hardened repair: the reference passes a model (s + ω_r)³ from the measured attitude; feedforward J0·(r̈ + τ_m·r⃛); yaw error wrapped." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="hardened_reference_bandwidth" valueReference="134" description="Hardened law: ω_r of reference_shaping, at most 1/actuator_time_constant and sized to the authority. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="20.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="hardened_disturbance_observer" valueReference="135" description="Hardened repair: an observer of J0·ω&apos; = τ_a - ω×J0·ω + d (τ_a: the command through the motor lag) and τ less its estimate d̂." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="hardened_observer_bandwidth" valueReference="136" description="Hardened law: the disturbance observer&apos;s bandwidth, at most 1/τ of the lag left in the rate loop and 0.5/sample_time. Allowed: (0, 1000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="100.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="hardened_disturbance_share" valueReference="137" description="Hardened law: largest |d̂| as a share of moment_limit. Allowed: [0, 1]." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="hardened_reference_governor" valueReference="138" description="Hardened repair (with reference_shaping and the constraint on): the reference model&apos;s target kept within ±0.95·b, so a reference outside the set is held inside it." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="hardened_saturation_feedback" valueReference="139" description="Hardened repair (with anti_windup): connect the inputs Mx_allocated, My_allocated, Mz_allocated to the moment your allocator realised from this controller&apos;s last Mx, My, Mz (before rotor faults and motor lag; QuadrotorPlant&apos;s outputs of the same names, PX4&apos;s achieved torque setpoint) and set true: an axis whose allocated moment fell short of the command by more than 0.1 % of moment_limit counts as saturated, so χ, Ŵa and ĥ do not wind up. false = not connected, the inputs are ignored." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="hardened_motor_lead" valueReference="140" description="Hardened repair: the rate feedback passes a lead (1 + τ_m·s)/(1 + τ_d·s) that cancels the motor lag, so the rate gain is bounded by τ_d instead of actuator_time_constant." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="hardened_lead_cutoff" valueReference="141" description="Hardened law: cut-off of the motor lead&apos;s derivative filter, τ_d = 1/(2π·cutoff). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="30.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="hardened_reward_past_reference" valueReference="142" description="Hardened repair (with critic_scaling): for a reference inside the set the reward rises from halfway between it and the boundary, so holding it is not penalised (no bias)." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="ideal_actuators" valueReference="143" description="The motors respond at once: actuator_time_constant = 0 on purpose (a moment-level plant such as the paper&apos;s). false: law = hardened refuses actuator_time_constant = 0 as a value left unset." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="hardened_lead_max_gain" valueReference="144" description="Hardened law: the motor lead&apos;s largest high-frequency gain, τ_d ≥ τ_m/G (the lead multiplies measurement noise by τ_m/τ_d; docs/paper-map.md, Input stage). Allowed: [1, 100]." causality="parameter" variability="fixed" initial="exact">
      <Real start="6.0" min="1.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="hardened_yaw_bound" valueReference="145" description="Hardened law: the heading is constrained too (governor, critic, penalty on yaw). Off: roll and pitch only, so the vehicle can turn." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="hardened_gyro_cutoff" valueReference="146" description="Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF 40 Hz); 0 = off. Below half the sample rate. Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="40.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="hardened_notch_frequency" valueReference="147" description="Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4&apos;s default). Allowed: [0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="hardened_notch_bandwidth" valueReference="148" description="Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz). Allowed: (0, 10000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" start="20.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="hardened_attitude_blend" valueReference="149" description="Input stage: time constant of the complementary filter that blends the attitude estimate with the integrated filtered gyro; 0 = off. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="hardened_gyro_noise" valueReference="150" description="Hardened law: the gyro&apos;s white noise per sample (1 σ) the gains are sized for: each axis&apos;s rate gain and observer bandwidth are capped so that this noise, through the input stage and the lead, moves the command by at most hardened_noise_variation limits per second (docs/paper-map.md, Input stage). Default 0.01, a MEMS gyro at 1 kHz; 0 = no cap. Allowed: [0, 10]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" start="0.01" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="hardened_noise_variation" valueReference="151" description="Hardened law: the command variation Σ|Δτ|/(u·T) the gyro noise may cause per axis (limits per second). Allowed: (0, 1000000]." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" start="2.5" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="Mx_allocated" valueReference="152" description="Saturation feedback: the roll moment your allocator realised from this controller&apos;s last command, before faults and motor lag; read only with hardened_saturation_feedback = true" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="My_allocated" valueReference="153" description="Saturation feedback: the pitch moment your allocator realised from this controller&apos;s last command, before faults and motor lag; read only with hardened_saturation_feedback = true" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="Mz_allocated" valueReference="154" description="Saturation feedback: the yaw moment your allocator realised from this controller&apos;s last command, before faults and motor lag; read only with hardened_saturation_feedback = true" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="reference_limited_x" valueReference="155" description="true while the hardened law&apos;s governor changes the roll reference to keep the attitude inside the constraint set (roll and pitch; yaw only with hardened_yaw_bound = true)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="reference_limited_y" valueReference="156" description="true while the hardened law&apos;s governor changes the pitch reference to keep the attitude inside the constraint set (roll and pitch; yaw only with hardened_yaw_bound = true)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="reference_limited_z" valueReference="157" description="true while the hardened law&apos;s governor changes the yaw reference to keep the attitude inside the constraint set (roll and pitch; yaw only with hardened_yaw_bound = true)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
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
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies="88"/>
      <Unknown index="17" dependencies="89"/>
      <Unknown index="18" dependencies="90"/>
      <Unknown index="19" dependencies="88"/>
      <Unknown index="20" dependencies="89"/>
      <Unknown index="21" dependencies="90"/>
      <Unknown index="22" dependencies="91"/>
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
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
