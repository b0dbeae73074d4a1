<!-- Bad deck: a noodle whose Stringer names a flat laminate. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="IM7/8552 skin-stringer panel, quick resolution"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../../../xml/materials/IM7_8552.xml"/>
    </ParameterList>
    <ParameterList name="8552_resin">
      <Parameter name="File" type="string" value="../../../xml/materials/8552_resin.xml"/>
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
    <ParameterList name="stringer">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[45/-45/0/0/90/45/-45/90/0/0/-45/45]"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="4"/>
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
    <ParameterList name="stringer">
      <Parameter name="Shape" type="string" value="Hat Stringer"/>
      <Parameter name="Laminate" type="string" value="stringer"/>
      <Parameter name="Center" type="string" value="0 0 0.0864 in"/>
      <Parameter name="Length" type="string" value="4.23 in"/>
      <Parameter name="Width" type="string" value="2.7 in"/>
      <Parameter name="Height" type="string" value="0.7 in"/>
      <Parameter name="Flange Width" type="string" value="0.7 in"/>
      <Parameter name="Crown Width" type="string" value="0.6 in"/>
      <Parameter name="Corner Radius" type="string" value="0.15 in"/>
    </ParameterList>
    <ParameterList name="noodle">
      <Parameter name="Shape" type="string" value="Hat Noodle"/>
      <Parameter name="Material" type="string" value="8552_resin"/>
      <Parameter name="Stringer" type="string" value="skin"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="under frame">
      <Parameter name="Shape" type="string" value="Frame"/>
      <Parameter name="Lower Corner" type="string" value="-2.2 -2.2 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="2.2 2.2 2 in"/>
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
    <Parameter name="Position" type="string" value="0 0 1.35 in"/>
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
    <Parameter name="Snapshots" type="int" value="10"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
