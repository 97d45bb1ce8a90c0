<?xml version="1.0"?>
<!-- Includes loop_b.xml, which includes this file. Used by composite_includes_itself.xml. -->
<behavior name="loop_a">
  <input name="in" to="b.in"/>
  <output name="out" from="b.out"/>
  <behavior id="b" file="loop_b.xml"/>
</behavior>
