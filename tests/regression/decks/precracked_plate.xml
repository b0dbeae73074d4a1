<!-- Regression deck: the small PMB plate of small_tension.xml with an edge pre-crack (a bond
     filter) across its width: 2.9 mm from the y = -5 mm edge to its tip at y = -2.1 mm, in the
     plane x = 0 (between node planes), through the thickness. No bond meets its edge: bonds
     meet x = 0 at y = -2.25 mm + multiples of 1/24 mm (-2 mm among them, -2.1 mm not). Pulled
     along x, it must break first at the tip (check_precrack.py). Pulled at 0.5 m/s: the 5 m/s
     of small_tension.xml breaks it at the grip by its first wave (strain v / c = 9.2e-4, 3.7
     times s0 = 2.5e-4). -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="Edge-cracked PMB plate pulled to fracture"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.5 mm"/>
    <Parameter name="Horizon" type="string" value="3.015 dx"/>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="glass">
      <Parameter name="Model" type="string" value="PMB"/>
      <Parameter name="Density" type="string" value="2440 kg/m^3"/>
      <Parameter name="Bulk Modulus" type="string" value="48 GPa"/>
      <Parameter name="Fracture Energy" type="string" value="8 J/m^2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="plate">
      <Parameter name="Shape" type="string" value="Plate"/>
      <Parameter name="Material" type="string" value="glass"/>
      <Parameter name="Center" type="string" value="0 0 0 mm"/>
      <Parameter name="Length" type="string" value="25 mm"/>
      <Parameter name="Width" type="string" value="10 mm"/>
      <Parameter name="Thickness" type="string" value="2 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Bond Filters">
    <ParameterList name="edge crack">
      <Parameter name="Corner" type="string" value="0 -6 -2 mm"/>
      <Parameter name="Edge A" type="string" value="0 3.9 0 mm"/>
      <Parameter name="Edge B" type="string" value="0 0 4 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="left end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="-12.5 -5 -1 mm"/>
      <Parameter name="Upper Corner" type="string" value="-11 5 1 mm"/>
    </ParameterList>
    <ParameterList name="right end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="11 -5 -1 mm"/>
      <Parameter name="Upper Corner" type="string" value="12.5 5 1 mm"/>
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
      <Parameter name="Velocity" type="string" value="0.5 0 0 m/s"/>
      <Parameter name="Ramp Time" type="string" value="5 us"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="End Time" type="string" value="30 us"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshot Interval" type="string" value="0.5 us"/>
    <Parameter name="Fields" type="string" value="damage"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
