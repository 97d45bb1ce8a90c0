<?xml version="1.0"?>
<!-- Exports that name components or parameters the composite does not have; used by
     composite_bad_exports.xml, which holds the expected errors. -->
<behavior name="bad_exports">
  <input name="in" to="smoth.in"/>
  <output name="out" from="scale.out"/>
  <output name="raw" from="scael.out"/>
  <param name="alpha" to="smoth.alpha" default="0.2"/>
  <param name="gain" to="scale.gian"/>
  <param name="both" to="smooth.alpha scale.gain"/>
  <component id="smooth" type="demo.lowpass"/>
  <component id="scale" type="demo.gain"/>
  <connect from="smooth.out" to="scale.in"/>
</behavior>
