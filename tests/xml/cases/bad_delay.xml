<!-- A delay is a whole number of cycles from 0 to 1000. A bad delay is reported and the
     connection is still made (without delay), so no other error follows from it.
     expect: 16: delay must be a whole number of cycles from 0 to 1000, got '-1'
     expect: 17: delay must be a whole number of cycles from 0 to 1000, got 'one'
     expect: 18: delay must be a whole number of cycles from 0 to 1000, got '1001'
     expect: 19: delay must be a whole number of cycles from 0 to 1000, got '1.5'
     expect: 20: delay must be a whole number of cycles from 0 to 1000, got ''
-->
<task name="bad_delay">
  <component id="source" type="demo.ramp"/>
  <component id="g1" type="demo.gain"/>
  <component id="g2" type="demo.gain"/>
  <component id="g3" type="demo.gain"/>
  <component id="g4" type="demo.gain"/>
  <component id="g5" type="demo.gain"/>
  <connect from="source.value" to="g1.in" delay="-1"/>
  <connect from="g1.out" to="g2.in" delay="one"/>
  <connect from="g2.out" to="g3.in" delay="1001"/>
  <connect from="g3.out" to="g4.in" delay="1.5"/>
  <connect from="g4.out" to="g5.in" delay=""/>
</task>
