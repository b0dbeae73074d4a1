<!-- Regression deck: a 4 x 4 x 4 node PMB cube, too small to share among 4 MPI ranks (each
     would hold three ghost copies per owned node). Used by check_bad_launches.sh. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Tiny cube"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.5 mm"/>
    <Parameter name="Horizon" type="string" value="3.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="glass">
      <Parameter name="Model" type="string" value="PMB"/>
      <Parameter name="Density" type="string" value="2440 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="48 GPa"/>
      <Parameter name="Fracture Energy" type="string" value="8 J/m^2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="cube">
      <Parameter name="Shape" type="string" value="Plate"/>
      <Parameter name="Material" type="string" value="glass"/>
      <Parameter name="Center" type="string" value="0 0 0 mm"/>
      <Parameter name="Length" type="string" value="2 mm"/>
      <Parameter name="Width" type="string" value="2 mm"/>
      <Parameter name="Thickness" type="string" value="2 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Number of Steps" type="int" value="10"/>
  </ParameterList>
</ParameterList>
