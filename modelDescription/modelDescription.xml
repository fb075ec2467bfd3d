<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table by `cargo run -p model-description`: do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="FoldingWing" guid="{e6a23b6b-c012-f5f8-a3b0-635815dd65ad}" description="Aeroelastic model of a missile&apos;s longitudinal double folding wing: deployment dynamics of the two plates and their loads on the missile" version="0.1.0" generationTool="FoldingWing model-description 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FoldingWing" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="1/rad2">
      <BaseUnit rad="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="events: impulses, latch release, lock impacts"/>
    <Category name="logStatusWarning" description="warnings, including physical ones"/>
    <Category name="logStatusError" description="errors: bad input, illegal call sequence"/>
    <Category name="logAll" description="everything, including progress messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.3" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="V" valueReference="0" description="flight speed (free-stream speed seen by the wing; the free stream is (-V, 0, 0) in frame B)" causality="input" variability="continuous">
      <Real unit="m/s" min="0" max="3000" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="rho" valueReference="1" description="air density" causality="input" variability="continuous">
      <Real unit="kg/m3" min="0" max="10" start="1.224"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="impulse" valueReference="2" description="cumulative impulse delivered by the actuator piston; each increase is applied as one impulse at piston.arm at the communication point where it is seen; it may not decrease" causality="input" variability="discrete">
      <Real unit="N.s" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="piston_force" valueReference="3" description="piston force on the inner wing at piston.arm (a time-resolved actuator instead of an impulse), held over the step" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="alpha" valueReference="4" description="incidence of the free stream on the wing plane (drives the out-of-plane aerodynamics; the in-plane edge loads of the deployment use V cos(alpha))" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="sound_speed" valueReference="5" description="speed of sound, for M = V / sound_speed" causality="input" variability="continuous">
      <Real unit="m/s" min="1" max="2000" start="340.29"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="body.accel_x" valueReference="6" description="specific force of O1 in frame B (acceleration minus gravity, what an accelerometer at O1 reads): a boost of n g along the nose is +n*9.81" causality="input" variability="continuous">
      <Real unit="m/s2" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="body.accel_y" valueReference="7" description="specific force of O1 in frame B, y component (outboard)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="body.accel_z" valueReference="8" description="specific force of O1 in frame B, z component (along the root pin)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="body.omega_x" valueReference="9" description="angular rate of the missile in frame B, x component (roll)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="body.omega_y" valueReference="10" description="angular rate of the missile in frame B, y component" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="body.omega_z" valueReference="11" description="angular rate of the missile in frame B, z component" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="inner.span" valueReference="100" description="inner plate span l1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.15"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="inner.chord" valueReference="101" description="inner plate chord c1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="outer.span" valueReference="102" description="outer plate span l2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.15"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="outer.chord" valueReference="103" description="outer plate chord c2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="thickness" valueReference="104" description="plate thickness t" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.1" start="0.003"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="density" valueReference="105" description="plate material density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1" max="30000" start="7850"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="spring.k" valueReference="106" description="fold spring stiffness k2 (the paper&apos;s 30 read as N.mm/rad, Adams units)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="0.03"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="spring.eta" valueReference="107" description="fold spring cubic hardening eta2: torque k2 (d + 2 eta2 d^3), d = spring.free_angle - phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="spring.free_angle" valueReference="108" description="fold angle at which the spring is relaxed (above lock.phi: preload when open)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1000" start="43.62587162998122"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="lock.theta1" valueReference="109" description="inner lock angle theta1_lock (119.5 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.01" max="3.141592653589793" start="2.0856684561332237"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="lock.phi" valueReference="110" description="outer lock angle (180 deg, straight)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.01" max="3.141592653589793" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="lock.restitution" valueReference="111" description="coefficient of restitution of the lock impacts (0 = plastic); the lock engages once a rebound is slower than 1e-3 rad/s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="latch.release_theta1" valueReference="112" description="the outer wing is released when theta1 reaches this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="3.141592653589793" start="0.920751191909924"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="latch.release_time" valueReference="113" description="or at this time, whichever comes first (a large value disables it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1e9"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="piston.arm" valueReference="114" description="lever arm r_p of the piston about the root pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10" start="0.015"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="actuator.impulse" valueReference="115" description="built-in charge: one impulse at actuator.fire_time (0 leaves deployment to the impulse input)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s" min="0" max="10000" start="4.2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="actuator.fire_time" valueReference="116" description="built-in charge: time at which the piston hits the inner wing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.0042"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="aero.enabled" valueReference="117" description="aerodynamic loads on (true) or off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="aero.edge_cd" valueReference="118" description="drag coefficient, on thickness, of the plates&apos; edges moving edge-on through the air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="aero.skin_cf" valueReference="119" description="skin-friction coefficient of each face of the plates (in-plane motion)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.004"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="E" valueReference="120" description="Young&apos;s modulus of the plates (out-of-plane model; shapes the aerodynamic database)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000" max="1e13" start="2.3e11"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="nu" valueReference="121" description="Poisson&apos;s ratio of the plates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.99" max="0.49" start="0.3"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="torsion.k" valueReference="122" description="root torsion stiffness k_alpha1 (about the inner span axis x1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e9" start="300000"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="flap.k" valueReference="123" description="root flap stiffness k_theta1 (about the inner chord axis y1 through O1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e8" start="4000"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="flap.eta" valueReference="124" description="root flap cubic hardening; the linear out-of-plane model takes the tangent stiffness at zero flap, flap.k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0" max="10000" start="120"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="fold_pin.k" valueReference="125" description="out-of-plane rotational stiffness of the fold pin (isotropic, on the relative rotation of the two footprints)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e8" start="3000"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="pin.footprint" valueReference="126" description="half-length of the edge segment over which the pin springs act (at most half of each chord)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="5" start="0.025"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="damping" valueReference="127" description="structural damping ratio zeta of every normal mode of the out-of-plane motion (viscous, Caughey)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="aeroelastic.enabled" valueReference="128" description="out-of-plane aeroelastic model (needs resources/aero.db): left at its start value it runs when the FMU has its database and is off, with a warning, when not; set to true it is required (a missing database is an error); false switches it off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="aeroelastic.schedule_tolerance" valueReference="129" description="the out-of-plane matrices (exact exponential of the step) are recomputed once theta1 or phi (rad) or, relatively, V, rho or the Mach number have moved by more than this from where they were computed (a new point is placed ahead of the motion: V, rho and the speed of sound carried on by 0.8 times their move since the last point, within the tolerance of the current ones); within it the step is corrected to the current schedule by exponential time differencing (the state cubic over the step, its rate at both ends from the current matrices), and a schedule held so for 50 steps is then computed at itself (exact, and modal after 500 more); 0 recomputes at every change (exact schedule, one exponential of 279 x 279 per step while the wing opens or the flight conditions change)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.1" start="0.03"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="aeroelastic.modes" valueReference="130" description="modal reduction of the out-of-plane model: 0 (the default) integrates all 31 structural coordinates (248 states); m = 1 to 31 projects them onto the m lowest normal modes of the deployed wing (one fixed basis q = T eta: states 2 m + 6 m, a Ritz projection valid at every configuration and most accurate near the deployed one), so that the exponentials and steps shrink with (8 m)^2 to ^3. Measured on the shipped database: m = 10 (80 states) keeps the deployed flutter speed within 0.01 % and the deployed outputs within 1e-4 of the full model&apos;s (alpha1 1e-2), and runs about 10 times faster with V and rho changing every step (bench_fmu, default tolerance: 81x to 109x against 8.5x to 11x real time); the deployed modes alone miss the folded wing&apos;s deflections during the deployment (tip.deflection 20 % off): add aeroelastic.folded_modes = 4 there (docs/timedomain.md, Modal reduction)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="31" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="aeroelastic.folded_modes" valueReference="131" description="with aeroelastic.modes &gt; 0: adds the lowest this many normal modes of the folded wing (phi = 0) to the reduction&apos;s basis, mass-orthonormalized against the deployed ones (vectors they already span are dropped), so that the deflections during the deployment are represented too; 0 (the default) keeps the deployed modes alone; ignored with aeroelastic.modes = 0 (docs/timedomain.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="31" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="aeroelastic.lag_modes" valueReference="134" description="with aeroelastic.modes &gt; 0: keeps the aerodynamic lag states (Roger&apos;s, 6 per mode) of the lowest this many modes of the reduction&apos;s basis only, the faster modes&apos; lags dropped with their lag forces (their quasi-steady A0, A1, A2 forces stay, so the forces stay exact at zero frequency); those modes lie above the fitted reduced frequencies (k = omega b / V of 1 to 3 for the six of 946 to 2465 Hz at m = 10 and 250 m/s, against the fit&apos;s 0.5), where the lag terms are the fit&apos;s extrapolation. 0 (the default), or at least the basis&apos;s size, keeps all; ignored with aeroelastic.modes = 0. Measured on the shipped database at m = 10: 4 keeps 44 of the 80 states, the deployed flutter speed unchanged (649.74 m/s, p-k 649.69) and the outputs within 4.3e-5 of all lags&apos; (V and rho every step); through the C API 1.5 to 1.7 times faster with V and rho every step (at tolerance 0.02 60x, every output within 4.6e-7 of the same model&apos;s exact-schedule reference) and 1.7 to 2.7 times during the deployment (README, Lag states of the fast modes)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="31" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="aeroelastic.deployment_step" valueReference="132" description="the out-of-plane step while the wing opens (the configuration moving within the step): 3 (the default) exponential time differencing about the matrices of the step&apos;s end configuration, the moving matrices and forcing interpolated quadratically over the step (through its middle, the configuration there from the deployment); 1 the same interpolated linearly; both leave the stiff modes in equilibrium with the end&apos;s matrices, where the outputs are read; 0 the matrices frozen at the mean of the step&apos;s end configurations (as before: root loads some 20 times further off at 1 ms); 2 the fourth-order commutator-free Magnus step on the step&apos;s two Gauss points (two exponentials per step; fourth order where the modes are resolved, the stiff ones as with 0); 1 and 3 integrate a moving step in pieces, split at the deployment&apos;s events and grid crossings and by aeroelastic.deployment_turn; steps without motion of the configuration are the same with all four (docs/timedomain.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="aeroelastic.deployment_turn" valueReference="135" description="with aeroelastic.deployment_step 1 or 3: the largest turn of theta1 or phi over one piece of a moving step. Such a step is integrated in pieces: split where the deployment has an event (a lock or stop impact, the latch release) and where theta1 or phi crosses a line of the database&apos;s grid (the schedule&apos;s kinks), then evenly so that no piece turns by more than this; each piece costs one exponential. 0.025 (the default) keeps the outputs within about 1e-5 (alpha1 2.3e-5) of 0.1 ms steps at 1 ms on the shipped database (m = 10, lag_modes 4) for about twice the CPU time of one piece per step, 0.0125 within about 3e-6 for three times; a value above the turn of any step (10) splits at the kinks only, at about one piece&apos;s cost (alpha1 1.7e-3, the others 8.6e-5 to 3.2e-4) (README, The moving step in pieces)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.005" max="10" start="0.025"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="aeroelastic.correction_order" valueReference="133" description="how a step served within aeroelastic.schedule_tolerance is corrected to the current schedule (exponential time differencing about the cached matrices): 6 (the default) as 5, the cubic then passed a second time, through the first pass&apos;s corrected end point instead of the exponential Euler prediction: on the shipped model (m = 10, V and rho every step after the deployment) every output within 1e-6 of the exact-schedule reference at the default tolerance (order 5: alpha1 2.3e-6) and within about 1e-6 at tolerance 0.1, for some 25 % more CPU time per corrected step (README, The cubic iterated); 5 the state cubic over the step (its value and rate at both ends, the rates from the current matrices), with the stiff structural pairs (turning more than 4 rad per step) taken out of the cubic and their free motion exponentiated at the current schedule (their eigenvalues shifted by the schedule&apos;s move; the pairs found at each new discretization by inverse iteration from the normal modes): alpha1 some 4 to 7 times and root.force_z 1.6 to 2 times closer than with 4; 4 the cubic alone; 2 and 3 the state linear over the step (ETD2RK); 1 exponential Euler; 0 none (the cached matrices frozen, the steady forces the current schedule&apos;s) (docs/timedomain.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="6"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="theta1" valueReference="200" description="inner wing angle about the root pin, from +x toward +y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="theta2" valueReference="201" description="theta1 - phi (the paper&apos;s absolute outer angle, up to the sense of phi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="phi" valueReference="202" description="opening angle of the outer wing about the fold pin (0 folded, pi straight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="theta1_dot" valueReference="203" description="rate of theta1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="theta2_dot" valueReference="204" description="rate of theta2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="phi_dot" valueReference="205" description="rate of phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="inner_locked" valueReference="206" description="the inner lock has engaged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="outer_locked" valueReference="207" description="the outer lock has engaged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="deployed" valueReference="208" description="both locks have engaged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="deploy_time" valueReference="209" description="time at which both locks engaged, -1 before" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="root.force_x" valueReference="210" description="force of the wing on the missile at O1, frame B, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="root.force_y" valueReference="211" description="force of the wing on the missile at O1, frame B, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="root.force_z" valueReference="212" description="force of the wing on the missile at O1, frame B, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="root.moment_x" valueReference="213" description="moment of the wing on the missile about O1, frame B, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="root.moment_y" valueReference="214" description="moment of the wing on the missile about O1, frame B, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="root.moment_z" valueReference="215" description="moment of the wing on the missile about O1, frame B, z (through pin, lock, stop and piston together)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="fold_pin.moment" valueReference="216" description="moment of the inner wing on the outer wing about the fold pin axis, positive in the sense of increasing phi (spring plus latch or lock)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="lock.inner_impulse" valueReference="217" description="angular impulse of the inner lock&apos;s impact (about the root pin), 0 before it" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="lock.outer_impulse" valueReference="218" description="angular impulse of the outer lock&apos;s impact (about the fold pin), 0 before it" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="latch.released" valueReference="219" description="the latch has released the outer wing" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="latch.released_at" valueReference="220" description="time of the latch release, -1 before" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="inner.centroid_x" valueReference="221" description="inner plate centroid, frame B, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="inner.centroid_y" valueReference="222" description="inner plate centroid, frame B, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="outer.centroid_x" valueReference="223" description="outer plate centroid, frame B, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="outer.centroid_y" valueReference="224" description="outer plate centroid, frame B, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="energy.kinetic" valueReference="225" description="kinetic energy of the in-plane motion relative to the missile" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="energy.spring" valueReference="226" description="energy stored in the fold spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="body.clearance" valueReference="227" description="smallest distance of the outer plate&apos;s corners from the body wall (negative: inside the body; a warning is logged)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="alpha1" valueReference="228" description="root torsion: rotation of the wing about the inner span axis x1 (out-of-plane model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="alpha1_dot" valueReference="229" description="rate of alpha1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="beta1" valueReference="230" description="root flap: rotation of the inner plate about its chord axis y1 through O1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="aero.lift" valueReference="231" description="total aerodynamic normal force on both plates along +z (frame B) from the out-of-plane model: incidence plus elastic motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tip.deflection" valueReference="232" description="out-of-plane displacement (+z, frame B) of the outer tip&apos;s trailing corner (the corner at c = +c2/2, downstream once deployed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="root.torsion_moment" valueReference="233" description="moment in the root torsion spring, torsion.k alpha1, about x1 (on the missile)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="root.bending_moment" valueReference="234" description="moment in the root flap spring, flap.k beta1, about y1 (on the missile)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="flutter.speed" valueReference="235" description="flutter speed of the current configuration at the current density and Mach (from the database flutter boundary); 1e6 m/s where there is none, or no boundary in the database" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="flutter.margin" valueReference="236" description="1 - V / flutter.speed (1 at rest, 0 at flutter, negative beyond)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="mach" valueReference="237" description="Mach number V / sound_speed at which the aerodynamics are scheduled; 0.95 to 1.2 is the transonic bridge (a warning is logged on entering it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="mode1.amplitude" valueReference="238" description="amplitude (kg^0.5 m, mass-normalised) of the lowest normal mode at the current fold angle: phi_k^T M q" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="mode2.amplitude" valueReference="239" description="amplitude of the second normal mode at the current fold angle" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="mode3.amplitude" valueReference="240" description="amplitude of the third normal mode at the current fold angle" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="mode4.amplitude" valueReference="241" description="amplitude of the fourth normal mode at the current fold angle" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="aeroelastic.active" valueReference="242" description="the out-of-plane aeroelastic model runs (see aeroelastic.enabled)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies="1 2 4 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="49" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="50" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="51" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="52" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="53" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="54" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="55" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="56" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="57" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="58" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="59" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="60" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="61" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="62" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="63" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="64" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="65" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="66" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="67" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="68" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="69" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="70" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="71" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="72" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="73" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="74" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="75" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="76" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="77" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="78" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="79" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="80" dependencies="1 2 4 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="81" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="82" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="83" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="84" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="85" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="86" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="87" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="88" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="89" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="90" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="91" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
