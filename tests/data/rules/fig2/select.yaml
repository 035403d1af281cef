sra-selection: 1
rules: [component.parametric, connector.one-pin, connector.two-pin, bridge.node-pair]
kinds: [parametric, short_to_ground, loose_contact, short]
components: [R1]
connectors:
  one-pin: [L1.n]
  two-pin: [R2.p]
bridges:
  - [R1.p, C1.n]
