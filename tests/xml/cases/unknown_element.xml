<!-- Misspelt and unknown elements in a task, and a misspelt <param> inside a component.
     expect: 8: unknown element <compnent> in a task (did you mean 'component'?)
     expect: 9: unknown element <sensor> in a task (valid elements: plugins, clock, run, executor, component, composite, connect, splice)
     expect: 11: unexpected <parm> inside <component> (did you mean <param>?)
     expect: 12: unexpected <value> inside <component> (only <param name="..." value="..."/> is allowed here)
-->
<task name="unknown_element">
  <compnent id="source" type="demo.ramp"/>
  <sensor id="camera" type="demo.image_source"/>
  <component id="ramp" type="demo.ramp">
    <parm name="slope" value="2"/>
    <value>3</value>
  </component>
</task>
