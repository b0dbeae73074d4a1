<!-- A tiny impact deck for V50 series tests (a shot takes well under a second): a 2 mm steel
     ball on a clamped 20 x 20 x 2 mm PMB plate at 1 mm spacing (800 nodes), with a bisection
     and a small perturbed ensemble (impact point, obliquity and failure-strain scatter). Near
     its ballistic limit the ball squeezes slowly through the hole it made, so its shots need
     the extension past End Time (Solver/Maximum Extension). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Tiny V50 deck: steel ball on a clamped PMB plate, with an ensemble"/>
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
      <Parameter name="Length" type="string" value="20 mm"/>
      <Parameter name="Width" type="string" value="20 mm"/>
      <Parameter name="Thickness" type="string" value="2 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="under frame">
      <Parameter name="Shape" type="string" value="Frame"/>
      <Parameter name="Lower Corner" type="string" value="-10 -10 -1 mm"/>
      <Parameter name="Upper Corner" type="string" value="10 10 1 mm"/>
      <Parameter name="Window Lower" type="string" value="-7 -7 mm"/>
      <Parameter name="Window Upper" type="string" value="7 7 mm"/>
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
    <Parameter name="Radius" type="string" value="2 mm"/>
    <Parameter name="Density" type="string" value="7850 kg/m^3"/>
    <Parameter name="Position" type="string" value="0 0 3.1 mm"/>
    <Parameter name="Velocity" type="string" value="0 0 -40 m/s"/>
  </ParameterList>
  <ParameterList name="Short-Range Forces"/>
  <ParameterList name="Strength Scatter">
    <Parameter name="Coefficient Of Variation" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Ballistic Limit">
    <Parameter name="Lower Velocity" type="string" value="10 m/s"/>
    <Parameter name="Upper Velocity" type="string" value="90 m/s"/>
    <Parameter name="Tolerance" type="string" value="5 m/s"/>
    <Parameter name="Ensemble Shots" type="int" value="6"/>
    <Parameter name="Ensemble Spread" type="string" value="6 m/s"/>
    <Parameter name="Impact Point Scatter" type="string" value="1 mm"/>
    <Parameter name="Obliquity Scatter" type="string" value="5 deg"/>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="0.5 ms"/>
    <Parameter name="Maximum Extension" type="string" value="5 ms"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="2"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
