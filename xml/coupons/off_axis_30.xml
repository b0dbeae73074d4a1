<!-- 30-degree off-axis tension coupon of IM7/8552 (the paper's Fig. 5 left): a unidirectional
     [30]4 strip (one node layer) of 8 x 1 in, loaded along x. The fibres lie at 30 degrees to
     the load, so the lattice is turned by 30 degrees (Lattice Angle) to put lattice bonds along
     them; the coupon keeps its rectangle. Spacing 0.05 in (20 nodes across the width; the
     calibration is done at this spacing). Grips hold / pull x only, so the ends may shear
     sideways as an off-axis coupon does; tabs over the grips do not fail. The stress-strain
     curve bends over before failure through the matrix softening C_m / (1 + eps / eps_0). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="30 degree off-axis tension coupon, IM7/8552"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.05 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="off axis">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[30]4"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="coupon">
      <Parameter name="Shape" type="string" value="Laminate"/>
      <Parameter name="Laminate" type="string" value="off axis"/>
      <Parameter name="Length" type="string" value="8 in"/>
      <Parameter name="Width" type="string" value="1 in"/>
      <Parameter name="Lattice Angle" type="double" value="30"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="left grip">
      <Parameter name="Lower Corner" type="string" value="-4 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-3.6 1 1 in"/>
    </ParameterList>
    <ParameterList name="right grip">
      <Parameter name="Lower Corner" type="string" value="3.6 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="4 1 1 in"/>
    </ParameterList>
    <ParameterList name="left tab">
      <Parameter name="Lower Corner" type="string" value="-4 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-3.2 1 1 in"/>
    </ParameterList>
    <ParameterList name="right tab">
      <Parameter name="Lower Corner" type="string" value="3.2 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="4 1 1 in"/>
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
      <Parameter name="Ramp Time" type="string" value="150 us"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="1.6 ms"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="100"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
