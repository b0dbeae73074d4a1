<!-- Double cantilever beam (mode I delamination growth, ASTM D5528 geometry class) at the
     paper's grid: a [0]24 IM7/8552 beam of 0.0072 in plies smeared into 8 sublaminates as in the
     paper (3 plies, one node layer each: two arms of 4 layers, h = 0.0864 in), 0.141 in spacing,
     5.64 in long and 0.564 in wide (40 x 4 nodes). The mid-plane interface is cut over the
     first 10 node columns (the insert film: a0 = 9.5 spacings = 1.34 in from the load line at
     the first column's centre), and the end columns of the two arms are pulled apart at 0.1 m/s
     each (after a 2 ms ramp) until the crack has grown by about 10 spacings.
     tests/regression/check_beam_delamination.py (ctest cli_delamination_dcb_growth) compares
     the energy release rate from the load, the opening and beam theory,
     G = 12 P^2 a^2 / (E b^2 h^3) with a from the compliance, against G_Ic during growth. The
     interface strength is lowered to the mesh-size adjusted one (Cohesive Zone Pairs 10: N =
     6.8 MPa): the cohesive zone of these slender arms at the interface's own 60 MPa is 0.6 mm,
     a sixth of a spacing, and growth would then be strength-controlled (see that script). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="DCB: mode I delamination growth, [0]24 in 8 sublaminates"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
      <Parameter name="Cohesive Zone Pairs" type="double" value="10"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="beam">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[0]24"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="8"/>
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
    <!-- The two node layers next to the mid-plane over the first 10 columns. -->
    <ParameterList name="insert">
      <Parameter name="Lower Corner" type="string" value="-3 -1 -0.02 in"/>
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
