sra: 1
model: signal_chain
description: A constant, amplified, drives a force on a mass held by a spring
components:
  - {name: k, type: signal.Constant, params: {k: 2}}
  - {name: amp, type: signal.Gain, params: {k: 5}}
  - {name: F, type: translational.Force}
  - {name: m, type: translational.Mass, params: {m: 3}}
  - {name: spring, type: translational.Spring, params: {c: 100}}
  - {name: wall, type: translational.Fixed}
connections:
  - [k.y, amp.u]
  - [amp.y, F.u]
  - [F.flange, m.flange_a]
  - [m.flange_b, spring.flange_a]
  - [spring.flange_b, wall.flange]
