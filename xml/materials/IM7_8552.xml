<!-- IM7/8552 carbon/epoxy lamina: Table 1 of the reference paper, in the units printed there.
     Use it from a deck as <Parameter name="File" type="string" value="materials/IM7_8552.xml"/>
     inside a material sublist (the path is relative to the deck's directory).
     Not in the paper, and so left to documented defaults (see `pdimpact check`): E33 = E22 is
     given by the paper; G13 = G12 likewise; Nu13 = Nu12, Nu23 = 0.5, G23 = E22/(2(1 + Nu23)),
     Softening Strain 0.02, Rate Time 0 s (the rate term off). -->
<ParameterList name="IM7_8552">
  <Parameter name="Model" type="string" value="Lamina"/>
  <Parameter name="Density" type="string" value="98.6 lb/ft^3"/>
  <Parameter name="E11" type="string" value="22.05 Msi"/>
  <Parameter name="E22" type="string" value="1.355 Msi"/>
  <Parameter name="Nu12" type="double" value="0.356"/>
  <Parameter name="G12" type="string" value="0.68 Msi"/>
  <Parameter name="E33" type="string" value="1.355 Msi"/>
  <Parameter name="G13" type="string" value="0.68 Msi"/>
  <Parameter name="Fiber Compression Failure Strain" type="double" value="-0.01229"/>
  <Parameter name="Fiber Tension Failure Strain" type="double" value="0.01578"/>
  <Parameter name="Matrix Compression Failure Strain" type="double" value="-0.0294"/>
  <Parameter name="Matrix Tension Failure Strain" type="double" value="0.00715"/>
  <Parameter name="Matrix Shear Failure Strain" type="double" value="0.01944"/>
  <Parameter name="Mode I Toughness" type="string" value="1.14 in-lbf/in^2"/>
  <Parameter name="Mode II Toughness" type="string" value="3.52 in-lbf/in^2"/>
</ParameterList>
