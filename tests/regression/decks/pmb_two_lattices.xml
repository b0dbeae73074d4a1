<!-- Regression deck: a PMB block (1 mm lattice) under a two-layer plate (1.5 mm layers), with
     an edge crack (a bond filter) through both, scattered critical stretches, a node-family
     calibrated micromodulus and a checkpoint: the set-up that each MPI rank builds only its
     part of (issue 17). compare_runs.py runs it on 1 and 3 ranks and compares mesh.h5 (nodes,
     micromodulus, critical stretch, bonds per node), the checkpoint (every bond's state, in
     global bond order) and the results bitwise. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="PMB block and plate pulled apart"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="1 mm"/>
    <Parameter name="Horizon" type="string" value="3.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="glass">
      <Parameter name="Model" type="string" value="PMB"/>
      <Parameter name="Density" type="string" value="2440 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="48 GPa"/>
      <Parameter name="Fracture Energy" type="string" value="8 J/m^2"/>
      <Parameter name="Micromodulus" type="string" value="Node Family"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="block">
      <Parameter name="Material" type="string" value="glass"/>
      <Parameter name="Lower Corner" type="string" value="-15 -6 -4 mm"/>
      <Parameter name="Upper Corner" type="string" value="15 6 0 mm"/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Shape" type="string" value="Plate"/>
      <Parameter name="Material" type="string" value="glass"/>
      <Parameter name="Center" type="string" value="0 0 1.5 mm"/>
      <Parameter name="Length" type="string" value="30 mm"/>
      <Parameter name="Width" type="string" value="12 mm"/>
      <Parameter name="Thickness" type="string" value="3 mm"/>
      <Parameter name="Layers" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Bond Filters">
    <ParameterList name="edge crack">
      <Parameter name="Corner" type="string" value="0.25 -7 -5 mm"/>
      <Parameter name="Edge A" type="string" value="0 5 0 mm"/>
      <Parameter name="Edge B" type="string" value="0 0 9 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Strength Scatter">
    <Parameter name="Coefficient Of Variation" type="double" value="0.1"/>
    <Parameter name="Seed" type="int" value="7"/>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="left end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="-15 -6 -4 mm"/>
      <Parameter name="Upper Corner" type="string" value="-13 6 3 mm"/>
    </ParameterList>
    <ParameterList name="right end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="13 -6 -4 mm"/>
      <Parameter name="Upper Corner" type="string" value="15 6 3 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="hold">
      <Parameter name="Type" type="string" value="Fixed"/>
      <Parameter name="Node Set" type="string" value="left end"/>
    </ParameterList>
    <ParameterList name="pull">
      <Parameter name="Type" type="string" value="Prescribed Velocity"/>
      <Parameter name="Node Set" type="string" value="right end"/>
      <Parameter name="Components" type="string" value="x"/>
      <Parameter name="Velocity" type="string" value="5 0 0 m/s"/>
      <Parameter name="Ramp Time" type="string" value="5 us"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="30 us"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="3"/>
    <Parameter name="History Interval" type="int" value="20"/>
    <Parameter name="Checkpoint Interval" type="int" value="100"/>
  </ParameterList>
</ParameterList>
