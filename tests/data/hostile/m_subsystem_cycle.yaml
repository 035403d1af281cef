sra: 1
model: m
subsystems:
  - {name: s, file: m_subsystem_cycle.yaml}
