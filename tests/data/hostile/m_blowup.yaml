sra: 1
model: m
components:
  - {name: I, type: signal.Integrator, params: {k: 1, y_start: 1}}
  - {name: K, type: signal.Gain, params: {k: 1000}}
connections:
  - [I.y, K.u]
  - [K.y, I.u]
outputs: [I.y]
requirements:
  - {name: bounded, assert: ['max(I.y) < 1e300']}
experiment: {t_end: 2.0}
