<!-- --set overrides name a component or composite by path; an unknown path gets a hint. The
     task itself is valid: every error comes from the overrides.
     set: filtr.alpha=0.3
     set: filter/smoth.alpha=0.3
     set: nothing_like_it.gain=1
     expect: set filtr.alpha=0.3: no component or composite named 'filtr' (did you mean 'filter'?)
     expect: set filter/smoth.alpha=0.3: no component or composite named 'filter/smoth' (did you mean 'filter/smooth'?)
     expect: set nothing_like_it.gain=1: no component or composite named 'nothing_like_it'
-->
<task name="override_unknown_target">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gain" value="2"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
