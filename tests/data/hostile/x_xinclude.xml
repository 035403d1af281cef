<?xml version='1.0'?>
<netlist xmlns:xi='http://www.w3.org/2001/XInclude' sra='1' model='m'><xi:include href='/etc/passwd' parse='text'/></netlist>
