<model sra='1' model='m'><components></model>
