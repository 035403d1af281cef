<?xml version='1.0' encoding='UTF-8'?>
<netlist sra="1" model="m">
  <component name="R1" type="electrical.Resistor">
    <param name="R">3 kg</param>
  </component>
  <component name="G" type="electrical.Ground"/>
  <connect>
    <port>R1.p</port>
    <port>G.p</port>
  </connect>
</netlist>
