<!-- A composite that includes itself, directly or through another one, is reported at the
     including line with the chain of files; the rest of the task is still checked.
     expect: behaviors/self_including.xml:7: composite file 'behaviors/self_including.xml' includes itself (behaviors/self_including.xml -> behaviors/self_including.xml)
     expect: behaviors/loop_b.xml:7: composite file 'behaviors/loop_a.xml' includes itself (behaviors/loop_a.xml -> behaviors/loop_b.xml -> behaviors/loop_a.xml)
-->
<task name="composite_includes_itself">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="self" file="behaviors/self_including.xml"/>
  <behavior id="loop" file="behaviors/loop_a.xml"/>
  <connect from="source.value" to="self.in"/>
  <connect from="self.out" to="loop.in"/>
  <connect from="loop.out" to="display.value"/>
</task>
