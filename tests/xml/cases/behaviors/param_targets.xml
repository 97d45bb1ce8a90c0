<?xml version="1.0"?>
<!-- Exported parameters that map to nothing; used by composite_param_unknown_target.xml. -->
<behavior name="param_targets">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <param name="alpha" to="smoother.alpha"/>
  <param name="gain" to="scale.gian"/>
  <param name="limit" to="scale.gain inner.gian"/>
  <component id="scale" type="demo.gain"/>
  <behavior id="inner" file="smoother.xml"/>
  <connect from="scale.out" to="inner.in"/>
</behavior>
