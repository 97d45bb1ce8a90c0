<?xml version="1.0"?>
<!-- Includes itself: cannot be expanded. Used by composite_includes_itself.xml. -->
<behavior name="self_including">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <component id="scale" type="demo.gain"/>
  <behavior id="again" file="self_including.xml"/>
</behavior>
