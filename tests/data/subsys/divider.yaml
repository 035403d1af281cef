sra: 1
model: divider
description: a voltage divider whose lower leg is a subsystem of its own
components:
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
subsystems:
  - {name: low, file: leg.yaml, params: {R.R: 2 kOhm}, expose: {top: R.p}}
connections:
  - [R1.n, low.top]
outputs: [low.R.v]
