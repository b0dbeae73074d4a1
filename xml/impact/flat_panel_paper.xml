<!-- The reference paper's unconfigured (flat) panel at the paper's resolution: IM7/8552 skin
     [45/0/-45/90]3s (24 plies of 0.0072 in = 0.1728 in) smeared into 8 sublaminates, each
     homogeneous (the layup's mix of angles: A/8 each, D = T^2/12 A, as the paper describes; by
     angle, 3-ply blocks of one angle split along a +45 band to the frame), 0.141 in in-plane spacing, horizon 3.015 dx (below), struck at its centre by the 2.0 in, 91 g aluminium
     projectile (hemispherical nose). Modelled extent: 106 x 106 spacings (14.946 in square, 8 node
     layers: 89,888 nodes), the nodes outside a 14.1 in window held fixed as under the picture frame.
     The paper gives neither the frame's window nor its modelled extent; this extent is chosen so
     that the skin-stringer model of the same extent has about the paper's 130,000 nodes. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Flat IM7/8552 panel, paper resolution"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.141 in"/>
    <!-- The one parameter set on this panel with the current model (2026-12-24). At fixed
         failure strains a bond-based family's fracture energy grows with the horizon (PMB:
         G = 9/5 K s0^2 delta), which a perforation feels and coupon strengths do not. The
         paper's "close to twice the spacing" (2.015 dx, 12 in-layer neighbours) gave V50 305
         ft/s, 14 % below the test's 356; 3.015 dx (28 neighbours) brackets it at 350-357.5 ft/s.
         README "What does move it: the horizon". The skin-stringer decks take the same value. -->
    <Parameter name="Horizon" type="string" value="3.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="IM7_8552">
      <Parameter name="File" type="string" value="../materials/IM7_8552.xml"/>
      <!-- The rate term's tau (D = tau x stiffness): the paper gives no D. 0.16 us was
           calibrated on this panel's V50 with the former explicit rate term (2026-12-15) and
           kept since, not re-tuned for the current model or the horizon; with the exact split
           step it saturates (0.16 to 0.32 us adds about 9 ft/s at 2.015 dx) but it is still a
           value once set on this panel (README, Results). The skin-stringer deck takes the
           same value. -->
      <Parameter name="Rate Time" type="string" value="0.16 us"/>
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
      <Parameter name="Length" type="string" value="14.946 in"/>
      <Parameter name="Width" type="string" value="14.946 in"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="under frame">
      <Parameter name="Shape" type="string" value="Frame"/>
      <Parameter name="Lower Corner" type="string" value="-7.5 -7.5 -1 in"/>
      <Parameter name="Upper Corner" type="string" value="7.5 7.5 1 in"/>
      <Parameter name="Window Lower" type="string" value="-7.05 -7.05 in"/>
      <Parameter name="Window Upper" type="string" value="7.05 7.05 in"/>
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
    <Parameter name="Radius" type="string" value="1 in"/>
    <Parameter name="Length" type="string" value="1 in"/>
    <Parameter name="Mass" type="string" value="91 g"/>
    <!-- The contact penalty a tenth of the stiffest node's bond stiffness (5.77e7 N/m per
         node): penetrations stay below 0.13 mm (3.6 % of the spacing) and the stable step grows
         from 1.33e-7 to 1.74e-7 s (1.31x fewer steps). At 350 ft/s this moved the residual
         velocity from 33.2 to 19.5 m/s, less than moving the impact point by 0.01 in did
         (17.5 m/s): README "Contact stiffness". -->
    <Parameter name="Contact Stiffness Factor" type="double" value="0.1"/>
    <Parameter name="Position" type="string" value="0 0 1.15 in"/>
    <Parameter name="Velocity" type="string" value="0 0 -356 ft/s"/>
  </ParameterList>
  <!-- A skin of twice the contact distance: few pairs between the thin layers, and a rebuild
       every few tens of steps instead of every few. -->
  <ParameterList name="Short-Range Forces">
    <Parameter name="Skin Factor" type="double" value="2"/>
  </ParameterList>
  <ParameterList name="Ballistic Limit">
    <Parameter name="Velocities" type="string" value="250 280 300 350 ft/s"/>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="3 ms"/>
    <!-- Near V50 the panel springs back for milliseconds with the projectile on it: a shot is
         a rebound once the projectile moves backwards. -->
    <Parameter name="Rebound At Reversal" type="bool" value="true"/>
    <!-- The interply pairs' stiffness in the mass (alpha dt^2 K_ip, solver/interply_inertia.hpp):
         the eight layers' through-thickness beat (8.7e6 1/s) no longer sets the step, which
         grows from 2.08e-7 to 4.47e-7 s (contact sets it now): a shot in half the wall time.
         0.5 is the least that frees the step (0.3 leaves it at 3.3e-7 s); the panel's lowest
         through-thickness mode (1.7e6 1/s) runs 8.5 % slow, its bending at a 2 in wavelength
         0.3 %. At 400 ft/s it moved the residual less than a 0.01 in offset of the impact
         point does (0.14 against 0.20 m/s); near V50 it changes outcomes (365 ft/s rebounds
         with it): the V50 in README (Results) is the lumped series'; the re-run with it
         (docs/results/flat_inertia_shots) puts V50 provisionally near 363-365 ft/s
         (perf/README.md "Interply inertia"). -->
    <Parameter name="Interply Inertia" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="20"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
