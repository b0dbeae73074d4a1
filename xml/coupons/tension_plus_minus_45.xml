<!-- +-45 [45/-45]2s tension coupon of IM7/8552 (in-plane shear, G12), 8 plies of 0.0072 in, each its own sublaminate,
     5.64 x 1.128 in at the paper's 0.141 in spacing. The left end is held along x, the right
     end pulled at a constant speed after a short ramp (strain rate about 7/s). Tabs over the
     grips and one horizon beyond them do not fail, as bonded tabs keep a real coupon from
     failing at its grips (next to a rigid grip the peridynamic strain is higher). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="+-45 tension coupon, IM7/8552"/>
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
    <ParameterList name="angle-ply">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[45/-45]2s"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="8"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="coupon">
      <Parameter name="Shape" type="string" value="Laminate"/>
      <Parameter name="Laminate" type="string" value="angle-ply"/>
      <Parameter name="Length" type="string" value="5.64 in"/>
      <Parameter name="Width" type="string" value="1.128 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="left grip">
      <Parameter name="Lower Corner" type="string" value="-2.82 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-2.55 1 1 in"/>
    </ParameterList>
    <ParameterList name="right grip">
      <Parameter name="Lower Corner" type="string" value="2.55 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="2.82 1 1 in"/>
    </ParameterList>
    <ParameterList name="left tab">
      <Parameter name="Lower Corner" type="string" value="-2.82 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-2.26 1 1 in"/>
    </ParameterList>
    <ParameterList name="right tab">
      <Parameter name="Lower Corner" type="string" value="2.26 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="2.82 1 1 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="hold">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="left grip"/>
      <Parameter name="Components" type="string" value="x"/>
    </ParameterList>
    <ParameterList name="left tab">
      <Parameter name="Type" type="string" value="No Failure"/>
      <Parameter name="Node Set" type="string" value="left tab"/>
    </ParameterList>
    <ParameterList name="right tab">
      <Parameter name="Type" type="string" value="No Failure"/>
      <Parameter name="Node Set" type="string" value="right tab"/>
    </ParameterList>
    <ParameterList name="pull">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="right grip"/>
      <Parameter name="Components" type="string" value="x"/>
      <Parameter name="Velocity" type="string" value="1 0 0 m/s"/>
      <Parameter name="Ramp Time" type="string" value="100 us"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="800 us"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="100"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
