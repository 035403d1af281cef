sra: '1'
model: m
