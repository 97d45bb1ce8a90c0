<!-- A task that extends a task that extends it back: the chain is named, once.
     expect: bases/cycle_back.xml:3: task 'extends_cycle.xml' extends itself (extends_cycle.xml -> bases/cycle_back.xml -> extends_cycle.xml)
-->
<task extends="bases/cycle_back.xml" name="extends_cycle">
  <component id="source" type="demo.ramp"/>
</task>
