<?xml version="1.0"?>
<!-- The inner level of composite_nested_errors.xml: a type mismatch of its own. -->
<behavior name="nested_inner">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <output name="level" from="level.mean"/>
  <param name="gain" to="scale.gain" default="1"/>
  <component id="scale" type="demo.gain"/>
  <component id="camera" type="demo.image_source"/>
  <component id="level" type="demo.mean_level"/>
  <connect from="scale.out" to="level.image"/>
</behavior>
