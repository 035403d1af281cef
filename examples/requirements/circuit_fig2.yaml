# Requirements of the paper's Figure-2 circuit (examples/models/circuit_fig2.yaml), kept apart from the
# nominal model so that it stays the paper's figure:  sra check examples/models/circuit_fig2.yaml -r THIS
# Nominal: C1 charges to 12 V through R1 + R2 = 320 Ohm (tau = 0.32 s); the supply current peaks at
# 12 V / 320 Ohm = 37.5 mA at the start.
requirements:
  - name: charged
    doc: the capacitor is charged to within 1 V of the 12 V supply at the end of the run
    assert: ['final(C1.v) > 11']
  - name: supply_current
    doc: the current into the inductor never exceeds 50 mA
    assert: ['50e-3 - max(abs(L1.i))']
