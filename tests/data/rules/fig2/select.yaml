sra-selection: 1
rules: [component.parametric, connector.one-pin, connector.two-pin, bridge.node-pair]
kinds: [parametric, short_to_ground, loose_contact, short]
components: [R1]
connectors:
  one-pin: [L1.n]
  two-pin: [R2.p]
bridges:
  # the paper's bridge: "a short circuit between two junctions in circuits of consuming
  # components" -- the R1-R2 junction and the L1-C1 junction, R2 and C1 (and R1, L1) between them
  - [R1.n, L1.n]
