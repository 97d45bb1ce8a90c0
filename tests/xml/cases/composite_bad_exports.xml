<!-- A composite whose exports name components or parameters it does not have, used twice:
     a mistake in the composite file is reported once, at its line there; what follows from it
     in each use (an inner input left unconnected) is reported per use, with the path.
     expect: behaviors/bad_exports.xml:5: input 'in' maps to unknown component 'smoth' (did you mean 'smooth'?)
     expect: behaviors/bad_exports.xml:7: output 'raw' maps to unknown component 'scael' (did you mean 'scale'?)
     expect: behaviors/bad_exports.xml:8: parameter 'alpha' maps to unknown component 'smoth' (did you mean 'smooth'?)
     expect: behaviors/bad_exports.xml:9: parameter 'gain' maps to 'scale.gian', but demo.gain has no parameter 'gian' (did you mean 'gain'?)
     expect: behaviors/bad_exports.xml:11: required input 'in' of component 'f1/smooth' (demo.lowpass) is not connected (connect it with <connect from="..." to="smooth.in"/>)
     expect: behaviors/bad_exports.xml:11: required input 'in' of component 'f2/smooth' (demo.lowpass) is not connected (connect it with <connect from="..." to="smooth.in"/>)
-->
<task name="composite_bad_exports">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="f1" file="behaviors/bad_exports.xml">
    <param name="gain" value="2"/>
  </behavior>
  <behavior id="f2" file="behaviors/bad_exports.xml"/>
  <connect from="source.value" to="f1.in"/>
  <connect from="f1.out" to="f2.in"/>
  <connect from="f2.raw" to="display.value"/>
</task>
