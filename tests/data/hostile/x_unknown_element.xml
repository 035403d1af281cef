<?xml version='1.0'?>
<netlist sra='1' model='m'>
  <colour>red</colour>
</netlist>
