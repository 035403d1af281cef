sra: 1
model: m
components:
  - &a {name: G, type: electrical.Ground}
  - *a
