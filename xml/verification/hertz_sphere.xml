<!-- Hertz check (issue 4): a rigid sphere (R = 20 mm, so massive that it keeps its 5 m/s) pressed
     into an unbreakable PMB block (K = 10 GPa, nu = 1/4: E* = E / (1 - nu^2) = 16 GPa),
     40 x 40 x 20 mm at 1 mm, held at its base. The contact force against the indentation of the
     top node layer follows Hertz, F = 4/3 E* sqrt(R) delta^(3/2), checked by
     tests/regression/check_hertz.py. The stiffer penalty (factor 10) keeps the nodes' own
     penetration into the sphere small against delta; the loading lasts about 50 wave transits
     of the block, so it is nearly quasi-static. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Rigid sphere indenting an elastic PMB block (Hertz)"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="1 mm"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="solid">
      <Parameter name="Density" type="string" value="1000 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="10 GPa"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="block">
      <Parameter name="Material" type="string" value="solid"/>
      <Parameter name="Lower Corner" type="string" value="-20 -20 -20 mm"/>
      <Parameter name="Upper Corner" type="string" value="20 20 0 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="base">
      <Parameter name="Lower Corner" type="string" value="-20 -20 -20 mm"/>
      <Parameter name="Upper Corner" type="string" value="20 20 -19 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="base">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="base"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Impactor">
    <Parameter name="Shape" type="string" value="Sphere"/>
    <Parameter name="Radius" type="string" value="20 mm"/>
    <Parameter name="Mass" type="string" value="1000 kg"/>
    <Parameter name="Position" type="string" value="0 0 19.6 mm"/>
    <Parameter name="Velocity" type="string" value="0 0 -5 m/s"/>
    <Parameter name="Contact Stiffness Factor" type="double" value="10"/>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="210 us"/>
    <Parameter name="Stop When Decided" type="bool" value="false"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="0"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
