<?xml version="1.0"?>
<!-- The soak's task (bench/soak/soak.sh): a 25 Hz wall-clock loop of an image chain and a
     signal chain, whose filter is swapped and re-parameterised every few seconds. -->
<task name="soak" doc="A 25 Hz loop whose components are hot-swapped while it runs.">
  <clock mode="wall" period="0.04"/>
  <!-- As a robot's control loop runs: builds and campaigns beside it do not delay its cycles
       (without it the hour at load 10 missed 0.15 % of them). A warning, not an error, where
       the system refuses it. -->
  <executor realtime_priority="50"/>
  <component id="camera" type="demo.image_source"/>
  <component id="invert" type="demo.invert"/>
  <component id="mean" type="demo.mean_level"/>
  <connect from="camera.image" to="invert.image"/>
  <connect from="invert.image" to="mean.image"/>
  <component id="source" type="demo.ramp"/>
  <component id="filter" type="demo.lowpass"/>
  <component id="limit" type="demo.limit"/>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="limit.in"/>
</task>
