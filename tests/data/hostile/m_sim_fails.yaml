sra: 1
model: m
components:
  - {name: C, type: signal.Constant, params: {k: 1}}
  - {name: A, type: signal.Add}
  - {name: K, type: signal.Gain, params: {k: 1}}
connections:
  - [C.y, A.u1]
  - [A.y, K.u]
  - [K.y, A.u2]
outputs: [A.y]
requirements:
  - {name: bounded, assert: ['max(A.y) < 1e300']}
