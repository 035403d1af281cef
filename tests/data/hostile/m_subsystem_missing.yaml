sra: 1
model: m
subsystems:
  - {name: s, file: nothere.yaml}
