# The faults of the paper's Figure 2 on examples/models/circuit_fig2.yaml:
#   sra augment examples/models/circuit_fig2.yaml --select examples/selections/circuit_fig2.yaml -o aug.yaml
# - the resistor R1 replaced by its fault-augmented counterpart (parametric fault on R);
# - a short to ground on the connection between the inductor and the capacitor (L1.n);
# - a loose contact cutting the connection between the two resistors (at R2.p);
# - a bridge (short circuit) "between two junctions in circuits of consuming components": the
#   R2-L1 junction and the L1-C1 junction, the inductor between them -- not across the ideal
#   source, where a short only short-circuits the source and changes nothing else.
sra-selection: 1
rules: [component.parametric, connector.one-pin, connector.two-pin, bridge.node-pair]
kinds: [parametric, short_to_ground, loose_contact, short]
components: [R1]
connectors:
  one-pin: [L1.n]
  two-pin: [R2.p]
bridges:
  - [R2.n, L1.n]
