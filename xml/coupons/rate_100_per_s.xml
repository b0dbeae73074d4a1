<!-- Strain-rate check, 100/s (with rate_100_per_s.xml / rate_1000_per_s.xml: the paper's
     Fig. 5 right): a [0]2 IM7/8552 strip (2 node layers, 2.82 x 1.41 in) stretched along the
     fibres at a uniform 100/s. Every node starts on the homogeneous velocity field
     v = eps-dot (x, -nu12 y, 0) of uniaxial stress, and the end columns keep it in x, so there
     is no wave: the stress is sigma = E11 (eps + tau eps-dot) with the rate term's tau
     (Rate Time 1 us here, large enough to stand well clear of the few-MPa
     oscillations the free edges start; off in Table 1's file) and the two rates differ by E11 tau
     (1000 - 100)/s (tests/regression/check_rates.py). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="0 degree strip at 100/s, IM7/8552"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter name="Horizon" type="string" value="2.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
      <Parameter name="Rate Time" type="string" value="1 us"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Laminates">
    <ParameterList name="strip">
      <Parameter name="Material" type="string" value="IM7_8552"/>
      <Parameter name="Layup" type="string" value="[0]2"/>
      <Parameter name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter name="Sublaminates" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="strip">
      <Parameter name="Shape" type="string" value="Laminate"/>
      <Parameter name="Laminate" type="string" value="strip"/>
      <Parameter name="Length" type="string" value="2.82 in"/>
      <Parameter name="Width" type="string" value="1.41 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="all">
      <Parameter name="Shape" type="string" value="All"/>
    </ParameterList>
    <ParameterList name="left end">
      <Parameter name="Lower Corner" type="string" value="-1.41 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="-1.269 1 1 in"/>
    </ParameterList>
    <ParameterList name="right end">
      <Parameter name="Lower Corner" type="string" value="1.269 -1 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="1.41 1 1 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="uniaxial field">
      <Parameter name="Type" type="string" value="Initial Velocity"/>
      <Parameter name="Node Set" type="string" value="all"/>
      <Parameter name="Velocity Gradient" type="string" value="100 0 0  0 -35.6 0  0 0 0 1/s"/>
    </ParameterList>
    <ParameterList name="hold">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="left end"/>
      <Parameter name="Components" type="string" value="x"/>
      <Parameter name="Velocity" type="string" value="-3.4023 0 0 m/s"/>
    </ParameterList>
    <ParameterList name="pull">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="right end"/>
      <Parameter name="Components" type="string" value="x"/>
      <Parameter name="Velocity" type="string" value="3.4023 0 0 m/s"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="100 us"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="0"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
