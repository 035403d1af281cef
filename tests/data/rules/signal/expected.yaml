# Hand-written: `--classes signal --kinds gain_error --include k` puts one gain error between
# k's output and amp's input; the signal amp -> F touches no included component and stays.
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
  - {name: gainError1, type: faults.signal.GainError}
connections:
  - [amp.u, gainError1.y]
  - [amp.y, F.u]
  - [F.flange, m.flange_a]
  - [m.flange_b, spring.flange_a]
  - [spring.flange_b, wall.flange]
  - [gainError1.u, k.y]
faults:
  - {name: gainError1, class: signal, kind: gain_error, domain: signal, target: k.y, element: gainError1, intensity: 0.0}
