<!-- Bad deck: a plate 1e8 m long, 2e11 grid spacings: more nodes along one axis than a model may hold (node indices are 32-bit; the count used to overflow and get past the memory check). Found by cli_fuzz_check. -->
<ParameterList name="pdimpact">
  <Parameter name="Title" type="string" value="PMB plate pulled to fracture"/>
  <ParameterList name="Discretization">
    <Parameter name="Grid Spacing" type="string" value="0.5 mm"/>
    <Parameter name="Memory Limit MiB" type="int" value="1024"/>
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
      <Parameter name="Length" type="string" value="99999999999 mm"/>
      <Parameter name="Width" type="string" value="20 mm"/>
      <Parameter name="Thickness" type="string" value="2 mm"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Node Sets">
    <ParameterList name="left end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="-25 -10 -1 mm"/>
      <Parameter name="Upper Corner" type="string" value="-23.5 10 1 mm"/>
    </ParameterList>
    <ParameterList name="right end">
      <Parameter name="Shape" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="string" value="23.5 -10 -1 mm"/>
      <Parameter name="Upper Corner" type="string" value="25 10 1 mm"/>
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
    <Parameter name="End Time" type="string" value="60 us"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshots" type="int" value="12"/>
    <Parameter name="History Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
