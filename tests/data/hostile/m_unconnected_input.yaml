sra: 1
model: m
components:
  - {name: K, type: signal.Gain}
