<!-- <clock>, <run> and <executor> are given once: a second one would silently replace the first.
     expect: 11: <clock> is given twice (first at line 7)
     expect: 12: <run> is given twice (first at line 8)
     expect: 13: <executor> is given twice (first at line 9)
-->
<task name="duplicate_settings">
  <clock mode="wall" period="0.02"/>
  <run cycles="100"/>
  <executor threads="2"/>
  <component id="source" type="demo.ramp"/>
  <clock mode="free"/>
  <run duration="5"/>
  <executor threads="1"/>
</task>
