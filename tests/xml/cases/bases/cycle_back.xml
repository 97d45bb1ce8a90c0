<?xml version="1.0"?>
<!-- extends_cycle.xml's base, which extends extends_cycle.xml again. -->
<task extends="../extends_cycle.xml" name="cycle_back"/>
