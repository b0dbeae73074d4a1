<!-- Bad deck: the root element is not a ParameterList. -->
<Deck>
  <ParameterList name="pdimpact"/>
</Deck>
