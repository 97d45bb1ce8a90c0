<!-- Attributes an element does not have: a hint for a misspelling, else the valid ones.
     expect: 9: unknown attribute 'kind' on <component> (valid attributes: id, type)
     expect: 10: unknown attribute 'unit' on <param> (valid attributes: name, value)
     expect: 13: unknown attribute 'dealy' on <connect> (did you mean 'delay'?)
     expect: 14: unknown attribute 'rate' on <clock> (valid attributes: mode, period, source)
     expect: 8: unknown attribute 'nmae' on <task> (did you mean 'name'?)
-->
<task nmae="unknown_attribute">
  <component id="source" type="demo.ramp" kind="sensor">
    <param name="slope" value="2" unit="1/s"/>
  </component>
  <component id="scale" type="demo.gain"/>
  <connect from="source.value" to="scale.in" dealy="1"/>
  <clock mode="wall" rate="50"/>
</task>
