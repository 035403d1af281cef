sra: 1
model: halfwave_rectifier
description: "A half-wave rectifier: a 50 Hz sine through a series resistor and an ideal diode (knee 0.6 V) charges a capacitor loaded by a resistor; the diode switches twice per period."
components:
  - {name: V, type: electrical.SineVoltage, params: {V: 10, offset: 0, f: 50}}
  - {name: D, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-6, Vknee: 0.6}}
  - {name: Rs, type: electrical.Resistor, params: {R: 10}}
  - {name: RL, type: electrical.Resistor, params: {R: 1000}}
  - {name: C, type: electrical.Capacitor, params: {C: 100e-6}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
connections:
  - [V.p, Rs.p]
  - [Rs.n, D.p]
  - [D.n, RL.p, C.p]
  - [G.p, V.n, RL.n, C.n]
outputs: [C.v, D.i]
experiment: {t_end: 0.012}
