<?xml version="1.0"?>
<!-- Includes loop_a.xml, which includes this file. Used by composite_includes_itself.xml. -->
<behavior name="loop_b">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <component id="scale" type="demo.gain"/>
  <behavior id="a" file="loop_a.xml"/>
</behavior>
