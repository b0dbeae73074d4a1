<!-- Quick impact deck: a steel ball on a clamped PMB plate (an acrylic-like solid), small enough
     for tests and the V50 example: 40 x 40 x 4 mm at 1 mm spacing (6,400 nodes), held under a
     5 mm picture frame. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Steel ball on a clamped PMB plate"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="1 mm"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="acrylic">
      <Parameter name="Model" type="string" value="PMB"/>
      <Parameter name="Density" type="string" value="1190 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="3.2 GPa"/>
      <Parameter name="Fracture Energy" type="string" value="400 J/m^2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="plate">
      <Parameter name="Shape" type="string" value="Plate"/>
      <Parameter name="Material" type="string" value="acrylic"/>
      <Parameter name="Center" type="string" value="0 0 0 mm"/>
      <Parameter name="Length" type="string" value="40 mm"/>
      <Parameter name="Width" type="string" value="40 mm"/>
      <Parameter name="Thickness" type="string" value="4 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="under frame">
      <Parameter name="Shape" type="string" value="Frame"/>
      <Parameter name="Lower Corner" type="string" value="-20 -20 -2 mm"/>
      <Parameter name="Upper Corner" type="string" value="20 20 2 mm"/>
      <Parameter name="Window Lower" type="string" value="-15 -15 mm"/>
      <Parameter name="Window Upper" type="string" value="15 15 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="clamp">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="under frame"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Impactor">
    <Parameter name="Shape" type="string" value="Sphere"/>
    <Parameter name="Radius" type="string" value="4 mm"/>
    <Parameter name="Density" type="string" value="7850 kg/m^3"/>
    <Parameter name="Position" type="string" value="0 0 5.6 mm"/>
    <Parameter name="Velocity" type="string" value="0 0 -60 m/s"/>
  </ParameterList>
  <!-- Broken material and the plug ahead of the ball repel instead of passing through. -->
  <ParameterList name="Short-Range Forces"/>
  <ParameterList name="Ballistic Limit">
    <Parameter name="Lower Velocity" type="string" value="20 m/s"/>
    <Parameter name="Upper Velocity" type="string" value="80 m/s"/>
    <Parameter name="Tolerance" type="string" value="4 m/s"/>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="1 ms"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="10"/>
    <Parameter name="History Interval" type="int" value="10"/>
  </ParameterList>
</ParameterList>
