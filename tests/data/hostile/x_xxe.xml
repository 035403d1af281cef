<?xml version='1.0'?>
<!DOCTYPE m [<!ENTITY x SYSTEM 'file:///etc/passwd'>]>
<netlist sra='1' model='m'><description>&x;</description></netlist>
