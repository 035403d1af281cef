sra: 1
model: m
---
sra: 1
model: m
