sra: 1
model: Sensors
description: Modelica.Mechanics.Translational.Examples.Sensors (MSL 4.0.0)
components:
  - {name: forceSensor, type: translational.ForceSensor}
  - {name: multiSensor, type: translational.MultiSensor}
  - {name: speedSensor1, type: translational.SpeedSensor}
  - {name: positionSensor1, type: translational.PositionSensor}
  - {name: accSensor1, type: translational.AccSensor}
  - {name: positionSensor2, type: translational.PositionSensor}
  - {name: mass, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 0, v: 0}}
  - {name: force, type: translational.Force}
  - {name: sineForce, type: signal.Sine, params: {amplitude: 10, f: 4}}
connections:
  - [sineForce.y, force.u]
  - [forceSensor.flange_a, force.flange]
  - [forceSensor.flange_b, multiSensor.flange_a]
  - [multiSensor.flange_b, mass.flange_a, positionSensor1.flange, speedSensor1.flange, accSensor1.flange]
  - [mass.flange_b, positionSensor2.flange]
outputs: [mass.s, mass.v, accSensor1.y, multiSensor.power, multiSensor.f, multiSensor.v, forceSensor.y]
experiment: {t_end: 1.0, interval: 0.001}
