<!-- Quick composite impact deck (the default run and the tests): the flat panel of
     flat_panel_paper.xml scaled down to run in seconds. The same IM7/8552 [45/0/-45/90]3s skin
     in 8 homogeneous sublaminates at the paper's 0.141 in spacing, 30 x 30 spacings (4.23 in square,
     7,200 nodes) held outside a 3.67 in window; a 1 in hemispherical-nosed projectile of 11.4 g
     (the paper's 91 g scaled with its volume). The rate term is off here (its explicit-step cost
     would triple the run). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Flat IM7/8552 panel, quick resolution"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="skin">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[45/0/-45/90]3s"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="8"/>
      <Parameter name="Smearing" type="string" value="Homogeneous"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="skin">
      <Parameter name="Shape" type="string" value="Laminate"/>
      <Parameter name="Laminate" type="string" value="skin"/>
      <Parameter name="Length" type="string" value="4.23 in"/>
      <Parameter name="Width" type="string" value="4.23 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="under frame">
      <Parameter name="Shape" type="string" value="Frame"/>
      <Parameter name="Lower Corner" type="string" value="-2.2 -2.2 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="2.2 2.2 1 in"/>
      <Parameter name="Window Lower" type="string" value="-1.835 -1.835 in"/>
      <Parameter name="Window Upper" type="string" value="1.835 1.835 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="clamp">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="under frame"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Impactor">
    <Parameter name="Shape" type="string" value="Hemispherical Cylinder"/>
    <Parameter name="Radius" type="string" value="0.5 in"/>
    <Parameter name="Length" type="string" value="0.5 in"/>
    <Parameter name="Mass" type="string" value="11.4 g"/>
    <Parameter name="Position" type="string" value="0 0 0.6 in"/>
    <Parameter name="Velocity" type="string" value="0 0 -400 ft/s"/>
  </ParameterList>
  <ParameterList name="Short-Range Forces">
    <Parameter name="Skin Factor" type="double" value="2"/>
  </ParameterList>
  <ParameterList name="Ballistic Limit">
    <Parameter name="Lower Velocity" type="string" value="100 ft/s"/>
    <Parameter name="Upper Velocity" type="string" value="800 ft/s"/>
    <Parameter name="Tolerance" type="string" value="50 ft/s"/>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="1.5 ms"/>
  </ParameterList>
  <ParameterList name="Output">
    <!-- A frame every 25 us however early the shot is decided (about 10 for a shot decided
         at 0.25 ms; an even spread over End Time would give 2). -->
    <Parameter name="Snapshot Interval" type="string" value="25 us"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
