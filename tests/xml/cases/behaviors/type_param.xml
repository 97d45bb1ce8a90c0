<?xml version="1.0"?>
<!-- A behavior whose type parameter names a component it does not have (composite_type_param.xml). -->
<behavior name="type_param">
  <input name="in" to="stage.in"/>
  <output name="out" from="stage.out"/>
  <param name="stage_type" type_of="stage"/>
  <param name="other_type" type_of="stag"/>
  <param name="both" to="stage.gain" type_of="stage"/>
  <component id="stage" type="demo.gain"/>
</behavior>
