sra: 1
model: RollingWheel
description: Modelica.Mechanics.Rotational.Examples.RollingWheel (MSL 4.0.0), rotational-translational coupling
components:
  - {name: idealRollingWheel, type: rotational.IdealRollingWheel, params: {radius: 1}}
  - {name: inertia, type: rotational.Inertia, params: {J: 1}, init: {phi: 0, w: 0}}
  - {name: torqueStep, type: rotational.StepTorque, params: {tau: 10, offset: 0, t_start: 0.1}}
  - {name: mass, type: translational.Mass, params: {m: 1, L: 0}}
  - {name: quadraticSpeedDependentForce, type: translational.QuadraticSpeedDependentForce,
     params: {f_nominal: -10, ForceDirection: false, v_nominal: 5}}
connections:
  - [torqueStep.flange, inertia.flange_a]
  - [inertia.flange_b, idealRollingWheel.flange_a]
  - [idealRollingWheel.flange_b, mass.flange_a]
  - [quadraticSpeedDependentForce.flange, mass.flange_b]
outputs: [inertia.phi, inertia.w]
experiment: {t_end: 5.0, interval: 0.001}
