<?xml version="1.0"?>
<!-- Not well-formed: composite_malformed.xml includes it. -->
<behavior name="malformed">
  <input name="in" to="scale.in"/>
  <component id="scale" type="demo.gain">
</behavior>
