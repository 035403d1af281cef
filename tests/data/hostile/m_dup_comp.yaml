sra: 1
model: m
components:
  - {name: G, type: electrical.Ground}
  - {name: G, type: electrical.Ground}
