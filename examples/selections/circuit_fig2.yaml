# Candidate selection of the paper's Figure 2 (component, connector and bridge faults of the circuit):
#   sra augment examples/models/circuit_fig2.yaml --select examples/selections/circuit_fig2.yaml -o aug.yaml
sra-selection: 1
rules: [component.parametric, connector.one-pin, connector.two-pin, bridge.node-pair]
kinds: [parametric, short_to_ground, loose_contact, short]
components: [R1]
connectors:
  one-pin: [L1.n]
  two-pin: [R2.p]
bridges:
  - [R1.p, C1.n]
