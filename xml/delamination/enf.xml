<!-- End-notched flexure (mode II delamination growth) at the paper's grid: the [0]24 beam of
     dcb.xml (8 node layers, h = 0.0864 in per arm), 11.421 in long (81 x 4 nodes), on supports
     under its end columns (span 2L = 80 spacings), pressed down at mid-span, on its middle
     column alone, at 0.1 m/s. The mid-plane interface is cut from the left end over 33 columns
     (a0 = 32.5 spacings from the support, a0 / L = 0.81: growth under a displacement-controlled
     load is stable above about 0.7, and the crack has 7.5 spacings to go to the load point).
     The crack faces touch (the broken pairs' crack-face contact; Short-Range Forces for the
     rest). tests/regression/check_beam_delamination.py compares G = 9 P^2 a^2 / (16 E b^2 h^3),
     a from the compliance, with G_IIc during growth (README, "Delamination growth"; about 30
     min at 1 thread: not in ctest).
     Why one loaded column: the ENF is not symmetric, and its beam turns at the load point; a
     nose on two columns 0.141 in apart held at one height clamps that turn (on the 80-column
     beam the supports then carried 35 % and 65 % of the load instead of half each, and the beam
     was 0.887 times as compliant as beam theory).
     Why this beam and this strength: a slender beam's mode II cohesive zone is about
     sqrt(E11 h G_IIc) / S long (h the arm's thickness): 5 mm at the interface's own S = 90 MPa,
     under 2 spacings, so the tip's column of pairs reaches S only far above the LEFM load (no
     growth up to 4.3 G_IIc); 11 mm (3 spacings) at S = 40 MPa, resolved and still short of the
     7.5-spacing ligament (S = 30 MPa, a 4-spacing zone, grew at 0.91 G_IIc, initiated at 0.84:
     the zone then reaches the load point). (The DCB's mesh-size adjusted N = 6.8 MPa, Cohesive Zone
     Pairs 10, is Turon's rule for a bulk zone; applied to mode II it gives S = 11.9 MPa and a
     38 mm zone, longer than the ligament: one Cohesive Zone Pairs value cannot serve both
     beams.) -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="ENF: mode II delamination growth, [0]24 in 8 sublaminates"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
      <!-- The mode II strength lowered so that the cohesive zone is resolved (see above). -->
      <Parameter name="Interlaminar Shear Strength" type="string" value="40 MPa"/>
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
      <Parameter name="Length" type="string" value="11.421 in"/>
      <Parameter name="Width" type="string" value="0.564 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="insert">
      <Parameter name="Lower Corner" type="string" value="-6 -1 -0.02 in"/>
      <Parameter name="Upper Corner" type="string" value="-1.1 1 0.02 in"/>
    </ParameterList>
    <ParameterList name="left support">
      <Parameter name="Lower Corner" type="string" value="-6 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-5.5 1 -0.07 in"/>
    </ParameterList>
    <ParameterList name="right support">
      <Parameter name="Lower Corner" type="string" value="5.5 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="6 1 -0.07 in"/>
    </ParameterList>
    <ParameterList name="nose">
      <Parameter name="Lower Corner" type="string" value="-0.05 -1 0.07 in"/>
      <Parameter name="Upper Corner" type="string" value="0.05 1 1 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="insert film">
      <Parameter name="Type" type="string" value="Delaminated"/>
      <Parameter name="Node Set" type="string" value="insert"/>
    </ParameterList>
    <ParameterList name="left">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="left support"/>
      <Parameter name="Components" type="string" value="z"/>
    </ParameterList>
    <ParameterList name="right">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="right support"/>
      <Parameter name="Components" type="string" value="x y z"/>
    </ParameterList>
    <ParameterList name="press">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="nose"/>
      <Parameter name="Components" type="string" value="z"/>
      <Parameter name="Velocity" type="string" value="0 0 -0.1 m/s"/>
      <Parameter name="Ramp Time" type="string" value="2 ms"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="115 ms"/>
  </ParameterList>
  <!-- Node-to-node contact besides the crack faces' own (the insert's broken pairs keep their
       faces apart along the layers' normal, lamina_forces.cpp): fragments, if any. -->
  <ParameterList name="Short-Range Forces"/>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="4"/>
    <Parameter name="History Interval" type="int" value="100"/>
  </ParameterList>
</ParameterList>
