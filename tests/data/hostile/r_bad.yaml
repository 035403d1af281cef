requirements:
  - {name: r, assert: ['max(R1.i) << 1']}
