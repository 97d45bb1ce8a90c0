<!-- A <set> that names nothing is an error at its line, with the closest name; so is a <set> of
     the wrong form, and an unknown type or parameter it gives. The base task is valid.
     expect: 20: <set>: no component or behavior 'smoth' in behavior 'filter' (../behaviors/smoother.xml) (did you mean 'smooth'?)
     expect: 21: <set>: no component or behavior 'filtr' in the task (did you mean 'filter'?)
     expect: 22: no component or composite named 'sourc' (did you mean 'source'?)
     expect: 23: composite 'filter' has no parameter 'alpah' (did you mean 'alpha'?)
     expect: 24: unknown parameter 'slop' for component 'source' (demo.ramp) (did you mean 'slope'?)
     expect: 25: unknown component type 'demo.lowpas' for component 'filter/smooth' (did you mean 'demo.lowpass'?)
     expect: 26: 'filter' is a behavior, not a component (choose its file with <set behavior="filter" file="..."/>)
     expect: 27: 'source' is a component, not a behavior (choose its type with <set component="source" type="..."/>)
     expect: 28: <set>: 'source' is a component: nothing is inside it
     expect: 29: <set> names nothing to change (<set param="path.name" value="..."/>, <set component="path" type="..."/>, <set behavior="path" file="..."/> or <set state="name" timeout_s="..."/>)
     expect: 30: <set> names more than one thing to change (<set param="path.name" value="..."/>, <set component="path" type="..."/>, <set behavior="path" file="..."/> or <set state="name" timeout_s="..."/>)
     expect: 31: <set param> needs a 'value' attribute (<set param="path.name" value="..."/>, <set component="path" type="..."/>, <set behavior="path" file="..."/> or <set state="name" timeout_s="..."/>)
     expect: 32: 'type' does not go with 'param' in a <set> (<set param="path.name" value="..."/>, <set component="path" type="..."/>, <set behavior="path" file="..."/> or <set state="name" timeout_s="..."/>)
     expect: 33: 'param' must be 'path.parameter', got 'source' (for example sim.scene or mission/approach/law.gain)
     expect: 34: <set state>: the task has no <sequencer>
-->
<task extends="bases/filter_task.xml" name="extends_set_unknown_targets">
  <set component="filter/smoth" type="demo.lowpass"/>
  <set component="filtr/smooth" type="demo.lowpass"/>
  <set param="sourc.slope" value="1"/>
  <set param="filter.alpah" value="0.5"/>
  <set param="source.slop" value="1"/>
  <set component="filter/smooth" type="demo.lowpas"/>
  <set component="filter" type="demo.gain"/>
  <set behavior="source" file="behaviors/smoother.xml"/>
  <set component="source/inner" type="demo.gain"/>
  <set value="1"/>
  <set param="source.slope" component="source" value="1"/>
  <set param="source.slope"/>
  <set param="source.slope" value="1" type="demo.gain"/>
  <set param="source" value="1"/>
  <set state="grasp_approach" timeout_s="60"/>
</task>
