sra: 1
model: leg
description: the lower leg of a divider, a resistor to ground
components:
  - {name: R, type: electrical.Resistor, params: {R: 5 kOhm}}
  - {name: G, type: electrical.Ground}
connections:
  - [R.n, G.p]
