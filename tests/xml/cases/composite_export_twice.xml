<!-- Mistakes in a composite file's own elements, reported at its lines: exports declared
     twice, an unknown attribute on the root and on an export, a misspelt element.
     expect: behaviors/export_twice.xml:4: unknown attribute 'mode' on <behavior> (valid attributes: name, doc)
     expect: behaviors/export_twice.xml:6: composite input 'in' is declared twice (first at line 5)
     expect: behaviors/export_twice.xml:7: unknown attribute 'too' on <output> (valid attributes: name, from, doc)
     expect: behaviors/export_twice.xml:8: composite output 'out' is declared twice (first at line 7)
     expect: behaviors/export_twice.xml:10: composite parameter 'gain' is declared twice (first at line 9)
     expect: behaviors/export_twice.xml:11: unknown element <ouput> in a composite (did you mean 'output'?)
-->
<task name="composite_export_twice">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/export_twice.xml"/>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
