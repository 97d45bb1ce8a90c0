<?xml version="1.0"?>
<!-- The outer level of composite_nested_errors.xml: it includes nested_inner.xml twice and
     names an inner parameter and an inner output that do not exist. -->
<composite name="nested_outer">
  <input name="in" to="first.in"/>
  <output name="out" from="second.out"/>
  <param name="gain" to="first.gian second.gain"/>
  <composite id="first" file="nested_inner.xml"/>
  <composite id="second" file="nested_inner.xml"/>
  <connect from="first.outt" to="second.in"/>
</composite>
