<!-- A misspelt root element.
     expect: 4: the root element is <tsak>, a task file needs <task> (did you mean <task>?)
-->
<tsak name="wrong_root">
  <component id="source" type="demo.ramp"/>
</tsak>
