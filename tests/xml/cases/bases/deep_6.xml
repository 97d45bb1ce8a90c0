<!-- A link of the chain extends_too_deep.xml follows. -->
<task extends="deep_7.xml"/>
