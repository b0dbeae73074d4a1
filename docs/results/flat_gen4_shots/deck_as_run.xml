<!-- /work/main/xml/impact/flat_panel_paper.xml as run by pdimpact 0.1.0 (5286cbd944eb-dirty) -->
<ParameterList name="ANONYMOUS">
  <Parameter docString="" id="0" isDefault="false" isUsed="true" name="Title" type="string" value="Flat IM7/8552 panel, paper resolution"/>
  <ParameterList id="4" name="Discretization">
    <Parameter docString="" id="1" isDefault="false" isUsed="true" name="Grid Spacing" type="string" value="0.141 in"/>
    <Parameter docString="" id="2" isDefault="false" isUsed="true" name="Horizon" type="string" value="2.015 dx"/>
    <Parameter docString="Memory one MPI rank may use for the model; a deck whose estimate (printed by check) exceeds it is refused before anything is allocated. 0: the host's available memory shared among its ranks" id="3" isDefault="false" isUsed="true" name="Memory Limit MiB" type="int" value="0"/>
  </ParameterList>
  <ParameterList id="30" name="Materials">
    <ParameterList id="29" name="IM7_8552">
      <Parameter docString="" id="5" isDefault="false" isUsed="true" name="File" type="string" value="../materials/IM7_8552.xml"/>
      <Parameter docString="" id="6" isDefault="false" isUsed="true" name="Rate Time" type="string" value="0.16 us"/>
      <Parameter docString="" id="7" isDefault="false" isUsed="true" name="Model" type="string" value="Lamina"/>
      <Parameter docString="" id="8" isDefault="false" isUsed="true" name="Density" type="string" value="98.6 lb/ft^3"/>
      <Parameter docString="" id="9" isDefault="false" isUsed="true" name="E11" type="string" value="22.05 Msi"/>
      <Parameter docString="" id="10" isDefault="false" isUsed="true" name="E22" type="string" value="1.355 Msi"/>
      <Parameter docString="" id="11" isDefault="false" isUsed="true" name="Nu12" type="double" value="3.55999999999999983e-01"/>
      <Parameter docString="" id="12" isDefault="false" isUsed="true" name="G12" type="string" value="0.68 Msi"/>
      <Parameter docString="" id="13" isDefault="false" isUsed="true" name="E33" type="string" value="1.355 Msi"/>
      <Parameter docString="" id="14" isDefault="false" isUsed="true" name="G13" type="string" value="0.68 Msi"/>
      <Parameter docString="" id="15" isDefault="false" isUsed="true" name="Fiber Compression Failure Strain" type="double" value="-1.22900000000000006e-02"/>
      <Parameter docString="" id="16" isDefault="false" isUsed="true" name="Fiber Tension Failure Strain" type="double" value="1.57799999999999989e-02"/>
      <Parameter docString="" id="17" isDefault="false" isUsed="true" name="Matrix Compression Failure Strain" type="double" value="-2.93999999999999991e-02"/>
      <Parameter docString="" id="18" isDefault="false" isUsed="true" name="Matrix Tension Failure Strain" type="double" value="7.15000000000000011e-03"/>
      <Parameter docString="" id="19" isDefault="false" isUsed="true" name="Matrix Shear Failure Strain" type="double" value="1.94399999999999989e-02"/>
      <Parameter docString="" id="20" isDefault="false" isUsed="true" name="Mode I Toughness" type="string" value="1.14 in-lbf/in^2"/>
      <Parameter docString="" id="21" isDefault="false" isUsed="true" name="Mode II Toughness" type="string" value="3.52 in-lbf/in^2"/>
      <Parameter docString="Poisson ratio 2-3 (not in the paper; 0.5 is typical of carbon/epoxy)" id="22" isDefault="false" isUsed="true" name="Nu23" type="double" value="5.00000000000000000e-01"/>
      <Parameter docString="N, the interply traction at which a delamination starts to open (not in the paper; 60 MPa is typical of the interlaminar tensile strength of carbon/toughened-epoxy tape such as IM7/8552). Used as min(N, the mesh-size adjusted strength, sqrt(2 G_Ic K_n)) with K_n = E33 / t the pair's penalty stiffness: see Cohesive Zone Pairs" id="23" isDefault="false" isUsed="true" name="Interlaminar Normal Strength" type="string" value="60 MPa"/>
      <Parameter docString="S, the interply shear traction at which a delamination starts to slide (not in the paper; 90 MPa is typical of IM7/8552-class tape). Used as min(S, the mesh-size adjusted strength, sqrt(2 G_IIc K_s))" id="24" isDefault="false" isUsed="true" name="Interlaminar Shear Strength" type="string" value="90 MPa"/>
      <Parameter docString="eta of the Benzeggagh-Kenane rule G_c = G_Ic + (G_IIc - G_Ic) B^eta, B the shear share of the energy (not in the paper; 2.1 is the value fitted for IM7/8552 in NASA's mixed-mode delamination benchmarks)" id="25" isDefault="false" isUsed="true" name="Mixed Mode Exponent" type="double" value="2.10000000000000009e+00"/>
      <Parameter docString="Interply pairs the cohesive zone should span: where the grid is coarser than the zone length 9 pi E33 G_c / (32 strength^2) over this many spacings, the strength is lowered to sqrt(9 pi E33 G_c / (32 pairs dx)) so that delaminations grow at G_c whatever the grid (Turon et al., Eng. Fract. Mech. 74, 2007). Default 0: no adjustment (at the paper's 0.141 in grid, 3 pairs would give 12 / 22 MPa, and an impact then delaminates most of a panel)" id="26" isDefault="false" isUsed="true" name="Cohesive Zone Pairs" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="eps_0 of the matrix softening C_m = C_m0 / (1 + eps / eps_0) (not in the paper; 0.02 makes matrix bonds 26 % softer at e_mt0 = 0.00715)" id="27" isDefault="false" isUsed="true" name="Softening Strain" type="double" value="2.00000000000000004e-02"/>
      <Parameter docString="beta of the control of the layers' zero-energy modes (solver/layer_fit.hpp): a penalty, with modulus beta (G13 + G23) / 2, on the part of the transverse displacements of each node's in-layer bonds that a quadratic fit cannot follow. It leaves every locally quadratic deformation (homogeneous strain, bending) and all in-plane fields untouched, so no elastic constant changes. Without it (0) a transverse displacement alternating from one node column to the next stores no energy, and a crack tip or a contact zone kinks between two columns. The default 4 gives a wave 2 spacings long the continuum's transverse shear energy (0.96 of it) and waves of 3 to 16 spacings 0.50 to 0.81 of it (0.02 to 0.80 without: tests/unit/test_transverse_modes.cpp). Acts on nodes with interply bonds (a lone layer has no frame)" id="28" isDefault="false" isUsed="true" name="Hourglass Stiffness" type="double" value="4.00000000000000000e+00"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="37" name="Laminates">
    <ParameterList id="36" name="skin">
      <Parameter docString="" id="31" isDefault="false" isUsed="true" name="Material" type="string" value="IM7_8552"/>
      <Parameter docString="" id="32" isDefault="false" isUsed="true" name="Layup" type="string" value="[45/0/-45/90]3s"/>
      <Parameter docString="" id="33" isDefault="false" isUsed="true" name="Ply Thickness" type="string" value="0.0072 in"/>
      <Parameter docString="" id="34" isDefault="false" isUsed="true" name="Sublaminates" type="int" value="8"/>
      <Parameter docString="" id="35" isDefault="false" isUsed="true" name="Smearing" type="string" value="Homogeneous"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="47" name="Regions">
    <ParameterList id="46" name="skin">
      <Parameter docString="" id="38" isDefault="false" isUsed="true" name="Shape" type="string" value="Laminate"/>
      <Parameter docString="" id="39" isDefault="false" isUsed="true" name="Laminate" type="string" value="skin"/>
      <Parameter docString="" id="40" isDefault="false" isUsed="true" name="Length" type="string" value="14.946 in"/>
      <Parameter docString="" id="41" isDefault="false" isUsed="true" name="Width" type="string" value="14.946 in"/>
      <Parameter docString="Name of the material (a sublist of Materials); Box and Plate only" id="42" isDefault="false" isUsed="true" name="Material" type="string" value=""/>
      <Parameter docString="Centre of the plate" id="43" isDefault="false" isUsed="true" name="Center" type="string" value="0 0 0 m"/>
      <Parameter docString="Node layers through each sublaminate (at most 100)" id="44" isDefault="false" isUsed="true" name="Layers Per Sublaminate" type="int" value="1"/>
      <Parameter docString="Turns the in-plane lattice about z by this many degrees, so that fibres at any angle (layup angle minus this one a multiple of 45) lie along lattice bonds; the plate keeps its rectangle, filled with the lattice points inside it (Length and Width then need not be whole numbers of grid spacings)" id="45" isDefault="false" isUsed="true" name="Lattice Angle" type="double" value="0.00000000000000000e+00"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="54" name="Node Sets">
    <ParameterList id="53" name="under frame">
      <Parameter docString="" id="48" isDefault="false" isUsed="true" name="Shape" type="string" value="Frame"/>
      <Parameter docString="" id="49" isDefault="false" isUsed="true" name="Lower Corner" type="string" value="-7.5 -7.5 -1 in"/>
      <Parameter docString="" id="50" isDefault="false" isUsed="true" name="Upper Corner" type="string" value="7.5 7.5 1 in"/>
      <Parameter docString="" id="51" isDefault="false" isUsed="true" name="Window Lower" type="string" value="-7.05 -7.05 in"/>
      <Parameter docString="" id="52" isDefault="false" isUsed="true" name="Window Upper" type="string" value="7.05 7.05 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="59" name="Boundary Conditions">
    <ParameterList id="58" name="clamp">
      <Parameter docString="" id="55" isDefault="false" isUsed="true" name="Type" type="string" value="Fixed"/>
      <Parameter docString="" id="56" isDefault="false" isUsed="true" name="Node Set" type="string" value="under frame"/>
      <Parameter docString="Constrained components: any of x, y, z separated by spaces" id="57" isDefault="false" isUsed="true" name="Components" type="string" value="x y z"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="68" name="Impactor">
    <Parameter docString="" id="60" isDefault="false" isUsed="true" name="Shape" type="string" value="Hemispherical Cylinder"/>
    <Parameter docString="" id="61" isDefault="false" isUsed="true" name="Radius" type="string" value="1 in"/>
    <Parameter docString="" id="62" isDefault="false" isUsed="true" name="Length" type="string" value="1 in"/>
    <Parameter docString="" id="63" isDefault="false" isUsed="true" name="Mass" type="string" value="91 g"/>
    <Parameter docString="" id="64" isDefault="false" isUsed="true" name="Contact Stiffness Factor" type="double" value="1.00000000000000006e-01"/>
    <Parameter docString="" id="65" isDefault="false" isUsed="true" name="Position" type="string" value="0 0 1.15 in"/>
    <Parameter docString="" id="66" isDefault="false" isUsed="true" name="Velocity" type="string" value="0 0 -88.39200000000001 m/s"/>
    <Parameter docString="Coulomb friction coefficient between impactor and nodes" id="67" isDefault="false" isUsed="true" name="Friction" type="double" value="0.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="72" name="Short-Range Forces">
    <Parameter docString="" id="69" isDefault="false" isUsed="true" name="Skin Factor" type="double" value="2.00000000000000000e+00"/>
    <Parameter docString="Contact distance as a fraction of the smaller lattice spacing" id="70" isDefault="false" isUsed="true" name="Radius Factor" type="double" value="9.00000000000000022e-01"/>
    <Parameter docString="Repulsion micromodulus as a multiple of the bonds'" id="71" isDefault="false" isUsed="true" name="Stiffness Factor" type="double" value="1.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="82" name="Ballistic Limit">
    <Parameter docString="" id="73" isDefault="false" isUsed="true" name="Velocities" type="string" value="290 320 300 ft/s"/>
    <Parameter docString="Bisection stops when the bracket is narrower" id="74" isDefault="false" isUsed="true" name="Tolerance" type="string" value="1 m/s"/>
    <Parameter docString="Upper bound on the number of bisection shots" id="75" isDefault="false" isUsed="true" name="Max Shots" type="int" value="12"/>
    <Parameter docString="After the bisection (or the listed speeds): this many perturbed shots at speeds spread evenly over V50 +- Ensemble Spread (V50 the middle of the bracket)" id="76" isDefault="false" isUsed="true" name="Ensemble Shots" type="int" value="0"/>
    <Parameter docString="Seed of the ensemble's perturbations: shot n draws its own from (Seed, n), so the seed and the deck reproduce every shot bitwise" id="77" isDefault="false" isUsed="true" name="Seed" type="int" value="1"/>
    <Parameter docString="Ensemble shots: the impact point moves across the flight direction to a point uniform in a disc of this radius" id="78" isDefault="false" isUsed="true" name="Impact Point Scatter" type="string" value="0 m"/>
    <Parameter docString="Ensemble shots: the flight direction tilts from the nominal one by an angle uniform over the cone of this half-angle, e.g. '2 deg' (at most 30 deg)" id="79" isDefault="false" isUsed="true" name="Obliquity Scatter" type="string" value="0 deg"/>
    <Parameter docString="MIL-STD-662F style V50: the mean of this many highest partial and as many lowest complete penetrations" id="80" isDefault="false" isUsed="true" name="MIL-STD Pairs" type="int" value="3"/>
    <Parameter docString="The MIL-STD-662F style V50 needs those speeds to lie within this spread" id="81" isDefault="false" isUsed="true" name="MIL-STD Spread" type="string" value="125 ft/s"/>
  </ParameterList>
  <ParameterList id="90" name="Solver">
    <Parameter docString="" id="83" isDefault="false" isUsed="true" name="End Time" type="string" value="3 ms"/>
    <Parameter docString="" id="84" isDefault="false" isUsed="true" name="Rebound At Reversal" type="bool" value="true"/>
    <Parameter docString="Steps to run; 0 runs to End Time" id="85" isDefault="false" isUsed="true" name="Number of Steps" type="int" value="0"/>
    <Parameter docString="Fraction of the stable time step used" id="86" isDefault="false" isUsed="true" name="Safety Factor" type="double" value="8.00000000000000044e-01"/>
    <Parameter docString="Accept a Time Step above the stable limit (unsafe)" id="87" isDefault="false" isUsed="true" name="Force Time Step" type="bool" value="false"/>
    <Parameter docString="With an impactor: end the run once the shot is a perforation or a rebound" id="88" isDefault="false" isUsed="true" name="Stop When Decided" type="bool" value="true"/>
    <Parameter docString="With an impactor: at the end of a run it is embedded (at rest in the target) when its speed along the flight axis is at most this fraction of the impact speed (0.05: below 0.25 % of its kinetic energy)" id="89" isDefault="false" isUsed="true" name="Rest Speed Fraction" type="double" value="5.00000000000000028e-02"/>
  </ParameterList>
  <ParameterList id="97" name="Output">
    <Parameter docString="" id="91" isDefault="false" isUsed="true" name="Snapshots" type="int" value="20"/>
    <Parameter docString="" id="92" isDefault="false" isUsed="true" name="History Interval" type="int" value="20"/>
    <Parameter docString="Output directory; empty: '&lt;deck name>_output' in the working directory" id="93" isDefault="false" isUsed="true" name="Directory" type="string" value=""/>
    <Parameter docString="Snapshot fields: any of displacement, velocity, force, damage (with laminate regions damage also writes fiber_damage, matrix_damage and delamination: broken fractions by bond family)" id="94" isDefault="false" isUsed="true" name="Fields" type="string" value="displacement velocity damage"/>
    <Parameter docString="Steps between checkpoints (checkpoint.h5, for `pdimpact run --restart`); 0: none" id="95" isDefault="false" isUsed="true" name="Checkpoint Interval" type="int" value="0"/>
    <Parameter docString="Wall-clock time between progress lines" id="96" isDefault="false" isUsed="true" name="Progress Interval" type="string" value="5 s"/>
  </ParameterList>
  <Validators/>
</ParameterList>

