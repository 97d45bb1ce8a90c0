<!-- A task extends a task, not a behavior.
     expect: 4: 'behaviors/smoother.xml' is not a task (its root element is <behavior>): a task extends a task (include a behavior with <behavior id="..." file="behaviors/smoother.xml"/>)
-->
<task extends="behaviors/smoother.xml" name="extends_behavior"/>
