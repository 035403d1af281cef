sra: 1
model: mech_chain
description: A force pushing two masses through a spring (Figure 4 style, nominal)
components:
  - {name: F, type: translational.ConstantForce, params: {F: 10}}
  - {name: m1, type: translational.Mass, params: {m: 1}}
  - {name: spring, type: translational.Spring, params: {c: 1000}}
  - {name: m2, type: translational.Mass, params: {m: 2}}
  - {name: wall, type: translational.Fixed}
connections:
  - [F.flange, m1.flange_a]
  - [m1.flange_b, spring.flange_a]
  - [spring.flange_b, m2.flange_a]
  - [m2.flange_b, wall.flange]
