sra: 1
model: oscillators_fig1
description: "Figure 1 of the paper: three analogous damped oscillators. Electrical series RLC (f0 = 159 Hz, damping ratio 0.1); translational mass-spring-damper released from 10 mm (5.03 Hz, 0.03); hydraulic pipe inertance filling a volume (195 Hz, 0.04)."
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 1 V, t_start: 0}}
  - {name: R1, type: electrical.Resistor, params: {R: 2 Ohm}}
  - {name: L1, type: electrical.Inductor, params: {L: 10 mH}, init: {i: 0}}
  - {name: C1, type: electrical.Capacitor, params: {C: 100 uF}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
  - {name: wall, type: translational.Fixed}
  - {name: spring, type: translational.Spring, params: {c: 1000 N/m}}
  - {name: damper, type: translational.Damper, params: {d: 2 N.s/m}}
  - {name: mass, type: translational.Mass, params: {m: 1 kg}, init: {s: 10 mm, v: 0}}
  - {name: supply, type: hydraulic.PressureSource, params: {p: 10 bar}}
  - {name: line, type: hydraulic.LaminarResistance, params: {R: 1e8}}
  - {name: pipe, type: hydraulic.PipeInertance, params: {I: 1e6}, init: {q: 0}}
  - {name: volume, type: hydraulic.Volume, params: {V: 1 L, K: 1.5e9}, init: {p: 1 bar}}
connections:
  - [V1.p, R1.p]
  - [R1.n, L1.p]
  - [L1.n, C1.p]
  - [C1.n, V1.n, G.p]
  - [wall.flange, spring.flange_a, damper.flange_a]
  - [spring.flange_b, damper.flange_b, mass.flange_a]
  - [supply.port, line.port_a]
  - [line.port_b, pipe.port_a]
  - [pipe.port_b, volume.port]
outputs: [C1.v, L1.i, mass.s, mass.v, volume.p, pipe.q]
experiment: {t_end: 0.5, interval: 0.1 ms}
