<!-- Hexcel HexPly 8552 neat resin, for the hat stringer's noodle (the reference paper: "The
     noodle is modeled as homogeneous isotropic material with a modulus corresponding to
     resin"; it gives no values). From Hexcel's HexPly 8552 product data sheet, "Neat Resin
     Properties": density 0.0470 lb/in^3 (1.30 g/cm^3), tensile modulus 0.677 Msi (4.67 GPa),
     strain energy release rate G1C 3.88 in-lb/in^2 (680 J/m^2); tensile strength 17.5 ksi and
     strain 1.7 % (not used: a PMB bond breaks by the energy).
     A PMB solid has Poisson's ratio 1/4, so E = 1.5 K: the bulk modulus is chosen to give the
     resin's tensile modulus, K = 0.677 / 1.5 = 0.4513 Msi (the resin's own nu, about 0.35-0.4,
     is not representable by a bond-based model). -->
<ParameterList name="8552_resin">
  <Parameter name="Model" type="string" value="PMB"/>
  <Parameter name="Density" type="string" value="0.0470 lb/in^3"/>
  <Parameter name="Bulk Modulus" type="string" value="0.4513 Msi"/>
  <Parameter name="Fracture Energy" type="string" value="3.88 in-lbf/in^2"/>
</ParameterList>
