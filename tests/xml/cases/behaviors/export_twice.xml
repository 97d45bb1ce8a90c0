<?xml version="1.0"?>
<!-- Exports declared twice, an unknown attribute and a misspelt element; used by
     composite_export_twice.xml. -->
<behavior name="export_twice" mode="fast">
  <input name="in" to="scale.in"/>
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out" too="x"/>
  <output name="out" from="scale.out"/>
  <param name="gain" to="scale.gain"/>
  <param name="gain" to="scale.gain" default="2"/>
  <ouput name="level" from="scale.out"/>
  <component id="scale" type="demo.gain"/>
</behavior>
