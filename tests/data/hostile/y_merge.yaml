sra: 1
model: m
base: &b {x: 1}
other:
  <<: *b
