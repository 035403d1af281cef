sra: 1
model: m
components:
  - {name: M1, type: translational.Mass, params: {m: 1}, init: {v: 1}}
  - {name: M2, type: translational.Mass, params: {m: 2}, init: {v: 2}}
connections:
  - [M1.flange_b, M2.flange_a]
