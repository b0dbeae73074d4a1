<!-- Bad deck: 24 plies into 30 sublaminates (the message used to count the plies of one angle: "6 plies into 8"). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="DCB: mode I delamination growth, [0]24 in 8 sublaminates"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../../../xml/materials/IM7_8552.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="beam">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[0]24"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="30"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="beam">
      <Parameter name="Shape" type="string" value="Laminate"/>
      <Parameter name="Laminate" type="string" value="beam"/>
      <Parameter name="Length" type="string" value="5.64 in"/>
      <Parameter name="Width" type="string" value="0.564 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <!-- Only the node layer just above the mid-plane: no interply bond lies within it. -->
    <ParameterList name="insert">
      <Parameter name="Lower Corner" type="string" value="-3 -1 0 in"/>
      <Parameter name="Upper Corner" type="string" value="-1.41 1 0.02 in"/>
    </ParameterList>
    <ParameterList name="upper end">
      <Parameter name="Lower Corner" type="string" value="-3 -1 0 in"/>
      <Parameter name="Upper Corner" type="string" value="-2.7 1 1 in"/>
    </ParameterList>
    <ParameterList name="lower end">
      <Parameter name="Lower Corner" type="string" value="-3 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-2.7 1 0 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="insert film">
      <Parameter name="Type" type="string" value="Delaminated"/>
      <Parameter name="Node Set" type="string" value="insert"/>
    </ParameterList>
    <ParameterList name="open">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="upper end"/>
      <Parameter name="Components" type="string" value="z"/>
      <Parameter name="Velocity" type="string" value="0 0 0.1 m/s"/>
      <Parameter name="Ramp Time" type="string" value="2 ms"/>
    </ParameterList>
    <ParameterList name="close">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="lower end"/>
      <Parameter name="Components" type="string" value="z"/>
      <Parameter name="Velocity" type="string" value="0 0 -0.1 m/s"/>
      <Parameter name="Ramp Time" type="string" value="2 ms"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="25 ms"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="4"/>
    <Parameter name="History Interval" type="int" value="100"/>
  </ParameterList>
</ParameterList>
