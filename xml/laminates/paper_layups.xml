<!-- The reference paper's layups, for `pdimpact check`: classical lamination theory of the
     24-ply quasi-isotropic skin [45/0/-45/90]3s and of a 12-ply 33/50/17 stringer layup (the paper
     gives only the percentages; this stacking of 4 x 0, 3 x 45, 3 x -45, 2 x 90 is our choice),
     each smeared into 8 sublaminates as the paper does. The PMB block only gives the deck a
     region: laminate regions come with the lamina bond model. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Paper layups: CLT and smearing"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
    </ParameterList>
    <ParameterList name="resin">
      <Parameter name="Model" type="string" value="PMB"/>
      <Parameter name="Density" type="string" value="1300 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="5 GPa"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="skin">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[45/0/-45/90]3s"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="8"/>
    </ParameterList>
    <ParameterList name="stringer">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[45/-45/0/0/90/45/-45/90/0/0/-45/45]"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="8"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="block">
      <Parameter name="Material" type="string" value="resin"/>
      <Parameter name="Lower Corner" type="string" value="0 0 0 in"/>
      <Parameter name="Upper Corner" type="string" value="1.41 1.41 1.41 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Number of Steps" type="int" value="1"/>
  </ParameterList>
</ParameterList>
